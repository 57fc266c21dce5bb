"""Files dropped on the window: a lesson is opened, a mesh read as the model."""

from __future__ import annotations

from PySide6.QtCore import QMimeData
from PySide6.QtGui import QDragEnterEvent, QDropEvent

from app.io import models
from app.qt.documents import LessonDocument
from app.qt.model_library import ModelLibrary


def dropped_path(data: QMimeData) -> str | None:
    """The one local file dropped, if it is a lesson or a mesh freerot reads; else None."""
    urls = [url for url in data.urls() if url.isLocalFile()]
    if len(urls) != 1:
        return None
    path = urls[0].toLocalFile()
    suffixes = (*models.SUPPORTED_SUFFIXES, ".json")
    return path if path.lower().endswith(suffixes) else None


class FileDrops:
    """Opens what is dropped on the window.

    Parameters
    ----------
    document : LessonDocument
        Which opens a lesson.
    library : ModelLibrary
        Which reads a mesh.
    """

    def __init__(self, document: LessonDocument, library: ModelLibrary) -> None:
        self.document = document
        self.library = library

    @staticmethod
    def enter(event: QDragEnterEvent) -> None:
        """Accept one dropped file: a lesson or a mesh."""
        if dropped_path(event.mimeData()) is not None:
            event.acceptProposedAction()

    def drop(self, event: QDropEvent) -> None:
        """Open a dropped lesson, or read a dropped mesh as the model."""
        path = dropped_path(event.mimeData())
        if path is None:
            return
        event.acceptProposedAction()
        if path.lower().endswith(".json"):
            self.document.open(path)
        else:
            self.library.open_model(path)
