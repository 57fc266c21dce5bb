"""Beyond the paper: the wrong matrices students write, each beside the right one. No Qt.

Every mistake is built from the lesson's own u, c and θ out of the paper's
factors, so that the scene can draw where it puts the model and the panels
can mark the entries it gets wrong. The right matrix of §2 is

    M = T(u) · Rx(−α) · Ry(−β) · Rz(θ) · Ry(β) · Rx(α) · T(−u)

with T(v) the translation by v, and α, β the composite's alignment angles
(:func:`freerot.composite_angles`).
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

import freerot as fr

FloatArray = NDArray[np.float64]


class LessonLike(Protocol):
    """What this module reads of an :class:`app.core.lesson.Lesson`, which imports it."""

    @property
    def point(self) -> tuple[float, float, float]: ...

    @property
    def direction(self) -> tuple[float, float, float]: ...

    @property
    def angle(self) -> float: ...

    @property
    def mistake(self) -> str | None: ...


#: Entries closer than this, relative to the larger matrix's largest entry, count as equal:
#: rounding in a 4x4 product of unit rotations and a translation stays far below it.
RELATIVE_TOLERANCE = 1e-9


@dataclass(frozen=True)
class Mistake:
    """A common mistake in writing the rotation about an axis.

    Attributes
    ----------
    name : str
        A stable identifier, such as ``"origin"``; the lesson file and
        ``--mistake`` use it.
    title : str
        A few words on what was done wrong.
    formula : str
        The wrong product in the paper's factors, in plain text.
    explanation : str
        One or two sentences: why it is wrong, and how to see it in the picture.
    same_when : str
        When it happens to give the right matrix after all.
    second_turn : bool
        Whether it needs a second turn (the two-turns view) besides the lesson's.
    """

    name: str
    title: str
    formula: str
    explanation: str
    same_when: str
    second_turn: bool = False


@dataclass(frozen=True)
class Turn:
    """A turn by ``degrees`` about the line through ``point`` along ``direction``.

    Attributes
    ----------
    point : array-like, shape (3,)
        u.
    direction : array-like, shape (3,)
        c as typed: nonzero, not necessarily unit.
    degrees : float
        θ in degrees.
    """

    point: Any
    direction: Any
    degrees: float

    @property
    def axis(self) -> fr.Axis:
        """The turn's axis, with c scaled to unit length."""
        return fr.Axis(self.point, self.direction)

    @property
    def matrix(self) -> FloatArray:
        """The right 4x4 matrix of the turn."""
        return fr.transform_about_axis(self.axis, self.degrees, degrees=True)


@dataclass(frozen=True)
class MistakeReading:
    """One mistake for one turn: its wrong matrix, the right one and where they differ.

    Attributes
    ----------
    mistake : Mistake
    wrong : ndarray, shape (4, 4)
        The matrix the mistake gives.
    right : ndarray, shape (4, 4)
        The matrix it should have been: the lesson's M, or for two turns M₂·M₁.
    differing : tuple of (int, int)
        The zero-based (row, column) of the entries that differ beyond
        :data:`RELATIVE_TOLERANCE`.
    """

    mistake: Mistake
    wrong: FloatArray
    right: FloatArray
    differing: tuple[tuple[int, int], ...]

    @property
    def same_as_right(self) -> bool:
        """Whether, for this axis and angle, the mistake gives the right matrix."""
        return not self.differing


