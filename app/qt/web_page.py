"""File > Export web page: the lesson as one HTML file that any browser opens."""

from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt
from PySide6.QtWidgets import QApplication

from app.core.mistakes import Turn
from app.io import models, web_export
from app.qt.documents import LessonDocument

WEB_FILTER = QT_TRANSLATE_NOOP("WebPage", "Web page (*.html)")


def export_web_page(
    document: LessonDocument, path: str | None = None, second_turn: Turn | None = None
) -> bool:
    """Write the document's lesson, with the camera as it is now, as a self-contained web page.

    Parameters
    ----------
    document : LessonDocument
        Its dialogs choose the file and report a failure; the old file, if any,
        stays whole when the export fails.
    path : str, optional
        The target; asked for when not given.
    second_turn : Turn, optional
        The Two turns panel's M₂ while the scene draws it: the page shows both turns,
        and the turn-order mistake with them.

    Returns
    -------
    written : bool
    """
    chosen = (
        path
        if path is not None
        else document.choose_save_path(
            "lesson.html", QCoreApplication.translate("WebPage", str(WEB_FILTER))
        )
    )
    if not chosen:
        return False
    lesson = document.current_lesson()
    QApplication.setOverrideCursor(Qt.CursorShape.WaitCursor)
    try:
        # The window holds the model's mesh; nothing is read again here.
        mesh = document.library.original(lesson.model)
        web_export.export_html(
            lesson, chosen, mesh=mesh, colours=document.colours.current, second_turn=second_turn
        )
    except (web_export.WebExportError, models.ModelLoadError) as error:
        QApplication.restoreOverrideCursor()
        document.show_error(
            QCoreApplication.translate("WebPage", "The web page cannot be exported"), str(error)
        )
        return False
    QApplication.restoreOverrideCursor()
    return True
