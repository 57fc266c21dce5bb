"""Practice mode's logic: exercises, the reading of answers, verdicts, hints and the score."""

import math
import random
import re

import numpy as np
import pytest

from app.core.practice import (
    PRESETS,
    Exercise,
    PracticeSession,
    check_angles,
    check_matrix,
    new_exercise,
    parse_number,
)


def typed(matrix, decimals=3):
    return [[f"{matrix[i, j]:.{decimals}f}" for j in range(3)] for i in range(3)]


def test_a_correct_matrix_is_accepted_entry_by_entry():
    exercise = Exercise((1, 2, 2), 90.0)
    verdicts = check_matrix(exercise, typed(exercise.rotation))
    assert [v.name for v in verdicts] == [f"r{i}{j}" for i in (1, 2, 3) for j in (1, 2, 3)]
    assert all(v.correct and not v.message for v in verdicts)


def test_exact_fractions_are_accepted():
    exercise = Exercise((1, 2, 2), 90.0)
    ninths = [["1/9", "-4/9", "8/9"], ["8/9", "4/9", "1/9"], ["-4/9", "7/9", "4/9"]]
    assert all(v.correct for v in check_matrix(exercise, ninths))


def test_one_wrong_entry_is_rejected_and_named_with_its_term_of_formula_3():
    exercise = Exercise((2, 3, 6), 90.0)
    answer = typed(exercise.rotation)
    answer[0][2] = "0.9"
    verdicts = check_matrix(exercise, answer)
    wrong = [v for v in verdicts if not v.correct]
    assert [v.name for v in wrong] == ["r13"]
    assert wrong[0].given == 0.9
    assert "r13 is not right: it comes from (1−cos θ)·c1·c3 + sin θ·c2" in wrong[0].message


def test_common_slips_get_a_hint():
    exercise = Exercise((1, 2, 2), 60.0)
    r = exercise.rotation
    flipped = typed(r)
    flipped[1][0] = f"{r[0, 1]:.3f}"
    (message,) = [v.message for v in check_matrix(exercise, flipped) if not v.correct]
    assert "sign of the sin θ term is flipped" in message and "r12" in message
    k, s = 1 - math.cos(math.radians(60)), math.sin(math.radians(60))
    raw = typed(r)
    raw[0][0] = f"{k * 1 * 1 + 0.5:.3f}"  # (1−cos θ)·c1² + cos θ with c1 = 1, not 1/3
    raw[2][1] = f"{k * 2 * 2 + s * 1:.3f}"
    messages = [v.message for v in check_matrix(exercise, raw) if not v.correct]
    assert len(messages) == 2
    assert all("c was not made unit length: |c| = 3" in m for m in messages)


def test_unreadable_entries_say_what_was_typed_and_what_is_expected():
    exercise = Exercise((0, 0, 1), 90.0)
    answer = typed(exercise.rotation)
    answer[1][1] = "zero"
    answer[2][2] = ""
    verdicts = {v.name: v for v in check_matrix(exercise, answer)}
    assert verdicts["r22"].message == (
        "r22: expected a number such as 0.5, 1/2 or sqrt(3)/2, got 'zero'"
    )
    assert verdicts["r33"].message == "r33: expected a number, got nothing"
    assert verdicts["r22"].given is None


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("0.5", 0.5),
        ("−1/2", -0.5),
        ("sqrt(3)/2", math.sqrt(3) / 2),
        ("√3/2", math.sqrt(3) / 2),
        ("1/√2", 1 / math.sqrt(2)),
        ("cos(60°)", 0.5),
        ("cos(pi/3)", 0.5),
        ("2/3 - 1/9", 5 / 9),
        ("(1 - cos(90°)) * 4/9", 4 / 9),
        ("π/4", math.pi / 4),
        ("１/２", 0.5),
        ("√３/２", math.sqrt(3) / 2),
        ("sqrt（3）/2", math.sqrt(3) / 2),
        ("－½", -0.5),
        ("⅓", 1 / 3),
        ("0,5", 0.5),
        ("－０，５", -0.5),
        ("2/3²", 2 / 9),
    ],
)
def test_answers_may_be_small_expressions(text, value):
    assert parse_number(text, "r11") == pytest.approx(value, rel=1e-15)


