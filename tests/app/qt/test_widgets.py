"""Each panel on a bare RotationState, with no window."""

import numpy as np
import pytest
from PySide6.QtWidgets import QApplication, QLabel

import freerot as fr
from app.qt.animation import SPIN, Animator
from app.qt.controls.numbers import number, vector
from app.qt.i18n import library_text
from app.qt.widgets.angle_control import AngleControl
from app.qt.widgets.axis_editor import AxisEditor
from app.qt.widgets.frame_panel import FramePanel
from app.qt.widgets.matrix_panel import MatrixPanel, symbolic_entry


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
    animator.mode = SPIN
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
    animator.mode = SPIN
    animator.speed = 100.0
    state.set_angle(0.0)
    animator.start()
    animator.show_time(4.5)
    assert state.lesson.angle == pytest.approx(90.0)
    assert animator.playing
    animator.stop()


def test_turn_from_zero_shows_the_turn_and_ends_at_theta_with_the_lesson_unchanged(qtbot, state):
    state.set_angle(-75.0)
    before = state.lesson
    animator = Animator(state)
    animator.speed = 50.0
    seen = []
    state.changed.connect(lambda lesson: seen.append(lesson.angle))
    animator.start()
    assert state.lesson.angle == 0.0
    animator.show_time(1.0)
    assert state.lesson.angle == -50.0
    animator.show_time(1.5)
    assert not animator.playing
    assert state.lesson == before
    assert seen == [0.0, -50.0, -75.0]


def test_a_turn_stopped_part_way_goes_back_to_theta(qtbot, state):
    animator = Animator(state)
    animator.start()
    animator.show_time(0.2)
    assert 0 < state.lesson.angle < 30
    animator.stop()
    assert state.lesson.angle == 30.0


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


@pytest.mark.parametrize("stacked", [True, False])
def test_matrix_panel_folds_to_its_docks_width_and_unfolds(qtbot, state, stacked):
    from PySide6.QtWidgets import QScrollArea

    assert symbolic_entry(1, 2, two_lines=True) == (
        "(1−cos θ)c<sub>2</sub>c<sub>3</sub><br>− sin θ·c<sub>1</sub>"
    )
    assert symbolic_entry(0, 0, two_lines=True) == "(1−cos θ)c<sub>1</sub><sup>2</sup><br>+ cos θ"
    panel = MatrixPanel(state)
    scroll = QScrollArea()
    qtbot.addWidget(scroll)
    scroll.setWidget(panel)
    scroll.setWidgetResizable(True)
    panel.set_stacked(stacked)
    scroll.resize(2400, 900)
    scroll.show()
    qtbot.waitExposed(scroll)
    qtbot.waitUntil(lambda: panel.folds.level == 0)
    unfolded = panel.minimumSizeHint().width()
    bar = scroll.horizontalScrollBar()
    # Narrower than the panel unfolded, but wide enough for the folded one: no sideways scroll.
    scroll.resize(round(0.8 * unfolded), 900)
    qtbot.waitUntil(lambda: panel.folds.level > 0 and panel.two_line_symbols)
    QApplication.processEvents()
    assert bar.maximum() == 0, (panel.folds.level, panel.minimumSizeHint().width(), scroll.width())
    assert "<br>" in panel.symbolic_cells[1][2].text()
    scroll.resize(unfolded + 40, 900)
    qtbot.waitUntil(lambda: panel.folds.level == 0)
    assert not panel.two_line_symbols and "<br>" not in panel.symbolic_cells[1][2].text()


def test_matrix_panel_readouts_and_gimbal_lock(qtbot, state):
    panel = MatrixPanel(state)
    qtbot.addWidget(panel)
    state.set_axis((0, 0, 0), (0, 1, 0))
    state.set_angle(90.0)
    assert panel.gimbal_lock.isVisibleTo(panel) and "only Z ∓ X" in panel.gimbal_lock.text()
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


def steps_panel(qtbot, state):
    from app.qt.animation import StepPlayer
    from app.qt.widgets.steps_panel import StepsPanel

    player = StepPlayer(state)
    panel = StepsPanel(state, player)
    qtbot.addWidget(panel)
    return panel


def shown(view, rows, columns):
    return np.array(
        [[float(view.text_at(i, j).replace("−", "-")) for j in range(columns)] for i in range(rows)]
    )


