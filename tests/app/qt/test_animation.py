"""The step player: moves through the derivation, each frame from the elapsed time."""

import itertools

import numpy as np
import pytest

import freerot as fr
from app.core.lesson import Lesson
from app.qt.animation import StepPlayer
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
