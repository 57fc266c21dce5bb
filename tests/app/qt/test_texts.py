"""The window's own words for the scene: its caption as the exports write it."""

import pytest

from app.core.lesson import Lesson
from app.core.placement import caption
from app.qt.texts import caption_text


@pytest.mark.parametrize(
    "lesson", [Lesson(swapped=2), Lesson(swapped=5, step=3), Lesson(), Lesson(step=2)]
)
def test_the_windows_caption_says_which_steps_are_swapped_as_the_exports_do(qapp, lesson):
    assert caption_text(lesson) == caption(lesson)
    assert ("swapped" in caption_text(lesson)) == bool(lesson.swapped)
