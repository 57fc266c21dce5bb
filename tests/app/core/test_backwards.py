"""The paper run backwards: each answer rebuilt here from the paper's factors or from scipy."""

from __future__ import annotations

import math
import random
import re

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from app.core import backwards as b
from app.core import practice
from app.core.mistakes import MISTAKE_NAMES
from tests.app.core.paper_factors import (
    alpha_beta,
    independent_wrong,
    paper_factors,
    product,
    rx,
    ry,
    ry_flipped,
    rz,
    translation,
)

U = (1, -2, 1)
C = (1, 2, 2)
DEGREES = 60.0
P = (1.0, 0.0, 0.0)


def scipy_pose(u, c, degrees):
    """The turn from scipy: p goes to R·(p − u) + u."""
    unit = np.asarray(c, dtype=float) / np.linalg.norm(c)
    rotation = Rotation.from_rotvec(math.radians(degrees) * unit).as_matrix()
    matrix = np.eye(4)
    matrix[:3, :3] = rotation
    matrix[:3, 3] = np.asarray(u, dtype=float) - rotation @ np.asarray(u, dtype=float)
    return matrix


def landed(matrix, p=P):
    return (matrix @ np.append(p, 1.0))[:3]


ONE_TURN = [name for name in MISTAKE_NAMES if name != "turn-order"]


def land_exercise(u=U, c=C, degrees=DEGREES, p=P):
    return b.BackwardsExercise("land", u, c, degrees, p)


def test_the_kinds_follow_matrix_and_angles_in_practice():
    assert b.BACKWARDS_KINDS == ("land", "turn", "step")
    assert ("matrix", "angles", *b.BACKWARDS_KINDS) == practice.KINDS


@pytest.mark.parametrize(
    ("u", "c", "degrees"),
    [(U, C, DEGREES), ((0, 0, 0), (0, -1, 1), -90.0), ((2, 0, -1), (-2, 1, -2), 135.0)],
)
def test_the_exercises_turn_is_the_papers_product_and_scipys_rotation(u, c, degrees):
    exercise = b.BackwardsExercise("turn", u, c, degrees)
    factors = paper_factors(u, c, degrees)
    # The test's own α and β do what §2 says: they bring c onto +Z.
    unit = np.append(np.asarray(c, float) / np.linalg.norm(c), 0.0)
    np.testing.assert_allclose((factors[2] @ factors[1] @ unit)[:3], (0, 0, 1), atol=1e-12)
    np.testing.assert_allclose(exercise.transform(), product(factors), atol=1e-12)
    np.testing.assert_allclose(exercise.transform(), scipy_pose(u, c, degrees), atol=1e-12)
    np.testing.assert_allclose(exercise.right_factors(), factors, atol=1e-12)


# Find the turn.


TURN = b.BackwardsExercise("turn", U, C, DEGREES)


@pytest.mark.parametrize(
    ("point", "direction", "degrees"),
    [
        (U, C, DEGREES),
        (U, [-v for v in C], -DEGREES),
        (np.add(U, np.multiply(2.5, C)).tolist(), C, DEGREES),
        (U, C, DEGREES + 360.0),
        (np.subtract(U, C).tolist(), [-3 * v for v in C], -DEGREES - 720.0),
    ],
    ids=["itself", "-c with -θ", "u + 2.5c", "θ + 360°", "all at once"],
)
def test_find_the_turn_takes_every_answer_that_gives_the_same_pose(point, direction, degrees):
    # The same pose indeed, by scipy: what makes these answers right.
    np.testing.assert_allclose(
        scipy_pose(point, direction, degrees), scipy_pose(U, C, DEGREES), atol=1e-9
    )
    judgement = b.check_turn(TURN, point, direction, degrees)
    assert judgement == b.Judgement(True, "")


def test_a_parallel_but_shifted_axis_is_about_another_line():
    # (2, -1, 0) is perpendicular to c, so the line through u + it is parallel and misses u.
    shifted = np.add(U, (2, -1, 0)).tolist()
    judgement = b.check_turn(TURN, shifted, C, DEGREES)
    assert not judgement.correct and judgement.mistake is None
    assert judgement.message == (
        "You turned about another line: the axis is parallel to yours but passes through "
        "u = (1, −2, 1)."
    )


def test_u_left_at_the_origin_is_the_origin_mistake():
    judgement = b.check_turn(TURN, (0, 0, 0), C, DEGREES)
    assert not judgement.correct and judgement.mistake == "origin"
    assert judgement.message.startswith(
        "You turned about the origin, not about the axis through u = (1, −2, 1)"
    )
    # About an axis through the origin, u left there is right.
    through = b.BackwardsExercise("turn", (0, 0, 0), C, DEGREES)
    assert b.check_turn(through, (0, 0, 0), C, DEGREES).correct


