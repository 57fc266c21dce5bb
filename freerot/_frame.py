"""§3 and §4 of the paper: a frame built from the axis, and changing into it.

§3 builds three orthogonal unit vectors from the axis with dot and cross
products (Gram–Schmidt with a helper vector that is not parallel to the axis).
§4 uses the orthonormal matrix A whose columns they are to change
coordinates: x = Aᵀ(p − u) (1) and p = A·x + u (2).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from freerot._validation import (
    PARALLEL_TOLERANCE,
    FloatArray,
    check_direction,
    check_frame,
    check_points,
    check_vector,
    describe,
)

_WORLD_AXES = ("X", "Y", "Z")


@dataclass(frozen=True, eq=False)
class FrameConstruction:
    """The Gram–Schmidt construction of the frame A, step by step (§3).

    With v1 = c the unit axis and v2 the helper:
    v2′ = v2 − (v1·v2)·v1, a = v2′/|v2′|, b = c × a. Then A = (a b c) is
    orthonormal and right-handed, and its third column is the axis.

    Attributes
    ----------
    direction : ndarray, shape (3,)
        c, the unit axis direction (v1).
    helper : ndarray, shape (3,)
        v2, the helper vector, as given or as chosen.
    helper_reason : str
        Why this helper: given by the caller, or which world axis was chosen.
    dot : float
        v1·v2, the helper's component along the axis.
    projection : ndarray, shape (3,)
        v2′ = v2 − (v1·v2)·v1, before normalisation.
    a, b, c : ndarray, shape (3,)
        The columns of A: a = v2′/|v2′|, b = c × a, c = v1.
    matrix : ndarray, shape (3, 3)
        A, with columns a, b, c.
    """

    direction: FloatArray
    helper: FloatArray
    helper_reason: str
    dot: float
    projection: FloatArray
    a: FloatArray
    b: FloatArray
    c: FloatArray
    matrix: FloatArray


def default_helper(direction: FloatArray) -> tuple[FloatArray, str]:
    """Choose the world axis most nearly perpendicular to a unit direction.

    The axis whose component in ``direction`` is smallest in magnitude (the
    first of equals) is at least 54.7° away from it, so v2′ never cancels.

    Parameters
    ----------
    direction : ndarray, shape (3,)
        A unit vector.

    Returns
    -------
    helper : ndarray, shape (3,)
    reason : str
    """
    magnitudes = np.abs(direction)
    index = int(np.argmin(magnitudes))
    helper = np.zeros(3)
    helper[index] = 1.0
    name = _WORLD_AXES[index]
    reason = (
        f"{name} was chosen: of the world axes it is the most nearly perpendicular "
        f"to c (|c{index + 1}| = {magnitudes[index]:.4g} is the smallest component)"
    )
    return helper, reason


def frame_construction(direction: Any, helper: Any = None) -> FrameConstruction:
    """Build the frame A from an axis direction, keeping each Gram–Schmidt step.

    Parameters
    ----------
    direction : array-like, shape (3,)
        c, nonzero; scaled to unit length.
    helper : array-like, shape (3,), optional
        v2, any vector not parallel to c. By default the world axis most
        nearly perpendicular to c.

    Returns
    -------
    construction : FrameConstruction
    """
    c = check_direction(direction)
    if helper is None:
        v2, reason = default_helper(c)
    else:
        v2 = check_vector(helper, "helper")
        reason = "given"
    size = float(np.max(np.abs(v2)))
    if size == 0.0:
        raise ValueError(f"helper: expected a nonzero vector, got {describe(helper)}")
    scaled = v2 / size
    dot = float(c @ scaled)
    projection = scaled - dot * c
    length = float(np.linalg.norm(projection))
    if length <= PARALLEL_TOLERANCE * float(np.linalg.norm(scaled)):
        raise ValueError(
            f"helper: expected a vector not parallel to the direction {describe(c)}, "
            f"got {describe(helper)}"
        )
    a = projection / length
    # A second pass removes what rounding left along c when the helper is
    # close to parallel ("twice is enough").
    a = a - float(c @ a) * c
    a /= np.linalg.norm(a)
    b = np.cross(c, a)
    matrix = np.column_stack((a, b, c))
    return FrameConstruction(
        direction=c,
        helper=v2,
        helper_reason=reason,
        dot=dot * size,
        projection=projection * size,
        a=a,
        b=b,
        c=c,
        matrix=matrix,
    )


def frame_from_axis(direction: Any, helper: Any = None) -> FloatArray:
    """The orthonormal, right-handed frame A whose third column is the axis.

    Parameters
    ----------
    direction : array-like, shape (3,)
        c, nonzero; scaled to unit length.
    helper : array-like, shape (3,), optional
        Any vector not parallel to c; it fixes the first column,
        a = (v2 − (c·v2)c)/|…|. By default the world axis most nearly
        perpendicular to c, so that an axis along +Z gives A = I.

    Returns
    -------
    A : ndarray, shape (3, 3)
        Columns a, b = c × a, c; AᵀA = I and det A = +1.
    """
    return frame_construction(direction, helper).matrix


def to_frame(A: Any, u: Any, p: Any) -> FloatArray:
    r"""Coordinates in the frame (A, u) of world points: equation (1).

    .. math:: x = A^T (p - u)

    Parameters
    ----------
    A : array-like, shape (3, 3)
        Orthonormal; columns are the frame's axes.
    u : array-like, shape (3,)
        The frame's origin in world coordinates.
    p : array-like, shape (3,) or (N, 3)
        World points.

    Returns
    -------
    x : ndarray, shape of ``p``
    """
    frame = check_frame(A)
    origin = check_points(u, "u")
    if origin.shape != (3,):
        raise ValueError(f"u: expected a point of shape (3,), got {describe(u)}")
    points = check_points(p, "p")
    # (p − u)·A on rows is Aᵀ(p − u) on columns.
    return (points - origin) @ frame


def from_frame(A: Any, u: Any, x: Any) -> FloatArray:
    r"""World points from coordinates in the frame (A, u): equation (2).

    .. math:: p = A x + u

    Parameters
    ----------
    A : array-like, shape (3, 3)
        Orthonormal; columns are the frame's axes.
    u : array-like, shape (3,)
        The frame's origin in world coordinates.
    x : array-like, shape (3,) or (N, 3)
        Coordinates in the frame.

    Returns
    -------
    p : ndarray, shape of ``x``
    """
    frame = check_frame(A)
    origin = check_points(u, "u")
    if origin.shape != (3,):
        raise ValueError(f"u: expected a point of shape (3,), got {describe(u)}")
    coordinates = check_points(x, "x")
    result: FloatArray = coordinates @ frame.T + origin
    return result
