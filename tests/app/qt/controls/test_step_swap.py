"""What the swapped steps make, in the panel's words: a screw, a turn about another line, or M."""

import numpy as np
import pytest

import freerot as fr
from app.core.lesson import Lesson
from app.core.step_order import swapped_order
from app.qt.controls.numbers import vector
from app.qt.controls.step_swap import StepSwapView, motion_text, verdict


def test_translating_after_alpha_makes_a_screw_and_says_so():
    decomposition = fr.decompose(fr.Axis((1, -2, 3), (1, 2, 2)), 0.87)
    swapped = swapped_order(decomposition, 1)
    assert swapped.reading.kind == "screw"
    text = motion_text(swapped, 49.85)
    assert text.startswith("a screw: a turn by") and "and a slide of" in text
    assert "with step 2 acting before step 1" in verdict(swapped, 49.85)


def test_a_turn_about_another_line_names_that_line():
    decomposition = fr.decompose(fr.Axis((1, -2, 3), (1, 2, 2)), 0.87)
    swapped = swapped_order(decomposition, 3)
    line = swapped.reading.screw.axis
    text = motion_text(swapped, 49.85)
    assert text.startswith("a turn by 49.85° about another line")
    assert f"through {vector(line.point)} along {vector(line.direction)}" in text
    assert abs(line.direction @ np.array([0.0, 1.0, 1.0]) / np.sqrt(2)) == pytest.approx(1.0)


@pytest.mark.parametrize("first", range(1, 7))
def test_along_z_every_swap_is_still_the_rotation_because_a_step_is_the_identity(first):
    swapped = swapped_order(fr.decompose(fr.Axis((1, 0, 0), (0, 0, 1)), 0.87), first)
    text = verdict(swapped, 49.85)
    assert text.startswith("<b>Still the rotation</b>")
    assert f"steps {first} and {first + 1} commute here" in text
    assert "identity for this axis" in text


def test_the_view_shades_the_entries_that_differ_from_m_and_hides_in_order(qtbot):
    view = StepSwapView()
    qtbot.addWidget(view)
    lesson = Lesson(point=(1, -2, 3), direction=(1, 2, 2), angle=50.0, swapped=3)
    decomposition = fr.decompose(lesson.axis, 50.0, degrees=True)
    view.show_lesson(lesson, decomposition)
    assert not view.isHidden()
    differs = np.abs(swapped_order(decomposition, 3).matrix - decomposition.matrix) > 1e-9
    assert view.matrix.shaded() == {tuple(map(int, ij)) for ij in np.argwhere(differs)}
    assert "1 → 2 → 4 → 3 → 5 → 6 → 7" in view.heading.text()
    view.show_lesson(lesson.replace(swapped=0), decomposition)
    assert view.isHidden()