def test_the_inverse_turn_is_named_and_another_turn_is_told_how_far_off():
    inverse = b.check_turn(TURN, U, C, -DEGREES)
    assert not inverse.correct and inverse.mistake == "inverse"
    assert "the other way round" in inverse.message
    off = b.check_turn(TURN, U, C, DEGREES + 30.0)
    assert not off.correct and off.mistake is None
    assert off.message == (
        "That does not reach the end pose: your angle is 30° off and your direction 0° off."
    )
    tilted = b.check_turn(TURN, U, (0, 0, 1), DEGREES)
    expected = math.degrees(math.acos(2 / 3))
    assert f"your direction {expected:.1f}° off" in tilted.message


@pytest.mark.parametrize(
    ("point", "direction", "degrees", "expected"),
    [
        (U, (0, 0, 0), DEGREES, "c: expected a direction, got (0, 0, 0)"),
        ((math.nan, 0, 0), C, DEGREES, "u: expected three finite numbers, got (nan, 0, 0)"),
        (U, (1, 2), DEGREES, "c: expected three finite numbers, got (1, 2)"),
        (U, C, math.inf, "θ: expected a finite angle in degrees, got inf"),
        (U, C, "x" * 40_000, "θ: expected a finite angle in degrees, got 'xxxx"),
    ],
)
def test_a_turn_that_cannot_be_read_is_told_so_not_raised(point, direction, degrees, expected):
    judgement = b.check_turn(TURN, point, direction, degrees)
    assert not judgement.correct and judgement.message.startswith(expected)
    assert len(judgement.message) < 200


# Where does it land.


def test_the_right_landing_is_right_and_two_tolerances_off_is_wrong_with_its_distance():
    exercise = land_exercise()
    right = landed(product(paper_factors(U, C, DEGREES)))
    np.testing.assert_allclose(exercise.landing(), right, atol=1e-12)
    assert b.check_landing_point(exercise, right).correct
    assert b.check_landing(exercise, [f"{v:.4f}" for v in right]).correct
    off = right + np.array([0.0, 2 * b.LAND_TOLERANCE, 0.0])
    judgement = b.check_landing_point(exercise, off)
    assert not judgement.correct
    assert judgement.distance == pytest.approx(2 * b.LAND_TOLERANCE)
    assert "your point is 0.02 from where it lands, and within 0.01 counts" in judgement.message
    # Just inside the tolerance is right, whichever way.
    assert b.check_landing_point(exercise, right - 0.9 * b.LAND_TOLERANCE * np.ones(3) / 3**0.5)


@pytest.mark.parametrize("name", ONE_TURN)
def test_each_mistakes_landing_is_named_as_that_mistake(name):
    exercise = land_exercise()
    right = landed(product(paper_factors(U, C, DEGREES)))
    wrong = landed(independent_wrong(name, U, C, DEGREES))
    # For this axis, angle and point every one-turn mistake sends p elsewhere, and apart.
    others = [landed(independent_wrong(other, U, C, DEGREES)) for other in ONE_TURN]
    assert np.linalg.norm(wrong - right) > 2 * b.LAND_TOLERANCE
    assert sum(np.linalg.norm(wrong - other) <= 2 * b.LAND_TOLERANCE for other in others) == 1
    judgement = b.check_landing(exercise, [f"{v:.4f}" for v in wrong])
    assert not judgement.correct and judgement.mistake == name, judgement
    assert judgement.distance == pytest.approx(np.linalg.norm(wrong - right), abs=1e-3)
    assert "That is where p lands with a common mistake" in judgement.message


def test_a_mistake_that_lands_p_rightly_is_not_named():
    # Through the origin, leaving T out changes nothing: that landing is just right.
    exercise = land_exercise(u=(0, 0, 0))
    right = landed(product(paper_factors((0, 0, 0), C, DEGREES)))
    assert b.check_landing_point(exercise, right).correct
    names = [words for _, words in b.landing_slips(exercise)]
    assert not any("origin instead" in words for words in names)


HOSTILE = {
    "a 400-digit number": ("9" * 400, "x: expected a number of at most 100 characters"),
    "1e400": ("1e400", "x: expected a number such as"),
    "nan": ("nan", "x: expected a number such as"),
    "empty": ("", "x: expected a number, got nothing"),
    "40 000 characters": ("7" * 40_000, "x: expected a number of at most 100 characters"),
}