def test_trigonometric_functions_take_radians_and_degrees_need_the_sign():
    assert parse_number("sin(pi/6)", "r11") == pytest.approx(0.5, rel=1e-15)
    assert parse_number("cos(π/6)", "r11") == pytest.approx(math.sqrt(3) / 2, rel=1e-15)
    assert parse_number("sin(30°)", "r11") == pytest.approx(0.5, rel=1e-15)
    assert parse_number("sin(30)", "r11") == pytest.approx(math.sin(30.0))
    assert parse_number("45°", "α", degrees=True) == 45.0
    assert parse_number("45", "α", degrees=True) == 45.0
    exercise = Exercise((0, 0, 1), 30.0)
    typed = [["cos(pi/6)", "-sin(pi/6)", "0"], ["sin(30°)", "cos(30°)", "0"], ["0", "0", "1"]]
    assert all(verdict.correct for verdict in check_matrix(exercise, typed))


def test_what_was_typed_is_quoted_short_and_on_one_line():
    with pytest.raises(ValueError, match="r11: expected") as caught:
        parse_number("<h1>" + "x" * 5000 + "\n</h1>", "r11")
    message = str(caught.value)
    assert "\n" not in message and len(message) < 200
    with pytest.raises(ValueError, match="r11: expected a number"):
        parse_number("1,2,3", "r11")


@pytest.mark.parametrize(
    "text",
    [
        "__import__('os').system('true')",
        "2**1000",
        "1/0",
        "x",
        "sqrt(-1)",
        "1e400",
        "[1]",
        "9" * 200,
    ],
)
def test_nothing_but_arithmetic_is_evaluated(text):
    with pytest.raises(ValueError, match="r11: expected a number"):
        parse_number(text, "r11")


def test_the_composite_angles_are_checked_with_hints():
    exercise = Exercise((1, 1, 1), 30.0, "angles")
    alpha, beta = exercise.alignment_angles
    assert alpha == pytest.approx(45.0)
    assert beta == pytest.approx(-35.26, abs=0.01)
    right = check_angles(exercise, "45", "-35.26")
    assert all(v.correct for v in right)
    alpha_verdict, beta_verdict = check_angles(exercise, "-45", "35.26")
    assert (
        alpha_verdict.message
    ) == "α is not right: it comes from α = atan(c2 / c3). The sign is flipped."
    assert "β is not right" in beta_verdict.message and "sin β = −c1" in beta_verdict.message
    assert check_angles(exercise, "405", "-35.3")[0].correct, "angles are equal modulo 360°"


def test_exercises_are_repeatable_from_a_seed_and_always_answerable():
    first = [new_exercise("matrix", random.Random(7)) for _ in range(3)]
    again = [new_exercise("matrix", random.Random(7)) for _ in range(3)]
    assert first == again
    rng = random.Random(1)
    for _ in range(200):
        exercise = new_exercise("angles", rng)
        assert any(exercise.direction[1:]), "α needs c2 or c3 nonzero"
        assert all(-2 <= v <= 2 for v in exercise.direction)
    for direction, angle in PRESETS:
        exercise = Exercise(direction, angle)
        assert all(v.correct for v in check_matrix(exercise, typed(exercise.rotation, 4)))
    with pytest.raises(ValueError, match="kind: expected one of"):
        new_exercise("quaternion", rng)


def test_the_score_counts_exercises_solutions_and_first_tries():
    session = PracticeSession(seed=3)
    exercise = session.new("matrix", from_presets=True)
    good = check_matrix(exercise, typed(exercise.rotation))
    assert session.submit(good)
    assert session.submit(good), "checking again does not count twice"
    exercise = session.new("matrix")
    bad = typed(exercise.rotation)
    bad[0][0] = "7"
    assert not session.submit(check_matrix(exercise, bad))
    assert session.submit(check_matrix(exercise, typed(exercise.rotation)))
    session.new("angles")
    session.give_up()
    assert (session.score.exercises, session.score.solved, session.score.first_try) == (3, 2, 1)
    assert session.score.text() == "Score: 2 of 3 solved, 1 at the first check."


