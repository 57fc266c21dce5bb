"""Practice: an axis and an angle to work out by hand, and a check of the answer. No Qt.

The student types the entries of R, or the composite's α and β. Each answer
is checked within a tolerance; a wrong entry is told which term of formula (3)
it comes from, and, when the mistake is a common one (the sign of the sine
term, a row for a column, c not made unit), what went wrong.
"""

from __future__ import annotations

import ast
import math
import operator
import random
import re
import unicodedata
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

import freerot as fr
from app.core.formatting import formula_3_entry
from app.core.mistakes import formula_3_with
from app.core.safe_read import printable

if TYPE_CHECKING:
    from app.core.backwards import BackwardsExercise

FloatArray = NDArray[np.float64]

#: The decimals an entry of R is asked to, and how close it must be: half a unit in the
#: third decimal, so that 0.866 is right for √3/2 = 0.86603 and 0.87 is not.
ENTRY_DECIMALS = 4
ENTRY_TOLERANCE = 0.0005
#: How close an angle must be, in degrees, and the decimals an answer key gives it to.
ANGLE_TOLERANCE = 0.5
ANGLE_DECIMALS = 2

#: Every kind of exercise: typing R or α and β, then the paper run backwards, whose last
#: three are :data:`app.core.backwards.BACKWARDS_KINDS` (that module builds on this one).
KINDS = ("matrix", "angles", "land", "turn", "step")
FORWARDS_KINDS = KINDS[:2]

#: Exercises with round numbers: axes of integer length such as (1, 2, 2)/3 and (2, 3, 6)/7.
PRESETS: tuple[tuple[tuple[int, int, int], float], ...] = (
    ((0, 0, 1), 90.0),
    ((1, 0, 0), 90.0),
    ((0, 1, 0), -90.0),
    ((1, 1, 1), 120.0),
    ((1, 2, 2), 90.0),
    ((0, 3, 4), 180.0),
    ((2, 3, 6), 90.0),
    ((1, 1, 0), 180.0),
    ((1, -1, 1), 60.0),
    ((0, 1, 1), 30.0),
)

RANDOM_ANGLES = (30.0, 45.0, 60.0, 90.0, 120.0, 135.0, 150.0, 180.0, -30.0, -60.0, -90.0)


@dataclass(frozen=True)
class Blank:
    """One number an exercise asks for, and how close an answer must be.

    Attributes
    ----------
    name : str
        Such as ``"r23"`` or ``"α"``.
    value : float
        The answer.
    tolerance : float
        An answer within ±``tolerance`` of ``value`` is right.
    decimals : int
        The decimals an answer key shows: enough that the shown value is well within the tolerance.
    unit : str
        ``"°"`` for an angle, else empty.
    source : str
        The formula the value comes from, such as formula (3)'s term for an entry of R.
    slips : tuple of (float, str)
        The values common slips give, each with what to say of it.
    """

    name: str
    value: float
    tolerance: float
    decimals: int
    unit: str = ""
    source: str = ""
    slips: tuple[Slip, ...] = ()