@pytest.mark.parametrize("case", HOSTILE, ids=list(HOSTILE))
def test_hostile_text_in_a_landing_field_is_a_clear_message_never_an_exception(case):
    text, expected = HOSTILE[case]
    judgement = b.check_landing(land_exercise(), [text, "0", "0"])
    assert not judgement.correct and judgement.message.startswith(expected), judgement
    assert len(judgement.message) < 200 and judgement.distance is None
    (later,) = {b.check_landing(land_exercise(), ["0", "0", text]).message[:2]}
    assert later == "z:"


def test_a_landing_of_the_wrong_shape_is_told_so():
    assert b.check_landing(land_exercise(), ["1", "2"]).message == (
        "p: expected three coordinates x, y and z, got 2"
    )
    for point in [(1.0, math.nan, 0.0), (1.0, 2.0), ("a", "b", "c"), None]:
        judgement = b.check_landing_point(land_exercise(), point)
        assert not judgement.correct and "p: expected three finite coordinates" in judgement.message


def test_the_blanks_of_a_landing_are_its_three_coordinates_with_the_tolerance():
    exercise = land_exercise()
    ((x, y, z),) = exercise.blanks()
    right = landed(scipy_pose(U, C, DEGREES))
    assert [blank.name for blank in (x, y, z)] == ["x", "y", "z"]
    np.testing.assert_allclose([x.value, y.value, z.value], right, atol=1e-12)
    assert {blank.tolerance for blank in (x, y, z)} == {b.LAND_TOLERANCE}
    assert "p = (1, 0, 0)" in exercise.statement() and "u = (1, -2, 1)" in exercise.statement()
    assert "a point within 0.01 of it is right" in exercise.statement()


def test_a_turn_has_no_blanks_and_says_which_kinds_can_be_typed():
    expected = "turn: expected a kind that can be typed (land, step), got turn"
    with pytest.raises(ValueError, match="^" + re.escape(expected) + "$"):
        TURN.blanks()


# Which step is wrong.


def expected_change(key, step, u, c, degrees):
    """What each change makes of the step, from the paper's factors."""
    alpha, beta = alpha_beta(c)
    theta = math.radians(degrees)
    u = np.asarray(u, dtype=float)
    changed = {
        ("translation-sign", 1): translation(u),
        ("translation-sign", 7): translation(-u),
        ("angle-sign", 2): rx(-alpha),
        ("angle-sign", 4): rz(-theta),
        ("angle-sign", 6): rx(alpha),
        ("sine-sign", 3): ry_flipped(beta),
        ("sine-sign", 5): ry_flipped(-beta),
        ("order", 2): ry(beta),
        ("order", 3): rx(alpha),
        ("order", 5): rx(-alpha),
        ("order", 6): ry(-beta),
        ("degrees", 4): rz(degrees),
    }
    return changed[key, step]


STEP_CASES = [
    (key, step)
    for key, step in [
        ("translation-sign", 1),
        ("translation-sign", 7),
        ("angle-sign", 2),
        ("angle-sign", 4),
        ("angle-sign", 6),
        ("sine-sign", 3),
        ("sine-sign", 5),
        ("order", 2),
        ("order", 3),
        ("order", 5),
        ("order", 6),
        ("degrees", 4),
    ]
]


def test_every_change_key_is_one_the_tests_know():
    assert set(b.step_changes()) == {key for key, _ in STEP_CASES}
    assert all(words and not words.endswith(".") for words in b.step_changes().values())


@pytest.mark.parametrize(("key", "step"), STEP_CASES)
def test_a_changed_step_is_the_change_named_and_its_product_is_not_m(key, step):
    exercise = b.BackwardsExercise("step", U, C, DEGREES, P, step, key)
    right = paper_factors(U, C, DEGREES)
    shown = exercise.factors()
    for number, (factor, expected) in enumerate(zip(shown, right, strict=True), start=1):
        if number == step:
            np.testing.assert_allclose(
                factor, expected_change(key, step, U, C, DEGREES), atol=1e-12
            )
            assert np.max(np.abs(factor - expected)) > 0.05
        else:
            np.testing.assert_allclose(factor, expected, atol=1e-12)
    assert np.max(np.abs(product(shown) - scipy_pose(U, C, DEGREES))) > 1e-3
    assert b.check_step(exercise, step) == b.Judgement(True, "")
    assert b.check_step(exercise, f" {step} ").correct
    assert b.check_step(exercise, np.int64(step)).correct, "a number from numpy or Qt is a step"
    other = 4 if step != 4 else 3
    judgement = b.check_step(exercise, other)
    assert not judgement.correct and judgement.message.startswith(f"Step {other} is right: it is ")


