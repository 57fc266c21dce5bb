"""The practice panel shows what a student typed as text, never as markup."""

import pytest
from PySide6.QtCore import Qt
from PySide6.QtGui import QTextDocument

from app.core.practice import INPUT_HELP, Exercise, PracticeSession
from app.qt.widgets.practice_panel import PracticePanel


def shown(rich_text: str) -> str:
    """The text a rich-text label displays."""
    document = QTextDocument()
    document.setHtml(rich_text)
    return document.toPlainText()


def test_typed_markup_is_shown_as_typed(qtbot, state):
    panel = PracticePanel(state, PracticeSession(seed=11))
    qtbot.addWidget(panel)
    hostile = "<h1>big</h1><img src='x.png'>"
    panel.entries[0][0].setText(hostile)
    panel.check()
    assert "<h1>" not in panel.feedback.text() and "<img" not in panel.feedback.text()
    assert hostile in shown(panel.feedback.text())
    assert hostile in shown(panel.entries[0][0].toolTip())


def test_the_panel_says_that_the_functions_take_radians(qtbot, state):
    panel = PracticePanel(state, PracticeSession(seed=11))
    qtbot.addWidget(panel)
    panel.show()
    assert panel.input_help.isVisible() and panel.input_help.text() == INPUT_HELP
    assert "radians" in INPUT_HELP and "cos(30°)" in INPUT_HELP and "π" in INPUT_HELP
    panel.pose(Exercise((0, 0, 1), 30.0))
    typed = [["cos(pi/6)", "-sin(π/6)", "0"], ["sin(30°)", "cos(30°)", "0"], ["0", "0", "1"]]
    for row, texts in zip(panel.entries, typed, strict=True):
        for field, text in zip(row, texts, strict=True):
            field.setText(text)
    panel.check()
    assert "All right" in panel.feedback.text()


def test_a_40000_character_answer_is_refused_by_its_length(qtbot, state, monkeypatch):
    from app.core import practice

    read = practice.normalised

    def short_only(text, *rest):
        assert len(text) <= 100, "an answer was read before its length was checked"
        return read(text, *rest)

    monkeypatch.setattr(practice, "normalised", short_only)
    panel = PracticePanel(state, PracticeSession(seed=11))
    qtbot.addWidget(panel)
    panel.pose(Exercise((0, 0, 1), 30.0))
    pasted = "1" * 40_000
    field = panel.entries[0][0]
    field.setText(pasted)
    kept = len(field.text())
    # Cut to a short line that Qt lays out at once (32 767 characters took 100 ms a field),
    # yet longer than an answer is read, so that it is refused, not read cut.
    assert 100 < kept <= 400
    qtbot.mouseClick(panel.check_button, Qt.MouseButton.LeftButton)
    expected = f"r11: expected a number of at most 100 characters, got {kept} characters"
    assert expected in shown(field.toolTip())
    assert expected in shown(panel.feedback.text())
    panel.pose(Exercise((1, 1, 1), 30.0, "angles"))
    panel.alpha.setText(pasted)
    panel.check()
    assert "α: expected a number of at most 100 characters" in shown(panel.alpha.toolTip())


def test_the_degree_button_types_into_the_field_in_use_and_a_radian_slip_is_hinted(
    qtbot, state, activate
):
    panel = PracticePanel(state, PracticeSession(seed=11))
    qtbot.addWidget(panel)
    panel.show()
    activate(panel)
    panel.pose(Exercise((0, 0, 1), 30.0))
    assert "within ±0.0005" in panel.statement.text()
    field = panel.entries[1][0]
    field.setFocus()
    qtbot.waitUntil(field.hasFocus)
    qtbot.keyClicks(field, "sin(30")
    qtbot.mouseClick(panel.degree_button, Qt.MouseButton.LeftButton)
    qtbot.keyClicks(field, ")")
    assert field.text() == "sin(30°)" and field.hasFocus()
    panel.entries[0][0].setText("cos(30)")
    panel.check()
    assert "Did you mean 30°?" in shown(panel.entries[0][0].toolTip())
    assert "Did you mean" not in shown(field.toolTip())
    panel.pose(Exercise((1, 1, 1), 30.0, "angles"))
    assert not panel.tolerance.isVisible() and "±0.5°" in panel.statement.text()
    qtbot.mouseClick(panel.degree_button, Qt.MouseButton.LeftButton)
    assert panel.alpha.text() == "°", "the angle field in use"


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


