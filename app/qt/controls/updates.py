"""Panels that cost nothing while hidden: updates deferred until shown, and coalesced.

A panel hands its redraw to :class:`ShownUpdates` instead of connecting it to
the state directly. While the panel is on screen, a burst of lessons (an
animation frame, a drag) becomes one redraw with the last of them, at the next
turn of the event loop, so at most once per rendered frame. While the panel is
hidden (a closed dock, a dock behind another's tab, presentation mode) nothing
is computed; the last lesson is drawn when the panel is shown again.

While the lessons keep coming (a play, a drag), a panel is redrawn at most every
:data:`READABLE_INTERVAL`, with the latest lesson, and the last lesson of the run is
drawn at most that long after it came. Numbers that change more often cannot be
read, and a widget that changes costs more than its own painting: Qt then composes
the whole window again around the scene's OpenGL view. A panel whose redraw takes
longer than a fiftieth of a second waits five times its redraw instead. A change
after a quiet moment (a click, a key) is drawn at the next turn of the event loop.

The panels of a window keep one clock (:class:`_Pacer`, :func:`pacer_of`): the
redraws that are due within :data:`ALIGNMENT` of one another come in the same turn,
timed from the tick. A frame in which any widget beside the scene changes costs
the main thread one to two milliseconds more on llvmpipe, however small the
change; on clocks of their own, a slow panel pushed the panels drawn after it
into other frames.

A dock behind another's tab still reports ``isVisible()``, so being on screen
is judged by the visible region, and the dock's ``visibilityChanged`` (emitted
when its tab is chosen) is the cue to catch up.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

import shiboken6
from PySide6.QtCore import QEvent, QObject, Qt, QTimer
from PySide6.QtWidgets import QDockWidget, QWidget

from app.core.lesson import Lesson
from app.qt.state import RotationState

#: The shortest time, in seconds, between two redraws of a panel while lessons keep coming.
READABLE_INTERVAL = 0.1
#: While lessons keep coming, a panel whose redraw is slow is redrawn less often still,
#: so that it takes at most this share of the time: the Compare tab measures every
#: vertex of a model, 50 ms for a million triangles.
BUSY_SHARE = 0.2
#: How early, in seconds, a panel at the readable rate may be redrawn to come in the
#: same turn as the others.
ALIGNMENT = 0.05


def on_screen(widget: QWidget) -> bool:
    """Whether any part of ``widget`` can be seen; a tab behind another counts as hidden."""
    return widget.isVisible() and not widget.visibleRegion().isEmpty()


class ShownUpdates(QObject):
    """Calls ``update(lesson)`` for a widget only when it is shown, once per event-loop turn.

    Parameters
    ----------
    widget : QWidget
        The panel; the object is its child and lives as long as it.
    state : RotationState
        Whose ``changed`` signal drives the updates.
    update : callable
        ``update(lesson)``, the panel's redraw.

    Attributes
    ----------
    count : int
        How many times ``update`` has run, for tests and benchmarks.
    drawn : Lesson or None
        The lesson ``update`` was last given, None before the first.
    """

    def __init__(
        self, widget: QWidget, state: RotationState, update: Callable[[Lesson], None]
    ) -> None:
        super().__init__(widget)
        self._widget = widget
        self._update = update
        self._pending: Lesson | None = None
        self._dock: QDockWidget | None = None
        self.count = 0
        self.drawn: Lesson | None = None
        self._drawn_at = -math.inf
        self._cost = 0.0
        self._pacer: _Pacer | None = None
        widget.installEventFilter(self)
        state.changed.connect(self.request)
        self.request(state.lesson)

    def _clock(self) -> _Pacer:
        # Found once, when first on screen, and kept: a redraw is due on one clock only.
        if self._pacer is None or not shiboken6.isValid(self._pacer):
            self._pacer = pacer_of(self._widget)
        return self._pacer

    @property
    def pending(self) -> bool:
        """Whether a lesson waits to be drawn."""
        return self._pending is not None

    def request(self, lesson: Lesson) -> None:
        """Draw ``lesson`` soon if the widget is shown, or when it is shown next."""
        self._pending = lesson
        self._watch_dock()
        if self._widget.isWindow() and not self._widget.isVisible():
            # A panel used on its own: its first showing must find it drawn.
            self._draw(time.monotonic())
        elif not self._widget.window().isVisible():
            # A window being built: each panel is drawn at the turn after the window is
            # shown, and only if it can be seen. A tab behind another costs nothing at
            # start (the Compare tab's timings alone are a tenth of a second).
            return
        elif not self._clock().is_waiting(self) and on_screen(self._widget):
            # A redraw that waits already will draw this lesson: it comes every frame of a play.
            self._clock().wait_for(self, self._drawn_at + self.gap)

    @property
    def gap(self) -> float:
        """The shortest time, in seconds, from one redraw to the next while lessons keep coming."""
        return max(READABLE_INTERVAL, self._cost / BUSY_SHARE)

    def flush(self, now: float | None = None) -> None:
        """Draw the waiting lesson now, if the widget is shown; ``now`` is the clock's tick."""
        self._clock().forget(self)
        if self._pending is not None and on_screen(self._widget):
            self._draw(time.monotonic() if now is None else now)

    def _draw(self, now: float) -> None:
        assert self._pending is not None
        lesson, self._pending = self._pending, None
        self.count += 1
        self.drawn = lesson
        # ``now`` is the tick's time, not this panel's own start: the panels drawn in
        # one turn stay due together.
        self._drawn_at = now
        started = time.monotonic()
        self._update(lesson)
        self._cost = time.monotonic() - started

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        """Catch up when the widget is shown."""
        if watched is self._widget and event.type() == QEvent.Type.Show:
            self._watch_dock()
            self._later()
        return False

    def _later(self) -> None:
        # The visible region is known only once the show has been laid out.
        if self._pending is not None:
            self._clock().wait_for(self, time.monotonic())

    def _on_dock_visibility(self, visible: bool) -> None:
        if visible:
            self._later()

    def _watch_dock(self) -> None:
        if self._dock is not None:
            return
        parent = self._widget.parentWidget()
        while parent is not None and not isinstance(parent, QDockWidget):
            parent = parent.parentWidget()
        if parent is not None:
            self._dock = parent
            parent.visibilityChanged.connect(self._on_dock_visibility)