def test_an_exercise_rotation_is_formula_3_of_the_unit_direction():
    exercise = Exercise((0, 3, 4), 180.0)
    np.testing.assert_allclose(exercise.unit, [0, 0.6, 0.8])
    np.testing.assert_allclose(
        exercise.rotation, 2 * np.outer(exercise.unit, exercise.unit) - np.eye(3), atol=1e-15
    )


def test_a_pasted_page_is_refused_by_its_length_before_it_is_read(monkeypatch):
    from app.core import practice

    def never(*_):
        raise AssertionError("the text was read before its length was checked")

    monkeypatch.setattr(practice, "normalised", never)
    for text in ("1" * 40_000, "1" * 20_000 + "°", "√" + " " * 32_765 + "3"):
        with pytest.raises(ValueError, match="at most 100 characters") as caught:
            parse_number(text, "r11")
        message = str(caught.value)
        assert message == (
            f"r11: expected a number of at most 100 characters, got {len(text)} characters"
        )


def test_an_answer_at_the_limit_is_still_read():
    assert parse_number("1" * 99 + "°", "α", degrees=True) == float("1" * 99)
    assert parse_number(" " * 200 + "√3/2" + " " * 200, "r11") == pytest.approx(math.sqrt(3) / 2)
    assert parse_number("cos(  60 ° )", "r11") == pytest.approx(0.5)
    assert parse_number("√ 3 ", "r11") == pytest.approx(math.sqrt(3))
    assert parse_number("√30°", "r11") == pytest.approx(math.sqrt(math.radians(30)))
    assert parse_number("(1+2)°", "r11") == pytest.approx(math.radians(3))


def _patterns_in(module):
    """Every regular expression a module's source writes, as (call, pattern text)."""
    import ast
    import inspect

    found = []
    for node in ast.walk(ast.parse(inspect.getsource(module))):
        if (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Attribute)
            and isinstance(node.func.value, ast.Name)
            and node.func.value.id == "re"
        ):
            first = node.args[0] if node.args else None
            text = first.value if isinstance(first, ast.Constant) else None
            found.append((node.func.attr, text))
    return found


def _repeats(pattern):
    """Whether a parsed regular expression repeats anything an unbounded number of times."""
    import re._parser as parser  # the parser behind re.compile, to read a pattern's structure

    def walk(items):
        for op, argument in items:
            if op in (parser.MAX_REPEAT, parser.MIN_REPEAT, parser.POSSESSIVE_REPEAT):
                _low, high, body = argument
                if high == parser.MAXREPEAT or walk(body):
                    return True
            elif op in (parser.SUBPATTERN, parser.ATOMIC_GROUP):
                if walk(argument[-1]):
                    return True
            elif op in (parser.BRANCH,):
                if any(walk(branch) for branch in argument[1]):
                    return True
            elif op in (parser.ASSERT, parser.ASSERT_NOT) and walk(argument[1]):
                return True
        return False

    return walk(parser.parse(pattern))


def test_every_pattern_of_the_answer_reader_is_linear_by_construction():
    # The reader lives in app.core.answers, on which practice builds.
    from app.core import answers

    patterns = _patterns_in(answers)
    assert patterns, "the reader compiles its patterns"
    for call, text in patterns:
        assert call == "compile" and text is not None, f"re.{call} with a pattern built at run time"
        # With no unbounded repeat, a match from any position looks at a bounded
        # number of characters: the whole search is linear in the text's length.
        assert not _repeats(text), f"{text!r} repeats without a bound"
    assert _repeats(r"(\d+(?:\.\d*)?)\s*°") and _repeats(r"(?<=\d),(?=(?:\d)+)")


def test_four_decimals_are_asked_and_the_tolerance_tells_0_87_from_0_866():
    exercise = Exercise((0, 0, 1), 30.0)
    assert "to 4 decimals" in exercise.statement() and "±0.0005" in exercise.statement()
    assert "±0.5°" in Exercise((1, 1, 1), 30.0, "angles").statement()
    answer = typed(exercise.rotation, 4)
    for text, right in (("0.866", True), ("0.8660", True), ("√3/2", True), ("0.87", False)):
        answer[0][0] = text
        assert check_matrix(exercise, answer)[0].correct is right, text