@dataclass(frozen=True)
class Exercise:
    """Rotate by ``angle`` degrees about an axis through the origin along ``direction``.

    Attributes
    ----------
    direction : tuple of 3 int
        As given to the student, not unit: normalising it is part of the work.
    angle : float
        θ in degrees.
    kind : str
        ``"matrix"`` (type R) or ``"angles"`` (type α and β of the composite).
    """

    direction: tuple[int, int, int]
    angle: float
    kind: str = "matrix"

    @property
    def unit(self) -> FloatArray:
        """c, the unit direction."""
        vector = np.array(self.direction, dtype=np.float64)
        unit: FloatArray = vector / np.linalg.norm(vector)
        return unit

    @property
    def rotation(self) -> FloatArray:
        """R, the answer for ``"matrix"``, shape (3, 3)."""
        return fr.matrix_from_axis_angle(self.direction, self.angle, degrees=True)

    @property
    def alignment_angles(self) -> tuple[float, float]:
        """α and β in degrees, the answer for ``"angles"``."""
        angles = fr.composite_angles(self.unit)
        return math.degrees(angles.alpha), math.degrees(angles.beta)

    def blanks(self) -> tuple[tuple[Blank, ...], ...]:
        """The numbers the exercise asks for, in rows as a sheet lays them out.

        What a writer of exercise sets needs of any kind: a new kind gives its
        own blanks (a point's three coordinates, say) and every writer follows.
        """
        if self.kind == "angles":
            return (
                tuple(
                    Blank(name, value, ANGLE_TOLERANCE, ANGLE_DECIMALS, "°", formula, slips)
                    for name, value, formula, slips in angle_slips(self)
                ),
            )
        rotation = self.rotation
        slips = matrix_slips(self)
        return tuple(
            tuple(
                Blank(
                    f"r{i + 1}{j + 1}",
                    float(rotation[i, j]),
                    ENTRY_TOLERANCE,
                    ENTRY_DECIMALS,
                    source=formula_3_entry(i, j),
                    slips=slips[i][j],
                )
                for j in range(3)
            )
            for i in range(3)
        )

    def statement(self) -> str:
        """The exercise in words."""
        x, y, z = self.direction
        axis = f"the axis through the origin along ({x}, {y}, {z})"
        if self.kind == "angles":
            return (
                f"For {axis}, find the composite's angles: α, the turn about X that brings the "
                "axis into the XZ plane, and β, the turn about Y that then brings it onto +Z. "
                f"Give them in degrees: each is right within ±{ANGLE_TOLERANCE:g}°."
            )
        return (
            f"Rotate by θ = {self.angle:g}° about {axis}. Make c unit length, then give "
            f"the nine entries of R to {ENTRY_DECIMALS} decimals, or exactly: each is right "
            f"within ±{ENTRY_TOLERANCE:g}."
        )


def _usable(direction: tuple[int, int, int], kind: str) -> bool:
    # α is undefined for an axis along X (c2 = c3 = 0): no question to ask.
    return any(direction) and (kind != "angles" or bool(direction[1] or direction[2]))


def new_exercise(kind: str, rng: random.Random, from_presets: bool = False) -> Exercise:
    """A new exercise, from the presets or with random components from −2 to 2.

    Parameters
    ----------
    kind : {"matrix", "angles"}
        The paper run backwards comes from :func:`app.core.backwards.new_backwards_exercise`.
    rng : random.Random
        The source of choices; seed it for a repeatable series.
    from_presets : bool
        Whether to pick one of :data:`PRESETS` instead.
    """
    if kind not in FORWARDS_KINDS:
        raise ValueError(f"kind: expected one of {FORWARDS_KINDS}, got {kind!r}")
    if from_presets:
        choices = [preset for preset in PRESETS if _usable(preset[0], kind)]
        direction, angle = rng.choice(choices)
        return Exercise(direction, angle, kind)
    while True:
        x, y, z = (rng.randint(-2, 2) for _ in range(3))
        if _usable((x, y, z), kind):
            return Exercise((x, y, z), rng.choice(RANDOM_ANGLES), kind)


#: The most exercises in one set: a term's worth of homework, and a file a learning system takes.
SET_LIMIT = 200
#: The largest seed a set is asked for by name: what a spin box holds, so that the window's
#: dialog and ``freerot quiz --seed`` take the same seeds.
SEED_LIMIT = 2**31 - 1
#: How many draws a set makes to find an exercise not already in it, before it takes a repeat.
_FRESH_TRIES = 50


def _same_question(exercise: Exercise | BackwardsExercise) -> object:
    if not isinstance(exercise, Exercise):
        return exercise  # frozen, and every field is part of the question
    # The angles ask nothing of θ, so two of them about one axis are the same question.
    if exercise.kind == "angles":
        return (exercise.kind, exercise.direction)
    return (exercise.kind, exercise.direction, exercise.angle)


