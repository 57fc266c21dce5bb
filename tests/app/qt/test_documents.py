"""The window's lesson file: open, save, unsaved changes, exports, and presentation mode."""

import os
import stat

import imageio.v3 as iio
import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QMessageBox, QProgressDialog

from app.core.lesson import Lesson, load_lesson, save_lesson


def test_save_then_open_round_trips_and_clears_the_modified_mark(window, tmp_path, errors):
    document = window.document
    assert not document.modified and not window.isWindowModified()
    window.state.set_angle(75.0)
    window.state.set_step(3)
    assert document.modified and window.isWindowModified()
    path = tmp_path / "lesson.json"
    assert document.save_as(str(path))
    assert not window.isWindowModified()
    assert window.windowTitle() == "lesson.json[*] — freerot"
    saved = load_lesson(path)
    assert (saved.angle, saved.step) == (75.0, 3)
    assert saved.camera is not None, "the camera is saved with the lesson"
    window.state.set_angle(10.0)
    document.ask_to_save = lambda: QMessageBox.StandardButton.Discard
    assert document.open(str(path))
    assert window.state.lesson == saved
    assert not document.modified and not errors


def test_a_failed_open_keeps_the_lesson_and_says_why(window, tmp_path, errors):
    before = window.state.lesson
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "freerot-lesson", "version": 9}', encoding="utf-8")
    assert not window.document.open(str(bad))
    assert window.state.lesson == before
    assert errors == [("The lesson cannot be opened", "version: expected 1, got 9")]


def test_a_failed_save_keeps_the_lesson_modified(window, tmp_path, errors):
    window.state.set_angle(20.0)
    assert not window.document.save_as(str(tmp_path / "missing" / "lesson.json"))
    assert window.document.modified
    assert errors[0][0] == "The lesson cannot be saved" and "cannot be written" in errors[0][1]


def test_a_missing_model_file_falls_back_to_the_airplane_with_a_message(window, tmp_path, errors):
    path = tmp_path / "lesson.json"
    save_lesson(Lesson(model=str(tmp_path / "gone.stl"), angle=45.0), path)
    assert window.document.open(str(path))
    assert window.state.lesson.model == "airplane" and window.state.lesson.angle == 45.0
    assert errors[0][0] == "The lesson's model is missing"
    assert "gone.stl: no such file" in errors[0][1]


def test_closing_with_unsaved_changes_asks(qtbot, settings, tmp_path):
    from app.qt.state import RotationState
    from app.qt.window import MainWindow

    window = MainWindow(RotationState(Lesson()), settings)
    window.show()
    qtbot.waitExposed(window)
    window.state.set_angle(33.0)
    window.document.ask_to_save = lambda: QMessageBox.StandardButton.Cancel
    window.close()
    assert window.isVisible(), "Cancel keeps the window open"
    target = tmp_path / "kept.json"
    window.document.choose_save_path = lambda suggested, kind: str(target)
    window.document.ask_to_save = lambda: QMessageBox.StandardButton.Save
    window.close()
    assert not window.isVisible()
    assert load_lesson(target).angle == 33.0


def test_export_image_from_the_window(window, tmp_path, errors):
    out = tmp_path / "scene.png"
    assert window.document.export_image(str(out), size=(320, 200))
    assert iio.imread(out).shape[:2] == (200, 320)
    assert not errors


def test_a_cancelled_animation_export_leaves_no_file(window, tmp_path, monkeypatch, errors):
    out = tmp_path / "turn.gif"
    monkeypatch.setattr(QProgressDialog, "wasCanceled", lambda self: True)
    assert not window.document.export_animation(str(out), kind="turn", fps=4)
    assert not list(tmp_path.iterdir())
    assert not errors


def test_presentation_mode_reduces_the_window_and_esc_leaves(window, qtbot, activate):
    activate(window)
    visible_before = {name for name, dock in window.docks.items() if dock.isVisible()}
    qtbot.keyClick(window.plotter, Qt.Key.Key_F11)
    assert window.presentation.active
    qtbot.waitUntil(window.isFullScreen)
    assert {name for name, dock in window.docks.items() if dock.isVisible()} == {"steps", "matrix"}
    assert not window.steps_panel.list.isVisible()
    assert not window.matrix_panel.symbols_column.isVisible()
    assert window.matrix_panel.rotation.cells[0][0].font().pointSizeF() >= 18
    assert window.scene.presentation and window.scene.actors["world_x"].prop.line_width == 5
    window.step_player.step_seconds = 0.02
    qtbot.keyClick(window.plotter, Qt.Key.Key_PageDown)
    qtbot.waitUntil(lambda: not window.step_player.playing, timeout=3000)
    assert window.state.lesson.step == 1
    qtbot.waitUntil(lambda: "caption" in window.scene.actors, timeout=2000)
    qtbot.keyClick(window.plotter, Qt.Key.Key_Escape)
    assert not window.presentation.active
    qtbot.waitUntil(lambda: not window.isFullScreen())
    assert "caption" not in window.scene.actors
    assert window.steps_panel.list.isVisibleTo(window.steps_panel)
    assert {name for name, dock in window.docks.items() if dock.isVisible()} == visible_before


