"""The players: each frame from the elapsed time, so a slow frame drops frames, never pace."""

import itertools
import time

import numpy as np
import pytest

import freerot as fr
from app.core import timeline
from app.core.lesson import Lesson
from app.qt.animation import SPIN, TURN, Animator, StepPlayer
from app.qt.state import RotationState


@pytest.fixture
def player(state):
    step_player = StepPlayer(state)
    step_player.step_seconds = 1.0
    step_player.pause_seconds = 0.5
    yield step_player
    step_player.stop()


def test_next_runs_one_step_from_its_start_to_its_end(player, state):
    player.next()
    assert player.playing
    assert (state.lesson.step, state.lesson.fraction) == (1, 0.0)
    player.show_time(0.5)
    assert state.lesson.step == 1 and state.lesson.fraction == pytest.approx(0.5)
    player.show_time(1.0)
    assert (state.lesson.step, state.lesson.fraction) == (1, 1.0)
    assert not player.playing
    player.next()
    assert state.lesson.step == 2
    player.finish()
    assert (state.lesson.step, state.lesson.fraction) == (2, 1.0)


def test_previous_runs_the_step_backwards_and_then_returns_to_the_whole_rotation(player, state):
    state.set_step(3)
    player.previous()
    player.finish()
    assert (state.lesson.step, state.lesson.fraction) == (2, 1.0), "step 3 undone is step 2 done"
    state.set_step(1)
    player.previous()
    player.finish()
    assert (state.lesson.step, state.lesson.fraction) == (1, 0.0), "the start pose"
    player.previous()
    assert state.lesson.step == 0 and not player.playing


def test_play_through_runs_every_step_with_pauses_and_ends_in_the_whole_rotation(player, state):
    state.set_lesson(Lesson(point=(1, 2, 3), direction=(0, 1, 1), angle=80.0))
    player.play_through()
    assert (state.lesson.step, state.lesson.fraction) == (1, 0.0)
    assert player.position_at(1.2) == (1, 1.0, False), "the pause after step 1"
    step, fraction, done = player.position_at(1.5 + 0.5)
    assert step == 2 and fraction == pytest.approx(0.5) and not done
    assert player.position_at(7 * 1.0 + 6 * 0.5) == (7, 1.0, True)
    player.finish()
    assert (state.lesson.step, state.lesson.fraction) == (7, 1.0)
    whole = fr.transform_about_axis(state.axis, 80.0, degrees=True)
    product = fr.decompose(state.axis, 80.0, degrees=True).product(7)
    np.testing.assert_allclose(product, whole, atol=1e-12)


def test_play_through_on_a_live_timer_finishes(qtbot, player, state):
    player.step_seconds = 0.03
    player.pause_seconds = 0.0
    state.set_method("frame")
    player.play_through()
    qtbot.waitUntil(lambda: not player.playing, timeout=5000)
    assert (state.lesson.step, state.lesson.fraction) == (5, 1.0)


def test_steps_ease_in_and_out_monotonically(player):
    player.next()
    fractions = [player.position_at(t / 100)[1] for t in range(101)]
    assert fractions[0] == 0.0 and fractions[-1] == 1.0
    assert all(b >= a for a, b in itertools.pairwise(fractions))
    assert fractions[10] < 0.1, "a step starts gently"


def test_choosing_another_derivation_stops_the_player(qtbot, player, state):
    player.play_through()
    state.set_method("frame")
    qtbot.waitUntil(lambda: not player.playing, timeout=2000)
    assert state.lesson.step == 0


def test_the_step_and_its_fraction_are_checked(state):
    with pytest.raises(ValueError, match="step: expected a whole number from 0 to 7, got 8"):
        state.set_step(8)
    with pytest.raises(ValueError, match=r"step fraction: expected 0 to 1, got 1.5"):
        state.set_step(2, 1.5)
    assert RotationState().lesson.fraction == 1.0


class JumpingClock:
    """A monotonic clock on which every reading comes ``frame_seconds`` after the last.

    The players read their clock once per frame, so this is a machine on which each
    frame takes ``frame_seconds`` to draw, however fast the test runs.
    """

    def __init__(self, frame_seconds):
        self.frame_seconds = frame_seconds
        self.readings = []

    def __call__(self):
        now = len(self.readings) * self.frame_seconds
        self.readings.append(now)
        return now


def _ten_second_turn(state, clock):
    state.set_angle(90.0)
    animator = Animator(state, clock=clock)
    animator.speed = 9.0
    return animator


def test_a_turn_with_slow_frames_drops_frames_and_keeps_its_pace(qtbot, state):
    clock = JumpingClock(0.12)
    animator = _ten_second_turn(state, clock)
    drawn = []
    state.changed.connect(lambda lesson: drawn.append((clock.readings[-1], lesson.angle)))
    ends = []
    animator.playing_changed.connect(lambda playing: ends.append((playing, len(clock.readings))))
    animator.start()
    qtbot.waitUntil(lambda: not animator.playing, timeout=20000)
    times = [seconds for seconds, _ in drawn]
    angles = [angle for _, angle in drawn]
    assert all(b > a for a, b in itertools.pairwise(times)), "one frame per reading"
    assert all(b >= a for a, b in itertools.pairwise(angles)), "the angles drawn are monotone"
    for seconds, angle in drawn:
        assert angle == pytest.approx(min(9.0 * seconds, 90.0)), f"the angle at {seconds} s"
    assert angles[-1] == 90.0 and times[-1] >= 10.0 > times[-2]
    # 0 s, 0.12 s, ... 10.08 s: 85 frames, where frames at the timer's rate would be 625.
    assert len(drawn) == 85
    assert ends == [(True, 1), (False, 85)], "playing ends at the first frame past 10 s"
    assert state.lesson.angle == 90.0


