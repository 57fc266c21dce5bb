"""The gallery of common mistakes: each wrong matrix rebuilt here from the paper's factors."""

from __future__ import annotations

import numpy as np
import pytest

from app.core import mistakes as m
from tests.app.core.paper_factors import (
    independent_wrong,
    right,
)

U = (1.0, -2.0, 0.5)
C = (1.0, 2.0, 3.0)
DEGREES = 50.0
TURN = m.Turn(U, C, DEGREES)


ONE_TURN = [name for name in m.MISTAKE_NAMES if name != "turn-order"]


@pytest.mark.parametrize("name", ONE_TURN)
def test_each_wrong_matrix_is_the_papers_factors_composed_the_wrong_way(name):
    expected = independent_wrong(name, U, C, DEGREES)
    np.testing.assert_allclose(m.wrong_matrix(name, TURN), expected, atol=1e-12)
    reading = m.read_mistake(name, TURN)
    np.testing.assert_allclose(reading.right, right(U, C, DEGREES), atol=1e-12)
    assert not reading.same_as_right
    assert reading.differing


def test_turn_order_is_first_times_second_instead_of_second_times_first():
    second = m.Turn((0.0, 1.0, 1.0), (0.0, 0.0, 1.0), 70.0)
    first_matrix = right(U, C, DEGREES)
    second_matrix = right(second.point, second.direction, second.degrees)
    reading = m.read_mistake("turn-order", TURN, second)
    np.testing.assert_allclose(reading.wrong, first_matrix @ second_matrix, atol=1e-12)
    np.testing.assert_allclose(reading.right, second_matrix @ first_matrix, atol=1e-12)
    assert not reading.same_as_right


def test_turn_order_without_a_second_turn_is_refused_naming_it():
    with pytest.raises(ValueError, match="turn-order: expected a second turn"):
        m.wrong_matrix("turn-order", TURN)


def test_differing_entries_are_exactly_those_off_beyond_the_tolerance():
    # Turning about the origin keeps R and gets only the translation column wrong.
    reading = m.read_mistake("origin", TURN)
    assert reading.differing == ((0, 3), (1, 3), (2, 3))
    # Read as radians, θ turns by another angle about the same axis: R's diagonal is off.
    degrees = m.read_mistake("degrees-as-radians", TURN)
    assert (3, 3) not in degrees.differing
    assert {(0, 0), (1, 1), (2, 2)} <= set(degrees.differing)


@pytest.mark.parametrize(
    ("name", "turn"),
    [
        ("origin", m.Turn((0.0, 0.0, 0.0), C, DEGREES)),
        ("origin", m.Turn((2.0, 4.0, 6.0), C, DEGREES)),
        ("origin", m.Turn((-3e5, -6e5, -9e5), C, DEGREES)),
        ("swapped-translations", m.Turn((0.5, 1.0, 1.5), C, DEGREES)),
        ("inverse", m.Turn(U, C, 180.0)),
        ("inverse", m.Turn(U, C, 0.0)),
        ("ry-sign", m.Turn(U, (0.0, 1.0, 2.0), DEGREES)),
        ("ry-sign", m.Turn(U, (0.0, 0.0, -1.0), DEGREES)),
        ("degrees-as-radians", m.Turn(U, C, 0.0)),
        ("not-unit", m.Turn(U, (0.0, 0.6, 0.8), DEGREES)),
        ("undo-order", m.Turn(U, (0.0, 1.0, 1.0), DEGREES)),
        ("undo-order", m.Turn(U, (1.0, 0.0, 1.0), DEGREES)),
    ],
)
def test_a_mistake_that_gives_the_right_matrix_for_this_axis_says_so(name, turn):
    assert m.same_as_right(name, turn)
    assert m.read_mistake(name, turn).differing == ()


def test_turn_order_is_the_same_for_turns_about_one_line():
    first = m.Turn(U, C, 30.0)
    second = m.Turn(np.add(U, C).tolist(), [2 * v for v in C], -75.0)
    assert m.same_as_right("turn-order", first, second)


def test_ry_sign_is_wrong_as_soon_as_c1_is_not_zero():
    assert not m.same_as_right("ry-sign", m.Turn(U, (1e-3, 1.0, 2.0), DEGREES))


def test_an_unknown_mistake_is_refused_with_the_names_expected():
    expected = "mistake: expected one of origin, swapped-translations, inverse, ry-sign, "
    with pytest.raises(ValueError, match=f"^{expected}.*, got 'bogus'$"):
        m.mistake("bogus")
    with pytest.raises(ValueError, match="got 'bogus'"):
        m.wrong_matrix("bogus", TURN)