MISTAKES: tuple[Mistake, ...] = (
    Mistake(
        name="origin",
        title="rotating about the origin instead of about the axis through u",
        formula="W = Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)   (T(u) and T(−u) left out)",
        explanation=(
            "Without T(−u) first and T(u) last the model turns about the parallel line through "
            "the origin. In the picture the ghost has the right attitude but stands shifted "
            "sideways, off the orbit circle around the drawn axis."
        ),
        same_when="u lies on the line through the origin along c (u is 0 or parallel to c).",
    ),
    Mistake(
        name="swapped-translations",
        title="T and T⁻¹ swapped",
        formula="W = T(−u)·Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)·T(u)",
        explanation=(
            "Moving by +u first carries the axis to 2u instead of to the origin, so the turn is "
            "about the parallel line through −u. The ghost has the right attitude but is shifted "
            "twice as far as in the origin mistake, to the other side of the origin."
        ),
        same_when="u lies on the line through the origin along c (u is 0 or parallel to c).",
    ),
    Mistake(
        name="inverse",
        title="the inverse rotation (Rᵀ, or θ's sign flipped)",
        formula="W = T(u)·Rx(−α)·Ry(−β)·Rz(−θ)·Ry(β)·Rx(α)·T(−u) = M⁻¹",
        explanation=(
            "Rz(−θ), or R transposed, turns the other way round the same axis: by the left-hand "
            "rule instead of the right-hand rule. The ghost lies on the orbit circle, as far "
            "from the start as the model but on the other side."
        ),
        same_when="θ is 0° or a half turn (±180°), where a turn and its inverse agree.",
    ),
    Mistake(
        name="ry-sign",
        title="the sine signs in R_y flipped",
        formula="W = T(u)·Rx(−α)·Ry(β)·Rz(θ)·Ry(−β)·Rx(α)·T(−u)   (Ry written as Ry(−β))",
        explanation=(
            "R_y is the one elementary rotation with +sin above the diagonal; written like R_x "
            "and R_z it turns the other way, so Ry does not bring c onto Z and the turn is about "
            "another line. The ghost is turned about an axis tilted away from the drawn one."
        ),
        same_when="β is 0 (c1 = 0: c already lies in the YZ plane), so that R_y is the identity.",
    ),
    Mistake(
        name="degrees-as-radians",
        title="degrees passed where radians are meant",
        formula="W = T(u)·Rx(−α)·Ry(−β)·Rz(θ° read as radians)·Ry(β)·Rx(α)·T(−u)",
        explanation=(
            "cos and sin take radians: 30 read as radians is about 1719°, i.e. 279° after "
            "whole turns. The ghost turns about the right axis but by an angle that looks "
            "unrelated to θ, often far round the orbit circle."
        ),
        same_when="θ in degrees, read as radians, is the same turn (as for θ = 0).",
    ),
    Mistake(
        name="not-unit",
        title="c not made a unit vector before formula (3)",
        formula="W = T(u)·((1−cosθ)·c·cᵀ + cosθ·I + sinθ·[c]ₓ)·T(−u) with the typed, non-unit c",
        explanation=(
            "Formula (3) holds only for |c| = 1; with a longer c the matrix stretches along the "
            "axis and is not a rotation. The ghost is scaled, larger or smaller than the model, "
            "and no longer a rigid copy of it."
        ),
        same_when="the typed c already has length 1 (or θ is 0).",
    ),
    Mistake(
        name="undo-order",
        title="α and β undone in the wrong order (Rx⁻¹ before Ry⁻¹)",
        formula="W = T(u)·Ry(−β)·Rx(−α)·Rz(θ)·Ry(β)·Rx(α)·T(−u)",
        explanation=(
            "The alignments must be undone last-in first-out: Ry⁻¹ then Rx⁻¹. In the other order "
            "the model is not brought back to the axis's own frame, so the ghost is turned and "
            "tipped away from both the start and the right pose."
        ),
        same_when="α or β is 0, so that the two undoing turns commute.",
    ),
    Mistake(
        name="turn-order",
        title="two turns composed in the wrong order (M₁·M₂ for “first M₁, then M₂”)",
        formula="W = M₁·M₂ instead of M₂·M₁   (column vectors: the first turn stands rightmost)",
        explanation=(
            "With column vectors the matrix nearest the point acts first, so M₁·M₂ does the "
            "second turn first. Turns about different axes do not commute: the ghost ends in "
            "another pose than the model after both turns."
        ),
        same_when="the two turns commute (the same axis line, or either angle 0).",
        second_turn=True,
    ),
)

MISTAKE_NAMES: tuple[str, ...] = tuple(m.name for m in MISTAKES)


def mistake(name: Any) -> Mistake:
    """The mistake called ``name``.

    Raises
    ------
    ValueError
        "mistake: expected one of origin, …, got 'bogus'".
    """
    for candidate in MISTAKES:
        if candidate.name == name:
            return candidate
    shown = repr(name) if not isinstance(name, str) or len(name) <= 60 else repr(name[:60] + "…")
    raise ValueError(f"mistake: expected one of {', '.join(MISTAKE_NAMES)}, got {shown}")


def origin_matrix(turn: Turn) -> FloatArray:
    """Rotation about the origin: W = Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α), T(±u) left out.

    Parameters
    ----------
    turn : Turn

    Returns
    -------
    W : ndarray, shape (4, 4)
    """
    return fr.transform_about_axis(fr.Axis((0, 0, 0), turn.direction), turn.degrees, degrees=True)


def swapped_translations_matrix(turn: Turn) -> FloatArray:
    """T and T⁻¹ swapped: W = T(−u)·R·T(u), R = Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α).

    Parameters
    ----------
    turn : Turn

    Returns
    -------
    W : ndarray, shape (4, 4)
    """
    u = np.asarray(turn.axis.point)
    result: FloatArray = fr.translation(-u) @ origin_matrix(turn) @ fr.translation(u)
    return result


