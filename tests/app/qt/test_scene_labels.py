"""The scene's labels in the window, as drawn: apart, inside the scene, off the handles.

Across modules: ``app.scene.labels`` and ``app.core.label_layout`` as the window
shows them, with the handles of ``app.scene.handles``.
"""

import numpy as np
import pytest

from tests.app.scene.label_boxes import assert_apart_and_inside, assert_by_their_points, drawn_boxes


def _handle_discs(window):
    """The shown handles' centres on the screen and their radii there, in pixels."""
    renderer = window.scene.plotter.renderer
    up = np.array(renderer.GetActiveCamera().GetViewUp())

    def display(point):
        renderer.SetWorldPoint(*point, 1.0)
        renderer.WorldToDisplay()
        return np.array(renderer.GetDisplayPoint()[:2])

    discs = []
    for widget in window.handles.widgets:
        if widget.GetEnabled():
            centre = np.array(widget.GetCenter())
            xy = display(centre)
            discs.append((xy, np.linalg.norm(display(centre + widget.GetRadius() * up) - xy)))
    return discs


def _check(window, where):
    scene = window.scene
    boxes = assert_apart_and_inside(drawn_boxes(scene), scene.plotter.renderer.GetSize(), where)
    for (cx, cy), radius in _handle_discs(window):
        for key, (x0, y0, x1, y1) in boxes.items():
            nearest = np.array([min(max(cx, x0), x1), min(max(cy, y0), y1)])
            assert np.linalg.norm(nearest - (cx, cy)) >= radius, (where, key, "on a handle")


def test_labels_as_drawn_keep_apart_inside_the_scene_and_off_the_handles(window):
    window.resize(1024, 768)
    window.scene.plotter.render()
    assert len(_handle_discs(window)) == 2, "the handles are shown at rest"
    _check(window, "default")
    window.presentation.enter()
    window.scene.plotter.render()
    _check(window, "presentation")
    window.state.set_step(3)
    window.scene.plotter.render()
    _check(window, "presentation, step 3")
    window.presentation.leave()


@pytest.mark.parametrize("size", [(1024, 768), (1366, 768)])
def test_in_the_window_every_label_is_by_its_point_or_led_to_it_at_every_step(window, qtbot, size):
    window.resize(*size)
    for point, degrees in (((0.2, 0.0, 0.0), 60.0), ((2.0, 1.0, 0.0), 90.0)):
        window.state.set_turn(point, (1, 1, 1), degrees)
        window.scene.fit_camera()
        for step in range(8):
            window.state.set_step(step)
            qtbot.waitUntil(lambda: window.scene.lesson == window.state.lesson)
            window.scene.plotter.render()
            where = f"{size}, u = {point}, step {step}"
            assert_by_their_points(window.scene, where)
            _check(window, where)
