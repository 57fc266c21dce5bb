"""What a window shares with its panels: the palette, theme, language, readers and formulas.

The app makes one :class:`AppContext` per window and hands it down: the window
passes each collaborator the part it needs in its constructor (the palette to
the panels that mark things in colour, the readers to the model library, the
theme and language to their menus). Two windows, or one test and the next,
each have their own, and nothing of it lives in a module.

A widget that needs a part only once it is drawn on screen, as a formula label
needs the formula images, finds its window's context with :meth:`AppContext.of`,
as Qt hands a window's palette and font down its widgets. The redraw clock of
the panels is likewise their window's own (:func:`app.qt.controls.updates.pacer_of`).

Qt itself keeps a few things once per process, on the one QApplication: its
palette and style (which a theme sets), its installed translators (which a
language installs) and the look the system gave it at start
(:func:`app.qt.theme.system_look`). Each window's choice of them is on its
context; what Qt shows is the last one applied.
"""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QObject, Qt
from PySide6.QtWidgets import QWidget

from app.io.formula_cache import FormulaCache
from app.qt.colours import Colours
from app.qt.i18n import Translations
from app.qt.loader import ReaderProcesses
from app.qt.theme import ThemeChoice


class AppContext(QObject):
    """One window's palette, theme, language, reading processes and formula images.

    Parameters
    ----------
    formula_folder : Path or None
        Where formula images are kept between runs; None keeps them in memory only.

    Attributes
    ----------
    colours : Colours
        The palette the window draws in, and its ``changed`` signal.
    theme : ThemeChoice
        The window's theme.
    translations : Translations
        The window's language and the translators it installed.
    readers : ReaderProcesses
        The model readers kept waiting, and the thread that checks what they read.
    formulas : FormulaCache
        The formula images, on disk or in memory.
    """

    def __init__(self, formula_folder: Path | None = None, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.colours = Colours(parent=self)
        self.theme = ThemeChoice()
        self.translations = Translations(self)
        self.readers = ReaderProcesses()
        self.formulas = FormulaCache(formula_folder)

    @staticmethod
    def of(widget: QWidget) -> AppContext | None:
        """The context of the window ``widget`` is in (a floating dock's too), or None."""
        outermost = widget
        while (parent := outermost.parentWidget()) is not None:
            outermost = parent
        return outermost.findChild(AppContext, "", Qt.FindChildOption.FindDirectChildrenOnly)

    def close(self) -> None:
        """Stop the waiting readers and take the window's translators out of the application."""
        self.readers.close()
        self.translations.remove()
