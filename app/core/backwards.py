"""The paper run backwards: where a point lands, the turn from two poses, the wrong step. No Qt.

Three practice kinds beside ``matrix`` and ``angles``, about axes off the origin
as well as through it:

- ``"land"``: a marked point p and the axis are given; the student says where
  M·p is, judged by distance within :data:`LAND_TOLERANCE`;
- ``"turn"``: the start and the end pose are shown; the student sets u, c and
  θ, judged by the pose, so that −c with −θ, any u on the same line and
  θ + 360° all count as right;
- ``"step"``: §2's seven step matrices with one of them changed; the student
  names the step.

A wrong answer that is what a gallery mistake (:mod:`app.core.mistakes`) gives
is told which one, so that its ghost can be shown at once.
"""

from __future__ import annotations

import math
import numbers
import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

import freerot as fr
from app.core import mistakes
from app.core.answers import Blank, parse_number
from app.core.formatting import TRUE_MINUS, number, shortest
from app.core.safe_read import printable

FloatArray = NDArray[np.float64]

#: The kinds this module poses; ``practice.KINDS`` lists them after ``matrix`` and ``angles``.
BACKWARDS_KINDS: tuple[str, ...] = ("land", "turn", "step")
#: The kinds whose answers are numbers a sheet or a learning system can take.
TYPED_KINDS: tuple[str, ...] = ("land", "step")
#: The angles exercises turn by, as practice's own: each a whole number of 15°.
ANGLES = (30.0, 45.0, 60.0, 90.0, 120.0, 135.0, 150.0, 180.0, -30.0, -60.0, -90.0)
#: How far, in the scene's units, a landing may be from M·p and still be right.
LAND_TOLERANCE = 0.01
#: What a landing's message suggests typing, for a coordinate that is not a number.
LAND_EXAMPLES = "1.5, -0.707 or sqrt(2)/2"
#: The decimals an answer key gives a landing's coordinates to: far inside the tolerance.
LAND_DECIMALS = 3
#: How close two poses' matrices must be, entry by entry: the rotation part as it is, the
#: translation column relative to the size of the scene (the larger of 1 and |u|).
TURN_TOLERANCE = 1e-3
#: How many steps §2's composite has.
STEP_COUNT = 7
#: A changed step differs from the right one by at least this much in some entry, so that
#: it can be told from it at the two decimals a matrix is read to.
_VISIBLE_CHANGE = 0.05

#: The points a "land" exercise marks when none is given: on the default model's outline
#: (the nose, the tail and the wing tips lie near ±X and ±Y, one unit from its centre).
MARKED_POINTS: tuple[tuple[float, float, float], ...] = (
    (1.0, 0.0, 0.0),
    (-1.0, 0.0, 0.0),
    (0.0, 1.0, 0.0),
    (0.0, -1.0, 0.0),
)

#: Each step of §2 as the paper writes it, from the first applied to the last.
STEP_NAMES: tuple[str, ...] = ("T(−u)", "Rx(α)", "Ry(β)", "Rz(θ)", "Ry(−β)", "Rx(−α)", "T(u)")

#: The changes a "step" exercise makes to one step: what it is, and the steps it can change.
_CHANGES: dict[str, tuple[str, tuple[int, ...]]] = {
    "translation-sign": ("T in place of T⁻¹ (or the reverse): the sign of u flipped", (1, 7)),
    "angle-sign": ("its angle's sign flipped", (2, 4, 6)),
    "sine-sign": ("the sign of its sine terms flipped, the classic slip in R_y", (3, 5)),
    "order": (
        "its neighbour's matrix in its place: Rx and Ry taken in the wrong order",
        (2, 3, 5, 6),
    ),
    "degrees": ("θ in degrees read as radians", (4,)),
}
#: For "order": the step whose matrix stands in each step's place.
_NEIGHBOUR = {2: 3, 3: 2, 5: 6, 6: 5}


def step_changes() -> dict[str, str]:
    """The changes a "step" exercise can make to one step, by key, each in words.

    Returns
    -------
    changes : dict of str to str
        Such as ``"sine-sign"``: ``"the sign of its sine terms flipped, …"``.
    """
    return {key: words for key, (words, _) in _CHANGES.items()}