def test_an_unknown_name_of_40000_characters_is_shown_cut_short():
    with pytest.raises(ValueError, match=r"^mistake: expected one of ") as raised:
        m.mistake("x" * 40_000)
    assert len(str(raised.value)) < 300


def test_every_mistake_has_a_title_a_formula_and_sentences():
    assert len(m.MISTAKES) == 8
    assert len(set(m.MISTAKE_NAMES)) == 8
    for each in m.MISTAKES:
        assert each.title and each.formula and each.same_when
        assert each.explanation.endswith(".") and len(each.explanation) < 400


def test_the_ghost_is_the_wrong_matrix_and_none_where_no_ghost_is_drawn():
    np.testing.assert_array_equal(m.ghost_matrix("inverse", TURN), m.wrong_matrix("inverse", TURN))
    assert m.ghost_matrix(None, TURN) is None
    assert m.ghost_matrix("inverse", m.Turn(U, C, 180.0)) is None
    assert m.ghost_matrix("turn-order", TURN) is None


def test_a_lessons_ghost_is_its_mistakes_wrong_matrix_for_its_own_turn():
    from app.core.lesson import Lesson

    lesson = Lesson(point=U, direction=C, angle=DEGREES, mistake="not-unit")
    np.testing.assert_allclose(
        m.lesson_ghost(lesson), independent_wrong("not-unit", U, C, DEGREES), atol=1e-12
    )
    assert m.lesson_ghost(lesson.replace(mistake=None)) is None


@pytest.mark.parametrize(
    ("second", "case"),
    [
        (m.Turn(np.add(U, C).tolist(), [-v for v in C], 75.0), "same axis"),
        (m.Turn((5.0, 5.0, 5.0), (0.0, 1.0, 0.0), 360.0), "identity"),
        (m.Turn((0.0, 1.0, 1.0), (0.0, 0.0, 1.0), 70.0), ""),
        # Parallel but another line: the turns do not commute.
        (m.Turn(np.add(U, (1.0, 0.0, 0.0)).tolist(), C, 75.0), ""),
    ],
)
def test_the_case_in_which_two_turns_commute_is_named(second, case):
    assert m.turn_order_case(TURN, second) == case
    assert m.same_as_right("turn-order", TURN, second) == bool(case)
    expected = m.TURN_ORDER_CASES[case] if case else m.mistake("turn-order").same_when
    assert m.same_when_text("turn-order", TURN, second) == expected


def test_half_turns_about_lines_meeting_at_right_angles_commute_and_say_so():
    first = m.Turn((1.0, 2.0, 3.0), (1.0, 0.0, 0.0), 180.0)
    second = m.Turn((1.0, 2.0, 3.0), (0.0, 1.0, 1.0), -180.0)
    assert m.turn_order_case(first, second) == "half turns"
    assert "half turns" in m.same_when_text("turn-order", first, second)
    # Half turns about perpendicular lines that miss each other do not commute.
    apart = m.Turn((1.0, 2.0, 4.0), (0.0, 1.0, 0.0), 180.0)
    assert m.turn_order_case(first, apart) == ""


def test_a_title_standing_alone_is_capitalised_and_a_symbol_opening_one_is_not():
    titles = {each.name: each.title for each in m.MISTAKES}
    assert m.standalone_title(titles["origin"]) == (
        "Rotating about the origin instead of about the axis through u"
    )
    assert m.standalone_title(titles["inverse"]).startswith("The inverse rotation (Rᵀ")
    assert m.standalone_title(titles["turn-order"]).startswith("Two turns composed")
    # c is the axis's direction and α an angle: their case is their meaning.
    assert m.standalone_title(titles["not-unit"]) == titles["not-unit"]
    assert m.standalone_title(titles["undo-order"]).startswith("α and β")
    assert m.standalone_title("T and T⁻¹ swapped") == "T and T⁻¹ swapped"
    assert m.standalone_title("绕原点旋转") == "绕原点旋转"
    symbols = {"not-unit", "undo-order", "swapped-translations"}
    for each in m.MISTAKES:
        alone = m.standalone_title(each.title)
        assert alone[0].isupper() or each.name in symbols, alone
        # Inside a sentence (the practice's hints, the command line) the title is as written.
        assert alone[1:] == each.title[1:]