@pytest.mark.parametrize("method", fr.DECOMPOSITIONS)
def test_steps_panel_shows_each_step_and_the_product_so_far(qtbot, state, method):
    panel = steps_panel(qtbot, state)
    state.set_axis((1, 2, 3), (0, 1, 1))
    state.set_method(method)
    decomposition = fr.decompose(state.axis, state.lesson.angle, method, degrees=True)
    count = fr.STEP_COUNTS[method]
    assert panel.list.count() == count + 1
    assert panel.method.currentData() == method
    for k in range(1, count + 1):
        state.set_step(k)
        assert panel.list.currentRow() == k
        step = decomposition.steps[k - 1]
        assert f"Step {k} of {count}: {step.name}" in panel.title.text()
        assert panel.explanation.text() == library_text(step.explanation)
        np.testing.assert_allclose(shown(panel.step_matrix, 4, 4), step.matrix, atol=5e-5)
        np.testing.assert_allclose(
            shown(panel.product_matrix, 4, 4), decomposition.product(k), atol=5e-5
        )
    assert "P<sub>" in panel.product_heading.text()
    assert "is M, the whole rotation" in panel.check.text()


def test_steps_panel_lists_degenerate_steps_as_identity_with_the_reason(qtbot, state):
    panel = steps_panel(qtbot, state)
    state.set_axis((0, 0, 0), (0, 0, 1))
    titles = [panel.list.item(row).text() for row in range(panel.list.count())]
    assert titles[1].endswith("— identity") and "Translate by −u" in titles[1]
    assert titles[2].endswith("— identity") and "α" in titles[2]
    assert "already lies along +Z" in panel.list.item(3).toolTip()
    assert not titles[4].endswith("— identity")


def test_the_list_of_steps_is_left_alone_while_the_angle_changes(qtbot, state):
    """A list whose text changes is laid out and painted again, 5 ms each frame of a play."""
    panel = steps_panel(qtbot, state)
    state.set_angle(30.0)
    panel.updates.flush()
    titles = [panel.list.item(row).text() for row in range(panel.list.count())]
    changes = []
    panel.list.model().dataChanged.connect(lambda *args: changes.append(args))
    for angle in (31.5, 90.0, 275.25):
        state.set_angle(angle)
        panel.updates.flush()
    assert changes == []
    assert [panel.list.item(row).text() for row in range(panel.list.count())] == titles
    # α and β follow from the axis and keep their numbers; θ's step is named by θ alone.
    assert "°)" in titles[2] and "θ" in titles[4] and "°" not in titles[4]
    # A turn of 0 makes θ's step the identity, which the list says.
    state.set_angle(0.0)
    panel.updates.flush()
    assert panel.list.item(4).text().endswith("— identity")


def test_choosing_a_row_or_a_method_goes_through_the_state(qtbot, state):
    panel = steps_panel(qtbot, state)
    panel.list.setCurrentRow(4)
    assert state.lesson.step == 4
    panel.method.setCurrentIndex(panel.method.findData("frame"))
    assert (state.lesson.method, state.lesson.step) == ("frame", 0)
    assert panel.list.count() == 6


def test_steps_panel_shades_what_the_step_changed(qtbot, state):
    panel = steps_panel(qtbot, state)
    state.set_axis((1, 2, 3), (0, 1, 1))
    state.set_step(2)
    shaded = {(i, j) for i in range(4) for j in range(4) if panel.step_matrix.cells[i][j].shading()}
    assert shaded == {(1, 1), (1, 2), (2, 1), (2, 2)}, "Rx(α) is made of the Y–Z block"
    state.set_step(1)
    shaded = {(i, j) for i in range(4) for j in range(4) if panel.step_matrix.cells[i][j].shading()}
    assert shaded == {(0, 3), (1, 3), (2, 3)}, "a translation is its last column"


