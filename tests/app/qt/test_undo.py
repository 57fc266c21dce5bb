"""Undo and redo of every kind of lesson change, with merged drags and plays as one step."""

import pytest

from app.core.lesson import Lesson, ViewOptions
from app.qt.animation import SPIN, Animator, StepPlayer
from app.qt.undo import LessonHistory, change_kind


class Clock:
    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now


@pytest.fixture
def clock():
    return Clock()


@pytest.fixture
def history(state, clock):
    return LessonHistory(state, clock=clock)


CHANGES = [
    ("axis", lambda s: s.set_axis((1, 2, 3), (0, 0, 1))),
    ("axis", lambda s: s.set_axis_through((0, 0, 0), (0, 2, 0))),
    ("angle", lambda s: s.set_angle(-75.5)),
    ("model", lambda s: s.set_model("die")),
    ("method", lambda s: s.set_method("frame")),
    ("step", lambda s: s.set_step(3)),
    ("orbit", lambda s: s.set_orbit_point((0.5, 0.5, 0.0))),
    ("probe", lambda s: s.set_probe_point((0.25, -0.5, 1.0))),
    ("view", lambda s: s.set_view(ghost=False)),
    ("view", lambda s: s.set_view(parallel=True)),
]


@pytest.mark.parametrize(("kind", "change"), CHANGES)
def test_every_kind_of_change_is_undone_and_redone(state, history, clock, kind, change):
    before = state.lesson
    change(state)
    after = state.lesson
    assert after != before
    assert change_kind(before, after) == kind
    assert history.stack.count() == 1
    history.stack.undo()
    assert state.lesson == before
    history.stack.redo()
    assert state.lesson == after


def test_changes_of_different_kinds_are_separate_steps(state, history, clock):
    lessons = [state.lesson]
    for _, change in CHANGES:
        change(state)
        clock.now += 1.0  # apart, as clicks are: two axis changes stay two steps
        lessons.append(state.lesson)
    assert history.stack.count() == len(CHANGES)
    for expected in reversed(lessons[:-1]):
        history.stack.undo()
        assert state.lesson == expected
    for expected in lessons[1:]:
        history.stack.redo()
        assert state.lesson == expected


def test_a_slider_drag_is_one_step_and_a_later_change_another(state, history, clock):
    for ticks in range(300, 900, 7):
        state.set_angle(ticks / 10)
        clock.now += 0.016
    assert history.stack.count() == 1
    clock.now += 5.0
    state.set_angle(10.0)
    assert history.stack.count() == 2
    history.stack.undo()
    assert state.lesson.angle == pytest.approx(89.5)  # the last of 30.0, 30.7, … 89.5
    history.stack.undo()
    assert state.lesson.angle == 30.0


def test_a_handle_drag_merges_but_not_with_the_angle(state, history, clock):
    for x in range(20):
        state.set_axis((x / 10, 0, 0), (1, 1, 1))
        clock.now += 0.016
    state.set_angle(45.0)
    assert history.stack.count() == 2
    history.stack.undo()
    history.stack.undo()
    assert state.lesson == Lesson()


def test_the_camera_alone_is_not_an_undo_step_and_undo_keeps_it(state, history):
    camera = ((5.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0))
    state.set_angle(50.0)
    state.set_lesson(state.lesson.replace(camera=camera))
    assert history.stack.count() == 1
    history.stack.undo()
    assert state.lesson.angle == 30.0 and state.lesson.camera == camera


def test_a_spin_is_one_step_back_to_the_angle_before_it(qtbot, state, history):
    animator = Animator(state)
    animator.mode = SPIN
    animator.playing_changed.connect(history.set_held)
    animator.start()
    for seconds in (0.5, 1.0, 1.5):
        animator.show_time(seconds)
    animator.stop()
    assert state.lesson.angle == pytest.approx(30 + 1.5 * 45)
    assert history.stack.count() == 1
    history.stack.undo()
    assert state.lesson.angle == 30.0


def test_a_turn_from_zero_leaves_nothing_to_undo(qtbot, state, history):
    animator = Animator(state)
    animator.playing_changed.connect(history.set_held)
    animator.start()
    animator.show_time(0.3)
    animator.show_time(100.0)
    assert not animator.playing
    assert state.lesson == Lesson()
    assert history.stack.count() == 0


def test_a_play_through_the_steps_is_one_step(qtbot, state, history):
    player = StepPlayer(state)
    player.playing_changed.connect(history.set_held)
    player.play_through()
    player.finish()
    assert history.stack.count() <= 1
    history.stack.undo()
    assert state.lesson.step == 0 and state.lesson.fraction == 1.0


def test_undo_after_opening_a_lesson_goes_back_to_the_work_before(state, history):
    state.set_angle(12.0)
    opened = Lesson(point=(1, 1, 1), direction=(0, 1, 0), angle=90, view=ViewOptions(ghost=False))
    state.set_lesson(opened)
    assert change_kind(Lesson(angle=12.0), opened) == "lesson"
    history.stack.undo()
    assert state.lesson.angle == 12.0


def test_a_new_model_forgets_p_in_the_same_step(state, history):
    state.set_probe_point((0.25, -0.5, 1.0))
    state.set_model("die")
    assert state.lesson.probe_point is None and history.stack.count() == 2
    assert history.stack.undoText().endswith("change of the model")
    history.stack.undo()
    assert state.lesson.probe_point == (0.25, -0.5, 1.0)


@pytest.mark.parametrize("point", [(0.0, float("nan"), 1.0), (0.0, 0.0, 2e6), (1.0, 2.0)])
def test_a_probe_point_that_no_lesson_could_save_is_refused(state, point):
    with pytest.raises(ValueError, match="probe point: expected three finite numbers"):
        state.set_probe_point(point)
    assert state.lesson.probe_point is None


def test_choosing_a_mistake_is_one_undo_step_of_its_own_kind(state, history):
    before = state.lesson
    state.set_mistake("undo-order")
    after = state.lesson
    assert change_kind(before, after) == "mistake"
    assert history.stack.count() == 1
    history.stack.undo()
    assert state.lesson == before
    history.stack.redo()
    assert state.lesson.mistake == "undo-order"


def test_a_swap_of_steps_is_undone_and_redone(state, history, clock):
    state.set_swapped(2)
    assert history.stack.count() == 1
    assert "order of the steps" in history.stack.undoText()
    history.stack.undo()
    assert state.lesson.swapped == 0
    history.stack.redo()
    assert state.lesson.swapped == 2
    clock.now += 10
    state.set_method("frame")
    assert change_kind(Lesson(swapped=2), Lesson(method="frame")) == "method"
    history.stack.undo()
    assert state.lesson.swapped == 2 and state.lesson.method == "composite"