def test_a_wrong_step_is_told_what_that_step_really_is():
    exercise = b.BackwardsExercise("step", U, C, 90.0, P, 1, "translation-sign")
    # c = (1, 2, 2)/3: α = atan(2/2) = 45°, β = atan2(−1/3, √8/3) = −19.47°.
    assert [round(math.degrees(v), 2) for v in alpha_beta(C)] == [45.0, -19.47]
    told = {number: b.check_step(exercise, number).message for number in range(2, 8)}
    assert told[4] == "Step 4 is right: it is Rz(θ) with θ = 90°."
    assert told[2] == "Step 2 is right: it is Rx(α) with α = 45°."
    assert told[3] == "Step 3 is right: it is Ry(β) with β = −19.47°."
    assert told[5] == "Step 5 is right: it is Ry(−β) with β = −19.47°."
    assert told[7] == "Step 7 is right: it is T(u), the translation by u = (1, −2, 1)."


@pytest.mark.parametrize("step", [0, 8, -1, True, "three", "", "3.0", "9" * 40_000, None, 2.5])
def test_a_step_that_is_not_1_to_7_is_told_so(step):
    exercise = b.BackwardsExercise("step", U, C, DEGREES, P, 3, "sine-sign")
    judgement = b.check_step(exercise, step)
    assert not judgement.correct
    assert judgement.message.startswith("step: expected a whole number 1 to 7, got ")
    assert len(judgement.message) < 200


def test_the_blank_of_a_step_is_its_number_with_tolerance_zero():
    exercise = b.BackwardsExercise("step", U, C, DEGREES, P, 5, "order")
    ((blank,),) = exercise.blanks()
    assert (blank.name, blank.value, blank.tolerance) == ("step", 5.0, 0.0)


# Drawing exercises.


@pytest.mark.parametrize("kind", b.BACKWARDS_KINDS)
def test_a_set_is_reproducible_has_no_repeats_and_is_mostly_off_the_origin(kind):
    exercises = practice.exercise_set(kind, 60, 3)
    assert exercises == practice.exercise_set(kind, 60, 3)
    assert exercises != practice.exercise_set(kind, 60, 4)
    assert len(set(exercises)) == 60 and all(e.kind == kind for e in exercises)
    off = [e for e in exercises if np.any(np.cross(e.point, e.direction))]
    assert len(off) >= 40, "most axes miss the origin"
    for e in exercises:
        assert all(isinstance(v, int) and -2 <= v <= 2 for v in (*e.point, *e.direction))
        assert any(e.direction) and e.angle % 15 == 0 and e.angle % 360
        if kind == "land":
            # p is off the axis, so that it moves.
            assert np.linalg.norm(e.landing() - e.marked) > 0.1
        if kind == "step":
            assert 1 <= e.wrong_step <= 7 and e.wrong_change in b.step_changes()


def test_a_set_is_pinned_so_that_every_machine_draws_the_same():
    drawn = [(e.point, e.direction, e.angle, e.marked) for e in practice.exercise_set("land", 2, 7)]
    assert drawn == [
        ((0, 0, 0), (0, -1, 1), 45.0, (1.0, 0.0, 0.0)),
        ((-1, -2, -2), (0, 2, -2), 150.0, (0.0, -1.0, 0.0)),
    ]
    (step,) = practice.exercise_set("step", 1, 7)
    assert (step.point, step.direction, step.angle) == ((-1, -2, -2), (0, 2, -2), 150.0)
    assert (step.wrong_step, step.wrong_change) == (4, "angle-sign")


def test_a_new_exercise_follows_the_marked_point_it_is_given():
    exercise = b.new_backwards_exercise("land", random.Random(1), marked=(0.25, -0.5, 0.125))
    assert exercise.marked == (0.25, -0.5, 0.125)
    with pytest.raises(ValueError, match=r"^marked: expected three finite numbers, got \(1, 2\)$"):
        b.new_backwards_exercise("land", random.Random(1), marked=(1, 2))
    with pytest.raises(ValueError, match=r"^marked: expected three finite numbers"):
        b.new_backwards_exercise("land", random.Random(1), marked=(1, math.inf, 0))
    with pytest.raises(ValueError, match=re.escape("kind: expected one of land, turn, step, got")):
        b.new_backwards_exercise("matrix", random.Random(1))
