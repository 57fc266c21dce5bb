"""Open and save dialogs that start in the folder last used for that kind of file.

A teacher opens lessons from one folder, models from another and exports to a
third; starting each dialog in the app's working folder (often the install
folder, or the system folder on Windows) would send them hunting every time.
The folders are kept in the settings the caller hands over (the window's), by kind.
"""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QSettings, QStandardPaths
from PySide6.QtWidgets import QFileDialog, QWidget

KEY = "dialogs/last-folder/{kind}"


def default_folder() -> str:
    """Where a first dialog starts: the user's documents, else their home."""
    for location in (
        QStandardPaths.StandardLocation.DocumentsLocation,
        QStandardPaths.StandardLocation.HomeLocation,
    ):
        folder = QStandardPaths.writableLocation(location)
        if folder and Path(folder).is_dir():
            return folder
    return str(Path.home())


def last_folder(kind: str, settings: QSettings) -> str:
    """The folder last used for ``kind`` ("lesson", "model", "export"), if it still exists."""
    value = settings.value(KEY.format(kind=kind))
    if isinstance(value, str) and value and Path(value).is_dir():
        return value
    return default_folder()


def remember_folder(kind: str, path: str, settings: QSettings) -> None:
    """Keep the folder of ``path`` as the start of the next dialog for ``kind``."""
    settings.setValue(KEY.format(kind=kind), str(Path(path).parent))


def open_file(
    parent: QWidget | None, caption: str, kind: str, file_filter: str, settings: QSettings
) -> str | None:
    """Ask for a file to open, starting where the last one of ``kind`` was; None if cancelled."""
    path, _ = QFileDialog.getOpenFileName(parent, caption, last_folder(kind, settings), file_filter)
    if not path:
        return None
    remember_folder(kind, path, settings)
    return path


def save_file(
    parent: QWidget | None,
    caption: str,
    kind: str,
    suggested: str,
    file_filter: str,
    settings: QSettings,
) -> str | None:
    """Ask where to save; a bare ``suggested`` name starts in the last folder of ``kind``."""
    start = Path(suggested)
    if not start.is_absolute():
        start = Path(last_folder(kind, settings)) / start.name
    path, _ = QFileDialog.getSaveFileName(parent, caption, str(start), file_filter)
    if not path:
        return None
    remember_folder(kind, path, settings)
    return path
