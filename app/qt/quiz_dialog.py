"""File ▸ Export exercises…: a set of exercises for a class, for Moodle or for paper.

The dialog asks what ``freerot quiz`` asks (how many, the seed, the kind, the
format and the file) and calls the same writers, :func:`app.io.quiz.write_quiz`
and, for the web page that checks the answers itself,
:func:`app.io.web_export.export_practice`.
Its figures are drawn one by one on the interface's thread, as an animation's
frames are, with the event loop run between them under a progress dialog
whose Cancel stops before anything is written: a figure takes a tenth of a
second, so the window answers all along.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from PySide6.QtCore import QT_TRANSLATE_NOOP, QSettings, Qt
from PySide6.QtWidgets import (
    QApplication,
    QComboBox,
    QDialog,
    QDialogButtonBox,
    QFormLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QProgressDialog,
    QPushButton,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from app.core.practice import SEED_LIMIT, SET_LIMIT, exercise_set
from app.io import quiz, web_export
from app.qt import file_dialogs
from app.qt.i18n import tr_args

#: What each kind asks for, as the dialog lists it.
KIND_TITLES: dict[str, str] = {
    "matrix": str(QT_TRANSLATE_NOOP("ExerciseSetDialog", "The nine entries of R")),
    "angles": str(QT_TRANSLATE_NOOP("ExerciseSetDialog", "The composite's angles α and β")),
    "land": str(QT_TRANSLATE_NOOP("ExerciseSetDialog", "Where a marked point lands")),
    "step": str(QT_TRANSLATE_NOOP("ExerciseSetDialog", "Which of the seven steps is wrong")),
}
FORMAT_TITLES: dict[str, str] = {
    "moodle": str(
        QT_TRANSLATE_NOOP("ExerciseSetDialog", "Moodle XML: a numerical question per answer")
    ),
    "html": str(
        QT_TRANSLATE_NOOP("ExerciseSetDialog", "Printable sheet, and its answer key beside it")
    ),
    "web": str(
        QT_TRANSLATE_NOOP(
            "ExerciseSetDialog", "Web page that checks the answers in the browser, offline"
        )
    ),
}
FORMAT_FILTERS: dict[str, str] = {
    "moodle": str(QT_TRANSLATE_NOOP("ExerciseSetDialog", "Moodle XML (*.xml)")),
    "html": str(QT_TRANSLATE_NOOP("ExerciseSetDialog", "Web pages (*.html *.htm)")),
    "web": str(QT_TRANSLATE_NOOP("ExerciseSetDialog", "Web pages (*.html *.htm)")),
}
# The formats the dialog offers: freerot quiz's, then the web page that checks itself.
FORMAT_SUFFIXES: dict[str, tuple[str, ...]] = {
    **quiz.FORMAT_SUFFIXES,
    "web": web_export.HTML_SUFFIXES,
}
DEFAULT_COUNT = 10
DEFAULT_NAME = "exercises"


class ExerciseSetDialog(QDialog):
    """The set's count, seed, kind, format and file, and Export, which writes it.

    A file that cannot be written is said in the dialog, which stays open;
    after a written set, :attr:`files` says what was written.

    Parameters
    ----------
    parent : QWidget or None
    settings : QSettings
        Where the folder last exported to is kept.
    folder : str, optional
        Where the file is first proposed; by default that last folder.

    Attributes
    ----------
    files : QuizFiles or None
        What the last export wrote.
    choose_path : callable
        Asks for the file (a save dialog); tests replace it.
    """

    def __init__(self, parent: QWidget | None, settings: QSettings, folder: str = "") -> None:
        super().__init__(parent)
        self.settings = settings
        self.setWindowTitle(self.tr("Export exercises"))
        self.files: quiz.QuizFiles | None = None
        self.progress: QProgressDialog | None = None
        self.choose_path: Callable[[], str | None] = self._choose_path
        self._build_fields()
        start = Path(folder or file_dialogs.last_folder("export", settings)) / f"{DEFAULT_NAME}.xml"
        self.path.setText(str(start))
        self.message = QLabel()
        self.message.setWordWrap(True)
        self.message.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel
        )
        self.buttons.button(QDialogButtonBox.StandardButton.Ok).setText(self.tr("Export"))
        self.buttons.accepted.connect(self.accept)
        self.buttons.rejected.connect(self.reject)
        layout = QVBoxLayout(self)
        layout.addLayout(self.form)
        layout.addWidget(self.message)
        layout.addWidget(self.buttons)

    def _build_fields(self) -> None:
        self.count = QSpinBox()
        self.count.setRange(1, SET_LIMIT)
        self.count.setValue(DEFAULT_COUNT)
        self.seed = QSpinBox()
        self.seed.setRange(0, SEED_LIMIT)
        self.seed.setValue(1)
        self.seed.setToolTip(self.tr("The same seed gives the same exercises, on any machine"))
        self.kind = QComboBox()
        # The kinds a set can be written of: finding the turn is done in the window.
        for kind in quiz.KINDS:
            self.kind.addItem(self.tr(KIND_TITLES[kind]), kind)
        self.format = QComboBox()
        for name in FORMAT_SUFFIXES:
            self.format.addItem(self.tr(FORMAT_TITLES[name]), name)
        self.format.currentIndexChanged.connect(lambda _: self._on_format_change())
        self.path = QLineEdit()
        # Room for a folder and a name such as ~/Documents/physics/week3-answers.html.
        self.path.setMinimumWidth(self.fontMetrics().horizontalAdvance("x") * 44)
        self.path.textEdited.connect(lambda _: self.message.clear())
        choose = QPushButton(self.tr("Choose…"))
        choose.clicked.connect(self._on_choose)
        file_row = QHBoxLayout()
        file_row.addWidget(self.path, 1)
        file_row.addWidget(choose)
        self.form = QFormLayout()
        self.form.addRow(self.tr("Exercises:"), self.count)
        self.form.addRow(self.tr("Seed:"), self.seed)
        self.form.addRow(self.tr("Find:"), self.kind)
        self.form.addRow(self.tr("Format:"), self.format)
        self.form.addRow(self.tr("File:"), file_row)

    def chosen_format(self) -> str:
        """``"moodle"``, ``"html"`` or ``"web"``."""
        return str(self.format.currentData())

    def _on_format_change(self) -> None:
        """Give the file the new format's suffix, so that the two always agree."""
        text = self.path.text().strip()
        if text:
            suffix = FORMAT_SUFFIXES[self.chosen_format()][0]
            self.path.setText(str(Path(text).with_suffix(suffix)))
        self.message.clear()

    def _choose_path(self) -> str | None:
        suggested = Path(self.path.text().strip() or DEFAULT_NAME).name
        return file_dialogs.save_file(
            self,
            self.tr("Export exercises"),
            "export",
            suggested,
            self.tr(FORMAT_FILTERS[self.chosen_format()]),
            self.settings,
        )

    def _on_choose(self) -> None:
        chosen = self.choose_path()
        if chosen:
            self.path.setText(chosen)
            self.message.clear()

    def export(self) -> quiz.QuizFiles | None:
        """Write the set, with a progress dialog over the figures; None if it was not written."""
        self.message.clear()
        if self.chosen_format() == "web":
            return self._export_web()
        count = self.count.value()
        self.progress = QProgressDialog(
            self.tr("Drawing the figures…"), self.tr("Cancel"), 0, count, self
        )
        self.progress.setWindowTitle(self.tr("Export exercises"))
        self.progress.setWindowModality(Qt.WindowModality.WindowModal)
        self.progress.setMinimumDuration(0)
        try:
            return quiz.write_quiz(
                str(self.kind.currentData()),
                count,
                self.seed.value(),
                self.chosen_format(),
                self.path.text().strip(),
                progress=self._on_progress,
            )
        except quiz.QuizCancelled:
            self.message.setText(self.tr("Cancelled: nothing was written."))
        except quiz.QuizError as error:
            self.message.setText(tr_args(self.tr("The exercises cannot be exported: %1"), error))
        finally:
            self.progress.close()
        return None

    def _export_web(self) -> quiz.QuizFiles | None:
        """Write the page that checks the answers itself: no figures, so no progress to show."""
        kind, count, seed = str(self.kind.currentData()), self.count.value(), self.seed.value()
        try:
            page = web_export.export_practice(kind, count, seed, self.path.text().strip())
        except web_export.WebExportError as error:
            self.message.setText(tr_args(self.tr("The exercises cannot be exported: %1"), error))
            return None
        blanks = sum(
            len(row) for exercise in exercise_set(kind, count, seed) for row in exercise.blanks()
        )
        return quiz.QuizFiles((page.path,), count, blanks, page.size)

    def _on_progress(self, done: int, total: int) -> bool:
        assert self.progress is not None
        self.progress.setValue(done)
        QApplication.processEvents()
        return not self.progress.wasCanceled()

    def accept(self) -> None:
        """Export, and close only once the set is written."""
        if self.progress is not None and self.progress.isVisible():
            return  # Export pressed again while the figures are drawn
        files = self.export()
        if files is not None:
            self.files = files
            # Where the next export, of any kind, starts.
            file_dialogs.remember_folder("export", str(files.paths[0]), self.settings)
            super().accept()


def export_exercises(parent: QWidget, settings: QSettings) -> ExerciseSetDialog:
    """File ▸ Export exercises…: open the dialog over ``parent``, and return it.

    It is window-modal (``open``) and deletes itself when closed.
    """
    dialog = ExerciseSetDialog(parent, settings)
    dialog.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
    dialog.open()
    return dialog