def _drawer(kind: str) -> Callable[[random.Random], Exercise | BackwardsExercise]:
    """How a set draws one exercise of ``kind`` from its random series."""
    if kind in FORWARDS_KINDS:
        return lambda rng: new_exercise(kind, rng)
    # Imported here: app.core.backwards builds on this module's Blank and parse_number.
    from app.core.backwards import new_backwards_exercise

    return lambda rng: new_backwards_exercise(kind, rng)


def exercise_set(kind: str, count: int, seed: int) -> tuple[Exercise | BackwardsExercise, ...]:
    """``count`` exercises of ``kind``, the same for the same seed on every machine.

    Only :class:`random.Random` seeded with the integer draws them, through
    :func:`new_exercise` or :func:`app.core.backwards.new_backwards_exercise`,
    whose calls (``randint`` and ``choice``) give the same series on every
    platform and Python 3 version; nothing depends on the order
    of a set or a hash. An exercise already in the set is drawn again, a bounded
    number of times, so a short set does not ask one question twice.

    Parameters
    ----------
    kind : str
        One of :data:`KINDS`.
    count : int
        1 to :data:`SET_LIMIT`.
    seed : int

    Raises
    ------
    ValueError
        For an unknown kind, a count out of range or a seed that is not an integer.
    """
    if kind not in KINDS:
        raise ValueError(f"kind: expected one of {', '.join(KINDS)}, got {printable(repr(kind))}")
    if isinstance(count, bool) or not isinstance(count, int) or not 1 <= count <= SET_LIMIT:
        raise ValueError(f"count: expected a whole number 1 to {SET_LIMIT}, got {count!r}")
    if isinstance(seed, bool) or not isinstance(seed, int):
        raise ValueError(f"seed: expected an integer, got {printable(repr(seed))}")
    rng = random.Random(seed)
    draw = _drawer(kind)
    exercises: list[Exercise | BackwardsExercise] = []
    seen: set[object] = set()
    for _ in range(count):
        for _ in range(_FRESH_TRIES):
            exercise = draw(rng)
            if _same_question(exercise) not in seen:
                break
        seen.add(_same_question(exercise))
        exercises.append(exercise)
    return tuple(exercises)


_OPERATORS: dict[type, Callable[..., float]] = {
    ast.Add: operator.add,
    ast.Sub: operator.sub,
    ast.Mult: operator.mul,
    ast.Div: operator.truediv,
    ast.Pow: operator.pow,
    ast.USub: operator.neg,
    ast.UAdd: operator.pos,
}
_FUNCTIONS: dict[str, Callable[[float], float]] = {
    "sqrt": math.sqrt,
    "sin": math.sin,
    "cos": math.cos,
    "tan": math.tan,
}
#: The name ``°`` becomes: one degree in radians. Not a name a student would type.
_DEGREE = "__degree__"
_CONSTANTS = {"pi": math.pi, _DEGREE: math.pi / 180.0}
#: Typed symbols and what they mean in Python's arithmetic, after NFKC normalisation.
_SYMBOLS = {
    "−": "-",
    "–": "-",
    "×": "*",
    "·": "*",
    "⋅": "*",
    "÷": "/",
    "⁄": "/",
    "^": "**",
    "π": "pi",
}
#: Superscripts, replaced before NFKC would turn ``3²`` into ``32``.
_POWERS = {"²": "**2", "³": "**3"}
_VULGAR = re.compile("[\u00bc-\u00be\u2150-\u215e]")
_DECIMAL_COMMA = re.compile(r"(?<=\d),(?=\d)")

#: The longest answer read, in characters as typed: a formula for one entry is far shorter,
#: and the cap comes before any other work so that a pasted page is refused at once.
ANSWER_LIMIT = 100

#: What the fields say about what may be typed.
INPUT_HELP = (
    "sin, cos and tan take radians, as in cos(pi/6); write ° or deg for degrees, as in "
    "cos(30°) or cos(30deg). pi and π are both known."
)


