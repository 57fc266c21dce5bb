"""View > Classic colours: the colour-blind-safe palette, or the textbooks' red, green and blue.

The choice is remembered in the settings and applied at once: the scene recolours
its actors in place, and every panel that marks something in colour listens to
:func:`notifier` and restyles itself.
"""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import QCoreApplication, QObject, QSettings, QSignalBlocker, Signal
from PySide6.QtGui import QAction
from PySide6.QtWidgets import QWidget

from app.core.palette import CLASSIC, DEFAULT, Palette

SETTING = "view/classic_colours"


class _Notifier(QObject):
    """Tells the panels that the palette changed."""

    changed = Signal(object)


_current: Palette = DEFAULT
_notifier: _Notifier | None = None


def current() -> Palette:
    """The palette the app draws in now."""
    return _current


def notifier() -> _Notifier:
    """The object whose ``changed(Palette)`` signal is emitted when the palette changes."""
    global _notifier
    if _notifier is None:
        _notifier = _Notifier()
    return _notifier


def saved_palette(settings: QSettings) -> Palette:
    """The palette the settings remember: the default unless classic colours were chosen."""
    value = settings.value(SETTING, False)
    classic = value is True or str(value).lower() in ("true", "1")
    return CLASSIC if classic else DEFAULT


def use(colours: Palette) -> None:
    """Draw in ``colours`` from now on, and tell the panels if that is a change."""
    global _current
    if colours == _current:
        return
    _current = colours
    notifier().changed.emit(colours)


class ClassicColoursAction(QAction):
    """The checkable View menu entry "Classic colours (red, green, blue)".

    Parameters
    ----------
    settings : QSettings
        Where the choice is remembered; it is applied when the action is made.
    on_change : callable
        Called with the new :class:`~app.core.palette.Palette` after a change.
    """

    def __init__(
        self,
        settings: QSettings,
        on_change: Callable[[Palette], None],
        parent: QWidget | None = None,
    ) -> None:
        super().__init__(
            QCoreApplication.translate("ClassicColours", "Classic colours (red, green, blue)"),
            parent,
        )
        self.settings = settings
        self.on_change = on_change
        self.setCheckable(True)
        self.setStatusTip(
            QCoreApplication.translate(
                "ClassicColours",
                "Red, green and blue for X, Y, Z and a, b, c; off, colours that stay apart "
                "with every common colour blindness.",
            )
        )
        use(saved_palette(settings))
        self.setChecked(current() is CLASSIC)
        self.toggled.connect(self.choose)

    def choose(self, classic: bool) -> None:
        """Switch to the classic palette (or back to the default) and remember it."""
        self.settings.setValue(SETTING, classic)
        if self.isChecked() != classic:
            with QSignalBlocker(self):
                self.setChecked(classic)
        use(CLASSIC if classic else DEFAULT)
        self.on_change(current())