def test_errata_panel_shows_the_printed_matrix_and_toggles_the_wrong_ghost(qtbot, state):
    from app.qt.widgets.errata_panel import ErrataPanel

    panel = ErrataPanel(state)
    qtbot.addWidget(panel)
    state.set_axis((0.5, 0, 0), (1, 2, 3))
    state.set_angle(70.0)
    printed = fr.paper_formula_as_printed(state.axis.direction, 70.0, degrees=True)
    np.testing.assert_allclose(shown(panel.printed, 3, 3), printed, atol=5e-5)
    np.testing.assert_allclose(shown(panel.gram, 3, 3), printed.T @ printed, atol=5e-5)
    wrong = {(i, j) for i in range(3) for j in range(3) if panel.printed.cells[i][j].shading()}
    assert wrong == {(1, 2), (2, 1)}
    assert "P is not a rotation" in panel.printed_checks.text()
    assert f"det P = {number(np.linalg.det(printed))}" in panel.printed_checks.text()
    np.testing.assert_allclose(shown(panel.cancelled, 3, 3), np.eye(3), atol=5e-5)
    assert "rotates nothing" in panel.cancelled_check.text()
    assert "it should be 0" in panel.gram_schmidt.text()
    panel.wrong_ghost.setChecked(True)
    assert state.lesson.view.wrong_ghost
    state.set_view(wrong_ghost=False)
    assert not panel.wrong_ghost.isChecked()


def practice_panel(qtbot, state):
    from app.core.practice import PracticeSession
    from app.qt.widgets.practice_panel import PracticePanel

    panel = PracticePanel(state, PracticeSession(seed=11))
    qtbot.addWidget(panel)
    return panel


def test_practice_accepts_a_correct_matrix_and_names_a_wrong_entry(qtbot, state):
    from app.qt.widgets.practice_panel import field_style

    panel = practice_panel(qtbot, state)
    before = state.lesson
    answer = panel.session.exercise.rotation
    for i, row in enumerate(panel.entries):
        for j, field in enumerate(row):
            field.setText(f"{answer[i, j]:.4f}")
    panel.entries[2][0].setText(f"{answer[2, 0] + 0.3:.4f}")
    panel.check()
    assert panel.entries[2][0].styleSheet() == field_style(False)
    assert panel.entries[0][0].styleSheet() == field_style(True)
    # Told apart by the frame's line and in words, not by the shade alone.
    assert "dashed" in field_style(False) and "solid" in field_style(True)
    assert "✗ 1 not right yet" in panel.feedback.text()
    assert "r31 is not right: it comes from (1−cos θ)·c1·c3 − sin θ·c2" in panel.feedback.text()
    assert "Score: 0 of 1 solved" in panel.score.text()
    panel.entries[2][0].setText(f"{answer[2, 0]:.4f}")
    panel.check()
    assert "All right" in panel.feedback.text()
    assert panel.score.text() == "Score: 1 of 1 solved, 0 at the first check."
    assert state.lesson == before, "practice does not show the answer in the other panels"


def test_practice_angles_reveal_and_show_in_the_scene(qtbot, state):
    panel = practice_panel(qtbot, state)
    panel.kind.setCurrentIndex(panel.kind.findData("angles"))
    exercise = panel.session.exercise
    assert exercise.kind == "angles" and not panel.matrix_box.isVisibleTo(panel)
    panel.reveal()
    alpha, _beta = exercise.alignment_angles
    assert float(panel.alpha.text()) == pytest.approx(alpha, abs=0.01)
    panel.check()
    assert "Score: 0 of 1 solved" in panel.score.text(), "a revealed answer does not score"
    panel.show_in_scene()
    assert state.lesson.direction == tuple(float(v) for v in exercise.direction)
    assert state.lesson.angle == exercise.angle and state.lesson.point == (0.0, 0.0, 0.0)


def test_the_play_mode_is_chosen_in_the_angle_control(qtbot, state):
    animator = Animator(state)
    control = AngleControl(state, animator)
    qtbot.addWidget(control)
    assert animator.mode == "turn" and control.mode.currentText() == "Turn from 0 to θ"
    assert not control.loop.isEnabled()
    control.mode.setCurrentIndex(control.mode.findData(SPIN))
    assert animator.mode == SPIN and control.loop.isEnabled()


