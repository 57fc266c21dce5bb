"""Placing the axis in the scene: the handles' drags and snapping, and picking on the model."""

import numpy as np
import pytest
import pyvista as pv
from PySide6.QtCore import QPointF

import freerot as fr
from app.qt.picking import display_point
from app.scene.handles import snap_direction


def drag(window, widget_index, centre):
    handles = window.handles
    (handles._moved_point if widget_index == 0 else handles._moved_tip)(tuple(centre))
    window.apply_pending_axis()


def test_dragging_the_tip_turns_the_axis_and_the_panels_follow(window, qtbot):
    u = np.array(window.state.lesson.point)
    drag(window, 1, u + np.array([0.0, 0.0, 2.0]))
    assert window.state.lesson.direction == (0.0, 0.0, 2.0)
    assert window.axis_editor.direction.boxes[2].value() == 2.0
    # The frame panel is a tab behind Steps: it catches up when its tab is chosen.
    window.docks["frame"].raise_()
    qtbot.waitUntil(lambda: window.frame_panel.frame.text_at(2, 2) == "1.0000", timeout=2000)
    tip = np.array(window.handles.tip_widget.GetCenter())
    np.testing.assert_allclose(tip, u + window.handles.length * np.array([0.0, 0.0, 1.0]))


def test_dragging_u_moves_the_axis_and_keeps_its_direction(window):
    before = window.state.axis.direction
    drag(window, 0, (0.5, -0.25, 1.0))
    assert window.state.lesson.point == (0.5, -0.25, 1.0)
    np.testing.assert_allclose(window.state.axis.direction, before)
    place = window.scene.placement
    along = place.arrow_end - place.arrow_start
    offset = np.array([0.5, -0.25, 1.0]) - place.arrow_start
    distance = np.linalg.norm(np.cross(along, offset)) / np.linalg.norm(along)
    assert distance < 1e-12, "the arrow passes through the new u"


def test_the_handles_follow_the_fields(window):
    window.state.set_axis((1.0, 2.0, 3.0), (0.0, 1.0, 0.0))
    np.testing.assert_allclose(window.handles.point_widget.GetCenter(), (1.0, 2.0, 3.0))
    tip = np.array(window.handles.tip_widget.GetCenter())
    np.testing.assert_allclose(tip - (1.0, 2.0, 3.0), (0.0, window.handles.length, 0.0), atol=1e-12)


def test_drags_are_applied_once_per_frame(window, qtbot):
    changes = []
    window.state.changed.connect(changes.append)
    u = np.array(window.state.lesson.point)
    for z in np.linspace(0.5, 2.0, 20):
        window.handles._moved_tip(tuple(u + (0.0, 0.3, z)))
    qtbot.waitUntil(lambda: window.scene_input.pending_axis is None, timeout=1000)
    assert len(changes) == 1
    np.testing.assert_allclose(window.state.lesson.direction, (0.0, 0.3, 2.0))


def test_shift_snaps_to_15_degree_steps_and_onto_world_axes(window, monkeypatch):
    monkeypatch.setattr(window.handles, "shift_pressed", lambda: True)
    u = np.array(window.state.lesson.point)
    drag(window, 1, u + (0.05, -0.02, 1.0))
    assert window.state.lesson.direction == (0.0, 0.0, 1.0), "exactly +Z"
    assert snap_direction((1.0, 0.02, 0.0)) == (1.0, 0.0, 0.0)
    x, y, z = snap_direction((1.0, 1.0, 1.0))
    assert np.degrees(np.arctan2(y, x)) == pytest.approx(45.0)
    assert np.degrees(np.arcsin(z)) == pytest.approx(30.0)


def test_the_handles_hide_while_a_step_is_shown(window):
    window.state.set_step(3)
    assert not window.handles.point_widget.GetEnabled()
    window.state.set_step(0)
    assert window.handles.point_widget.GetEnabled()
    window.handles_action.setChecked(False)
    assert not window.handles.tip_widget.GetEnabled()


