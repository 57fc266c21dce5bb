"""Order matters in the steps: two neighbours swapped, and what the product is then. No Qt.

The product of the steps is Sₙ···S₂·S₁. With steps k and k + 1 swapped it is
the same product with S_k·S_{k+1} in place of S_{k+1}·S_k, and so the same
motion exactly when those two commute: otherwise it is some other rigid
motion, a turn about another line or a screw. :func:`swapped_order` says which,
by the product itself (the axis fixed point by point and a turn of θ about
it), and names the special case when the two steps commute.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

import freerot as fr
from app.core.lesson import Lesson
from app.core.screws import ScrewReading, read_motion

FloatArray = NDArray[np.float64]

#: Differences below this, relative to the size of what is compared, count as none.
TOLERANCE = 1e-9

#: Why two steps commute, by the names :func:`commuting_case` gives.
COMMUTING_CASES = ("identity", "translations", "along the axis", "same axis", "half turns")


@dataclass(frozen=True)
class SwappedOrder:
    """The steps with ``first`` and ``first + 1`` swapped, and what their product is.

    Attributes
    ----------
    first : int
        The first of the two steps swapped, from 1; it now acts after the next one.
    order : tuple of int
        The step numbers in the order they act, such as (1, 3, 2, 4, 5, 6, 7).
    matrix : ndarray, shape (4, 4)
        The product in that order: where the model ends up instead.
    reading : ScrewReading
        The product read as a turn about a line and a slide along it.
    fixes_axis : bool
        Whether the product leaves every point of the lesson's axis where it is.
    turn : float
        With ``fixes_axis``, the angle in radians, in (−π, π], by which it turns
        about the axis in the sense of c; otherwise NaN.
    is_the_rotation : bool
        Whether the product is still the rotation about the axis by θ.
    case : str
        One of :data:`COMMUTING_CASES` when the two steps commute, so that the
        product is the rotation; "" when they do not.
    """

    first: int
    order: tuple[int, ...]
    matrix: FloatArray
    reading: ScrewReading
    fixes_axis: bool
    turn: float
    is_the_rotation: bool
    case: str


def swapped_product(decomposition: fr.Decomposition, first: int) -> FloatArray:
    """The product of the steps with ``first`` and ``first + 1`` swapped.

    Parameters
    ----------
    decomposition : freerot.Decomposition
    first : int
        From 1 to the number of steps less 1.

    Returns
    -------
    M : ndarray, shape (4, 4)

    Raises
    ------
    ValueError
        For a ``first`` that has no next step.
    """
    matrix = np.eye(4)
    for number in swapped_numbers(len(decomposition.steps), first):
        matrix = decomposition.steps[number - 1].matrix @ matrix
    return matrix


def swapped_numbers(count: int, first: int) -> tuple[int, ...]:
    """The step numbers 1 … ``count`` in the order they act, ``first`` and its next swapped."""
    if isinstance(first, bool) or not isinstance(first, (int, np.integer)):
        raise ValueError(f"first: expected a whole step number, got {first!r}")
    if not 1 <= first < count:
        raise ValueError(f"first: expected a step from 1 to {count - 1}, got {first}")
    numbers = list(range(1, count + 1))
    numbers[first - 1], numbers[first] = numbers[first], numbers[first - 1]
    return tuple(numbers)


def swapped_order(decomposition: fr.Decomposition, first: int) -> SwappedOrder:
    """Swap steps ``first`` and ``first + 1``, and say whether the product still turns by θ.

    Parameters
    ----------
    decomposition : freerot.Decomposition
    first : int
        From 1 to the number of steps less 1.

    Returns
    -------
    swapped : SwappedOrder
    """
    matrix = swapped_product(decomposition, first)
    fixes = fixes_axis(matrix, decomposition.axis)
    turn = turn_about(matrix, decomposition.axis.direction) if fixes else math.nan
    steps = decomposition.steps
    return SwappedOrder(
        first=first,
        order=swapped_numbers(len(steps), first),
        matrix=matrix,
        reading=read_motion(matrix),
        fixes_axis=fixes,
        turn=turn,
        is_the_rotation=fixes and _same_angle(turn, decomposition.angle),
        case=commuting_case(steps[first - 1].matrix, steps[first].matrix),
    )


def fixes_axis(matrix: FloatArray, axis: fr.Axis) -> bool:
    """Whether a rigid motion leaves every point of ``axis`` in place.

    A rigid motion that keeps two points of a line keeps every point of it, so
    u and u + c are enough.
    """
    u, c = axis.point, axis.direction
    scale = max(1.0, float(np.max(np.abs(u))), float(np.max(np.abs(matrix[:3, 3]))))
    for point in (u, u + c):
        moved = matrix[:3, :3] @ point + matrix[:3, 3]
        if float(np.max(np.abs(moved - point))) > TOLERANCE * scale:
            return False
    return True


def turn_about(matrix: FloatArray, direction: FloatArray) -> float:
    """The angle, in (−π, π], by which a rotation part turns vectors square to ``direction``.

    Parameters
    ----------
    matrix : ndarray, shape (4, 4) or (3, 3)
        A motion that keeps ``direction``.
    direction : ndarray, shape (3,)
        The unit c; the angle is by the right-hand rule about it.
    """
    side = fr.frame_from_axis(direction)[:, 0]
    turned = matrix[:3, :3] @ side
    sine = float(direction @ np.cross(side, turned))
    return math.atan2(sine, float(side @ turned)) + 0.0


def _same_angle(first: float, second: float) -> bool:
    """Whether two angles in radians are one turn, whole turns apart or not."""
    difference = math.remainder(first - second, 2 * math.pi)
    return abs(difference) <= TOLERANCE


def commuting_case(first: FloatArray, second: FloatArray) -> str:
    """Why two steps' 4x4 matrices commute, or "" when they do not.

    Returns
    -------
    case : str
        "identity" when one of them is the identity; "translations" when both
        translate; "along the axis" for a translation along a turn's own axis
        through O; "same axis" for turns about one line through O; "half
        turns" for half turns about perpendicular lines through O; "" when
        ``first @ second`` and ``second @ first`` differ.
    """
    scale = max(1.0, float(np.max(np.abs(first))), float(np.max(np.abs(second))))
    if float(np.max(np.abs(first @ second - second @ first))) > TOLERANCE * scale**2:
        return ""
    identity = np.eye(4)
    if any(np.allclose(step, identity, rtol=0.0, atol=TOLERANCE) for step in (first, second)):
        return "identity"
    moves = [float(np.max(np.abs(step[:3, 3]))) > TOLERANCE for step in (first, second)]
    if all(moves):
        return "translations"
    if any(moves):
        return "along the axis"
    axes = [fr.axis_angle_from_matrix(step[:3, :3])[0] for step in (first, second)]
    if abs(abs(float(axes[0] @ axes[1])) - 1.0) <= TOLERANCE:
        return "same axis"
    return "half turns"


def swap_ghost(lesson: Lesson) -> FloatArray | None:
    """Where the lesson's swapped steps put the model, or None when there is no ghost to draw.

    None with no steps swapped, and where the swapped order is still the rotation
    (two steps that commute for this axis, such as Rx(α) and Ry(β) when β = 0): the
    ghost would stand inside the model's end pose, as a mistake that is right for an
    axis draws none.

    Returns
    -------
    M : ndarray, shape (4, 4), or None
    """
    if not lesson.swapped:
        return None
    decomposition = fr.decompose(lesson.axis, lesson.angle, lesson.method, degrees=True)
    swapped = swapped_order(decomposition, lesson.swapped)
    return None if swapped.is_the_rotation else swapped.matrix


def swapped_matrix(lesson: Lesson) -> FloatArray:
    """Where the lesson's model ends up with its swapped steps; the identity with none swapped.

    Parameters
    ----------
    lesson : Lesson

    Returns
    -------
    M : ndarray, shape (4, 4)
        The product of all the steps in the swapped order, as the scene's ghost of
        the swapped steps is drawn.
    """
    if not lesson.swapped:
        return np.eye(4)
    decomposition = fr.decompose(lesson.axis, lesson.angle, lesson.method, degrees=True)
    return swapped_product(decomposition, lesson.swapped)
