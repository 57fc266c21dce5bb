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
