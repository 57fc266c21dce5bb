"""Playing the angle: each frame sets the total angle from the elapsed time.

The matrix is never built by multiplying small steps; every frame asks for
the rotation by the whole angle, so nothing drifts however long it plays.
"""

from __future__ import annotations

import math

from PySide6.QtCore import QElapsedTimer, QObject, QTimer, Signal

from app.state import ANGLE_LIMIT, RotationState

FRAME_INTERVAL_MS = 16


class Animator(QObject):
    """Plays the state's angle at ``speed`` degrees per second.

    Signals
    -------
    playing_changed(bool)
    """

    playing_changed = Signal(bool)

    def __init__(self, state: RotationState, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._state = state
        self.speed = 45.0
        self.loop = True
        self._start_angle = 0.0
        self._clock = QElapsedTimer()
        self._timer = QTimer(self)
        self._timer.setInterval(FRAME_INTERVAL_MS)
        self._timer.timeout.connect(self._on_timeout)

    @property
    def playing(self) -> bool:
        """Whether the angle is playing."""
        return self._timer.isActive()

    def start(self) -> None:
        """Play from the current angle; at ±360° without loop, start again from 0."""
        if self.playing:
            return
        angle = self._state.lesson.angle
        if not self.loop and abs(angle) >= ANGLE_LIMIT:
            self._state.set_angle(0.0)
            angle = 0.0
        self._start_angle = angle
        self._clock.start()
        self._timer.start()
        self.playing_changed.emit(True)

    def stop(self) -> None:
        """Pause where the angle is."""
        if not self.playing:
            return
        self._timer.stop()
        self.playing_changed.emit(False)

    def toggle(self) -> None:
        """Play or pause."""
        if self.playing:
            self.stop()
        else:
            self.start()

    def angle_at(self, seconds: float) -> tuple[float, bool]:
        """The angle ``seconds`` after the start, and whether playing has ended."""
        angle = self._start_angle + self.speed * seconds
        if self.loop:
            return math.fmod(angle, ANGLE_LIMIT), False
        if abs(angle) >= ANGLE_LIMIT:
            return math.copysign(ANGLE_LIMIT, angle), True
        return angle, False

    def show_time(self, seconds: float) -> None:
        """Set the state's angle for ``seconds`` after the start."""
        angle, finished = self.angle_at(seconds)
        self._state.set_angle(angle)
        if finished:
            self.stop()

    def _on_timeout(self) -> None:
        self.show_time(self._clock.elapsed() / 1000.0)