def _number_end(text: str, start: int) -> int:
    """Where the number that starts at ``start`` ends (``start`` itself if none does).

    A number is digits with an optional point and more digits, or a point and digits.
    """
    end = start
    while end < len(text) and text[end].isdecimal():
        end += 1
    if end < len(text) and text[end] == "." and (end > start or _is_digit(text, end + 1)):
        end += 1
        while end < len(text) and text[end].isdecimal():
            end += 1
    return end


def _is_digit(text: str, index: int) -> bool:
    return index < len(text) and text[index].isdecimal()


def _after_spaces(text: str, index: int) -> int:
    while index < len(text) and text[index].isspace():
        index += 1
    return index


def _degree_sign_end(text: str, index: int) -> int:
    """Where a degree sign at ``index``, ``°`` or ``deg`` (not ``degree``), ends; else ``index``."""
    if text.startswith("°", index):
        return index + 1
    end = index + 3
    if text.startswith("deg", index) and not (end < len(text) and text[end].isalnum()):
        return end
    return index


def _degrees_and_roots(text: str) -> str:
    """``30°`` and ``30deg`` as ``(30*°)``, ``(…)°`` as ``(…)*°`` and ``√3`` as ``sqrt(3)``.

    One scan from left to right, each character looked at a bounded number
    of times: regular expressions for the same work backtracked over a long
    run of digits, in time that grew with its square.
    """
    pieces = []
    index = 0
    while index < len(text):
        character = text[index]
        end = _number_end(text, index)
        if end > index:
            degree = _after_spaces(text, end)
            sign_end = _degree_sign_end(text, degree)
            if sign_end > degree:
                pieces.append(f"({text[index:end]}*{_DEGREE})")
                index = sign_end
            else:
                pieces.append(text[index:end])
                index = end
            continue
        # Only ")" and "√" look past the spaces after them (a number does above), so a
        # run of spaces is looked over once ahead and once in passing.
        after = _after_spaces(text, index + 1) if character in ")√" else index + 1
        if character == ")" and _degree_sign_end(text, after) > after:
            pieces.append(f")*{_DEGREE}")
            index = _degree_sign_end(text, after)
        elif character == "√":
            if (pieces and pieces[-1][-1:].isdecimal()) or pieces[-1:] == [")"]:
                pieces.append("*")  # 2√3, as a teacher writes it, is 2·√3
            root_end = _number_end(text, after)
            degree = _after_spaces(text, root_end)
            if root_end > after and _degree_sign_end(text, degree) == degree:
                # √3 is sqrt(3); √30° is left to the number, as sqrt(30°).
                pieces.append(f"sqrt({text[after:root_end]})")
                index = root_end
            else:
                pieces.append("sqrt")
                index += 1
        else:
            pieces.append(character)
            index += 1
    return "".join(pieces)


def normalised(text: str, degrees: bool = False) -> str:
    """What a student typed, as the arithmetic the parser reads.

    Input from any keyboard is read: NFKC normalisation turns full-width
    digits and brackets (``１/２``, ``sqrt（3）``) into ASCII, ``½`` and ``⅓``
    become fractions, ``√3`` a square root, ``°`` a degree in radians, and one
    decimal comma between digits (``0,5``) a point.

    Parameters
    ----------
    text : str
        At most :data:`ANSWER_LIMIT` characters, which :func:`parse_number` checks first.
    degrees : bool
        Whether the answer itself is in degrees, so that a final ``°`` is its unit.
    """
    for superscript, power in _POWERS.items():
        text = text.replace(superscript, power)
    text = _VULGAR.sub(lambda match: f"({unicodedata.numeric(match.group())!r})", text)
    text = unicodedata.normalize("NFKC", text).strip()
    for symbol, meaning in _SYMBOLS.items():
        text = text.replace(symbol, meaning)
    if text.count(",") == 1:
        text = _DECIMAL_COMMA.sub(".", text)
    if degrees and text.endswith("°"):
        text = text[:-1].rstrip()
    elif degrees and text.endswith("deg"):
        text = text[:-3].rstrip()
    return _degrees_and_roots(text)