# The paper run backwards, end to end in the window: the panel, the lesson and the scene.

BACKWARDS_POINT, BACKWARDS_DIRECTION, BACKWARDS_DEGREES = (1, -1, 0), (1, 2, 2), 90.0


def practice_in(window):
    """The window's Practice panel, its dock in front, as a student opens it."""
    window.docks["practice"].raise_()
    return window.practice_panel


def backwards_exercise(kind, **changes):
    from app.core.backwards import BackwardsExercise

    fields = {"marked": (1.0, 0.0, 0.0)} | changes
    return BackwardsExercise(
        kind, BACKWARDS_POINT, BACKWARDS_DIRECTION, BACKWARDS_DEGREES, **fields
    )


def paper_turn(point, direction, degrees):
    """T(u)·Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)·T(−u), written out with numpy."""
    import numpy as np

    c = np.array(direction, dtype=float) / np.linalg.norm(direction)
    alpha, beta = np.arctan2(c[1], c[2]), np.arctan2(-c[0], np.hypot(c[1], c[2]))

    def about(axis, angle):
        cos, sin = np.cos(angle), np.sin(angle)
        i, j = [k for k in range(3) if k != axis]
        matrix = np.eye(4)
        matrix[i, i] = matrix[j, j] = cos
        sign = -1.0 if axis == 1 else 1.0  # Ry has +sin above the diagonal
        matrix[i, j], matrix[j, i] = -sign * sin, sign * sin
        return matrix

    there, back = np.eye(4), np.eye(4)
    there[:3, 3], back[:3, 3] = -np.array(point), np.array(point)
    theta = np.radians(degrees)
    return np.linalg.multi_dot(
        [
            back,
            about(0, -alpha),
            about(1, -beta),
            about(2, theta),
            about(1, beta),
            about(0, alpha),
            there,
        ]
    )


def type_landing(qtbot, panel, point):
    for field, value in zip(panel.backwards.land.fields, point, strict=True):
        field.clear()
        qtbot.keyClicks(field, f"{value:.4f}")


def ball_at(window):
    """Where the scene draws p's ball now: its mesh's centre carried by its matrix."""
    import numpy as np

    ball = window.scene.actors["marked"]
    points = np.asarray(ball.GetMapper().GetInput().GetPoints().GetData())
    return (ball.user_matrix @ np.r_[points.mean(axis=0), 1.0])[:3]


def test_where_does_it_land_a_right_landing_in_the_window(qtbot, window):
    import numpy as np

    panel, lesson = practice_in(window), window.state.lesson
    panel.kind.setCurrentIndex(panel.kind.findData("land"))
    assert panel.backwards.exercise.kind == "land"
    exercise = backwards_exercise("land")
    panel.pose(exercise)
    assert "p = (1, 0, 0)" in panel.statement.text() and "0.01" in panel.statement.text()
    # The exercise's axis, the model at rest, so that p is not shown where it lands.
    shown = window.state.lesson
    assert (shown.point, shown.direction, shown.angle) == ((1, -1, 0), (1, 2, 2), 0.0)
    assert window.scene.actors["marked"].GetVisibility()
    np.testing.assert_allclose(ball_at(window), (1.0, 0.0, 0.0), atol=1e-9)
    landing = paper_turn(BACKWARDS_POINT, BACKWARDS_DIRECTION, BACKWARDS_DEGREES) @ [1, 0, 0, 1]
    type_landing(qtbot, panel, landing[:3])
    np.testing.assert_allclose(window.scene.backwards.landing, landing[:3], atol=1e-4)
    qtbot.mouseClick(panel.check_button, Qt.MouseButton.LeftButton)
    assert "✓ Right" in panel.feedback.text()
    assert "Score: 1 of 1 solved, 1 at the first check." in panel.score.text()
    # p travels onto the student's marker.
    assert window.state.lesson.angle == BACKWARDS_DEGREES
    np.testing.assert_allclose(ball_at(window), landing[:3], atol=1e-9)
    qtbot.mouseClick(panel.backwards.leave_button, Qt.MouseButton.LeftButton)
    assert window.state.lesson == lesson, "leaving practice gives the lesson back"
    assert not window.scene.actors["marked"].GetVisibility()
    assert panel.kind.currentData() == "matrix"