def inverse_matrix(turn: Turn) -> FloatArray:
    """The inverse turn: W = T(u)·Rx(−α)·Ry(−β)·Rz(−θ)·Ry(β)·Rx(α)·T(−u) = M⁻¹.

    Parameters
    ----------
    turn : Turn

    Returns
    -------
    W : ndarray, shape (4, 4)
    """
    return fr.transform_about_axis(turn.axis, -turn.degrees, degrees=True)


def _composite(turn: Turn, factors: Callable[[float, float, float], FloatArray]) -> FloatArray:
    """T(u)·factors(α, β, θ)·T(−u), the rotations given as a 4x4 product."""
    axis = turn.axis
    angles = fr.composite_angles(axis.direction)
    theta = math.radians(turn.degrees)
    rotation = factors(angles.alpha, angles.beta, theta)
    result: FloatArray = fr.translation(axis.point) @ rotation @ fr.translation(-axis.point)
    return result


def _homogeneous(rotation: FloatArray) -> FloatArray:
    matrix = np.eye(4)
    matrix[:3, :3] = rotation
    return matrix


def ry_sign_matrix(turn: Turn) -> FloatArray:
    """R_y's sines flipped: W = T(u)·Rx(−α)·Ry(β)·Rz(θ)·Ry(−β)·Rx(α)·T(−u).

    Written with −sin β above the diagonal, R_y(β) is the right Ry(−β), and its
    inverse written the same way is Ry(β).

    Parameters
    ----------
    turn : Turn

    Returns
    -------
    W : ndarray, shape (4, 4)
    """

    def factors(alpha: float, beta: float, theta: float) -> FloatArray:
        rx, ry, rz = fr.rot_x(alpha), fr.rot_y(-beta), fr.rot_z(theta)
        return _homogeneous(rx.T @ ry.T @ rz @ ry @ rx)

    return _composite(turn, factors)


def degrees_as_radians_matrix(turn: Turn) -> FloatArray:
    """θ in degrees read as radians: W = T(u)·Rx(−α)·Ry(−β)·Rz(θ°)·Ry(β)·Rx(α)·T(−u).

    Parameters
    ----------
    turn : Turn

    Returns
    -------
    W : ndarray, shape (4, 4)
        The turn about the right axis by θ radians, where θ is the number of degrees.
    """
    return fr.transform_about_axis(turn.axis, turn.degrees)


def not_unit_matrix(turn: Turn) -> FloatArray:
    """Formula (3) with the typed c: W = T(u)·((1−C)·ccᵀ + C·I + S·[c]ₓ)·T(−u).

    C = cos θ and S = sin θ; [c]ₓ is the cross-product matrix of c. Unless
    |c| = 1 this is not a rotation.

    Parameters
    ----------
    turn : Turn

    Returns
    -------
    W : ndarray, shape (4, 4)
    """
    rotation = formula_3_with(np.asarray(turn.direction, dtype=np.float64), turn.degrees)
    u = turn.axis.point
    result: FloatArray = fr.translation(u) @ _homogeneous(rotation) @ fr.translation(-u)
    return result


def formula_3_with(direction: FloatArray, degrees: float) -> FloatArray:
    """Formula (3) with c as typed, not made unit: (1−C)·ccᵀ + C·I + S·[c]ₓ.

    Built from freerot's two parts for the unit ĉ, scaled by |c|: with c = |c|·ĉ
    the rank-one part grows by |c|² and the sine part by |c|, while C·I stays.

    Parameters
    ----------
    direction : ndarray, shape (3,)
        c, of any non-zero length.
    degrees : float
        θ in degrees.

    Returns
    -------
    W : ndarray, shape (3, 3)
    """
    length = float(np.linalg.norm(direction))
    terms = fr.closed_form_terms(direction, degrees, degrees=True)
    diagonal = terms[0, 0, 1] * np.eye(3)  # cos θ·I
    unnormalised: FloatArray = (
        length**2 * terms[:, :, 0] + length * (terms[:, :, 1] - diagonal) + diagonal
    )
    return unnormalised


