"""The named camera views look where their names say."""

import numpy as np
import pytest

import freerot as fr
from app.core.camera_views import VIEWS, camera_for, fit, keeps_view, view_direction
from app.core.lesson import Lesson

EXPECTED = {
    "x": ((1, 0, 0), (0, 0, 1)),
    "y": ((0, 1, 0), (0, 0, 1)),
    "z": ((0, 0, 1), (0, 1, 0)),
    "iso": (np.array([1, -1, 1]) / np.sqrt(3), np.array([-1, 1, 2]) / np.sqrt(6)),
}


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_world_views(name):
    towards, up = view_direction(name, Lesson())
    np.testing.assert_allclose(towards, EXPECTED[name][0], atol=1e-15)
    np.testing.assert_allclose(up, EXPECTED[name][1], atol=1e-15)


@pytest.mark.parametrize("direction", [(1, 1, 1), (0, 0, -1), (1e-9, 0, 1), (3, -2, 0.5)])
def test_along_the_axis_looks_down_c_with_a_right_and_b_up(direction):
    lesson = Lesson(point=(1, 2, 3), direction=direction)
    towards, up = view_direction("axis", lesson)
    frame = fr.frame_from_axis(lesson.axis.direction)
    np.testing.assert_allclose(towards, lesson.axis.direction, atol=1e-15)
    np.testing.assert_allclose(up, frame[:, 1], atol=1e-15)
    # The screen's right is the direction of projection crossed with up: a.
    np.testing.assert_allclose(np.cross(-towards, up), frame[:, 0], atol=1e-15)


def test_every_view_is_a_unit_direction_with_a_perpendicular_up():
    for name in VIEWS:
        towards, up = view_direction(name, Lesson(direction=(0.3, -1, 2)))
        assert np.linalg.norm(towards) == pytest.approx(1.0)
        assert np.linalg.norm(up) == pytest.approx(1.0)
        assert abs(towards @ up) < 1e-15


def test_camera_for_stands_at_the_distance_along_the_view():
    position, focal, up = camera_for("z", Lesson(), np.array([1.0, 2.0, 3.0]), 10.0)
    assert position == (1.0, 2.0, 13.0) and focal == (1.0, 2.0, 3.0) and up == (0.0, 1.0, 0.0)


def test_an_unknown_view_is_refused():
    with pytest.raises(ValueError, match="view: expected one of axis, x, y, z, iso, got 'w'"):
        view_direction("w", Lesson())


def test_a_view_is_kept_through_zoom_and_pan_but_not_a_turn_by_hand():
    lesson = Lesson(direction=(1, 2, 2))
    camera = camera_for("axis", lesson, np.array([1.0, 0.0, 0.0]), 5.0)
    assert keeps_view("axis", lesson, camera)
    position, focal, up = (np.array(v) for v in camera)
    closer = camera_for("axis", lesson, focal + (0.3, 0.1, 0.0), 2.0)
    assert keeps_view("axis", lesson, closer), "zoom and pan keep the view"
    turned = fr.matrix_from_axis_angle(up, 0.5, degrees=True)
    assert not keeps_view("axis", lesson, (tuple(turned @ position), camera[1], camera[2]))
    rolled = fr.matrix_from_axis_angle(position - focal, 0.5, degrees=True) @ up
    assert not keeps_view("axis", lesson, (camera[0], camera[1], tuple(rolled)))
    assert not keeps_view("axis", lesson.replace(direction=(1, 2, 2.01)), camera)
    assert keeps_view("z", lesson, camera_for("z", lesson, focal, 3.0))


def _projected(camera, scale, points, view_angle, aspect, parallel):
    position, focal, up = (np.array(v) for v in camera)
    towards = (position - focal) / np.linalg.norm(position - focal)
    right = np.cross(up, towards)
    relative = points - position
    depth = -(relative @ towards)
    x, y = relative @ right, relative @ up
    if parallel:
        return x / (scale * aspect), y / scale
    slope = np.tan(np.radians(view_angle) / 2)
    return x / (depth * slope * aspect), y / (depth * slope)


@pytest.mark.parametrize("parallel", [False, True])
@pytest.mark.parametrize("aspect", [0.5, 4 / 3, 2.4])
def test_fit_shows_every_point_and_touches_the_margin(parallel, aspect):
    rng = np.random.default_rng(7)
    points = rng.normal(size=(200, 3)) * (1.0, 3.0, 0.2) + (50.0, 0.0, 0.0)
    towards, up = view_direction("iso", Lesson())
    camera, scale = fit(points, towards, up, 30.0, aspect, margin=1.1)
    x, y = _projected(camera, scale, points, 30.0, aspect, parallel)
    reach = max(np.abs(x).max(), np.abs(y).max())
    # In view with the margin, and no larger than needed: one point is at the margin.
    assert reach <= 1 / 1.1 + 1e-9
    if parallel:
        assert reach == pytest.approx(1 / 1.1)
    else:
        assert reach > 0.8 / 1.1
    np.testing.assert_allclose(
        (np.array(camera[0]) - camera[1]) / np.linalg.norm(np.subtract(camera[0], camera[1])),
        towards,
        atol=1e-12,
    )