def test_a_play_through_with_slow_frames_drops_frames_and_keeps_its_pace(qtbot, state):
    clock = JumpingClock(0.12)
    player = StepPlayer(state, clock=clock)
    player.step_seconds, player.pause_seconds = 1.0, 0.5
    segments = timeline.play_through(7)
    assert timeline.duration(segments, 1.0, 0.5) == 10.0
    drawn = []
    state.changed.connect(
        lambda lesson: drawn.append((clock.readings[-1], lesson.step, lesson.fraction))
    )
    ends = []
    player.playing_changed.connect(lambda playing: ends.append((playing, len(clock.readings))))
    player.play_through()
    qtbot.waitUntil(lambda: not player.playing, timeout=20000)
    positions = [(step, fraction) for _, step, fraction in drawn]
    assert all(b > a for a, b in itertools.pairwise(positions)), "the steps drawn move on"
    for seconds, step, fraction in drawn:
        expected_step, expected_fraction, _ = timeline.position_at(segments, seconds, 1.0, 0.5)
        assert (step, fraction) == (expected_step, pytest.approx(expected_fraction))
    assert positions[-1] == (7, 1.0) and drawn[-1][0] >= 10.0
    # The clock was read at the start and at each tick to 10.08 s, the first past the end.
    assert ends == [(True, 1), (False, 85)]
    assert len(drawn) < 85, "the pauses draw nothing new"


def test_the_window_drops_frames_when_its_render_is_slow(qtbot, window):
    readings = []

    def clock():
        readings.append(time.monotonic())
        return readings[-1]

    drawn = []

    def slow_render(*_):
        # The elapsed time of the frame being drawn: the clock's last reading.
        drawn.append((readings[-1] - readings[0], window.state.lesson.angle))
        time.sleep(0.12)

    window.state.set_angle(90.0)
    qtbot.waitUntil(lambda: not window.render_soon.pending, timeout=5000)
    animator = window.animator
    animator.clock, animator.speed, animator.mode = clock, 90.0, TURN
    observer = window.plotter.render_window.AddObserver("StartEvent", slow_render)
    try:
        animator.start()
        # Nothing to gather in a play, one change a tick: its frame is drawn in the tick.
        assert len(drawn) == 1 and not window.render_soon.pending
        qtbot.waitUntil(lambda: not animator.playing, timeout=20000)
        qtbot.waitUntil(lambda: not window.render_soon.pending, timeout=5000)
    finally:
        window.plotter.render_window.RemoveObserver(observer)
    angles = [angle for _, angle in drawn]
    assert all(b >= a for a, b in itertools.pairwise(angles)), "the angles drawn are monotone"
    for seconds, angle in drawn:
        assert angle == pytest.approx(min(90.0 * seconds, 90.0)), f"the angle at {seconds} s"
    assert angles[-1] == 90.0 and drawn[-1][0] >= 1.0
    # A second of 0.12 s frames holds at most nine after the first; the timer asks for 62.
    assert len(drawn) <= 10


def test_animation_uses_the_total_angle(qtbot, state):
    animator = Animator(state)
    animator.mode = SPIN
    animator.speed = 90.0
    animator.loop = False
    state.set_angle(10.0)
    animator.start()
    animator.show_time(2.0)
    assert state.lesson.angle == 190.0
    animator.show_time(10.0)
    assert state.lesson.angle == 360.0
    assert not animator.playing


def test_animation_loops(qtbot, state):
    animator = Animator(state)
    animator.mode = SPIN
    animator.speed = 100.0
    state.set_angle(0.0)
    animator.start()
    animator.show_time(4.5)
    assert state.lesson.angle == pytest.approx(90.0)
    assert animator.playing
    animator.stop()


def test_turn_from_zero_shows_the_turn_and_ends_at_theta_with_the_lesson_unchanged(qtbot, state):
    state.set_angle(-75.0)
    before = state.lesson
    animator = Animator(state)
    animator.speed = 50.0
    seen = []
    state.changed.connect(lambda lesson: seen.append(lesson.angle))
    animator.start()
    assert state.lesson.angle == 0.0
    animator.show_time(1.0)
    assert state.lesson.angle == -50.0
    animator.show_time(1.5)
    assert not animator.playing
    assert state.lesson == before
    assert seen == [0.0, -50.0, -75.0]


def test_a_turn_stopped_part_way_goes_back_to_theta(qtbot, state):
    animator = Animator(state)
    animator.start()
    animator.show_time(0.2)
    assert 0 < state.lesson.angle < 30
    animator.stop()
    assert state.lesson.angle == 30.0
