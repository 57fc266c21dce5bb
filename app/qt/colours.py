"""View > Classic colours: the colour-blind-safe palette, or the textbooks' red, green and blue.

The choice is remembered in the settings and applied at once: the scene recolours
its actors in place, and every panel that marks something in colour listens to
its window's :class:`Colours` and restyles itself.
"""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import QCoreApplication, QObject, QSettings, QSignalBlocker, Signal
from PySide6.QtGui import QAction
from PySide6.QtWidgets import QWidget

from app.core.palette import CLASSIC, DEFAULT, Palette

SETTING = "view/classic_colours"


def saved_palette(settings: QSettings) -> Palette:
    """The palette the settings remember: the default unless classic colours were chosen."""
    value = settings.value(SETTING, False)
    classic = value is True or str(value).lower() in ("true", "1")
    return CLASSIC if classic else DEFAULT


class Colours(QObject):
    """The palette one window draws in, and the signal that tells its panels of a change.

    Each window has its own (on its :class:`~app.qt.context.AppContext`), so
    that two windows, or a test and the next, never see each other's choice.

    Parameters
    ----------
    palette : Palette
        The palette to start with.

    Signals
    -------
    changed(Palette)
        Emitted by :meth:`use` when the palette changes.
    """

    changed = Signal(object)

    def __init__(self, palette: Palette = DEFAULT, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._current = palette

    @property
    def current(self) -> Palette:
        """The palette drawn in now."""
        return self._current

    def use(self, palette: Palette) -> None:
        """Draw in ``palette`` from now on, and tell the panels if that is a change."""
        if palette == self._current:
            return
        self._current = palette
        self.changed.emit(palette)


class ClassicColoursAction(QAction):
    """The checkable View menu entry "Classic colours (red, green, blue)".

    Parameters
    ----------
    settings : QSettings
        Where the choice is remembered; it is applied when the action is made.
    colours : Colours
        The window's palette, which the action switches.
    on_change : callable
        Called with the new :class:`~app.core.palette.Palette` after a change.
    """

    def __init__(
        self,
        settings: QSettings,
        colours: Colours,
        on_change: Callable[[Palette], None],
        parent: QWidget | None = None,
    ) -> None:
        super().__init__(
            QCoreApplication.translate("ClassicColours", "Classic colours (red, green, blue)"),
            parent,
        )
        self.settings = settings
        self.colours = colours
        self.on_change = on_change
        self.setCheckable(True)
        self.setStatusTip(
            QCoreApplication.translate(
                "ClassicColours",
                "Red, green and blue for X, Y, Z and a, b, c; off, colours that stay apart "
                "with every common colour blindness.",
            )
        )
        colours.use(saved_palette(settings))
        self.setChecked(colours.current is CLASSIC)
        self.toggled.connect(self.choose)

    def choose(self, classic: bool) -> None:
        """Switch to the classic palette (or back to the default) and remember it."""
        self.settings.setValue(SETTING, classic)
        if self.isChecked() != classic:
            with QSignalBlocker(self):
                self.setChecked(classic)
        self.colours.use(CLASSIC if classic else DEFAULT)
        self.on_change(self.colours.current)