@pytest.mark.parametrize("kind", ["lesson", "model"])
def test_a_name_that_looks_like_markup_is_shown_as_text_in_the_error(window, qtbot, tmp_path, kind):
    from PySide6.QtCore import QTimer
    from PySide6.QtWidgets import QApplication

    # Rich text would render the name and read the image it names.
    name = "<b>bold<i><img src='picture.png'>" + (".json" if kind == "lesson" else ".stl")
    path = tmp_path / name
    path.write_text("not a lesson" if kind == "lesson" else "not an stl at all" * 10)
    seen = []

    def read_the_box():
        box = QApplication.activeModalWidget()
        if not isinstance(box, QMessageBox):
            QTimer.singleShot(50, read_the_box)
            return
        seen.append((box.textFormat(), box.text()))
        box.accept()

    QTimer.singleShot(50, read_the_box)
    if kind == "lesson":
        window.document.open(str(path))
    else:
        window.library.open_model(str(path))
    qtbot.waitUntil(lambda: bool(seen), timeout=20000)
    ((text_format, text),) = seen
    assert text_format == Qt.TextFormat.PlainText
    assert name in text


def test_the_axis_through_far_apart_points_saves_a_lesson_that_opens(window, tmp_path, errors):
    # The case, through the dialog's own path: q - p = (2e6, 1e6, 0).
    assert window.axis_editor.apply_two_points((-1e6, 0.0, 0.0), (1e6, 1e6, 0.0))
    path = tmp_path / "far.json"
    assert window.document.save_as(str(path))
    saved = load_lesson(path)
    window.state.set_angle(10.0)
    window.document.ask_to_save = lambda: QMessageBox.StandardButton.Discard
    assert window.document.open(str(path)) and not errors
    assert window.state.lesson == saved


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="this system has no FIFOs")
def test_saving_over_a_fifo_says_why_and_keeps_the_lesson_modified(window, tmp_path, errors):
    fifo = tmp_path / "lesson.json"
    os.mkfifo(fifo)
    window.state.set_angle(20.0)
    assert not window.document.save_as(str(fifo))
    assert window.document.modified and stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert errors == [
        (
            "The lesson cannot be saved",
            "lesson.json: cannot be written (it is a FIFO, expected a regular file or a new name)",
        )
    ]


def test_a_document_told_to_discard_lets_the_window_close_without_asking(qtbot, settings):
    # As SIGINT ends the app: the unsaved lesson goes, and no question holds the close up.
    from app.qt.state import RotationState
    from app.qt.window import MainWindow

    window = MainWindow(RotationState(Lesson()), settings)
    window.show()
    qtbot.waitExposed(window)
    window.state.set_angle(33.0)
    asked = []
    window.document.ask_to_save = lambda: asked.append(True) or QMessageBox.StandardButton.Cancel
    window.document.discard_changes()
    window.close()
    assert not window.isVisible() and not asked


def test_the_lesson_dialogs_remember_their_folder_in_the_windows_settings(
    window, settings, tmp_path, monkeypatch
):
    from PySide6.QtWidgets import QFileDialog

    lessons = tmp_path / "lessons"
    lessons.mkdir()
    started = []

    def ask(parent, caption, folder, file_filter):
        started.append(folder)
        return str(lessons / "week1.json"), file_filter

    monkeypatch.setattr(QFileDialog, "getOpenFileName", ask)
    monkeypatch.setattr(QFileDialog, "getSaveFileName", ask)
    assert window.document.choose_open_path() == str(lessons / "week1.json")
    assert settings.value("dialogs/last-folder/lesson") == str(lessons)
    window.document.choose_save_path("lesson.json", "freerot lessons (*.json)")
    assert started[-1] == str(lessons / "lesson.json"), "the save starts where the open was"