def undo_order_matrix(turn: Turn) -> FloatArray:
    """Rx⁻¹ before Ry⁻¹: W = T(u)·Ry(−β)·Rx(−α)·Rz(θ)·Ry(β)·Rx(α)·T(−u).

    Parameters
    ----------
    turn : Turn

    Returns
    -------
    W : ndarray, shape (4, 4)
    """

    def factors(alpha: float, beta: float, theta: float) -> FloatArray:
        rx, ry, rz = fr.rot_x(alpha), fr.rot_y(beta), fr.rot_z(theta)
        return _homogeneous(ry.T @ rx.T @ rz @ ry @ rx)

    return _composite(turn, factors)


def turn_order_matrix(first: Turn, second: Turn) -> FloatArray:
    """First M₁, then M₂, written the wrong way round: W = M₁·M₂ (right: M₂·M₁).

    Parameters
    ----------
    first, second : Turn
        M₁ and M₂, each M = T(u)·Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)·T(−u).

    Returns
    -------
    W : ndarray, shape (4, 4)
    """
    result: FloatArray = first.matrix @ second.matrix
    return result


_ONE_TURN: dict[str, Callable[[Turn], FloatArray]] = {
    "origin": origin_matrix,
    "swapped-translations": swapped_translations_matrix,
    "inverse": inverse_matrix,
    "ry-sign": ry_sign_matrix,
    "degrees-as-radians": degrees_as_radians_matrix,
    "not-unit": not_unit_matrix,
    "undo-order": undo_order_matrix,
}


def wrong_matrix(name: str, turn: Turn, second: Turn | None = None) -> FloatArray:
    """The 4x4 matrix that mistake ``name`` gives for ``turn``.

    Parameters
    ----------
    name : str
        One of :data:`MISTAKE_NAMES`.
    turn : Turn
        The lesson's turn (M₁ for two turns).
    second : Turn or None
        The second turn, which ``"turn-order"`` needs and the others ignore.

    Returns
    -------
    W : ndarray, shape (4, 4)

    Raises
    ------
    ValueError
        For an unknown name, or ``"turn-order"`` without a second turn.
    """
    chosen = mistake(name)
    if chosen.second_turn:
        return turn_order_matrix(turn, _second(second))
    return _ONE_TURN[chosen.name](turn)


def right_matrix(name: str, turn: Turn, second: Turn | None = None) -> FloatArray:
    """The matrix mistake ``name`` should have given: the turn's M, or M₂·M₁ for two turns.

    Parameters
    ----------
    name : str
    turn : Turn
    second : Turn or None

    Returns
    -------
    M : ndarray, shape (4, 4)
    """
    if mistake(name).second_turn:
        result: FloatArray = _second(second).matrix @ turn.matrix
        return result
    return turn.matrix


#: Why two turns commute, so that composing them the wrong way round gives the right
#: matrix after all, by the names :func:`turn_order_case` gives.
TURN_ORDER_CASES: dict[str, str] = {
    "identity": (
        "the two turns commute: one of them is by 0° (or whole turns) and leaves every "
        "point where it is."
    ),
    "same axis": (
        "the two turns commute: they are about the same line, and turns about one line "
        "add up in either order."
    ),
    "half turns": (
        "the two turns commute: both are half turns (180°) about lines that meet at right "
        "angles, and each carries the other's line onto itself."
    ),
}


def turn_order_case(first: Turn, second: Turn) -> str:
    """Why ``first`` and ``second`` commute, or "" when M₁·M₂ and M₂·M₁ differ.

    Two turns commute only when one of them is the identity, when both are about
    the same line, or when both are half turns about lines that meet at right
    angles; the two products are compared as :func:`read_mistake` compares them.

    Parameters
    ----------
    first, second : Turn
        M₁ and M₂.

    Returns
    -------
    case : str
        A key of :data:`TURN_ORDER_CASES`, or "".
    """
    m1, m2 = first.matrix, second.matrix
    if differing_entries(m1 @ m2, m2 @ m1):
        return ""
    identity = np.eye(4)
    if any(not differing_entries(matrix, identity) for matrix in (m1, m2)):
        return "identity"
    a, b = first.axis, second.axis
    along = abs(abs(float(a.direction @ b.direction)) - 1.0) <= RELATIVE_TOLERANCE
    apart = np.asarray(b.point) - np.asarray(a.point)
    off_line = apart - float(apart @ a.direction) * a.direction
    scale = max(1.0, float(np.max(np.abs(a.point))), float(np.max(np.abs(b.point))))
    if along and float(np.max(np.abs(off_line))) <= RELATIVE_TOLERANCE * scale:
        return "same axis"
    return "half turns"