def test_a_landing_about_the_origin_is_named_and_its_ghost_shown_at_once(qtbot, window):
    import numpy as np

    panel = practice_in(window)
    panel.pose(backwards_exercise("land"))
    about_origin = paper_turn((0, 0, 0), BACKWARDS_DIRECTION, BACKWARDS_DEGREES) @ [1, 0, 0, 1]
    type_landing(qtbot, panel, about_origin[:3])
    qtbot.mouseClick(panel.check_button, Qt.MouseButton.LeftButton)
    text = shown(panel.feedback.text())
    assert "✗ Not right yet" in text
    assert "rotating about the origin instead of about the axis through u" in text
    assert window.state.lesson.angle == 0.0, "a wrong landing does not show the answer"
    assert panel.backwards.mistake_button.isVisible()
    qtbot.mouseClick(panel.backwards.mistake_button, Qt.MouseButton.LeftButton)
    assert window.state.lesson.mistake == "origin"
    ghost = window.scene.actors["mistake_ghost"]
    assert ghost.GetVisibility()
    np.testing.assert_allclose(
        ghost.user_matrix, paper_turn((0, 0, 0), BACKWARDS_DIRECTION, BACKWARDS_DEGREES), atol=1e-12
    )
    assert window.menu_bar.mistakes.dock.isVisible(), "the Mistakes panel opens, as from its menu"
    assert "no longer counts" in panel.feedback.text()


def set_turn_in_controls(qtbot, window, point, direction, degrees):
    """Set u, c and θ with the window's own axis and angle controls."""
    editor = window.axis_editor
    for box, value in zip(editor.point.boxes, point, strict=True):
        box.setValue(value)
    # The nonzero component first, so that c is never (0, 0, 0) on the way.
    order = sorted(range(3), key=lambda i: direction[i] == 0)
    for index in order:
        editor.direction.boxes[index].setValue(direction[index])
    window.angle_control.spin.setValue(degrees)
    qtbot.waitUntil(
        lambda: (
            window.state.lesson.point == tuple(float(v) for v in point)
            and window.state.lesson.angle == degrees
        )
    )


def test_find_the_turn_minus_c_and_minus_theta_is_right_in_the_window(qtbot, window):
    import numpy as np

    panel, lesson = practice_in(window), window.state.lesson
    exercise = backwards_exercise("turn")
    panel.pose(exercise)
    assert not panel.show_button.isVisible()
    target = window.scene.actors["target_pose"]
    assert target.GetVisibility() and window.scene.actors["ghost"].GetVisibility()
    np.testing.assert_allclose(target.user_matrix, exercise.transform(), atol=1e-12)
    # The student starts at rest, about Z through the origin.
    assert window.state.lesson.angle == 0.0
    minus_c = tuple(-v for v in BACKWARDS_DIRECTION)
    set_turn_in_controls(qtbot, window, BACKWARDS_POINT, minus_c, -BACKWARDS_DEGREES)
    # The model follows the controls; the target stays.
    np.testing.assert_allclose(window.scene.actors["model"].user_matrix, exercise.transform())
    np.testing.assert_allclose(target.user_matrix, exercise.transform(), atol=1e-12)
    qtbot.mouseClick(panel.check_button, Qt.MouseButton.LeftButton)
    assert "✓ Right" in panel.feedback.text()
    panel.kind.setCurrentIndex(panel.kind.findData("matrix"))
    assert window.state.lesson == lesson, "another kind of exercise gives the lesson back"
    assert not target.GetVisibility()


def test_find_the_turn_about_a_parallel_shifted_axis_is_another_line(qtbot, window):
    panel = practice_in(window)
    panel.pose(backwards_exercise("turn"))
    set_turn_in_controls(qtbot, window, (1, -1, 1), BACKWARDS_DIRECTION, BACKWARDS_DEGREES)
    qtbot.mouseClick(panel.check_button, Qt.MouseButton.LeftButton)
    text = shown(panel.feedback.text())
    assert "✗ Not right yet" in text and "You turned about another line" in text
    assert "u = (1, −1, 0)" in text
    assert not panel.backwards.mistake_button.isVisible()


