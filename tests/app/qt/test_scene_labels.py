"""The scene's labels in the window, as drawn: apart, inside the scene, off the handles.

Across modules: ``app.scene.labels`` and ``app.core.label_layout`` as the window
shows them, with the handles of ``app.scene.handles``.
"""

import numpy as np
import pytest
from PySide6.QtWidgets import QApplication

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


def test_a_drag_of_the_angle_carries_the_labels_and_lays_them_out_again_at_rest(
    window, qtbot, monkeypatch
):
    import app.scene.labels as labels_module
    from app.qt.widgets.angle_control import TICKS_PER_DEGREE

    renderer = window.scene.plotter.renderer
    sizes = [tuple(renderer.GetSize())]
    #: For each search for the labels' places, whether the view had a new size.
    searches = []
    search = labels_module.place_labels

    def counted(*args, **kwargs):
        sizes.append(tuple(renderer.GetSize()))
        searches.append(sizes[-1] != sizes[-2])
        return search(*args, **kwargs)

    monkeypatch.setattr(labels_module, "place_labels", counted)
    # The handles come after the first frame, and the labels keep off them.
    qtbot.waitUntil(lambda: len(_handle_discs(window)) == 2, timeout=3000)
    window.scene.plotter.render()
    searches.clear()
    slider = window.angle_control.slider
    for degrees in range(62, 120, 4):
        slider.setValue(round(degrees * TICKS_PER_DEGREE))
        QApplication.processEvents()
    assert window.scene.labels.actor("angle_0").GetInput() == "θ = 118.0°"
    # The window may still be settling its docks: only a new size of the view lays out.
    assert all(searches), "each new angle carries the labels laid out before the drag"
    during = len(searches)
    qtbot.waitUntil(lambda: len(searches) > during, timeout=3000)
    assert searches[during:] == [False], "once at rest, the labels are laid out again, once"
    _check(window, "at rest after a drag of the angle")