def _vector_text(vector: Sequence[float]) -> str:
    """A vector as a statement gives it: ``(1, -2, 0.5)``, read back as typed."""
    return "(" + ", ".join(shortest(float(v), minus="-") for v in vector) + ")"


def _shown(vector: Sequence[float], decimals: int = 3) -> str:
    """A vector as a message shows it: a true minus, at most ``decimals`` decimals."""
    return "(" + ", ".join(_short(float(v), decimals) for v in vector) + ")"


def _short(value: float, decimals: int = 3) -> str:
    text = number(value, decimals, minus=TRUE_MINUS)
    return text.rstrip("0").rstrip(".") if "." in text else text


@dataclass(frozen=True)
class BackwardsExercise:
    """An exercise run backwards: about the axis through ``point`` along ``direction``.

    Attributes
    ----------
    kind : str
        ``"land"``, ``"turn"`` or ``"step"``.
    point : tuple of 3 int
        u, a point on the axis: off the origin in most exercises.
    direction : tuple of 3 int
        c as given to the student, not unit.
    angle : float
        θ in degrees.
    marked : tuple of 3 float
        For ``"land"``: the point p to follow, in world coordinates at rest.
    wrong_step : int
        For ``"step"``: 1 to 7, the step whose matrix is changed.
    wrong_change : str
        For ``"step"``: the key of the change made to it (:func:`step_changes`).
    """

    kind: str
    point: tuple[int, int, int]
    direction: tuple[int, int, int]
    angle: float
    marked: tuple[float, float, float] = (1.0, 0.0, 0.0)
    wrong_step: int = 0
    wrong_change: str = ""

    @property
    def turn(self) -> mistakes.Turn:
        """The exercise's turn, as the gallery of mistakes takes it."""
        return mistakes.Turn(self.point, self.direction, self.angle)

    def transform(self) -> FloatArray:
        """M = T(u)·Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)·T(−u), shape (4, 4)."""
        return self.turn.matrix

    def landing(self) -> FloatArray:
        """M·p, where the marked point lands: the answer for ``"land"``, shape (3,)."""
        point = np.append(np.asarray(self.marked, dtype=np.float64), 1.0)
        landed: FloatArray = (self.transform() @ point)[:3]
        return landed

    def right_factors(self) -> tuple[FloatArray, ...]:
        """§2's seven step matrices for this turn, from step 1 to step 7, none changed."""
        decomposition = fr.decompose(self.turn.axis, self.angle, degrees=True)
        return tuple(step.matrix for step in decomposition.steps)

    def factors(self) -> tuple[FloatArray, ...]:
        """The seven (4, 4) step matrices as shown: for ``"step"``, one of them changed."""
        right = self.right_factors()
        if self.kind != "step":
            return right
        changed = list(right)
        changed[self.wrong_step - 1] = _changed_factor(self, right)
        return tuple(changed)

    def statement(self) -> str:
        """The exercise in words (English; the window translates its own)."""
        axis = (
            f"the axis through u = {_vector_text(self.point)} along c = "
            f"{_vector_text(self.direction)}"
        )
        if self.kind == "land":
            return (
                f"Turn by θ = {self.angle:g}° about {axis}. Where does the marked point "
                f"p = {_vector_text(self.marked)} land? Give x, y and z of M·p to "
                f"{LAND_DECIMALS} decimals: a point within {LAND_TOLERANCE:g} of it is right."
            )
        if self.kind == "turn":
            return (
                "The start pose and the end pose are shown. Find the turn that takes the model "
                "from one to the other: set u, c and θ. Any u on the axis, −c with −θ, and "
                "θ + 360° count as right."
            )
        return (
            f"The turn by θ = {self.angle:g}° about {axis} is the product of seven steps, "
            "M = T(u)·Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)·T(−u), applied from step 1, T(−u), "
            "to step 7, T(u). One step's matrix below is wrong. Which step is it (1 to 7)?"
        )

    def blanks(self) -> tuple[tuple[Blank, ...], ...]:
        """The numbers the exercise asks for, as :meth:`app.core.practice.Exercise.blanks`.

        ``"land"``: one row, x, y and z of M·p; ``"step"``: one blank, the step's
        number, with tolerance 0.

        Raises
        ------
        ValueError
            For ``"turn"``, whose answer is set with the window's controls, not typed.
        """
        if self.kind == "step":
            return ((Blank("step", float(self.wrong_step), 0.0, 0, source=_STEP_SOURCE),),)
        if self.kind != "land":
            raise ValueError(
                f"{self.kind}: expected a kind that can be typed "
                f"({', '.join(TYPED_KINDS)}), got {self.kind}"
            )
        landing = self.landing()
        slips = landing_slips(self)
        return (
            tuple(
                Blank(
                    name,
                    float(landing[index]),
                    LAND_TOLERANCE,
                    LAND_DECIMALS,
                    source="M·p = R·(p − u) + u",
                    slips=tuple((float(where[index]), words) for where, words in slips),
                )
                for index, name in enumerate("xyz")
            ),
        )