def test_a_typed_direction_of_1e_minus_9_reaches_the_library_exactly(qtbot, state, monkeypatch):
    editor = AxisEditor(state)
    qtbot.addWidget(editor)
    editor.show()
    reached = []
    original = fr.Axis.__init__

    def spy(self, point, direction):
        reached.append(tuple(direction))
        original(self, point, direction)

    monkeypatch.setattr(fr.Axis, "__init__", spy)
    for box, text in zip(editor.direction.boxes, ("1e-9", "0", "1"), strict=True):
        box.setFocus()
        box.selectAll()
        qtbot.keyClicks(box, text)
        qtbot.keyClick(box, "\r")
    assert state.lesson.direction == (1e-9, 0.0, 1.0)
    assert (1e-9, 0.0, 1.0) in reached
    assert editor.direction.boxes[0].text() == "1e−9"
    assert state.axis.direction[0] == 1e-9, "not rounded to 0 on the way"


def test_exact_fields_keep_seventeen_digits_and_step_cleanly(qtbot, state):
    editor = AxisEditor(state)
    qtbot.addWidget(editor)
    box = editor.point.boxes[0]
    box.setValue(0.30000000000000004)
    assert box.value() == 0.30000000000000004 and box.text() == "0.30000000000000004"
    assert state.lesson.point[0] == 0.30000000000000004
    box.setValue(0.2)
    box.stepBy(1)
    assert box.text() == "0.3" and state.lesson.point[0] == 0.3
    box.setValue(-2.0)
    assert box.text() == "−2"


def test_the_plane_panel_shows_section_1_numbers_from_the_library(qtbot, state):
    from app.qt.widgets.plane_panel import PlanePanel

    state.set_lesson(state.lesson.replace(point=(1, 2, 3), direction=(0, 1, 1), angle=50.0))
    state.set_orbit_point((2.0, -1.0, 0.5))
    panel = PlanePanel(state)
    qtbot.addWidget(panel)
    panel.show()
    frame = fr.frame_from_axis(state.axis.direction)
    x = frame.T @ (np.array([2.0, -1.0, 0.5]) - np.array([1.0, 2.0, 3.0]))
    x_turned, y_turned = fr.rotate_2d(x[0], x[1], 50.0, degrees=True)
    assert f"= <b>{number(x_turned)}</b>" in panel.numbers.text()
    assert f"= <b>{number(y_turned)}</b>" in panel.numbers.text()
    np.testing.assert_allclose(panel.turn.turned, (x_turned, y_turned), atol=0)
    assert panel.turn.difference < 1e-14
    state.set_angle(-120.0)
    x_turned, _ = fr.rotate_2d(x[0], x[1], -120.0, degrees=True)
    # Shown, it redraws at the next turn of the event loop, once for a burst of changes.
    qtbot.waitUntil(lambda: f"= <b>{number(x_turned)}</b>" in panel.numbers.text(), timeout=2000)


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


def test_the_errata_fit_a_narrow_dock_with_their_formulas_drawn_smaller(qtbot, state):
    from PySide6.QtCore import Qt
    from PySide6.QtWidgets import QScrollArea

    from app.qt.controls.formula import FormulaLabel
    from app.qt.widgets.errata_panel import ErrataPanel

    scroll = QScrollArea()
    scroll.setWidgetResizable(True)
    panel = ErrataPanel(state)
    scroll.setWidget(panel)
    qtbot.addWidget(scroll)
    scroll.resize(360, 500)
    scroll.show()
    qtbot.waitExposed(scroll)
    formulas = panel.findChildren(FormulaLabel)
    # Formulas below the fold stay undrawn, and their stand-in text must not widen the panel.
    qtbot.waitUntil(lambda: any(f.drawn for f in formulas))
    assert not all(f.drawn for f in formulas)
    assert scroll.horizontalScrollBar().maximum() == 0, "every wrapped line fits the dock"
    scroll.ensureWidgetVisible(formulas[-1])
    qtbot.waitUntil(lambda: formulas[-1].drawn)
    assert scroll.horizontalScrollBar().maximum() == 0, "and so do the formulas once drawn"
    drawn = [f for f in formulas if f.drawn and f.isVisible()]
    shrunk = [f for f in drawn if f.pixmap().deviceIndependentSize().width() < f.sizeHint().width()]
    assert shrunk, "the widest formulas are drawn smaller, not cut"
    for label in shrunk:
        assert label.pixmap().deviceIndependentSize().width() <= label.contentsRect().width() + 1
    assert scroll.horizontalScrollBarPolicy() == Qt.ScrollBarPolicy.ScrollBarAsNeeded


