"""Practice: an axis and an angle to work out by hand, and a check of the answer. No Qt.

The student types the entries of R, or the composite's α and β. Each answer
is checked within a tolerance; a wrong entry is told which term of formula (3)
it comes from, and, when the mistake is a common one (the sign of the sine
term, a row for a column, c not made unit), what went wrong.
"""

from __future__ import annotations

import math
import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

import freerot as fr

# Those named "as" themselves are also read from here, by the window, scripts and tests.
from app.core.answers import ANSWER_LIMIT as ANSWER_LIMIT
from app.core.answers import INPUT_HELP as INPUT_HELP
from app.core.answers import Blank, Slip, degrees_meant, parse_number
from app.core.answers import normalised as normalised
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