_STEP_SOURCE = "M = T(u)·Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)·T(−u), one factor checked at a time"


def _changed_factor(exercise: BackwardsExercise, right: Sequence[FloatArray]) -> FloatArray:
    """The matrix shown for the exercise's wrong step, in place of ``right[step − 1]``."""
    step, key = exercise.wrong_step, exercise.wrong_change
    if key not in _CHANGES or step not in _CHANGES[key][1]:
        fitting = ", ".join(k for k, (_, steps) in _CHANGES.items() if step in steps)
        raise ValueError(
            f"wrong_change: expected one of {fitting or 'none'} for step {step}, "
            f"got {printable(repr(key))}"
        )
    original = right[step - 1]
    if key == "translation-sign":
        flipped: FloatArray = original.copy()
        flipped[:3, 3] = -flipped[:3, 3]
        return flipped
    if key in ("angle-sign", "sine-sign"):
        # An elementary rotation with its sines flipped is its transpose: the turn by −angle.
        transposed: FloatArray = original.T.copy()
        return transposed
    if key == "order":
        neighbour: FloatArray = right[_NEIGHBOUR[step] - 1].copy()
        return neighbour
    radians_read = np.eye(4)
    radians_read[:3, :3] = fr.rot_z(exercise.angle)
    return radians_read


def _nonzero_triple(rng: random.Random) -> tuple[int, int, int]:
    while True:
        x, y, z = (rng.randint(-2, 2) for _ in range(3))
        if x or y or z:
            return x, y, z


def _draw_turn(rng: random.Random) -> tuple[tuple[int, int, int], tuple[int, int, int], float]:
    """u, c and θ: a fifth of the axes through the origin, the rest off it."""
    direction = _nonzero_triple(rng)
    if rng.randint(1, 5) == 1:
        point = (0, 0, 0)
    else:
        while True:
            point = _nonzero_triple(rng)
            # Off the origin means the line misses it: u not along c.
            if np.any(np.cross(point, direction)):
                break
    return point, direction, rng.choice(ANGLES)


def _checked_marked(marked: Sequence[float]) -> tuple[float, float, float]:
    try:
        values = tuple(float(v) for v in marked)
    except (TypeError, ValueError):
        values = ()
    if len(values) != 3 or not all(math.isfinite(v) for v in values):
        raise ValueError(
            f"marked: expected three finite numbers, got {printable(repr(marked), 80)}"
        )
    return values[0], values[1], values[2]


def _off_axis(marked: Sequence[float], point: Sequence[int], direction: Sequence[int]) -> bool:
    return bool(np.linalg.norm(np.cross(np.subtract(marked, point), direction)) > 1e-9)