def same_when_text(name: str, turn: Turn, second: Turn | None = None) -> str:
    """Why mistake ``name`` gives the right matrix here: for two turns, the case named.

    Parameters
    ----------
    name : str
    turn : Turn
    second : Turn or None
        The second turn, for ``"turn-order"``.

    Returns
    -------
    text : str
        :attr:`Mistake.same_when`, or for ``"turn-order"`` the sentence of
        :data:`TURN_ORDER_CASES` that names why the two turns commute.
    """
    chosen = mistake(name)
    if chosen.second_turn and second is not None:
        case = turn_order_case(turn, second)
        if case:
            return TURN_ORDER_CASES[case]
    return chosen.same_when


def _second(second: Turn | None) -> Turn:
    if second is None:
        raise ValueError("turn-order: expected a second turn (the two-turns view's M₂), got none")
    return second


def differing_entries(wrong: FloatArray, right: FloatArray) -> tuple[tuple[int, int], ...]:
    """The (row, column) where ``wrong`` and ``right`` differ beyond :data:`RELATIVE_TOLERANCE`.

    The tolerance is relative to the largest entry of either matrix (at least 1),
    so that a large u's rounding in the last column is not taken for a mistake.

    Parameters
    ----------
    wrong, right : ndarray, shape (4, 4)

    Returns
    -------
    entries : tuple of (int, int)
    """
    scale = max(1.0, float(np.max(np.abs(right))), float(np.max(np.abs(wrong))))
    far = np.abs(wrong - right) > RELATIVE_TOLERANCE * scale
    return tuple((int(row), int(column)) for row, column in zip(*np.nonzero(far), strict=True))


def read_mistake(name: str, turn: Turn, second: Turn | None = None) -> MistakeReading:
    """Mistake ``name`` for ``turn``: both matrices and the entries where they differ.

    Parameters
    ----------
    name : str
    turn : Turn
    second : Turn or None
        The second turn, for ``"turn-order"``.

    Returns
    -------
    reading : MistakeReading
    """
    wrong = wrong_matrix(name, turn, second)
    right = right_matrix(name, turn, second)
    return MistakeReading(mistake(name), wrong, right, differing_entries(wrong, right))


def same_as_right(name: str, turn: Turn, second: Turn | None = None) -> bool:
    """Whether mistake ``name`` gives the right matrix for this turn after all.

    Parameters
    ----------
    name : str
    turn : Turn
    second : Turn or None

    Returns
    -------
    same : bool
        True, for instance, for ``"origin"`` when u is 0 or parallel to c, and
        for ``"ry-sign"`` when β = 0.
    """
    return read_mistake(name, turn, second).same_as_right


def ghost_matrix(name: str | None, turn: Turn, second: Turn | None = None) -> FloatArray | None:
    """The matrix that carries the mistake's ghost, or None when no ghost is drawn.

    No ghost for no mistake, for a mistake that gives the right matrix for this
    turn (it would hide inside the model), and for ``"turn-order"`` without its
    second turn.

    Parameters
    ----------
    name : str or None
    turn : Turn
    second : Turn or None

    Returns
    -------
    W : ndarray, shape (4, 4), or None
    """
    if name is None or (mistake(name).second_turn and second is None):
        return None
    reading = read_mistake(name, turn, second)
    return None if reading.same_as_right else reading.wrong


def lesson_turn(lesson: LessonLike) -> Turn:
    """The lesson's own turn: its u, its c as typed and its θ."""
    return Turn(lesson.point, lesson.direction, lesson.angle)


def lesson_ghost(lesson: LessonLike, second: Turn | None = None) -> FloatArray | None:
    """The matrix of the lesson's mistake ghost, or None where the scene draws none.

    Parameters
    ----------
    lesson : Lesson
    second : Turn or None
        The two-turns view's M₂, which only ``"turn-order"`` needs.

    Returns
    -------
    W : ndarray, shape (4, 4), or None
    """
    return ghost_matrix(lesson.mistake, lesson_turn(lesson), second)


#: A title's first word where it is an ordinary lowercase word, not a symbol such as c.
_FIRST_WORD = re.compile(r"[a-z]{2,}\b")


def standalone_title(title: str) -> str:
    """A mistake's title as it stands alone, as a heading or a list entry: capitalised.

    The titles are written to stand inside a sentence ("… is the inverse rotation"), as
    the practice's hints and the command line use them. Alone, the first word takes a
    capital; a symbol that opens a title (c, α, T) keeps its case, and a title in a
    language without capitals (Chinese) is left as it reads.

    Parameters
    ----------
    title : str
        A title, in English or translated.

    Returns
    -------
    str
    """
    if _FIRST_WORD.match(title):
        return title[0].upper() + title[1:]
    return title
