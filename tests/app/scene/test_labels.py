"""The scene's labels as drawn: each by what it names, or joined to it by a leader line."""

import pytest
import pyvista as pv

from app.core.lesson import Lesson
from app.io import models
from app.scene.scene import Scene
from tests.app.scene.label_boxes import assert_by_their_points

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
