"""The world axes: a line through the camera is cut to the part in front of it."""

import numpy as np
import pytest

from app.core.lesson import Lesson
from app.scene.parts.world_axes import in_front


def test_a_segment_across_the_near_plane_keeps_only_its_part_in_front():
    eye, forward = np.zeros(3), np.array([1.0, 0.0, 0.0])
    ends = in_front(np.array([-2.0, 0.0, 0.0]), np.array([3.0, 1.0, 0.0]), eye, forward, 0.5)
    assert ends[0][0] == pytest.approx(0.5) and ends[0][1] == pytest.approx(0.5)
    np.testing.assert_array_equal(ends[1], [3.0, 1.0, 0.0])


@pytest.mark.parametrize("xs", [(1.0, 4.0), (-4.0, -1.0)])
def test_a_segment_wholly_in_front_or_behind_is_left_as_it_is(xs):
    start, end = np.array([xs[0], 0.2, 0.0]), np.array([xs[1], -0.3, 0.0])
    ends = in_front(start, end, np.zeros(3), np.array([1.0, 0.0, 0.0]), 0.5)
    np.testing.assert_array_equal(ends, [start, end])


def _depths(scene, role):
    camera = scene.plotter.camera
    points = np.asarray(scene.actors[role].GetMapper().GetInput().GetPoints().GetData())
    forward = np.array(camera.direction)
    return (points - np.array(camera.position)) @ forward


def test_the_axis_through_the_camera_sends_no_end_behind_it(scene):
    # The camera on the X axis, inside its span, looking back along it: a zoom far in
    # along X. OpenGL widened this line into a band across the view.
    reach = float(
        np.asarray(scene.actors["world_x"].GetMapper().GetInput().GetPoints().GetData())[1, 0]
    )
    camera = scene.plotter.camera
    camera.position = (0.6 * reach, 0.0, 0.0)
    camera.focal_point = (0.6 * reach - 1.0, 0.0, -0.05)
    camera.up = (0.0, 0.0, 1.0)
    scene.plotter.reset_camera_clipping_range()
    scene.plotter.screenshot(return_img=True)
    for role in ("world_x", "world_y", "world_z"):
        depths = _depths(scene, role)
        assert np.all(depths > 0) or np.all(depths < 0), (role, depths)
    np.testing.assert_allclose(np.sort(_depths(scene, "world_x")).max(), 1.6 * reach, rtol=0.01)


def test_an_axis_in_front_of_the_camera_is_drawn_whole(scene):
    scene.show(Lesson(angle=40.0), render=False)
    scene.plotter.screenshot(return_img=True)
    points = np.asarray(scene.actors["world_y"].GetMapper().GetInput().GetPoints().GetData())
    assert -points[0][1] == points[1][1] > 0
    np.testing.assert_array_equal(points[:, [0, 2]], 0.0)


def _line(scene, role):
    return np.asarray(scene.actors[role].GetMapper().GetInput().GetPoints().GetData()).copy()


def test_a_camera_moved_after_a_redraw_cuts_the_axis_again(scene):
    scene.show(Lesson(angle=40.0), render=False)
    scene.plotter.render_window.Render()
    whole = _line(scene, "world_x")
    reach = float(whole[1, 0])
    before = scene.camera()
    camera = scene.plotter.camera
    camera.position = (0.6 * reach, 0.0, 0.0)
    camera.focal_point = (0.6 * reach - 1.0, 0.0, -0.05)
    scene.plotter.reset_camera_clipping_range()
    scene.plotter.render_window.Render()
    depths = _depths(scene, "world_x")
    assert np.all(depths > 0), depths
    # And back where it was, the whole line again.
    scene.set_camera(before)
    scene.plotter.render_window.Render()
    np.testing.assert_array_equal(_line(scene, "world_x"), whole)