def test_a_sine_of_degrees_typed_as_radians_is_told_so():
    exercise = Exercise((0, 0, 1), 30.0)
    answer = typed(exercise.rotation, 4)
    answer[0][0], answer[1][0] = "cos(30)", "sin(31)"
    verdicts = check_matrix(exercise, answer)
    assert not verdicts[0].correct
    assert "Did you mean 30°? sin, cos and tan read 30 as radians" in verdicts[0].message
    assert "Did you mean" not in verdicts[3].message, "31° is not right either"
    for text in ("cos(30°)", "cos(30deg)", "cos(30 deg)", "cos((15+15)deg)", "cos(π/6)"):
        answer[0][0] = text
        assert check_matrix(exercise, answer)[0].correct, text
    assert parse_number("45deg", "α", degrees=True) == 45.0
    with pytest.raises(ValueError, match="expected a number"):
        parse_number("30degrees", "r11")


def test_an_exercise_set_is_the_same_for_the_same_seed_and_another_for_another():
    from app.core.practice import exercise_set

    assert exercise_set("matrix", 20, 7) == exercise_set("matrix", 20, 7)
    assert exercise_set("matrix", 20, 7) != exercise_set("matrix", 20, 8)
    assert exercise_set("angles", 20, 7) == exercise_set("angles", 20, 7)


def test_an_exercise_set_is_pinned_so_that_every_machine_draws_the_same():
    # random.Random(int) with randint and choice is the same series on every platform and
    # Python 3 version; a change to how a set is drawn shows here, not in a teacher's class.
    from app.core.practice import exercise_set

    drawn = [(e.direction, e.angle) for e in exercise_set("matrix", 5, 7)]
    assert drawn == [
        ((0, -1, 1), -90.0),
        ((-2, -2, 2), 45.0),
        ((0, 2, -2), -30.0),
        ((-1, -2, -2), 150.0),
        ((1, -2, -1), 45.0),
    ]


def test_an_exercise_set_asks_no_question_twice_while_there_are_others():
    from app.core.practice import exercise_set

    for kind, key in (
        ("matrix", lambda e: (e.direction, e.angle)),
        ("angles", lambda e: e.direction),
    ):
        exercises = exercise_set(kind, 60, 3)
        assert len({key(e) for e in exercises}) == 60
        assert all(e.kind == kind for e in exercises)


def test_a_set_of_the_angles_never_asks_for_an_axis_along_x():
    from app.core.practice import exercise_set

    assert all(e.direction[1] or e.direction[2] for e in exercise_set("angles", 200, 0))


@pytest.mark.parametrize(
    ("kind", "count", "seed", "expected"),
    [
        ("steps", 5, 1, "kind: expected one of matrix, angles, land, turn, step, got 'steps'"),
        ("matrix", 0, 1, "count: expected a whole number 1 to 200, got 0"),
        ("matrix", 201, 1, "count: expected a whole number 1 to 200, got 201"),
        ("matrix", True, 1, "count: expected a whole number 1 to 200, got True"),
        ("matrix", 5, 1.5, "seed: expected an integer, got 1.5"),
        ("matrix", 5, "7", "seed: expected an integer, got '7'"),
    ],
)
def test_a_bad_exercise_set_is_refused_naming_what_was_expected(kind, count, seed, expected):
    from app.core.practice import exercise_set

    with pytest.raises(ValueError, match="^" + re.escape(expected) + "$"):
        exercise_set(kind, count, seed)


def test_the_blanks_of_an_exercise_are_its_answers_with_their_tolerances():
    from app.core.practice import ANGLE_TOLERANCE, ENTRY_TOLERANCE

    exercise = Exercise((1, 2, 2), 90.0)
    rows = exercise.blanks()
    assert [[b.name for b in row] for row in rows] == [
        [f"r{i}{j}" for j in (1, 2, 3)] for i in (1, 2, 3)
    ]
    assert np.allclose([[b.value for b in row] for row in rows], exercise.rotation, atol=0)
    assert {(b.tolerance, b.unit) for row in rows for b in row} == {(ENTRY_TOLERANCE, "")}
    ((alpha, beta),) = Exercise((1, 2, 2), 90.0, "angles").blanks()
    assert (alpha.name, beta.name) == ("α", "β")
    assert (alpha.value, beta.value) == Exercise((1, 2, 2), 90.0, "angles").alignment_angles
    assert alpha.tolerance == beta.tolerance == ANGLE_TOLERANCE and alpha.unit == "°"