def new_backwards_exercise(
    kind: str, rng: random.Random, marked: Sequence[float] | None = None
) -> BackwardsExercise:
    """A new exercise of ``kind``, drawn with ``rng``: small integer u and c, friendly angles.

    Only ``randint`` and ``choice`` draw, so a seeded ``rng`` gives the same
    exercises on every platform and Python 3 version.

    Parameters
    ----------
    kind : {"land", "turn", "step"}
    rng : random.Random
    marked : sequence of 3 float, optional
        For ``"land"``: the point to follow, such as a vertex of the model; by
        default one of :data:`MARKED_POINTS` off the axis.

    Raises
    ------
    ValueError
        For an unknown kind, or a marked point that is not three finite numbers.
    """
    if kind not in BACKWARDS_KINDS:
        raise ValueError(
            f"kind: expected one of {', '.join(BACKWARDS_KINDS)}, got {printable(repr(kind))}"
        )
    chosen = None if marked is None else _checked_marked(marked)
    while True:
        point, direction, angle = _draw_turn(rng)
        if kind == "turn":
            return BackwardsExercise(kind, point, direction, angle)
        if kind == "land":
            if chosen is not None:
                return BackwardsExercise(kind, point, direction, angle, chosen)
            candidates = [p for p in MARKED_POINTS if _off_axis(p, point, direction)]
            return BackwardsExercise(kind, point, direction, angle, rng.choice(candidates))
        exercise = _draw_step(rng, point, direction, angle)
        if exercise is not None:
            return exercise


def _draw_step(
    rng: random.Random, point: tuple[int, int, int], direction: tuple[int, int, int], angle: float
) -> BackwardsExercise | None:
    """A "step" exercise about this axis, or None when the change drawn would not show."""
    step = rng.randint(1, STEP_COUNT)
    keys = sorted(key for key, (_, steps) in _CHANGES.items() if step in steps)
    exercise = BackwardsExercise(
        "step", point, direction, angle, (1.0, 0.0, 0.0), step, rng.choice(keys)
    )
    right = exercise.right_factors()
    changed = exercise.factors()[step - 1]
    if np.max(np.abs(changed - right[step - 1])) < _VISIBLE_CHANGE:
        return None
    return exercise


@dataclass(frozen=True)
class Judgement:
    """The check of an answer to a backwards exercise.

    Attributes
    ----------
    correct : bool
    message : str
        Empty when correct; otherwise what is wrong, in one or two sentences.
    mistake : str or None
        The name of the gallery mistake (:mod:`app.core.mistakes`) the answer matches, if any.
    distance : float or None
        For ``"land"``: how far the answer is from M·p.
    """

    correct: bool
    message: str
    mistake: str | None = None
    distance: float | None = None


def _one_turn_mistakes() -> tuple[str, ...]:
    return tuple(m.name for m in mistakes.MISTAKES if not m.second_turn)


def landing_slips(exercise: BackwardsExercise) -> tuple[tuple[FloatArray, str], ...]:
    """Where each gallery mistake sends p, with what to say of it, where it is not M·p.

    A mistake whose landing is within twice the tolerance of M·p, or of an
    earlier mistake's, is left out: an answer there could not be told apart.

    Returns
    -------
    slips : tuple of (ndarray shape (3,), str)
    """
    return tuple((where, _mistake_words(name)) for name, where in mistake_landings(exercise))


def mistake_landings(exercise: BackwardsExercise) -> list[tuple[str, FloatArray]]:
    """Each gallery mistake's name and where it sends p, as :func:`landing_slips` keeps them.

    The web page is given these, so that it names a mistake's landing as
    :func:`check_landing_point` does without working out the mistakes again.
    """
    point = np.append(np.asarray(exercise.marked, dtype=np.float64), 1.0)
    taken = [exercise.landing()]
    found = []
    for name in _one_turn_mistakes():
        where = (mistakes.wrong_matrix(name, exercise.turn) @ point)[:3]
        if all(np.linalg.norm(where - other) > 2 * LAND_TOLERANCE for other in taken):
            found.append((name, where))
            taken.append(where)
    return found


def _mistake_words(name: str) -> str:
    chosen = mistakes.mistake(name)
    first = chosen.explanation.split(". ")[0].rstrip(".")
    return f"That is where p lands with a common mistake, {chosen.title}. {first}."


def check_landing(exercise: BackwardsExercise, texts: Sequence[str]) -> Judgement:
    """Check three typed coordinates of where p lands, read as the practice's answers are.

    Parameters
    ----------
    exercise : BackwardsExercise
    texts : sequence of 3 str
        x, y and z as typed.

    Returns
    -------
    judgement : Judgement
        Never raises: text that is not a number is told so, naming the coordinate.
    """
    if len(texts) != 3:
        return Judgement(False, f"p: expected three coordinates x, y and z, got {len(texts)}")
    values = []
    for name, text in zip("xyz", texts, strict=True):
        if not isinstance(text, str):
            return Judgement(False, f"{name}: expected a number, got {printable(repr(text))}")
        try:
            values.append(parse_number(text, name, LAND_EXAMPLES))
        except ValueError as error:
            return Judgement(False, str(error))
    return check_landing_point(exercise, values)


