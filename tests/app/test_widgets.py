"""Each panel on a bare RotationState, with no window."""

import numpy as np
import pytest

import freerot as fr
from app.animation import Animator
from app.widgets.angle_control import AngleControl
from app.widgets.axis_editor import AxisEditor
from app.widgets.common import number
from app.widgets.frame_panel import FramePanel
from app.widgets.matrix_panel import MatrixPanel, symbolic_entry


def test_axis_editor_sends_edits_to_the_state(qtbot, state):
    editor = AxisEditor(state)
    qtbot.addWidget(editor)
    editor.direction.boxes[0].setValue(2.0)
    assert state.lesson.direction == (2.0, 1.0, 1.0)
    editor.point.boxes[2].setValue(-1.5)
    assert state.lesson.point == (0.0, 0.0, -1.5)


def test_axis_editor_refuses_a_zero_direction_inline(qtbot, state):
    editor = AxisEditor(state)
    qtbot.addWidget(editor)
    editor.show()
    state.set_axis((0, 0, 0), (0, 0, 1))
    before = state.lesson
    editor.direction.boxes[2].setValue(0.0)
    assert state.lesson == before
    assert editor.message.isVisible()
    assert "Direction c: expected a nonzero vector" in editor.message.text()
    assert "last valid axis is kept" in editor.message.text()
    editor.direction.boxes[0].setValue(1.0)
    assert not editor.message.isVisible()
    assert state.lesson.direction == (1.0, 0.0, 0.0)


def test_axis_editor_follows_the_state_and_shows_the_unit_direction(qtbot, state):
    editor = AxisEditor(state)
    qtbot.addWidget(editor)
    state.set_axis((1, 2, 3), (0, 3, 4))
    assert editor.point.value() == (1.0, 2.0, 3.0)
    assert editor.direction.value() == (0.0, 3.0, 4.0)
    assert editor.unit.text() == "unit c = (0.0000, 0.6000, 0.8000)"


def test_axis_presets_and_two_points(qtbot, state):
    editor = AxisEditor(state)
    qtbot.addWidget(editor)
    editor.preset_buttons["Y"].click()
    assert state.lesson.direction == (0.0, 1.0, 0.0)
    assert editor.apply_two_points((1, 0, 0), (1, 0, 2))
    assert state.lesson.point == (1.0, 0.0, 0.0)
    assert not editor.apply_two_points((1, 0, 0), (1, 0, 0))
    assert "Point q: expected a point different from p" in editor.message.text()


def test_angle_control_slider_and_spin_box(qtbot, state):
    animator = Animator(state)
    control = AngleControl(state, animator)
    qtbot.addWidget(control)
    control.slider.setValue(-1234)
    assert state.lesson.angle == pytest.approx(-123.4)
    assert control.spin.value() == pytest.approx(-123.4)
    control.spin.setValue(270.5)
    assert state.lesson.angle == 270.5
    assert control.slider.value() == 2705


def test_animation_uses_the_total_angle(qtbot, state):
    animator = Animator(state)
    animator.speed = 90.0
    animator.loop = False
    state.set_angle(10.0)
    animator.start()
    animator.show_time(2.0)
    assert state.lesson.angle == 190.0
    animator.show_time(10.0)
    assert state.lesson.angle == 360.0
    assert not animator.playing


def test_animation_loops(qtbot, state):
    animator = Animator(state)
    animator.speed = 100.0
    state.set_angle(0.0)
    animator.start()
    animator.show_time(4.5)
    assert state.lesson.angle == pytest.approx(90.0)
    assert animator.playing
    animator.stop()


def test_play_button_plays_and_pauses(qtbot, state):
    animator = Animator(state)
    control = AngleControl(state, animator)
    qtbot.addWidget(control)
    control.play.click()
    assert animator.playing and "Pause" in control.play.text()
    qtbot.waitUntil(lambda: state.lesson.angle != 30.0, timeout=2000)
    control.play.click()
    assert not animator.playing and "Play" in control.play.text()


def test_matrix_panel_shows_freerots_numbers(qtbot, state):
    panel = MatrixPanel(state)
    qtbot.addWidget(panel)
    state.set_axis((1, 2, 3), (0, 1, 1))
    state.set_angle(30.0)
    expected = fr.transform_about_axis(state.axis, 30.0, degrees=True)
    for i in range(4):
        for j in range(4):
            assert panel.matrix.text_at(i, j) == number(expected[i, j])
    for i in range(3):
        for j in range(3):
            assert panel.rotation.text_at(i, j) == number(expected[i, j])


def test_matrix_panel_symbols_and_tooltips(qtbot, state):
    panel = MatrixPanel(state)
    qtbot.addWidget(panel)
    assert symbolic_entry(1, 2) == "(1−cos θ)c<sub>2</sub>c<sub>3</sub> − sin θ·c<sub>1</sub>"
    assert symbolic_entry(0, 0) == "(1−cos θ)c<sub>1</sub><sup>2</sup> + cos θ"
    tip = panel.symbolic_cells[1][2].toolTip()
    terms = fr.closed_form_terms(state.axis.direction, state.lesson.angle, degrees=True)
    rank_one, rest = terms[1, 2]
    assert tip == f"r23 = {number(rank_one)} + {number(rest)} = {number(rank_one + rest)}"


def test_matrix_panel_readouts_and_gimbal_lock(qtbot, state):
    panel = MatrixPanel(state)
    qtbot.addWidget(panel)
    state.set_axis((0, 0, 0), (0, 1, 0))
    state.set_angle(90.0)
    assert "gimbal lock" in panel.euler.text()
    assert panel.axis_angle.text() == "90.00° about (0.000, 1.000, 0.000)"
    assert panel.quaternion.text() == "(0.7071, 0.0000, 0.7071, 0.0000)"


def test_copy_formats(qtbot, state):
    panel = MatrixPanel(state)
    qtbot.addWidget(panel)
    namespace = {"np": np}
    exec(panel.copy_text("numpy"), namespace)
    np.testing.assert_array_equal(
        namespace["M"], fr.transform_about_axis(state.axis, state.lesson.angle, degrees=True)
    )
    assert "\\begin{pmatrix}" in panel.copy_text("latex")
    panel.copy("text")
    from PySide6.QtGui import QGuiApplication

    assert QGuiApplication.clipboard().text().startswith("Rotation by 30.0°")


def test_frame_panel_shows_the_construction(qtbot, state):
    panel = FramePanel(state)
    qtbot.addWidget(panel)
    state.set_axis((0, 0, 0), (0, 0, 1))
    assert "Z was chosen" not in panel.helper.text()
    assert panel.helper.text().startswith("v2 = (1, 0, 0): X was chosen")
    assert [panel.frame.text_at(i, i) for i in range(3)] == ["1.0000"] * 3
    assert "AᵀA = I" in panel.checks.text() and "ε" in panel.checks.text()
