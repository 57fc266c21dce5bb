import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from app.core.lesson import COORDINATE_LIMIT, Lesson, load_lesson, save_lesson
from app.qt.state import RotationState


def test_changes_emit_the_new_lesson(qtbot, state):
    with qtbot.waitSignal(state.changed) as blocker:
        state.set_angle(45.0)
    assert blocker.args[0].angle == 45.0
    assert state.lesson.angle == 45.0


def test_a_zero_direction_is_refused_and_nothing_changes(qtbot, state):
    before = state.lesson
    with (
        qtbot.assertNotEmitted(state.changed),
        pytest.raises(ValueError, match="direction: expected a nonzero vector"),
    ):
        state.set_axis((0, 0, 0), (0, 0, 0))
    assert state.lesson is before


def test_an_angle_out_of_range_is_refused(state):
    with pytest.raises(ValueError, match="angle: expected -360 to 360 degrees, got 400"):
        state.set_angle(400.0)
    with pytest.raises(ValueError, match="angle: expected a finite number"):
        state.set_angle(float("nan"))


def test_axis_through_two_points(state):
    state.set_axis_through((1, 1, 1), (1, 1, 3))
    assert state.lesson.point == (1.0, 1.0, 1.0)
    assert state.axis.direction.tolist() == [0.0, 0.0, 1.0]


def test_no_signal_when_nothing_changes(qtbot, state):
    state.set_angle(10.0)
    with qtbot.assertNotEmitted(state.changed):
        state.set_angle(10.0)


def test_view_options_and_model(state):
    state.set_view(ghost=False)
    assert state.lesson.view.ghost is False and state.lesson.view.orbit is True
    with pytest.raises(ValueError, match="view: expected some of ghost, orbit, frame, world_axes"):
        state.set_view(shadow=True)
    state.set_model("die")
    assert state.lesson.model == "die"


def test_step_range_follows_the_method(state):
    state.set_step(7)
    state.set_method("frame")
    assert state.lesson.step == 0
    with pytest.raises(ValueError, match="step: expected a whole number from 0 to 5, got 6"):
        state.set_step(6)


def test_an_invalid_lesson_is_refused(state):
    with pytest.raises(ValueError, match="direction"):
        state.set_lesson(Lesson(direction=(0.0, 0.0, 0.0)))


def test_the_axis_through_far_apart_points_is_saved_as_a_lesson_that_opens(state, tmp_path):
    # The case: q - p = (2e6, 1e6, 0) is beyond what a lesson file holds.
    state.set_axis_through((-1e6, 0, 0), (1e6, 1e6, 0))
    assert all(abs(v) <= COORDINATE_LIMIT for v in state.lesson.direction)
    assert np.allclose(state.axis.direction, np.array([2.0, 1.0, 0.0]) / np.sqrt(5.0))
    save_lesson(state.lesson, tmp_path / "far.json")
    assert load_lesson(tmp_path / "far.json") == state.lesson


def test_a_direction_within_the_limits_is_kept_as_typed(state):
    state.set_axis_through((0, 0, 0), (1, 1, 1))
    assert state.lesson.direction == (1.0, 1.0, 1.0)


def test_what_a_file_cannot_hold_is_refused_naming_it_and_nothing_changes(qtbot, state):
    before = state.lesson
    cases = [
        (lambda: state.set_axis((2e6, 0, 0), (1, 0, 0)), "point: expected three finite"),
        (lambda: state.set_orbit_point((0, 0, 1e308)), "orbit point: expected three finite"),
        (lambda: state.set_model("bad\nname"), "model: expected one line"),
        (lambda: state.set_model("m" * 5000), "model: expected at most 4096 characters"),
        (lambda: state.set_lesson(Lesson(angle=1e308)), "angle_degrees: expected a number"),
    ]
    with qtbot.assertNotEmitted(state.changed):
        for change, message in cases:
            with pytest.raises(ValueError, match=message):
                change()
    assert state.lesson is before


def _points(finite: bool = False):
    coordinate = st.floats(-1e6, 1e6) | st.sampled_from([-1e6, 1e6, 0.0, -0.0, 5e-324])
    if not finite:
        coordinate = coordinate | st.floats() | st.sampled_from([2e6, 1e308, -1e300])
    return st.tuples(coordinate, coordinate, coordinate)


_CHANGES = st.one_of(
    st.tuples(st.just("set_axis"), _points(), _points()),
    st.tuples(st.just("set_axis_through"), _points(finite=True), _points(finite=True)),
    st.tuples(st.just("set_axis_through"), _points(), _points()),
    st.tuples(st.just("set_turn"), _points(), _points(), st.floats()),
    st.tuples(st.just("set_angle"), st.floats() | st.floats(-360, 360)),
    st.tuples(st.just("set_orbit_point"), st.none() | _points()),
    st.tuples(st.just("set_probe_point"), st.none() | _points()),
    st.tuples(st.just("set_model"), st.text(max_size=30) | st.just("n" * 5000)),
    st.tuples(st.just("set_method"), st.sampled_from(["composite", "frame", "bogus"])),
    st.tuples(st.just("set_step"), st.integers(-1, 8), st.floats(-0.5, 1.5)),
    st.tuples(st.just("set_view"), st.sampled_from(["ghost", "parallel"]), st.booleans()),
)


@settings(max_examples=150, deadline=None)
@given(changes=st.lists(_CHANGES, min_size=1, max_size=6))
def test_every_lesson_the_state_can_hold_survives_save_and_load_unchanged(
    qapp, tmp_path_factory, changes
):
    state = RotationState(Lesson())
    path = tmp_path_factory.mktemp("property") / "lesson.json"
    for name, *args in changes:
        before = state.lesson
        try:
            if name == "set_view":
                state.set_view(**{args[0]: args[1]})
            else:
                getattr(state, name)(*args)
        except ValueError:
            assert state.lesson is before
            continue
        save_lesson(state.lesson, path)
        assert load_lesson(path) == state.lesson


def test_a_mistake_is_chosen_and_cleared_through_the_state(qtbot, state):
    with qtbot.waitSignal(state.changed) as blocker:
        state.set_mistake("origin")
    assert blocker.args[0].mistake == "origin"
    state.set_mistake(None)
    assert state.lesson.mistake is None


def test_an_unknown_mistake_is_refused_by_the_state_and_nothing_changes(qtbot, state):
    before = state.lesson
    with (
        qtbot.assertNotEmitted(state.changed),
        pytest.raises(ValueError, match=r"mistake: expected one of origin, .*got 'bogus'"),
    ):
        state.set_mistake("bogus")
    assert state.lesson is before


def test_steps_swap_and_a_new_derivation_puts_them_back_in_order():
    state = RotationState(Lesson())
    seen = []
    state.changed.connect(seen.append)
    state.set_swapped(6)
    assert state.lesson.swapped == 6 and len(seen) == 1
    for bad in (7, -1, True, 2.5):
        with pytest.raises(ValueError, match="swapped: expected 0 or a step from 1 to 6"):
            state.set_swapped(bad)
    assert state.lesson.swapped == 6
    state.set_method("frame")
    assert state.lesson.swapped == 0
    with pytest.raises(ValueError, match="from 1 to 4, got 5"):
        state.set_swapped(5)
    state.set_swapped(0)
    assert len(seen) == 2
