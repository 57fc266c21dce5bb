"""The app on the desktop: its name, version and icon, Help > About, and dialogs that remember."""

from pathlib import Path

import pytest
from PySide6.QtCore import QSettings
from PySide6.QtWidgets import QFileDialog, QWidget

import freerot as fr
from app.qt import about, file_dialogs


@pytest.fixture
def named_application(qapp):
    before = (
        qapp.applicationName(),
        qapp.applicationVersion(),
        qapp.organizationName(),
        qapp.applicationDisplayName(),
        qapp.desktopFileName(),
        qapp.windowIcon(),
    )
    about.set_up_application(qapp)
    yield qapp
    qapp.setApplicationName(before[0])
    qapp.setApplicationVersion(before[1])
    qapp.setOrganizationName(before[2])
    qapp.setApplicationDisplayName(before[3])
    qapp.setDesktopFileName(before[4])
    qapp.setWindowIcon(before[5])


def test_the_application_has_its_name_version_and_icon(named_application):
    assert named_application.applicationName() == "freerot"
    assert named_application.organizationName() == "freerot"
    assert named_application.applicationVersion() == fr.__version__
    assert named_application.desktopFileName() == about.APPLICATION_ID
    icon = named_application.windowIcon()
    assert not icon.isNull()
    sizes = {(size.width(), size.height()) for size in icon.availableSizes()}
    assert {(16, 16), (32, 32), (48, 48), (256, 256)} <= sizes


def test_every_icon_size_is_drawn_at_its_size():
    for size in about.ICON_SIZES:
        image = about.application_icon().pixmap(size, size).toImage()
        assert (image.width(), image.height()) == (size, size)
        # The corners are transparent and the middle is the axis, drawn and opaque.
        assert image.pixelColor(0, 0).alpha() == 0
        assert image.pixelColor(size // 2, size // 2).alpha() == 255
    svg = (about.ICONS / "freerot.svg").read_text()
    assert svg.startswith("<?xml") and "<svg" in svg


def test_about_says_version_licence_paper_and_renderer(qtbot):
    dialog = about.AboutDialog("llvmpipe (LLVM 15.0.6, 256 bits)")
    qtbot.addWidget(dialog)
    text = dialog.text.text()
    assert f"freerot {fr.__version__}" in text
    assert "MIT licence" in text and "2026 the freerot authors" in text
    assert "Legend Chen" in text and "Free-rotation in the Three-dimensional Space" in text
    assert "llvmpipe (LLVM 15.0.6, 256 bits)" in text


def test_about_escapes_what_it_is_told():
    assert "<b>x</b>" not in about.about_html("<b>x</b>")


def test_help_about_in_the_window_names_its_renderer(window, qtbot):
    titles = [action.text() for action in window.menus["Help"].actions()]
    assert "&About freerot" in titles
    dialog = window.show_about()
    qtbot.waitExposed(dialog)
    assert window.renderer in dialog.text.text()
    dialog.close()


class Asked:
    """Stands in for the user at QFileDialog: records where it started, gives an answer."""

    def __init__(self, answer):
        self.answer = answer
        self.started = []

    def __call__(self, parent, caption, start, file_filter):
        self.started.append(start)
        return self.answer, file_filter


def test_dialogs_start_where_the_last_file_of_their_kind_was(tmp_path, monkeypatch, qtbot):
    widget = QWidget()
    qtbot.addWidget(widget)
    settings = QSettings(str(tmp_path / "settings.ini"), QSettings.Format.IniFormat)
    lessons = tmp_path / "lessons"
    lessons.mkdir()
    exports = tmp_path / "exports"
    exports.mkdir()
    monkeypatch.chdir(tmp_path)

    opened = Asked(str(lessons / "week1.json"))
    monkeypatch.setattr(QFileDialog, "getOpenFileName", opened)
    assert (
        file_dialogs.open_file(widget, "Open a lesson", "lesson", "*.json", settings)
        == opened.answer
    )
    assert (
        file_dialogs.open_file(widget, "Open a lesson", "lesson", "*.json", settings)
        == opened.answer
    )
    assert opened.started[0] != str(tmp_path), "not the working folder"
    assert opened.started[1] == str(lessons)

    saved = Asked(str(exports / "scene.png"))
    monkeypatch.setattr(QFileDialog, "getSaveFileName", saved)
    file_dialogs.save_file(widget, "Save as", "export", "scene.png", "*.png", settings)
    file_dialogs.save_file(widget, "Save as", "export", "scene.png", "*.png", settings)
    assert saved.started[1] == str(exports / "scene.png")
    # A document saved before is offered where it is.
    file_dialogs.save_file(widget, "Save as", "export", str(lessons / "a.png"), "*.png", settings)
    assert saved.started[2] == str(lessons / "a.png")

    cancelled = Asked("")
    monkeypatch.setattr(QFileDialog, "getOpenFileName", cancelled)
    assert file_dialogs.open_file(widget, "Open a lesson", "lesson", "*.json", settings) is None
    assert file_dialogs.last_folder("lesson", settings) == str(lessons)


def test_a_folder_that_is_gone_is_not_offered(tmp_path):
    settings = QSettings(str(tmp_path / "settings.ini"), QSettings.Format.IniFormat)
    gone = tmp_path / "usb-stick" / "lesson.json"
    file_dialogs.remember_folder("lesson", str(gone), settings)
    assert file_dialogs.last_folder("lesson", settings) == file_dialogs.default_folder()
    assert Path(file_dialogs.default_folder()).is_dir()