def parse_number(
    text: str, name: str, examples: str = "0.5, 1/2 or sqrt(3)/2", degrees: bool = False
) -> float:
    """Read a typed answer: a number or a small expression.

    ``0.5``, ``0,5``, ``−1/2``, ``½``, ``sqrt(3)/2``, ``√3/2``, ``1/√2``,
    ``cos(pi/3)`` (radians), ``cos(60°)`` and ``2/3 - 1/9`` are all accepted,
    as are their full-width forms; nothing else is evaluated.

    Parameters
    ----------
    text : str
    name : str
        The entry, for the message.
    examples : str
        What the message suggests.
    degrees : bool
        Whether the answer is an angle in degrees, which may end in ``°``.

    Raises
    ------
    ValueError
        Naming the entry and quoting at most 80 characters of what was typed.
    """
    typed = text.strip()
    if len(typed) > ANSWER_LIMIT:
        raise ValueError(
            f"{name}: expected a number of at most {ANSWER_LIMIT} characters, "
            f"got {len(typed)} characters"
        )
    cleaned = normalised(typed, degrees)
    if not cleaned:
        raise ValueError(f"{name}: expected a number, got nothing")
    expected = f"{name}: expected a number such as {examples}, got {printable(repr(typed))}"
    try:
        tree = ast.parse(cleaned, mode="eval")
        value = _evaluate(tree.body)
    except (SyntaxError, ValueError, TypeError, ZeroDivisionError, OverflowError):
        raise ValueError(expected) from None
    if not math.isfinite(value):
        raise ValueError(expected)
    return value


def _evaluate(node: ast.expr) -> float:
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
        if isinstance(node.value, bool):
            raise ValueError("not a number")
        return float(node.value)
    if isinstance(node, ast.Name) and node.id in _CONSTANTS:
        return _CONSTANTS[node.id]
    if isinstance(node, ast.UnaryOp) and type(node.op) in _OPERATORS:
        return _OPERATORS[type(node.op)](_evaluate(node.operand))
    if isinstance(node, ast.BinOp) and type(node.op) in _OPERATORS:
        left, right = _evaluate(node.left), _evaluate(node.right)
        if isinstance(node.op, ast.Pow) and abs(right) > 8:
            raise ValueError("power too large")
        return float(_OPERATORS[type(node.op)](left, right))
    if (
        isinstance(node, ast.Call)
        and isinstance(node.func, ast.Name)
        and node.func.id in _FUNCTIONS
        and len(node.args) == 1
        and not node.keywords
    ):
        return _FUNCTIONS[node.func.id](_evaluate(node.args[0]))
    raise ValueError("not a number")


def degrees_meant(text: str) -> tuple[float, str] | None:
    """What ``text`` is worth if each sine, cosine or tangent of a bare number meant degrees.

    ``cos(30)`` is the cosine of 30 radians; a student who typed it most often
    meant 30°.

    Returns
    -------
    value, first : (float, str) or None
        The value so read and the first such number as typed, such as ``"30"``;
        None when the text has no trigonometric function of a bare number, or
        is not an answer at all.
    """
    typed = text.strip()
    if len(typed) > ANSWER_LIMIT:
        return None
    try:
        tree = ast.parse(normalised(typed), mode="eval")
    except SyntaxError:
        return None
    bare = []
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Name)
            and node.func.id in ("sin", "cos", "tan")
            and len(node.args) == 1
            and _is_bare_number(node.args[0])
        ):
            bare.append(ast.unparse(node.args[0]))
            node.args = [ast.BinOp(node.args[0], ast.Mult(), ast.Name(_DEGREE, ast.Load()))]
    if not bare:
        return None
    try:
        value = _evaluate(tree.body)
    except (ValueError, TypeError, ZeroDivisionError, OverflowError):
        return None
    return (value, bare[0]) if math.isfinite(value) else None


