"""The camera's framing: below the caption, and a single picture's by the pose it shows."""

import numpy as np
import pytest
import pyvista as pv

from app.core.lesson import Lesson
from app.core.placement import AXIS_REACH, model_matrix
from app.io import models
from app.scene.offscreen import OffscreenScene
from app.scene.scene import Scene

LESSON = Lesson(point=(0.2, 0.0, 0.0), direction=(1, 1, 1), angle=60.0)


def _guide_points(scene):
    """Points along the Z guide as drawn, in the world."""
    low, high = scene.actors["guide_z"].GetBounds()[4:]
    return np.column_stack((np.zeros(50), np.zeros(50), np.linspace(low, high, 50)))


def _under_caption(scene, points):
    (caption,) = scene.labels.keep_clear()
    xy = scene.labels.project(points)
    return (xy[:, 0] >= caption.x0) & (xy[:, 0] <= caption.x1) & (xy[:, 1] >= caption.y0)


@pytest.mark.parametrize("size", [(620, 768), (1024, 768)])
def test_the_caption_covers_no_step_guide_in_presentation(size):
    # (620, 768): the scene beside presentation's column on a 1024x768 projector;
    # (1024, 768): freerot render --presentation at that size.
    plotter = pv.Plotter(off_screen=True, window_size=size)
    try:
        scene = Scene(plotter)
        # As the window: shown and fitted first, then presented, with its caption.
        scene.show(LESSON, models.builtin_model(LESSON.model))
        plotter.screenshot(return_img=True)
        scene.fit_camera()
        before = scene.camera()
        scene.captions = True
        scene.set_presentation(True)
        for step in (3, 4):
            scene.show(LESSON.replace(step=step))
            plotter.screenshot(return_img=True)
            guide = _guide_points(scene)
            assert not _under_caption(scene, guide).any(), (size, step)
            xy = scene.labels.project(guide)
            assert np.all((xy >= 0) & (xy <= size)), "and the guide is in view"
        scene.captions = False
        scene.refresh_caption(scene.lesson)
        assert scene.camera() == before, "leaving, the camera is the one fitted before"
    finally:
        plotter.close()


def _model_extent(offscreen, lesson):
    """The model's larger side on the picture, as a share of its height."""
    points = np.asarray(offscreen.scene.mesh.points)[::10]
    matrix = model_matrix(lesson)
    xy = offscreen.scene.labels.project(points @ matrix[:3, :3].T + matrix[:3, 3])
    return float(np.ptp(xy, axis=0).max()) / offscreen.plotter.window_size[1]


#: u, and the least share of the picture's height the model's larger side takes at any step.
#: u = (10, 0, 0) puts the axis 8 to 10 model radii from the model, which must show as well.
FAR = [((6.0, 4.0, 0.0), 0.15), ((0.0, 10.0, 0.0), 0.15), ((7.0, 7.0, 0.0), 0.15)]
FAR += [((10.0, 0.0, 0.0), 0.12), ((0.0, 0.0, 10.0), 0.14)]


@pytest.mark.parametrize(("point", "share"), FAR)
def test_a_picture_alone_frames_its_pose_and_the_axis_beside_it_large(point, share):
    mesh = models.model_mesh(LESSON.model)
    width, height = 1280, 800
    with OffscreenScene((width, height)) as offscreen:
        for step in range(8):
            lesson = LESSON.replace(point=point, angle=30.0, step=step)
            offscreen.draw(lesson, mesh, alone=True)
            assert _model_extent(offscreen, lesson) >= share, (point, step)
            # The axis as drawn at this step, where it passes the model, is in the picture.
            scene, place = offscreen.scene, offscreen.scene.placement
            carried = np.eye(4) if step == 0 else model_matrix(lesson)
            u = carried[:3, :3] @ np.asarray(point) + carried[:3, 3]
            c = carried[:3, :3] @ place.frame[:, 2]
            centre = model_matrix(lesson)[:3, :3] @ place.centre + model_matrix(lesson)[:3, 3]
            foot = u + ((centre - u) @ c) * c
            reach = AXIS_REACH * place.radius
            xy = scene.labels.project(np.array([foot - reach * c, foot, foot + reach * c]))
            assert np.all((xy >= 0) & (xy <= (width, height))), (point, step, "the axis")
            (caption,) = scene.labels.keep_clear()
            assert np.all(xy[:, 1] <= caption.y0), (point, step, "under the caption")


@pytest.mark.parametrize("presentation", [False, True])
def test_a_film_keeps_one_camera_for_every_step_whatever_its_caption_says(presentation):
    mesh = models.model_mesh(LESSON.model)
    with OffscreenScene((640, 400), presentation) as offscreen:
        cameras = set()
        for step in range(8):
            offscreen.draw(LESSON.replace(step=step), mesh)
            cameras.add(offscreen.scene.camera())
        assert len(cameras) == 1


@pytest.mark.parametrize(("point", "refits"), [((3.0, 0.0, 0.0), True), ((0.0, 3.0, 0.0), False)])
def test_a_turn_refits_a_fitted_camera_only_when_the_steps_would_leave_the_view(
    scene, point, refits
):
    lesson = LESSON.replace(point=point, direction=(0.0, 0.0, 1.0), angle=0.0)
    scene.show(lesson, models.model_mesh(lesson.model), render=False)
    scene.fit_camera(render=False)
    fitted = scene.camera()
    width, height = scene.plotter.window_size
    moved = False
    for angle in range(0, 181, 10):
        scene.show(lesson.replace(angle=float(angle)), render=False)
        moved = moved or scene.camera() != fitted
        # Whether refitted or kept, the camera holds what a fit frames at this angle.
        xy = scene.labels.project(scene.framed_points())
        assert np.all((xy >= 0) & (xy <= (width, height))), angle
    assert moved == refits