#: The object name of a window's :class:`_Pacer`.
PACER_NAME = "freerot-redraw-clock"


class _Pacer(QObject):
    """The clock of every panel's redraws: one timer, and the redraws due together in one turn."""

    def __init__(self, window: QWidget) -> None:
        super().__init__(window)
        self.setObjectName(PACER_NAME)
        self._due: dict[ShownUpdates, float] = {}
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.timeout.connect(self._tick)

    def wait_for(self, updates: ShownUpdates, due: float) -> None:
        """Redraw ``updates`` at ``due`` (seconds on the monotonic clock), or sooner if it waits."""
        if updates in self._due:
            due = min(due, self._due[updates])
        self._due[updates] = due
        self._schedule()

    def is_waiting(self, updates: ShownUpdates) -> bool:
        """Whether a redraw of ``updates`` is due."""
        return updates in self._due

    def forget(self, updates: ShownUpdates) -> None:
        """No redraw of ``updates`` is waiting any more."""
        self._due.pop(updates, None)

    def _schedule(self) -> None:
        if not self._due:
            self._timer.stop()
            return
        wait = min(self._due.values()) - time.monotonic()
        milliseconds = math.ceil(wait * 1000) if wait > 0 else 0
        if not self._timer.isActive() or self._timer.remainingTime() > milliseconds:
            self._timer.start(milliseconds)

    def _tick(self) -> None:
        now = time.monotonic()
        for gone in [updates for updates in self._due if not shiboken6.isValid(updates)]:
            del self._due[gone]
        ready = [
            updates
            for updates, due in self._due.items()
            # A slow panel keeps its own pace: coming early would raise its share.
            if due <= now + (ALIGNMENT if updates.gap <= READABLE_INTERVAL else 0.0)
        ]
        for updates in ready:
            updates.flush(now)
        self._schedule()


def pacer_of(widget: QWidget) -> _Pacer:
    """The clock of the window ``widget`` is in, made with its first redraw.

    It is a child of the window's outermost widget (a floating dock's too is
    the main window's), so that two windows, or a test's panels and the next
    test's, keep to clocks of their own.
    """
    outermost = widget
    while (parent := outermost.parentWidget()) is not None:
        outermost = parent
    found = outermost.findChild(_Pacer, PACER_NAME, Qt.FindChildOption.FindDirectChildrenOnly)
    if found is None:
        found = _Pacer(outermost)
    return found