def test_compare_panel_folds_four_methods_a_row_to_two_then_one(qtbot, state):
    from PySide6.QtWidgets import QScrollArea

    from app.qt.widgets.compare_panel import ComparePanel

    panel = ComparePanel(state, lambda _: np.zeros((4, 3)))
    scroll = QScrollArea()
    qtbot.addWidget(scroll)
    scroll.setWidget(panel)
    scroll.setWidgetResizable(True)
    scroll.resize(2400, 600)
    scroll.show()
    qtbot.waitExposed(scroll)
    qtbot.waitUntil(lambda: panel.methods_per_row == 4)
    four = panel.minimumSizeHint().width()
    bar = scroll.horizontalScrollBar()
    for width, across in ((round(0.7 * four), 2), (round(0.3 * four), 1), (four + 40, 4)):
        scroll.resize(width, 600)
        qtbot.waitUntil(lambda across=across: panel.methods_per_row == across)
        QApplication.processEvents()
        # One method a row is the last fold: a view narrower than one matrix still scrolls.
        assert bar.maximum() == 0 or across == 1, (width, panel.minimumSizeHint().width())
        columns = {
            panel.grid.getItemPosition(panel.grid.indexOf(view))[1]
            for view in panel.matrices.values()
        }
        assert len(columns) == min(across, len(panel.matrices))


def test_an_exact_field_too_narrow_for_its_digits_shows_them_rounded(qtbot, activate):
    from PySide6.QtCore import Qt

    from app.qt.controls.exact import ExactSpinBox

    box = ExactSpinBox()
    qtbot.addWidget(box)
    box.setFixedWidth(90)
    box.show()
    qtbot.waitExposed(box)
    value = 0.7071067811865476
    box.setValue(value)
    shown = box.text()
    assert shown != "0.7071067811865476" and float(shown) == pytest.approx(value, abs=1e-4)
    assert not "0.7071067811865476".startswith(shown), "rounded, not cut"
    assert box.toolTip() == "0.7071067811865476"
    box.setValue(-5.551115123125783e-17)
    assert box.text() in ("−5.55e−17", "−5.6e−17", "−6e−17", "−5.551e−17", "−5.55e−17")
    box.setValue(value)
    activate(box)
    box.setFocus(Qt.FocusReason.TabFocusReason)
    qtbot.waitUntil(lambda: box.text() == "0.7071067811865476")
    box.clearFocus()
    qtbot.waitUntil(lambda: box.text() == shown)
    assert box.value() == value, "the rounded text shown does not change the value"
    box.setFixedWidth(300)
    qtbot.waitUntil(lambda: box.text() == "0.7071067811865476")
    assert box.toolTip() == ""


def test_matrix_panel_shows_exact_entries_where_there_are_some(qtbot, state):
    panel = MatrixPanel(state)
    qtbot.addWidget(panel)
    panel.show()

    def row_of(view, i=0, columns=3):
        return [view.text_at(i, j) for j in range(columns)]

    state.set_axis((1, 0, 0), (0, 0, 1))
    state.set_angle(30.0)
    qtbot.waitUntil(lambda: row_of(panel.rotation) == ["0.8660", "−0.5000", "0.0000"])
    narrow = panel.matrix.cells[0][3].width()
    panel.exact.setChecked(True)
    qtbot.waitUntil(lambda: row_of(panel.rotation) == ["√3/2", "−1/2", "0"])
    assert panel.matrix.text_at(0, 3) == "(2 − √3)/2" and panel.matrix.text_at(1, 3) == "−1/2"
    assert panel.matrix.cells[0][3].width() > narrow, "the exact entry is wider"
    assert panel.exact_note.text() == "R and M are exact."
    state.set_axis((0, 0, 0), (0.3, 0.1, 2))
    qtbot.waitUntil(lambda: "(0.3, 0.1, 2) is not made of whole numbers" in panel.exact_note.text())
    assert panel.rotation.text_at(0, 0) == "0.8690"
    state.set_axis((0.1234, 0, 0), (0, 0, 1))
    qtbot.waitUntil(lambda: "M: not exact: u has 0.1234" in panel.exact_note.text())
    assert panel.rotation.text_at(0, 0) == "√3/2"
    assert panel.matrix.text_at(0, 0) == "0.8660"
    panel.exact.setChecked(False)
    qtbot.waitUntil(lambda: panel.rotation.text_at(0, 0) == "0.8660")
    assert not panel.exact_note.isVisible()
    assert panel.matrix.cells[0][3].width() == narrow, "the column narrows back"