def check_landing_point(exercise: BackwardsExercise, point: Sequence[float]) -> Judgement:
    """Check where the student put p (a dragged marker, or typed coordinates), by distance.

    Returns
    -------
    judgement : Judgement
        Right within :data:`LAND_TOLERANCE` of M·p; a point where a gallery
        mistake sends p is told that mistake's name and why it is wrong.
    """
    try:
        given = np.array([float(v) for v in point], dtype=np.float64)
    except (TypeError, ValueError):
        given = np.array([])
    if given.shape != (3,) or not np.all(np.isfinite(given)):
        return Judgement(
            False, f"p: expected three finite coordinates, got {printable(repr(point), 80)}"
        )
    distance = float(np.linalg.norm(given - exercise.landing()))
    if distance <= LAND_TOLERANCE:
        return Judgement(True, "", distance=distance)
    told = (
        f"p does not land there: your point is {_short(distance)} from where it lands, and "
        f"within {LAND_TOLERANCE:g} counts."
    )
    for name, where in mistake_landings(exercise):
        if np.linalg.norm(given - where) <= LAND_TOLERANCE:
            return Judgement(False, f"{told} {_mistake_words(name)}", name, distance)
    return Judgement(False, told, distance=distance)


def _pose(point: object, direction: object, degrees: float) -> FloatArray:
    return fr.transform_about_axis(fr.Axis(point, direction), degrees, degrees=True)


def _read_turn(
    point: Sequence[float], direction: Sequence[float], degrees: float
) -> tuple[FloatArray, str]:
    """The student's pose, or an empty array and what is wrong with the input."""
    values = {}
    for name, given in (("u", point), ("c", direction)):
        try:
            vector = np.array([float(v) for v in given], dtype=np.float64)
        except (TypeError, ValueError):
            vector = np.array([])
        if vector.shape != (3,) or not np.all(np.isfinite(vector)):
            return np.array(
                []
            ), f"{name}: expected three finite numbers, got {printable(repr(given), 80)}"
        values[name] = vector
    if not np.any(values["c"]):
        return np.array([]), "c: expected a direction, got (0, 0, 0)"
    try:
        angle = float(degrees)
    except (TypeError, ValueError):
        angle = math.nan
    if not math.isfinite(angle):
        return np.array(
            []
        ), f"θ: expected a finite angle in degrees, got {printable(repr(degrees), 80)}"
    return _pose(values["u"], values["c"], angle), ""


def _poses_close(a: FloatArray, b: FloatArray, scale: float) -> bool:
    return bool(
        np.max(np.abs(a[:3, :3] - b[:3, :3])) <= TURN_TOLERANCE
        and np.max(np.abs(a[:3, 3] - b[:3, 3])) <= TURN_TOLERANCE * scale
    )


def check_turn(
    exercise: BackwardsExercise,
    point: Sequence[float],
    direction: Sequence[float],
    degrees: float,
) -> Judgement:
    """Check the student's u, c and θ by the pose they give.

    The pose is M's rotation and translation: −c with −θ, another u on the
    same line and θ + 360° give the same pose, so they are right.

    Returns
    -------
    judgement : Judgement
        Wrong answers are told, in this order: about the origin instead of
        about the axis (the gallery's ``origin``), about another line parallel
        to the axis, the inverse turn (``inverse``), else how far off the
        angle and the direction are.
    """
    pose, problem = _read_turn(point, direction, degrees)
    if problem:
        return Judgement(False, problem)
    target = exercise.transform()
    scale = max(1.0, float(np.linalg.norm(exercise.point)), float(np.linalg.norm(point)))
    if _poses_close(pose, target, scale):
        return Judgement(True, "")
    if np.max(np.abs(pose[:3, :3] - target[:3, :3])) <= TURN_TOLERANCE:
        return _another_line(exercise, point, direction)
    if _poses_close(pose, mistakes.wrong_matrix("inverse", exercise.turn), scale):
        inverse = mistakes.mistake("inverse")
        return Judgement(
            False,
            f"You turned the other way round the axis: {inverse.title}. Flip the sign of θ, "
            "or of c.",
            "inverse",
        )
    return Judgement(False, _how_far_off(pose, target))


