"""The app as a desktop citizen: its name, version and icon, and Help > About."""

from __future__ import annotations

import html
import platform
import sys
from collections.abc import Callable
from pathlib import Path

import vtkmodules
from PySide6 import __version__ as pyside_version
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QStandardPaths, Qt
from PySide6.QtGui import QGuiApplication, QIcon
from PySide6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QHBoxLayout,
    QLabel,
    QMainWindow,
    QMenu,
    QVBoxLayout,
    QWidget,
)

import freerot as fr
from app.qt.i18n import tr_args

ICONS = Path(__file__).resolve().parent / "icons"
ICON_SIZES = (16, 24, 32, 48, 64, 128, 256, 512)
APPLICATION_NAME = "freerot"
#: The reverse-DNS id of the .desktop file and the AppStream metainfo under share/.
APPLICATION_ID = "io.github.freerot.freerot"

PAPER = (
    "Legend Chen, “A Derivation of Free-rotation in the Three-dimensional Space”, "
    "University of Shanghai for Science and Technology"
)
LICENCE = QT_TRANSLATE_NOOP("About", "MIT licence. Copyright © 2026 the freerot authors.")


def application_icon() -> QIcon:
    """The icon at every size drawn for it, so that no size is scaled from another."""
    icon = QIcon()
    for size in ICON_SIZES:
        png = ICONS / f"freerot-{size}.png"
        if png.is_file():
            icon.addFile(str(png))
    return icon


def set_up_application(application: QGuiApplication) -> None:
    """Name the application, its version and its maker, and give it the icon.

    The names are where QSettings keeps the user's settings and what the
    desktop shows; the desktop file name lets a Wayland shell find the icon.
    """
    application.setApplicationName(APPLICATION_NAME)
    application.setApplicationDisplayName(APPLICATION_NAME)
    application.setApplicationVersion(fr.__version__)
    application.setOrganizationName(APPLICATION_NAME)
    application.setDesktopFileName(APPLICATION_ID)
    application.setWindowIcon(application_icon())


def formula_folder() -> Path | None:
    """Where formula images are kept between runs: the user's cache folder, or None if none.

    It follows the application's name, so :func:`set_up_application` comes first.
    """
    location = QStandardPaths.writableLocation(QStandardPaths.StandardLocation.CacheLocation)
    # An empty location would make a relative path, inside whatever folder the app started in.
    return Path(location) / "formulas" if location else None


INTRO = QT_TRANSLATE_NOOP(
    "About",
    "Rotation about any axis in 3D, derived step by step: through a point u, "
    "along a direction c, by an angle θ.",
)


def _tr(text: str) -> str:
    return QCoreApplication.translate("About", text)


def about_html(renderer: str) -> str:
    """What the About box says, as rich text: version, licence, the paper and the renderer."""
    python = f"{platform.python_implementation()} {platform.python_version()}"
    rows = [
        (QCoreApplication.translate("About", "Version"), fr.__version__),
        (QCoreApplication.translate("About", "Licence"), _tr(str(LICENCE))),
        (QCoreApplication.translate("About", "Following"), PAPER),
        (QCoreApplication.translate("About", "OpenGL renderer"), renderer),
        ("Python", python),
        ("Qt (PySide6)", pyside_version),
        ("VTK", vtkmodules.__version__),
        (
            QCoreApplication.translate("About", "System"),
            f"{platform.system()} {platform.release()} ({sys.platform})",
        ),
    ]
    cells = "".join(
        f"<tr><td style='padding-right:12px'><b>{html.escape(name)}</b></td>"
        f"<td>{html.escape(value)}</td></tr>"
        for name, value in rows
    )
    return (
        f"<h2>{APPLICATION_NAME} {html.escape(fr.__version__)}</h2>"
        f"<p>{html.escape(_tr(str(INTRO)))}</p>"
        f"<table>{cells}</table>"
    )


class AboutDialog(QDialog):
    """Help > About: the icon, the version, the licence, the paper and the renderer.

    Parameters
    ----------
    renderer : str
        The OpenGL renderer that draws the scene, as the window found it.
    parent : QWidget, optional
    """

    def __init__(self, renderer: str, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle(
            tr_args(QCoreApplication.translate("About", "About %1"), APPLICATION_NAME)
        )
        icon = QLabel()
        icon.setPixmap(application_icon().pixmap(96, 96))
        icon.setAlignment(Qt.AlignmentFlag.AlignTop)
        self.text = QLabel(about_html(renderer))
        self.text.setTextFormat(Qt.TextFormat.RichText)
        self.text.setWordWrap(True)
        self.text.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.text.setMinimumWidth(420)
        row = QHBoxLayout()
        row.addWidget(icon)
        row.addWidget(self.text, 1)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        buttons.rejected.connect(self.reject)
        layout = QVBoxLayout(self)
        layout.addLayout(row)
        layout.addWidget(buttons)


def add_about_action(
    window: QMainWindow, menu: QMenu, renderer: Callable[[], str]
) -> Callable[[], AboutDialog]:
    """Put "About freerot" in ``menu``; the dialog asks ``renderer()`` when it opens.

    Returns the function that opens the dialog, for tests and shortcuts.
    """

    def show() -> AboutDialog:
        dialog = AboutDialog(renderer(), window)
        dialog.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
        dialog.open()
        return dialog

    action = menu.addAction(
        tr_args(QCoreApplication.translate("About", "&About %1"), APPLICATION_NAME)
    )
    action.setMenuRole(action.MenuRole.AboutRole)
    action.triggered.connect(show)
    return show
