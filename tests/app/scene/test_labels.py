"""The scene's labels as drawn: each by what it names, or joined to it by a leader line."""

import numpy as np
import pytest
import pyvista as pv

from app.core.lesson import Lesson
from app.io import models
from app.scene.scene import Scene
from tests.app.scene.label_boxes import assert_by_their_points, drawn_boxes

#: The scene's size in the window, its DPI and whether it presents, as measured at each screen.
SCREENS = {
    "1024x768": ((731, 396), 72, False),
    "1366x768": ((978, 396), 72, False),
    "1920x1080 x1.5": ((1143, 864), 108, False),
    "1024x768 presentation": ((394, 768), 72, True),
    "1366x768 presentation": ((736, 768), 72, True),
    "1920x1080 x1.5 presentation": ((1162, 1092), 108, True),
}
LESSONS = {
    "default": Lesson(point=(0.2, 0.0, 0.0), direction=(1, 1, 1), angle=60.0),
    "off origin": Lesson(point=(2.0, 1.0, 0.0), direction=(1, 1, 1), angle=90.0),
}


@pytest.fixture
def screen_scene(request):
    size, dpi, presentation = SCREENS[request.param]
    plotter = pv.Plotter(off_screen=True, window_size=size)
    plotter.render_window.SetDPI(dpi)
    scene = Scene(plotter)
    scene.captions = presentation
    scene.set_presentation(presentation)
    yield scene
    plotter.close()


@pytest.mark.parametrize("screen_scene", list(SCREENS), indirect=True)
@pytest.mark.parametrize("name", list(LESSONS))
def test_every_label_is_by_its_point_or_led_to_it_at_every_step(screen_scene, name):
    scene = screen_scene
    lesson = LESSONS[name]
    scene.show(lesson, models.builtin_model(lesson.model))
    scene.plotter.screenshot(return_img=True)  # past pyvista's reset of the first render
    scene.fit_camera()
    for step in range(8):
        scene.show(lesson.replace(step=step))
        scene.plotter.screenshot(return_img=True)
        assert_by_their_points(scene, f"{name}, step {step}")


def _carried_scene(size=(731, 396)):
    plotter = pv.Plotter(off_screen=True, window_size=size)
    scene = Scene(plotter)
    lesson = LESSONS["default"]
    scene.show(lesson, models.builtin_model(lesson.model))
    plotter.screenshot(return_img=True)  # past pyvista's reset of the first render
    scene.fit_camera()
    return scene, lesson


def _count_layouts(monkeypatch):
    """A list that grows by one at each search for the labels' places."""
    import app.scene.labels as labels_module

    searches = []
    search = labels_module.place_labels

    def counted(*args, **kwargs):
        searches.append(1)
        return search(*args, **kwargs)

    monkeypatch.setattr(labels_module, "place_labels", counted)
    return searches


def test_a_new_angle_carries_the_labels_with_their_points_without_a_new_layout(monkeypatch):
    scene, lesson = _carried_scene()
    try:
        searches = _count_layouts(monkeypatch)
        scene.plotter.render()
        assert searches == [], "nothing changed: the last layout stands"
        before = scene.labels.boxes()
        points = dict(
            zip(
                before,
                scene.labels.project(np.array([scene.labels.anchor(key) for key in before])),
                strict=True,
            )
        )
        scene.show(lesson.replace(angle=75.0))
        assert searches == [], "a new angle is no new layout"
        after = scene.labels.boxes()
        assert set(after) == set(before)
        assert scene.labels.actor("angle_0").GetInput() == "θ = 75.0°"
        moved = []
        for key, box in after.items():
            x, y = scene.labels.project(scene.labels.anchor(key)[None, :])[0]
            shift = np.array([x, y]) - points[key]
            # Each label moved with its point, its corner by as much, or stayed with it.
            np.testing.assert_allclose(
                (box.x0, box.y0), np.array((before[key].x0, before[key].y0)) + shift, atol=1e-6
            )
            if np.abs(shift).max() > 0.5:
                moved.append(key)
        assert "angle_0" in moved, "the θ value moves along its growing arc"
        assert after["world_0"] == before["world_0"], "X stands in the world"
        # The actors are drawn where the boxes say.
        scene.plotter.screenshot(return_img=True)
        for key, (x0, y0, _, _) in drawn_boxes(scene).items():
            assert (x0, y0) == pytest.approx((after[key].x0, after[key].y0), abs=1.0), key
    finally:
        scene.plotter.close()


@pytest.mark.parametrize("change", ["step", "camera", "size", "axis", "font"])
def test_a_new_step_camera_size_axis_or_font_lays_the_labels_out_again(monkeypatch, change):
    scene, lesson = _carried_scene()
    try:
        searches = _count_layouts(monkeypatch)
        if change == "step":
            scene.show(lesson.replace(step=2))
        elif change == "camera":
            scene.plotter.camera.azimuth = 20.0
            scene.plotter.render()
        elif change == "size":
            scene.plotter.window_size = (600, 380)
            scene.plotter.render()
        elif change == "axis":
            scene.show(lesson.replace(direction=(1.0, 0.0, 1.0)))
        else:
            scene.set_presentation(True)
            scene.plotter.render()
        assert searches == [1], change
    finally:
        scene.plotter.close()


def test_a_label_out_of_view_shows_neither_its_words_nor_their_veil():
    scene, _ = _carried_scene()
    try:
        veiled = scene.labels.actor("ghost_0").GetTextProperty()
        assert scene.labels.actor("ghost_0").GetVisibility() and veiled.GetOpacity() == 1.0
        assert veiled.GetBackgroundOpacity() == pytest.approx(0.6)
        # Turned away from everything: each label's point is out of view.
        camera = scene.plotter.camera
        focal, position = np.array(camera.focal_point), np.array(camera.position)
        camera.focal_point = tuple(position + (position - focal))
        scene.plotter.render()
        assert scene.labels.boxes() == {}, "every label is out of view"
        assert veiled.GetOpacity() == 0.0
        assert veiled.GetBackgroundOpacity() == 0.0, "the veil stays behind as an empty box"
        image = scene.plotter.screenshot(return_img=True)
        background = image[0, 0]
        assert (np.abs(image.astype(int) - background).max(axis=2) < 8).mean() > 0.99
        camera.focal_point = tuple(focal)
        scene.plotter.render()
        assert veiled.GetOpacity() == 1.0 and veiled.GetBackgroundOpacity() == pytest.approx(0.6)
    finally:
        scene.plotter.close()