def test_which_step_is_wrong_pick_the_changed_step_in_the_window(qtbot, window):
    import numpy as np

    panel, lesson = practice_in(window), window.state.lesson
    exercise = backwards_exercise("step", wrong_step=3, wrong_change="sine-sign")
    panel.pose(exercise)
    assert window.state.lesson == lesson, "the steps need no scene: the lesson stays"
    matrices = panel.backwards.steps.matrices
    assert len(matrices) == 7 and all(m.isVisible() for m in matrices)
    third = matrices[2]
    texts = [[third.text_at(i, j).replace("−", "-") for j in range(4)] for i in range(4)]
    shown_third = np.array(texts, dtype=float)
    np.testing.assert_allclose(shown_third, exercise.factors()[2], atol=5e-3)
    qtbot.mouseClick(panel.check_button, Qt.MouseButton.LeftButton)
    assert "Pick the step" in panel.feedback.text()
    qtbot.mouseClick(panel.backwards.steps.buttons[3], Qt.MouseButton.LeftButton)
    qtbot.mouseClick(panel.check_button, Qt.MouseButton.LeftButton)
    assert "Step 4 is right: it is Rz(θ) with θ = 90°" in shown(panel.feedback.text())
    qtbot.mouseClick(panel.backwards.steps.buttons[2], Qt.MouseButton.LeftButton)
    qtbot.mouseClick(panel.check_button, Qt.MouseButton.LeftButton)
    assert "✓ Right" in panel.feedback.text() and "Step 3 was changed" in panel.feedback.text()
    assert "Score: 1 of 1 solved, 0 at the first check." in panel.score.text()


def test_a_lesson_opened_during_an_exercise_is_not_replaced_when_practice_ends(qtbot, window):
    from app.core.lesson import Lesson

    panel = practice_in(window)
    panel.pose(backwards_exercise("turn"))
    opened = Lesson(point=(0.5, 0.5, 0.0), direction=(0, 1, 0), angle=45.0, title="Monday")
    window.state.set_lesson(opened)
    qtbot.mouseClick(panel.backwards.leave_button, Qt.MouseButton.LeftButton)
    assert window.state.lesson == opened


def test_a_changed_step_that_makes_a_gallery_mistake_offers_its_ghost(qtbot, window):
    panel = practice_in(window)
    exercise = backwards_exercise("step", wrong_step=4, wrong_change="angle-sign")
    panel.pose(exercise)
    qtbot.mouseClick(panel.backwards.steps.buttons[3], Qt.MouseButton.LeftButton)
    qtbot.mouseClick(panel.check_button, Qt.MouseButton.LeftButton)
    text = shown(panel.feedback.text())
    assert "✓ Right" in text and "the inverse rotation" in text
    qtbot.mouseClick(panel.backwards.mistake_button, Qt.MouseButton.LeftButton)
    lesson = window.state.lesson
    assert lesson.mistake == "inverse" and lesson.angle == BACKWARDS_DEGREES
    assert window.scene.actors["mistake_ghost"].GetVisibility()


def test_a_lesson_file_of_the_same_title_opened_during_an_exercise_is_kept(qtbot, window, tmp_path):
    # The put-aside lesson and the file are both "Untitled lesson", the default title:
    # giving the lesson back must not put the old one over the file just opened.
    from PySide6.QtWidgets import QMessageBox

    from app.core.lesson import Lesson, save_lesson

    panel = practice_in(window)
    put_aside = window.state.lesson
    panel.pose(backwards_exercise("land"))
    path = tmp_path / "monday.json"
    opened = Lesson(point=(0.5, 0.5, 0.0), direction=(0, 1, 0), angle=45.0, title=put_aside.title)
    save_lesson(opened, path)
    window.document.ask_to_save = lambda: QMessageBox.StandardButton.Discard
    assert window.document.open(str(path))
    qtbot.waitUntil(lambda: window.state.lesson.angle == 45.0)
    assert not panel.backwards.leave_button.isVisible(), "nothing is put aside any more"
    panel.backwards.leave()
    shown_now = window.state.lesson
    assert (shown_now.point, shown_now.direction, shown_now.angle) == ((0.5, 0.5, 0), (0, 1, 0), 45)
    assert not window.document.modified, "the file opened is what the window shows"
