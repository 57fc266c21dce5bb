"""File ▸ Export exercises…: the dialog writes what ``freerot quiz`` writes, and never freezes."""

import pytest
from PySide6.QtCore import QTimer
from PySide6.QtWidgets import QDialog, QDialogButtonBox, QPushButton

from app.io import quiz
from app.qt.quiz_dialog import ExerciseSetDialog


@pytest.fixture
def dialog(qtbot, tmp_path, settings):
    shown = ExerciseSetDialog(None, settings, folder=str(tmp_path))
    qtbot.addWidget(shown)
    shown.show()
    qtbot.waitExposed(shown)
    return shown


def choose(dialog, *, count=2, seed=7, kind="matrix", format_name="moodle", path=None):
    dialog.count.setValue(count)
    dialog.seed.setValue(seed)
    dialog.kind.setCurrentIndex(dialog.kind.findData(kind))
    dialog.format.setCurrentIndex(dialog.format.findData(format_name))
    if path is not None:
        dialog.path.setText(str(path))


def test_export_writes_byte_for_byte_what_the_command_writes(dialog, tmp_path):
    choose(dialog, kind="angles", format_name="html", path=tmp_path / "week3.html")
    dialog.buttons.button(QDialogButtonBox.StandardButton.Ok).click()
    assert dialog.result() == QDialog.DialogCode.Accepted and not dialog.isVisible()
    assert dialog.files.paths == (tmp_path / "week3.html", tmp_path / "week3-answers.html")
    (tmp_path / "command").mkdir()
    quiz.write_quiz("angles", 2, 7, "html", tmp_path / "command" / "week3.html")
    for name in ("week3.html", "week3-answers.html"):
        assert (tmp_path / name).read_bytes() == (tmp_path / "command" / name).read_bytes()


def test_the_event_loop_runs_after_every_figure(dialog, tmp_path):
    passes = []
    ticker = QTimer()
    ticker.timeout.connect(lambda: passes.append(dialog.progress.value()))
    ticker.start(0)
    choose(dialog, count=4, path=tmp_path / "set.xml")
    dialog.accept()
    ticker.stop()
    assert dialog.files is not None and dialog.files.exercises == 4
    # A timer due at once fired while each figure's progress was shown: the window answered.
    assert {1, 2, 3} <= set(passes)


def test_cancel_writes_nothing_and_leaves_the_dialog_open_saying_so(dialog, tmp_path):
    def cancel_after_the_first_figure():
        if dialog.progress is not None and dialog.progress.value() >= 1:
            dialog.progress.cancel()

    canceller = QTimer()
    canceller.timeout.connect(cancel_after_the_first_figure)
    canceller.start(0)
    choose(dialog, count=5, path=tmp_path / "set.xml")
    dialog.accept()
    canceller.stop()
    assert dialog.isVisible() and dialog.files is None
    assert dialog.message.text() == "Cancelled: nothing was written."
    assert list(tmp_path.iterdir()) == []


def test_a_folder_as_the_file_is_said_in_the_dialog_which_stays_open(dialog, tmp_path):
    (tmp_path / "set.xml").mkdir()
    choose(dialog, path=tmp_path / "set.xml")
    dialog.accept()
    assert dialog.isVisible() and dialog.files is None
    assert dialog.message.text().startswith("The exercises cannot be exported: set.xml: cannot")
    assert "it is a folder" in dialog.message.text()
    dialog.path.textEdited.emit("x")
    assert dialog.message.text() == ""


def test_the_file_follows_the_format_and_choose_sets_it(dialog, tmp_path):
    assert dialog.path.text() == str(tmp_path / "exercises.xml")
    choose(dialog, format_name="html")
    assert dialog.path.text() == str(tmp_path / "exercises.html")
    choose(dialog, format_name="moodle")
    assert dialog.path.text() == str(tmp_path / "exercises.xml")
    dialog.choose_path = lambda: str(tmp_path / "chosen.xml")
    (choose_button,) = [b for b in dialog.findChildren(QPushButton) if b.text() == "Choose…"]
    choose_button.click()
    assert dialog.path.text() == str(tmp_path / "chosen.xml")


