"""Playing the angle and the derivation's steps, each frame from the elapsed time alone.

The matrix is never built by multiplying small steps; every frame asks for
the rotation by the whole angle, so nothing drifts however long it plays.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

from PySide6.QtCore import QObject, Qt, QTimer, Signal

import freerot as fr
from app.core import timeline
from app.core.lesson import ANGLE_LIMIT
from app.qt.state import RotationState

FRAME_INTERVAL_MS = 16


class _FramePlayer(QObject):
    """A timer at the frame rate and a clock: what both players share.

    The timer only asks for frames; what a frame shows comes from the clock. A
    frame that takes longer than the timer's interval delays the next tick, whose
    frame then shows the time it is drawn at: frames are dropped, never slowed, so
    a 10 s turn takes 10 s on a software renderer as on a fast graphics card.

    Parameters
    ----------
    state : RotationState
        The state whose lesson is played.
    parent : QObject, optional
        The Qt parent.
    clock : callable, optional
        Seconds on a monotonic clock (:func:`time.monotonic` by default); a test
        hands in a clock of its own to play at the pace it chooses.

    Signals
    -------
    playing_changed(bool)
    """

    playing_changed = Signal(bool)

    def __init__(
        self,
        state: RotationState,
        parent: QObject | None = None,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        super().__init__(parent)
        self._state = state
        self.clock = clock
        self._started = 0.0
        self._timer = QTimer(self)
        # A precise timer: the coarse one may come 5 % late, a frame in twenty.
        self._timer.setTimerType(Qt.TimerType.PreciseTimer)
        self._timer.setInterval(FRAME_INTERVAL_MS)
        self._timer.timeout.connect(self._on_timeout)

    @property
    def playing(self) -> bool:
        """Whether it is playing."""
        return self._timer.isActive()

    def stop(self) -> None:
        """Stop where the scene stands."""
        if not self.playing:
            return
        self._timer.stop()
        self.playing_changed.emit(False)

    @property
    def elapsed(self) -> float:
        """Seconds on the clock since the play began."""
        return self.clock() - self._started

    def _begin(self) -> None:
        self._started = self.clock()
        self._timer.start()
        self.playing_changed.emit(True)

    def _on_timeout(self) -> None:
        self.show_time(self.elapsed)

    def show_time(self, seconds: float) -> None:
        """Show the scene ``seconds`` after the start."""
        raise NotImplementedError


#: Play's modes: show the turn from 0 to θ and stop there, or spin on from θ.
TURN = "turn"
SPIN = "spin"
MODES = {TURN: "Turn from 0 to θ", SPIN: "Spin"}


class Animator(_FramePlayer):
    """Plays the state's angle at ``speed`` degrees per second.

    In the ``"turn"`` mode (the default) it shows the turn from 0 to the
    lesson's θ and stops there: the lesson ends as it began. In the ``"spin"``
    mode it turns on from the current angle, looping if ``loop`` is set.

    Signals
    -------
    playing_changed(bool)
    """

    def __init__(
        self,
        state: RotationState,
        parent: QObject | None = None,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        super().__init__(state, parent, clock)
        self.speed = 45.0
        self.loop = True
        self.mode = TURN
        self._start_angle = 0.0
        self._target = 0.0
        self._mode = TURN

    def start(self) -> None:
        """Play: the turn from 0 to θ, or a spin from the current angle."""
        if self.playing:
            return
        if self.mode not in MODES:
            raise ValueError(f"mode: expected one of {sorted(MODES)}, got {self.mode!r}")
        self._mode = self.mode
        angle = self._state.lesson.angle
        if self._mode == TURN:
            self._target = angle
        elif not self.loop and abs(angle) >= ANGLE_LIMIT:
            angle = 0.0
        self._start_angle = 0.0 if self._mode == TURN else angle
        # Playing is announced first, so that what listens (the undo history) sees
        # the first frame as part of the play.
        self._begin()
        self._state.set_angle(self._start_angle)

    def stop(self) -> None:
        """Stop; a turn stopped part-way goes back to the lesson's θ."""
        if not self.playing:
            return
        if self._mode == TURN:
            self._state.set_angle(self._target)
        super().stop()

    def toggle(self) -> None:
        """Play or pause."""
        if self.playing:
            self.stop()
        else:
            self.start()

    def angle_at(self, seconds: float) -> tuple[float, bool]:
        """The angle ``seconds`` after the start, and whether playing has ended."""
        if self._mode == TURN:
            turned = abs(self.speed) * seconds
            if turned >= abs(self._target):
                return self._target, True
            return math.copysign(turned, self._target), False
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


class StepPlayer(_FramePlayer):
    """Runs the derivation's steps in the scene, each with :meth:`freerot.Step.at`.

    A move is a list of :mod:`app.core.timeline` segments; each frame computes its
    position from the elapsed time alone.

    Signals
    -------
    playing_changed(bool)
    """

    def __init__(
        self,
        state: RotationState,
        parent: QObject | None = None,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        super().__init__(state, parent, clock)
        self.step_seconds = timeline.STEP_SECONDS
        self.pause_seconds = timeline.STEP_PAUSE_SECONDS
        self._segments: list[timeline.Segment] = []
        self._method = ""

    @property
    def _count(self) -> int:
        return fr.STEP_COUNTS[self._state.lesson.method]

    def next(self) -> None:
        """Run the next step, from where the scene stands."""
        self.stop()
        lesson = self._state.lesson
        if lesson.step == 0:
            self._play([(1, 0.0, 1.0)])
        elif lesson.fraction < 1.0:
            self._play([(lesson.step, lesson.fraction, 1.0)])
        elif lesson.step < self._count:
            self._play([(lesson.step + 1, 0.0, 1.0)])

    def previous(self) -> None:
        """Run the current step backwards; before step 1, go back to the whole rotation."""
        self.stop()
        lesson = self._state.lesson
        if lesson.step == 0:
            return
        if lesson.fraction > 0.0:
            self._play([(lesson.step, lesson.fraction, 0.0)])
        elif lesson.step == 1:
            self._state.set_step(0)
        else:
            self._play([(lesson.step - 1, 1.0, 0.0)])

    def play_through(self) -> None:
        """Run every step in turn from the start pose, ending in the whole rotation."""
        self.stop()
        self._play(timeline.play_through(self._count))

    def finish(self) -> None:
        """Jump to the end of the current move."""
        if self.playing:
            self.show_time(float("inf"))

    def position_at(self, seconds: float) -> tuple[int, float, bool]:
        """The step and fraction ``seconds`` into the move, and whether it has ended."""
        return timeline.position_at(self._segments, seconds, self.step_seconds, self.pause_seconds)

    def show_time(self, seconds: float) -> None:
        """Set the state for ``seconds`` into the move."""
        step, fraction, finished = self.position_at(seconds)
        if finished and fraction == 0.0 and step > 1:
            # Step k not yet run is step k − 1 done: the panels then name the step shown.
            step, fraction = step - 1, 1.0
        self._state.set_step(step, fraction)
        if finished:
            self.stop()

    def _play(self, segments: list[timeline.Segment]) -> None:
        self._segments = segments
        self._method = self._state.lesson.method
        step, start, _ = segments[0]
        self._begin()
        self._state.set_step(step, start)

    def _on_timeout(self) -> None:
        if self._state.lesson.method != self._method:
            self.stop()  # another derivation was chosen: these steps no longer exist
            return
        super()._on_timeout()
