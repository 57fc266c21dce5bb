"""The lesson value and its JSON form."""

import pytest

from app.lesson import Lesson, LessonError, ViewOptions


def test_the_step_fraction_and_the_wrong_ghost_round_trip():
    lesson = Lesson(step=3, fraction=0.25, view=ViewOptions(wrong_ghost=True, orbit=False))
    assert Lesson.from_dict(lesson.to_dict()) == lesson


def test_older_lessons_without_the_new_fields_get_their_defaults():
    data = Lesson().to_dict()
    del data["derivation"]["fraction"]
    del data["view"]["wrong_ghost"]
    lesson = Lesson.from_dict(data)
    assert lesson.fraction == 1.0 and lesson.view.wrong_ghost is False


def test_a_fraction_outside_0_to_1_is_refused():
    data = Lesson().to_dict()
    data["derivation"]["fraction"] = 1.5
    with pytest.raises(LessonError, match="derivation.fraction: expected 0 to 1, got 1.5"):
        Lesson.from_dict(data)