def test_the_fields_hold_what_the_command_takes(dialog):
    assert (dialog.count.minimum(), dialog.count.maximum()) == (1, 200)
    assert (dialog.seed.minimum(), dialog.seed.maximum()) == (0, 2**31 - 1)
    kinds = [dialog.kind.itemData(i) for i in range(dialog.kind.count())]
    formats = [dialog.format.itemData(i) for i in range(dialog.format.count())]
    assert kinds == ["matrix", "angles", "land", "step"]
    assert formats == ["moodle", "html", "web"]


def _file_action(window, text):
    (file_menu,) = [a.menu() for a in window.menuBar().actions() if a.text() == "&File"]
    (action,) = [a for a in file_menu.actions() if a.text() == text]
    return action


def test_file_export_exercises_opens_the_dialog_over_the_window(qtbot, window, settings, tmp_path):
    from app.qt import file_dialogs

    file_dialogs.remember_folder("export", str(tmp_path / "last.png"), settings)
    action = _file_action(window, "Export e&xercises…")
    assert action.shortcut().toString() == "Ctrl+Shift+X"
    action.trigger()
    (dialog,) = [d for d in window.findChildren(ExerciseSetDialog) if d.isVisible()]
    assert dialog.isModal() and dialog.path.text() == str(tmp_path / "exercises.xml")
    choose(dialog, count=1, path=tmp_path / "sets" / "week3.xml")
    (tmp_path / "sets").mkdir()
    lesson = window.state.lesson
    dialog.accept()
    assert (tmp_path / "sets" / "week3.xml").is_file() and window.state.lesson == lesson
    assert file_dialogs.last_folder("export", settings) == str(tmp_path / "sets")
    qtbot.waitUntil(lambda: not window.findChildren(ExerciseSetDialog))


def test_a_set_of_landings_is_written_with_three_answers_each(dialog, tmp_path):
    choose(dialog, kind="land", path=tmp_path / "land.xml")
    dialog.accept()
    assert dialog.files is not None and dialog.files.questions == 2 * 3


@pytest.mark.parametrize("kind", ["matrix", "land", "step"])
def test_export_as_a_web_page_writes_the_page_the_command_writes(dialog, tmp_path, kind):
    from app.io import web_export

    choose(dialog, kind=kind, format_name="web", path=tmp_path / "week3.xml")
    # Choosing the web format after the path gives the file the page's suffix.
    dialog.format.setCurrentIndex(dialog.format.findData("moodle"))
    dialog.format.setCurrentIndex(dialog.format.findData("web"))
    assert dialog.path.text() == str(tmp_path / "week3.html")
    dialog.buttons.button(QDialogButtonBox.StandardButton.Ok).click()
    assert dialog.result() == QDialog.DialogCode.Accepted and not dialog.isVisible()
    assert dialog.files.paths == (tmp_path / "week3.html",)
    assert dialog.files.exercises == 2 and dialog.files.size > 0
    (tmp_path / "command").mkdir()
    web_export.export_practice(kind, 2, 7, tmp_path / "command" / "week3.html")
    written = (tmp_path / "week3.html").read_bytes()
    assert written == (tmp_path / "command" / "week3.html").read_bytes()
    assert b'"practice":{"seed":7' in written
    # One page and no answer key: the page checks the answers itself.
    assert sorted(p.name for p in tmp_path.iterdir()) == ["command", "week3.html"]


def test_a_web_page_that_cannot_be_written_is_said_and_the_dialog_stays(dialog, tmp_path):
    choose(dialog, kind="step", format_name="web", path=tmp_path / "none" / "week3.html")
    dialog.accept()
    assert dialog.isVisible() and dialog.files is None
    assert "does not exist" in dialog.message.text()
    choose(dialog, format_name="web", path=tmp_path / "week3.xml")
    dialog.accept()
    assert dialog.isVisible() and "expected a .html file, got .xml" in dialog.message.text()
    assert list(tmp_path.iterdir()) == []