def test_steps_panel_shows_the_composites_steps_exactly(qtbot, state):
    panel = steps_panel(qtbot, state)
    panel.show()
    state.set_axis((0, 0, 0), (1, 1, 1))
    state.set_angle(60.0)
    state.set_method("composite")
    panel.exact.setChecked(True)
    state.set_step(3)
    # Step 3 turns about Y by β, cos β = √(2/3): written √6/3, not 0.8165.
    qtbot.waitUntil(lambda: panel.step_matrix.text_at(0, 0) == "√6/3")
    assert panel.step_matrix.text_at(0, 2) == "−√3/3"
    assert panel.exact_note.text() == "The entries are exact."
    state.set_step(7)
    qtbot.waitUntil(lambda: panel.product_matrix.text_at(0, 0) == "2/3")
    assert [panel.product_matrix.text_at(0, j) for j in range(4)] == ["2/3", "−1/3", "2/3", "0"]
    state.set_angle(37.0)
    qtbot.waitUntil(lambda: "θ = 37° is not a multiple of 15°" in panel.exact_note.text())
    assert panel.product_matrix.text_at(0, 3) == "0.0000"
    panel.exact.setChecked(False)
    assert not panel.exact_note.isVisible()


#: The width of a side dock's view on a 1024×768 projector, less a little for the
#: platform's type: what the Steps and Matrix panels have there.
SIDE_DOCK_1024 = 380


def _last_columns_inside(scroll, views):
    """The matrices whose last column, bracket margin included, lies outside the dock's view."""
    port = scroll.viewport()
    outside = []
    for view in views:
        if not view.isVisible():
            continue
        right = view.mapTo(port, view.rect().topRight()).x()
        last = view.cells[0][-1]
        cell_right = view.mapTo(port, last.geometry().topRight()).x()
        if right > port.width() or cell_right > port.width():
            outside.append((view.name, right, port.width()))
    return outside


@pytest.fixture
def window_type():
    """The application's type at least 11 pt, as the window sets it, for the widths it has."""
    application = QApplication.instance()
    before = application.font()
    font = application.font()
    font.setPointSizeF(max(font.pointSizeF(), 11.0))
    application.setFont(font)
    yield
    application.setFont(before)


def _in_side_dock(qtbot, panel):
    from PySide6.QtWidgets import QScrollArea

    scroll = QScrollArea()
    scroll.setWidgetResizable(True)
    scroll.setWidget(panel)
    qtbot.addWidget(scroll)
    scroll.resize(SIDE_DOCK_1024 + scroll.verticalScrollBar().sizeHint().width(), 700)
    scroll.show()
    qtbot.waitExposed(scroll)
    return scroll


def test_steps_panel_folds_wide_exact_entries_into_a_1024_side_dock(qtbot, state, window_type):
    state.set_axis((1, 2, 3), (1, 1, 1))
    state.set_angle(30.0)
    state.set_method("composite")
    state.set_step(3)
    panel = steps_panel(qtbot, state)
    scroll = _in_side_dock(qtbot, panel)
    bar = scroll.horizontalScrollBar()
    qtbot.waitUntil(lambda: bar.maximum() == 0)
    panel.exact.setChecked(True)
    qtbot.waitUntil(lambda: panel.exact_note.text() == "The entries are exact.")
    QApplication.processEvents()
    assert bar.maximum() == 0, (panel.folds.level, panel.minimumSizeHint().width())
    assert not _last_columns_inside(scroll, (panel.step_matrix, panel.product_matrix))
    # The whole rotation's M, at step 0, as well.
    state.set_step(0)
    qtbot.waitUntil(lambda: panel.product_matrix.text_at(0, 0) == "(1 + √3)/3")
    QApplication.processEvents()
    assert bar.maximum() == 0, (panel.folds.level, panel.minimumSizeHint().width())
    assert not _last_columns_inside(scroll, (panel.product_matrix,))
    # Unticked, the decimals stand unfolded again.
    panel.exact.setChecked(False)
    qtbot.waitUntil(lambda: panel.folds.level == 0)
    assert bar.maximum() == 0