def _is_bare_number(node: ast.expr) -> bool:
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        node = node.operand
    return (
        isinstance(node, ast.Constant)
        and isinstance(node.value, (int, float))
        and not isinstance(node.value, bool)
    )


@dataclass(frozen=True)
class Verdict:
    """The check of one typed entry.

    Attributes
    ----------
    name : str
        Such as ``"r23"`` or ``"α"``.
    correct : bool
    given : float or None
        The typed value, or None when it could not be read.
    message : str
        Empty when correct; otherwise what is wrong and where the entry comes from.
    """

    name: str
    correct: bool
    given: float | None
    message: str = ""


def _close(a: float, b: float, tolerance: float) -> bool:
    return abs(a - b) <= tolerance


#: A common slip: the value it gives, and what to say of it.
Slip = tuple[float, str]


def matrix_slips(exercise: Exercise) -> tuple[tuple[tuple[Slip, ...], ...], ...]:
    """For each entry of R, the values the common slips give, first the likelier.

    The sign of the sine term flipped (R's transpose, off the diagonal) and
    c not made unit length.

    Returns
    -------
    slips : 3 tuples of 3 tuples of Slip
        ``slips[i][j]`` for r(i+1)(j+1).
    """
    raw = np.array(exercise.direction, dtype=np.float64)
    terms = fr.closed_form_terms(exercise.unit, exercise.angle, degrees=True)
    # R built from the direction as typed, without making it unit.
    unnormalised = formula_3_with(raw, exercise.angle)
    not_unit = f"It looks as if c was not made unit length: |c| = {np.linalg.norm(raw):g}."
    rows = []
    for i in range(3):
        row = []
        for j in range(3):
            rank_one, rest = terms[i, j]
            slips: list[Slip] = []
            if i != j:
                # R's transpose differs from R just in the sign of the sine terms.
                flipped = f"The sign of the sin θ term is flipped: that is r{j + 1}{i + 1}'s value."
                slips.append((float(rank_one - rest), flipped))
            slips.append((float(unnormalised[i, j]), not_unit))
            row.append(tuple(slips))
        rows.append(tuple(row))
    return tuple(rows)


def check_matrix(exercise: Exercise, texts: Sequence[Sequence[str]]) -> tuple[Verdict, ...]:
    """Check the nine typed entries of R, row by row.

    Parameters
    ----------
    exercise : Exercise
    texts : 3 sequences of 3 str
        What was typed, ``texts[i][j]`` for r(i+1)(j+1).

    Returns
    -------
    verdicts : tuple of 9 Verdict
    """
    answer = exercise.rotation
    slips = matrix_slips(exercise)
    verdicts = []
    for i in range(3):
        for j in range(3):
            name = f"r{i + 1}{j + 1}"
            try:
                given = parse_number(texts[i][j], name)
            except ValueError as error:
                verdicts.append(Verdict(name, False, None, str(error)))
                continue
            if _close(given, answer[i, j], ENTRY_TOLERANCE):
                verdicts.append(Verdict(name, True, given))
                continue
            hint = ""
            meant = degrees_meant(texts[i][j])
            if meant is not None and _close(meant[0], answer[i, j], ENTRY_TOLERANCE):
                number = meant[1]
                hint = (
                    f" Did you mean {number}°? sin, cos and tan read {number} as radians; "
                    f"type {number}° or {number}deg."
                )
            else:
                hint = next(
                    (
                        f" {words}"
                        for value, words in slips[i][j]
                        if _close(given, value, ENTRY_TOLERANCE)
                    ),
                    "",
                )
            verdicts.append(
                Verdict(
                    name,
                    False,
                    given,
                    f"{name} is not right: it comes from {formula_3_entry(i, j)}.{hint}",
                )
            )
    return tuple(verdicts)


def _angle_close(a: float, b: float) -> bool:
    return abs(math.remainder(a - b, 360.0)) <= ANGLE_TOLERANCE


