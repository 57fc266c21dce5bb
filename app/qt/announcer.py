"""The step and the angle told to a screen reader when they change, without flooding it.

A play changes the angle sixty times a second; a screen reader that read each
would never finish a sentence. So a change is announced after the burst it
belongs to (a key held, a slider dragged) settles, and while a play runs at
most once a second; when the play stops the place it stopped at is announced
at once. The text goes out as an accessible announcement
(``QAccessibleAnnouncementEvent``) from the status line, whose accessible
name holds the last one, so that a reader that does not take announcements
finds it there.
"""

from __future__ import annotations

import time

from PySide6.QtCore import QObject, QTimer
from PySide6.QtGui import QAccessible, QAccessibleAnnouncementEvent
from PySide6.QtWidgets import QWidget

import freerot as fr
from app.core.lesson import Lesson
from app.qt.controls.numbers import number
from app.qt.i18n import tr_args
from app.qt.state import RotationState
from app.qt.texts import step_name

#: The shortest time between two announcements, in seconds.
INTERVAL = 1.0
#: How long a burst of changes must pause before it is announced, in seconds.
SETTLE = 0.3


class Announcer(QObject):
    """Tells a screen reader the lesson's step and angle as they change.

    Parameters
    ----------
    state : RotationState
    source : QWidget
        The live region the announcements come from, such as the status line.
    interval, settle : float
        :data:`INTERVAL` and :data:`SETTLE`, shorter in tests.

    Attributes
    ----------
    announced : list of str
        Every announcement made, oldest first, for tests.
    """

    def __init__(
        self,
        state: RotationState,
        source: QWidget,
        interval: float = INTERVAL,
        settle: float = SETTLE,
    ) -> None:
        super().__init__(source)
        self._state = state
        self._source = source
        self._interval = interval
        self._settle = settle
        self._last_time = -float("inf")
        self._last_key = self._key(state.lesson)
        self._playing = 0
        self._burst_start: float | None = None
        self.announced: list[str] = []
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.timeout.connect(self.flush)
        state.changed.connect(self._on_lesson_change)

    def watch_player(self, playing_changed: object) -> None:
        """Announce at once when a play stops; ``playing_changed`` is its ``Signal(bool)``."""
        playing_changed.connect(self._on_playing_change)  # type: ignore[attr-defined]

    @staticmethod
    def _key(lesson: Lesson) -> tuple[object, ...]:
        return (lesson.method, lesson.step, round(lesson.angle, 1))

    def text(self, lesson: Lesson) -> str:
        """What is said for ``lesson``: its step, if any, and its angle."""
        angle = number(lesson.angle, 1)
        if lesson.step == 0:
            return tr_args(self.tr("The whole rotation, θ = %1°"), angle)
        steps = fr.decompose(lesson.axis, lesson.angle, lesson.method, degrees=True).steps
        return tr_args(
            self.tr("Step %1 of %2: %3. θ = %4°"),
            lesson.step,
            len(steps),
            step_name(steps[lesson.step - 1]),
            angle,
        )

    def _on_lesson_change(self, lesson: Lesson) -> None:
        if self._key(lesson) == self._last_key:
            return
        now = time.monotonic()
        if self._playing:
            if not self._timer.isActive():
                wait = max(self._settle, self._interval - (now - self._last_time))
                self._timer.start(round(1000 * wait))
            return
        # A held key or a drag goes on changing: wait until it rests, but not past the
        # interval, so that a long drag is still heard now and then.
        if self._burst_start is None:
            self._burst_start = now
        if now - self._burst_start < self._interval or not self._timer.isActive():
            self._timer.start(round(1000 * self._settle))

    def _on_playing_change(self, playing: bool) -> None:
        self._playing = max(0, self._playing + (1 if playing else -1))
        if not playing:
            self.flush()

    def flush(self) -> None:
        """Announce the lesson now, if it changed since the last announcement."""
        self._timer.stop()
        self._burst_start = None
        lesson = self._state.lesson
        key = self._key(lesson)
        if key == self._last_key:
            return
        self._last_key = key
        self._last_time = time.monotonic()
        self.announce(self.text(lesson))

    def announce(self, text: str) -> None:
        """Say ``text`` through the screen reader, and leave it in the live region."""
        self.announced.append(text)
        self._source.setAccessibleName(text)
        QAccessible.updateAccessibility(QAccessibleAnnouncementEvent(self._source, text))