def _another_line(
    exercise: BackwardsExercise, point: Sequence[float], direction: Sequence[float]
) -> Judgement:
    """The right rotation about the wrong line: through the origin, or another parallel one."""
    unit = np.asarray(direction, dtype=np.float64) / np.linalg.norm(direction)
    through_origin = np.linalg.norm(np.cross(np.asarray(point, dtype=np.float64), unit))
    if through_origin <= TURN_TOLERANCE:
        return Judgement(
            False,
            "You turned about the origin, not about the axis through u = "
            f"{_shown(exercise.point)}: the attitude is right, the position is not.",
            "origin",
        )
    return Judgement(
        False,
        "You turned about another line: the axis is parallel to yours but passes through "
        f"u = {_shown(exercise.point)}.",
    )


def _canonical(rotation: FloatArray) -> tuple[FloatArray, float]:
    axis, angle = fr.axis_angle_from_matrix(rotation)
    return np.asarray(axis, dtype=np.float64), math.degrees(float(angle))


def _how_far_off(pose: FloatArray, target: FloatArray) -> str:
    mine, my_angle = _canonical(pose[:3, :3])
    wanted, angle = _canonical(target[:3, :3])
    cosine = float(np.clip(mine @ wanted, -1.0, 1.0))
    if abs(angle - 180.0) < 1e-6 or abs(my_angle - 180.0) < 1e-6:
        cosine = abs(cosine)  # a half turn about c is one about −c
    off_direction = math.degrees(math.acos(cosine))
    if my_angle < 1e-6:
        return "That is no turn at all: θ is 0 (or a whole number of turns). Set θ too."
    return (
        "That does not reach the end pose: your angle is "
        f"{_short(abs(my_angle - angle), 1)}° off and your direction "
        f"{_short(off_direction, 1)}° off."
    )


def _step_words(exercise: BackwardsExercise, step: int) -> str:
    """What step ``step`` really is, with its number: "Rz(θ) with θ = 90°"."""
    angles = fr.composite_angles(exercise.turn.axis.direction)
    alpha, beta = math.degrees(angles.alpha), math.degrees(angles.beta)
    u = exercise.point
    words: dict[int, Callable[[], str]] = {
        1: lambda: f"T(−u), the translation by −u = {_shown([-v for v in u])}",
        2: lambda: f"Rx(α) with α = {_short(alpha, 2)}°",
        3: lambda: f"Ry(β) with β = {_short(beta, 2)}°",
        4: lambda: f"Rz(θ) with θ = {exercise.angle:g}°",
        5: lambda: f"Ry(−β) with β = {_short(beta, 2)}°",
        6: lambda: f"Rx(−α) with α = {_short(alpha, 2)}°",
        7: lambda: f"T(u), the translation by u = {_shown(u)}",
    }
    return words[step]()


def check_step(exercise: BackwardsExercise, step: int | str) -> Judgement:
    """Check the step the student names as the changed one.

    Parameters
    ----------
    exercise : BackwardsExercise
    step : int or str
        1 to 7, or its text as typed.

    Returns
    -------
    judgement : Judgement
        A wrong step is told what it really is ("step 3 is right: it is Ry(β) with β = …").
    """
    number_given = _step_number(step)
    if number_given is None:
        return Judgement(
            False,
            f"step: expected a whole number 1 to {STEP_COUNT}, got {printable(repr(step), 80)}",
        )
    if number_given == exercise.wrong_step:
        return Judgement(True, "")
    return Judgement(
        False, f"Step {number_given} is right: it is {_step_words(exercise, number_given)}."
    )


def _step_number(step: object) -> int | None:
    if isinstance(step, bool):
        return None
    if isinstance(step, numbers.Integral):
        value = int(step)
    elif isinstance(step, str) and len(step) <= 20 and step.strip().isdecimal():
        value = int(step.strip())
    else:
        return None
    return value if 1 <= value <= STEP_COUNT else None