def centre_on_screen(window):
    """Display coordinates of the model's centre, which the model covers in the default view."""
    renderer = window.plotter.renderer
    renderer.SetWorldPoint(*window.scene.placement.centre, 1.0)
    renderer.WorldToDisplay()
    x, y, _ = renderer.GetDisplayPoint()
    return x, y


def test_picking_sets_u_to_a_point_on_the_surface(window, qtbot):
    window.state.set_model("die")
    window.state.set_angle(0.0)
    window.plotter.render()
    window.picker.start("point")
    assert "Click on the model" in window.statusBar().currentMessage()
    assert window.picker.click(*centre_on_screen(window))
    point = np.array(window.state.lesson.point)
    mesh = pv.wrap(window.scene.actors["model"].GetMapper().GetInput())
    _, closest = mesh.find_closest_cell(point, return_closest_point=True)
    assert np.linalg.norm(np.asarray(closest) - point) < 1e-6, "u lies on the surface"
    assert "picked" in window.scene.actors
    assert window.picker.mode == ""


def test_two_picked_points_set_the_axis_through_them(window):
    window.state.set_model("letter F")
    window.state.set_angle(0.0)
    window.plotter.render()
    x, y = centre_on_screen(window)
    window.picker.start("two")
    assert window.picker.click(x - 20, y)
    assert "second point" in window.statusBar().currentMessage()
    assert window.picker.click(x + 20, y + 15)
    direction = fr.Axis((0, 0, 0), window.state.lesson.direction).direction
    assert np.all(np.isfinite(direction))
    assert window.picker.mode == ""


def test_a_click_beside_the_model_changes_nothing(window):
    before = window.state.lesson
    window.picker.start("orbit")
    assert not window.picker.click(2.0, 2.0)
    assert window.state.lesson == before and window.picker.mode == "orbit"
    window.menu_bar.escape()
    assert window.picker.mode == ""


def test_a_real_click_picks_where_the_cursor_is(window, qtbot):
    from PySide6.QtCore import QPoint, Qt

    window.state.set_model("die")
    window.state.set_angle(0.0)
    window.plotter.render()
    x, y = centre_on_screen(window)
    ratio = window.plotter.devicePixelRatioF()
    at = QPoint(round(x / ratio), round(window.plotter.height() - y / ratio))
    camera = window.plotter.camera_position
    window.picker.start("point")
    qtbot.mouseClick(window.plotter, Qt.MouseButton.LeftButton, pos=at)
    assert window.picker.mode == "", "the click was taken"
    assert window.plotter.camera_position == camera, "the camera did not turn"
    assert "picked" in window.scene.actors


def test_display_points_use_the_widgets_own_pixel_ratio(window, monkeypatch):
    widget = window.plotter
    monkeypatch.setattr(widget, "devicePixelRatioF", lambda: 2.0)
    x, y = display_point(widget, QPointF(10.0, 5.0))
    assert (x, y) == (20.0, (widget.height() - 5.0) * 2.0)


def test_p_is_picked_on_the_model_apart_from_the_orbit_point_and_undone_in_one_step(window, qtbot):
    window.state.set_model("die")
    window.state.set_angle(0.0)
    window.plotter.render()
    orbit = window.scene.placement.orbit_point.copy()
    window.frame_panel.probe_row.pick.click()
    assert window.picker.mode == "probe"
    assert window.picker.click(*centre_on_screen(window))
    p = np.array(window.state.lesson.probe_point)
    mesh = pv.wrap(window.scene.actors["model"].GetMapper().GetInput())
    _, closest = mesh.find_closest_cell(p, return_closest_point=True)
    assert np.linalg.norm(np.asarray(closest) - p) < 1e-6, "p lies on the surface"
    np.testing.assert_allclose(window.scene.placement.orbit_point, orbit)
    # The §1 panel, behind another tab, catches up when its tab is chosen.
    window.docks["plane"].raise_()
    qtbot.waitUntil(
        lambda: np.allclose(window.plane_panel.turn.coordinates.p, p, rtol=0, atol=1e-12),
        timeout=2000,
    )
    assert window.scene.actors["probe"].GetVisibility()
    window.history.stack.undo()
    assert window.state.lesson.probe_point is None
    assert not window.scene.actors["probe"].GetVisibility()
