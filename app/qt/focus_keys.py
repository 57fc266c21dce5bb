"""Key presses seen where they arrive: at the focus widget, not through the whole application.

An event filter on the application is a Python call for every event of every
widget: each paint of each panel, each timer, each mouse move. At start that
is about 12,000 calls (20 ms), and while the angle plays it is a share of
every frame. Qt sends a key press to the focus widget first, before that
widget or its parents handle it, so a filter on the focus widget alone sees
every key an application-wide filter would act on, and few other events.
"""

from __future__ import annotations

import shiboken6
from PySide6.QtCore import QEvent, QObject
from PySide6.QtGui import QKeyEvent
from PySide6.QtWidgets import QApplication, QWidget


class FocusKeyFilter(QObject):
    """Calls :meth:`key_press` for each key pressed in the focus widget, whichever it is.

    Subclasses override :meth:`key_press`. Call :meth:`detach` to stop.

    Parameters
    ----------
    parent : QObject
        The owner; the filter stops following the focus when it goes.
    """

    def __init__(self, parent: QObject) -> None:
        super().__init__(parent)
        self._watched: QWidget | None = None
        self._following = False
        application = QApplication.instance()
        if isinstance(application, QApplication):
            application.focusChanged.connect(self._follow)
            self._following = True
            self._follow(None, application.focusWidget())

    @property
    def watched(self) -> QWidget | None:
        """The widget whose keys are seen now: the focus widget."""
        return self._watched

    def detach(self) -> None:
        """Stop following the focus; a second call does nothing."""
        application = QApplication.instance()
        if self._following and isinstance(application, QApplication):
            application.focusChanged.disconnect(self._follow)
        self._following = False
        self._follow(None, None)

    def key_press(self, watched: QWidget, event: QKeyEvent) -> bool:
        """Handle a key press in ``watched``; True stops the widget from seeing it."""
        return False

    def _follow(self, _old: QWidget | None, new: QWidget | None) -> None:
        if self._watched is not None and shiboken6.isValid(self._watched):
            self._watched.removeEventFilter(self)
        self._watched = new
        if new is not None:
            new.installEventFilter(self)

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        """Hand key presses to :meth:`key_press`."""
        if (
            isinstance(event, QKeyEvent)
            and isinstance(watched, QWidget)
            and event.type() == QEvent.Type.KeyPress
        ):
            return self.key_press(watched, event)
        return False
