"""Draw the scene once per settled change: after its layout settles, and once per turn.

:class:`LayoutHold` holds a widget's painting while the window around it changes its
layout. :class:`DrawSoon` draws once per turn of the event loop however many changes
came in that turn.

Entering or leaving presentation hides and shows docks, the menu bar and the
status bar, and the window goes full screen or back: the scene passes through
three or four sizes in one toggle. Drawing each of them costs a frame apiece
and shows the user layouts that last a few milliseconds; with Mesa's software
OpenGL, each new size also makes the driver's rasterizer threads keep buffers
of that size (40 toggles grew the resident size by 36-53 MiB, against 4-13 MiB
when only the settled size is drawn).
"""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import QCoreApplication, QEvent, QObject, QTimer
from PySide6.QtWidgets import QWidget

#: How long the widget's size must stay the same before it is drawn again.
QUIET_MS = 60
#: The longest the widget is held, however the window manager keeps resizing it.
LONGEST_MS = 600


class LayoutHold(QObject):
    """Keeps ``widget`` from painting until its size has settled, then calls ``draw``.

    Parameters
    ----------
    widget : QWidget
        The widget whose painting waits (the scene's view).
    draw : callable
        Called once when the hold ends, to draw the settled size.
    """

    def __init__(self, widget: QWidget, draw: Callable[[], None]) -> None:
        super().__init__(widget)
        self.widget = widget
        self.draw = draw
        self._quiet = QTimer(self, singleShot=True, interval=QUIET_MS)
        self._quiet.timeout.connect(self.release)
        self._longest = QTimer(self, singleShot=True, interval=LONGEST_MS)
        self._longest.timeout.connect(self.release)

    @property
    def holding(self) -> bool:
        """Whether the widget is held now."""
        return self._longest.isActive()

    def hold(self) -> None:
        """Stop painting until the size has been quiet for :data:`QUIET_MS`."""
        if not self.holding:
            self.widget.setUpdatesEnabled(False)
            self.widget.installEventFilter(self)
            self._longest.start()
        self._quiet.start()

    def release(self) -> None:
        """Paint again, and draw once: the whole window, and the widget's scene in it."""
        if not self.holding:
            return
        self._quiet.stop()
        self._longest.stop()
        self.widget.removeEventFilter(self)
        self.widget.setUpdatesEnabled(True)
        # The scene's view is an OpenGL widget, whose picture Qt lays into the window's
        # when it paints the window. Painted while the view was held (the window manager's
        # last resize fell inside the hold), the window is laid out without it, and the
        # view's own repaints do not lay it in again: the scene stayed blank after a
        # presentation, about one toggle in ten at 1366×768, through renders and keys,
        # until a menu's closing repainted the window. A repaint of the whole window does.
        self.widget.window().update()
        self.draw()

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        if watched is self.widget and event.type() == QEvent.Type.Resize:
            self._quiet.start()
        return False


#: The event DrawSoon posts to itself to draw at the next turn of the event loop.
DRAW_EVENT = QEvent.Type(QEvent.registerEventType())


class DrawSoon(QObject):
    """Calls ``draw`` once at the next turn of the event loop, however often it is asked.

    A slider dragged, or an arrow key held on it or on a spin box, can change the
    angle many times in one turn of the event loop: Qt delivers the queued key
    repeats, or the mouse moves, one after another. Rendering at each change drew
    frames no one would see, each as dear as the last (a frame of the airplane on
    llvmpipe, 30 ms), and the scene lagged behind the keys; asked here instead, the
    scene is drawn once, with the last of them, from an event posted to this object.

    A play asks once per tick of its timer, so there is nothing to gather: while
    ``at_once()`` is true, each request draws at once. A frame put off to the next
    turn, even by a timer of no interval, lost a play 10-27 % of its frames on
    llvmpipe, the timer's next tick coming in between.

    Parameters
    ----------
    parent : QObject
        The object this lives as long as.
    draw : callable
        Draws the latest of what was asked for.
    at_once : callable, optional
        Whether to draw at each request (while a play runs); never by default.

    Attributes
    ----------
    count : int
        How many times ``draw`` has run, for tests and benchmarks.
    """

    def __init__(
        self,
        parent: QObject,
        draw: Callable[[], None],
        at_once: Callable[[], bool] = lambda: False,
    ) -> None:
        super().__init__(parent)
        self.draw = draw
        self.at_once = at_once
        self.count = 0
        self._wanted = False
        self._posted = False

    @property
    def pending(self) -> bool:
        """Whether a draw waits for the next turn."""
        return self._wanted

    def request(self) -> None:
        """Draw at the next turn of the event loop, once for all asked for until then."""
        self._wanted = True
        if self.at_once():
            self.flush()
        elif not self._posted:
            self._posted = True
            QCoreApplication.postEvent(self, QEvent(DRAW_EVENT))

    def flush(self) -> None:
        """Draw now what waits, if anything does."""
        if self._wanted:
            self._wanted = False
            self.count += 1
            self.draw()

    def event(self, event: QEvent) -> bool:
        """Draw when the posted event comes."""
        if event.type() != DRAW_EVENT:
            return super().event(event)
        self._posted = False
        self.flush()
        return True
