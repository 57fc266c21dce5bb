"""The frame panel on a bare RotationState: the construction and section 4's point in the frame."""

import numpy as np
from PySide6.QtWidgets import QLabel

import freerot as fr
from app.qt.controls.numbers import vector
from app.qt.widgets.frame_panel import FramePanel


def test_frame_panel_shows_the_construction(qtbot, state):
    panel = FramePanel(state)
    qtbot.addWidget(panel)
    state.set_axis((0, 0, 0), (0, 0, 1))
    assert "Z was chosen" not in panel.helper.text()
    assert panel.helper.text().startswith("v2 = (1, 0, 0): X was chosen")
    assert [panel.frame.text_at(i, i) for i in range(3)] == ["1.0000"] * 3
    assert "AᵀA = I" in panel.checks.text() and "ε" in panel.checks.text()


def test_the_frame_panel_shows_section_4_both_ways_for_the_orbit_point(qtbot, state):
    state.set_lesson(state.lesson.replace(point=(1, 2, 3), direction=(1, 2, 2)))
    state.set_orbit_point((0.5, 0.25, -2.0))
    panel = FramePanel(state)
    qtbot.addWidget(panel)
    section = panel.point_in_frame
    frame = fr.frame_from_axis(state.axis.direction)
    x = fr.to_frame(frame, state.axis.point, np.array([0.5, 0.25, -2.0]))
    back = fr.from_frame(frame, state.axis.point, x)
    np.testing.assert_allclose(back, (0.5, 0.25, -2.0), atol=1e-15)
    assert f"<b>{vector(x)}</b>" in section.to_frame.text()
    assert f"<b>{vector(back)}</b>" in section.from_frame.text()
    assert "c = v1 is the new Z" in " ".join(w.text() for w in section.findChildren(QLabel))
    section.show_in_scene.setChecked(True)
    assert state.lesson.view.coordinates
    state.set_orbit_point((3.0, 0.0, 0.0))
    x = fr.to_frame(frame, state.axis.point, np.array([3.0, 0.0, 0.0]))
    assert f"<b>{vector(x)}</b>" in section.to_frame.text()


def test_p_is_the_orbit_point_until_typed_and_both_panels_follow_it(qtbot, state):
    from app.qt.widgets.plane_panel import PlanePanel

    state.set_lesson(state.lesson.replace(point=(1, 2, 3), direction=(1, 2, 2)))
    state.set_orbit_point((0.5, 0.25, -2.0))
    frame_panel, plane_panel = FramePanel(state), PlanePanel(state)
    for panel in (frame_panel, plane_panel):
        qtbot.addWidget(panel)
        panel.show()
    row = frame_panel.probe_row
    assert row.value() == (0.5, 0.25, -2.0) and not row.follow.isEnabled()
    row.boxes[2].setValue(4.0)
    assert state.lesson.probe_point == (0.5, 0.25, 4.0)
    assert state.lesson.orbit_point == (0.5, 0.25, -2.0), "the orbit point stays"
    x = fr.to_frame(fr.frame_from_axis(state.axis.direction), state.axis.point, (0.5, 0.25, 4.0))
    qtbot.waitUntil(
        lambda: f"<b>{vector(x)}</b>" in frame_panel.point_in_frame.to_frame.text(), timeout=2000
    )
    # Each panel is redrawn at most ten times a second: the other may come a little later.
    qtbot.waitUntil(lambda: not plane_panel.updates.pending, timeout=2000)
    np.testing.assert_allclose(plane_panel.turn.coordinates.x, x, atol=1e-15)
    assert plane_panel.probe_row.value() == (0.5, 0.25, 4.0)
    assert plane_panel.probe_row.follow.isEnabled()
    plane_panel.probe_row.follow.click()
    assert state.lesson.probe_point is None
    qtbot.waitUntil(lambda: row.value() == (0.5, 0.25, -2.0), timeout=2000)
    with qtbot.waitSignal(plane_panel.probe_row.pick_requested):
        plane_panel.probe_row.pick.click()