def test_matrix_panel_folds_wide_exact_entries_into_a_1024_side_dock(qtbot, state, window_type):
    state.set_axis((1, 2, 3), (1, 1, 1))
    state.set_angle(30.0)
    panel = MatrixPanel(state)
    panel.set_stacked(True)
    scroll = _in_side_dock(qtbot, panel)
    bar = scroll.horizontalScrollBar()
    qtbot.waitUntil(lambda: bar.maximum() == 0)
    panel.exact.setChecked(True)
    qtbot.waitUntil(lambda: panel.exact_note.text() == "R and M are exact.")
    QApplication.processEvents()
    assert "√" in panel.matrix.text_at(0, 0)
    assert bar.maximum() == 0, (panel.folds.level, panel.minimumSizeHint().width())
    assert not _last_columns_inside(scroll, (panel.rotation, panel.matrix))
    panel.exact.setChecked(False)
    qtbot.waitUntil(lambda: panel.matrix.text_at(0, 0).replace(".", "").isdigit())
    QApplication.processEvents()
    assert bar.maximum() == 0


def test_an_exact_entry_folds_tight_then_onto_two_lines():
    from app.qt.controls.numbers import folded_entry

    assert folded_entry("(1 + √3)/3", 0) == "(1 + √3)/3"
    assert folded_entry("(1 + √3)/3", 1) == "(1+√3)/3"
    assert folded_entry("(3 − 2√3)/3", 2) == "(3−2√3)\n/3"
    assert folded_entry("−√3/2", 2) == "−√3/2", "a short entry keeps its one line"
    assert folded_entry("−0.5000", 2) == "−0.5000"


def test_matrix_panel_folds_exact_entries_no_further_than_its_dock_needs(qtbot, state, window_type):
    from PySide6.QtWidgets import QScrollArea

    state.set_axis((1, 2, 3), (1, 1, 1))
    state.set_angle(30.0)
    panel = MatrixPanel(state)
    panel.set_stacked(True)
    scroll = QScrollArea()
    scroll.setWidgetResizable(True)
    scroll.setWidget(panel)
    qtbot.addWidget(scroll)
    scroll.resize(2400, 900)
    scroll.show()
    qtbot.waitExposed(scroll)
    panel.exact.setChecked(True)
    qtbot.waitUntil(lambda: panel.exact_note.text() == "R and M are exact.")
    one_line = panel.matrix.minimumSizeHint().width() + 2 * panel.layout().contentsMargins().left()
    # Room for M's exact entries on one line, not for formula (3)'s: only the formula folds.
    scroll.resize(one_line + 20 + scroll.verticalScrollBar().sizeHint().width(), 900)
    qtbot.waitUntil(lambda: panel.two_line_symbols)
    QApplication.processEvents()
    assert panel.matrix.fold == 0, panel.folds.level
    assert panel.matrix.shown_at(0, 0) == "(1 + √3)/3"


def test_steps_panel_shows_the_frame_methods_steps_exactly_and_right(qtbot, state):
    from tests.app.core.exact_text import value_of

    panel = steps_panel(qtbot, state)
    panel.show()
    state.set_method("frame")
    panel.exact.setChecked(True)
    point = (0.5, 0.0, -1.0)
    for direction in [(1, 0, 0), (0, 0, 1), (1, 1, 0), (1, 1, 1), (1, 2, 2), (2, -1, 2)]:
        state.set_axis(point, direction)
        for degrees in range(0, 360, 15):
            state.set_angle(float(degrees))
            numeric = fr.decompose(fr.Axis(point, direction), degrees, "frame", degrees=True)
            for k in range(1, 6):
                state.set_step(k)
                # Drawn now, not at the pace of a play: 720 lessons.
                panel.updates.flush()
                assert not panel.updates.pending
                assert panel.exact_note.text() == "The entries are exact.", (direction, degrees)
                expected = (
                    (panel.step_matrix, numeric.steps[k - 1].matrix),
                    (panel.product_matrix, numeric.product(k)),
                )
                for view, values in expected:
                    for i in range(4):
                        for j in range(4):
                            text = view.text_at(i, j)
                            assert "." not in text, (direction, degrees, k, text)
                            assert abs(value_of(text) - values[i, j]) < 1e-12, (text, values[i, j])