def angle_slips(exercise: Exercise) -> tuple[tuple[str, float, str, tuple[Slip, ...]], ...]:
    """α and β: for each its name, its value, the formula it comes from and its common slips.

    Returns
    -------
    angles : 2 tuples (name, degrees, formula, slips)
    """
    alpha, beta = exercise.alignment_angles
    c1, c2, c3 = exercise.unit
    steps = fr.decompose(fr.Axis((0, 0, 0), exercise.direction), 0.0).steps
    return (
        (
            "α",
            alpha,
            steps[1].formula,
            ((-alpha, "The sign is flipped."), (90.0 - alpha, "That is atan(c3 / c2).")),
        ),
        (
            "β",
            beta,
            steps[2].formula,
            (
                (-beta, "The sign is flipped: β turns +Z's way, so sin β = −c1."),
                (
                    math.degrees(math.atan2(-c1, math.hypot(c2, c3))),
                    "After step 2 the axis has z = sgn(c3)·√(c2² + c3²); mind the sign of c3.",
                ),
            ),
        ),
    )


def check_angles(exercise: Exercise, alpha_text: str, beta_text: str) -> tuple[Verdict, Verdict]:
    """Check typed α and β, in degrees, against the composite's (§2).

    Returns
    -------
    verdicts : tuple of 2 Verdict
        For α, then β.
    """
    results = []
    for (name, answer, formula, slips), text in zip(
        angle_slips(exercise), (alpha_text, beta_text), strict=True
    ):
        try:
            given = parse_number(text, name, "45, −30 or 35.26 (degrees)", degrees=True)
        except ValueError as error:
            results.append(Verdict(name, False, None, str(error)))
            continue
        if _angle_close(given, answer):
            results.append(Verdict(name, True, given))
            continue
        hint = next((f" {words}" for value, words in slips if _angle_close(given, value)), "")
        results.append(
            Verdict(name, False, given, f"{name} is not right: it comes from {formula}.{hint}")
        )
    return results[0], results[1]


@dataclass
class Score:
    """The session's tally.

    Attributes
    ----------
    exercises : int
        Exercises answered at least once.
    solved : int
        Exercises answered right, at any try.
    first_try : int
        Exercises answered right at the first check.
    """

    exercises: int = 0
    solved: int = 0
    first_try: int = 0

    def text(self) -> str:
        """The score in words."""
        if not self.exercises:
            return "Score: no exercise answered yet."
        return (
            f"Score: {self.solved} of {self.exercises} solved, {self.first_try} at the first check."
        )


class PracticeSession:
    """A series of exercises and the score over them.

    Parameters
    ----------
    seed : int, optional
        For a repeatable series.
    """

    def __init__(self, seed: int | None = None) -> None:
        self.rng = random.Random(seed)
        self.score = Score()
        self.exercise: Exercise | None = None
        self._checks = 0
        # Solved or given up: later checks no longer count.
        self._closed = False

    def new(self, kind: str, from_presets: bool = False) -> Exercise:
        """Start the next exercise."""
        return self.start(new_exercise(kind, self.rng, from_presets))

    def start(self, exercise: Exercise) -> Exercise:
        """Make ``exercise`` the current one, such as one a teacher chose."""
        self.exercise = exercise
        self._checks = 0
        self._closed = False
        return exercise

    def submit(self, verdicts: Sequence[Verdict]) -> bool:
        """Count one check of the current exercise; return whether every entry is right."""
        right = all(verdict.correct for verdict in verdicts)
        if self._closed:
            return right
        if self._checks == 0:
            self.score.exercises += 1
        self._checks += 1
        if right:
            self._closed = True
            self.score.solved += 1
            if self._checks == 1:
                self.score.first_try += 1
        return right

    def give_up(self) -> None:
        """Count the current exercise as answered and not solved; later checks do not count."""
        if self._closed:
            return
        if self._checks == 0:
            self.score.exercises += 1
        self._checks += 1
        self._closed = True
