"""The paper's derivations side by side: one matrix, three ways, and points."""

from __future__ import annotations

from typing import Any

import numpy as np

from freerot import _fast
from freerot._axis import Axis
from freerot._closed_form import check_axis, transform_about_axis
from freerot._composite import composite_steps
from freerot._cylindrical import rotate_cylindrical
from freerot._elementary import homogeneous
from freerot._frame_method import frame_rotation, frame_steps
from freerot._steps import Decomposition
from freerot._validation import (
    MAX_COORDINATE,
    FloatArray,
    as_real_array,
    check_angle,
    check_points,
    describe,
)

#: The methods that give a 4x4 matrix, in the paper's order (§2, §5, §6).
METHODS = ("composite", "frame", "closed_form")

#: The methods :func:`rotate_points` takes: the matrix methods and §3's per-point way.
POINT_METHODS = (*METHODS, "cylindrical")

#: The methods :func:`decompose` takes.
DECOMPOSITIONS = ("composite", "frame")

#: How many steps each decomposition has: §2's 7 and §5's 5.
STEP_COUNTS = {"composite": 7, "frame": 5}


def _check_method(method: Any, allowed: tuple[str, ...]) -> str:
    if method not in allowed:
        choices = ", ".join(repr(m) for m in allowed)
        raise ValueError(f"method: expected one of {choices}, got {describe(method)}")
    return str(method)


def decompose(
    axis: Axis, angle: Any, method: str = "composite", *, degrees: bool = False
) -> Decomposition:
    """The rotation about ``axis`` as the steps of one of the paper's derivations.

    Parameters
    ----------
    axis : Axis
    angle : float
        θ, positive by the right-hand rule about the axis direction.
    method : {"composite", "frame"}, default "composite"
        ``"composite"``: the 7 steps of §2, T(u)·Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)·T(−u).
        ``"frame"``: the 5 steps of §5, T(u)·A·Rz(θ)·Aᵀ·T(−u).
    degrees : bool, default False

    Returns
    -------
    decomposition : Decomposition
        Its ``matrix``, the product of the steps, equals
        :func:`transform_about_axis`.
    """
    check_axis(axis)
    theta = check_angle(angle, degrees=degrees)
    chosen = _check_method(method, DECOMPOSITIONS)
    steps = composite_steps(axis, theta) if chosen == "composite" else frame_steps(axis, theta)
    return Decomposition(method=chosen, axis=axis, angle=theta, steps=steps)


def derive(axis: Axis, angle: Any, method: str, *, degrees: bool = False) -> FloatArray:
    """The 4x4 matrix of the rotation about ``axis``, by one of the paper's methods.

    All methods agree to rounding; they differ in how the matrix is built.

    Parameters
    ----------
    axis : Axis
    angle : float
    method : {"composite", "frame", "closed_form"}
        §2's product of 7 steps, §5's T(u)·A·Rz(θ)·Aᵀ·T(−u), or §6's formula (3).
    degrees : bool, default False

    Returns
    -------
    M : ndarray, shape (4, 4)
    """
    check_axis(axis)
    theta = check_angle(angle, degrees=degrees)
    chosen = _check_method(method, METHODS)
    if chosen == "composite":
        return decompose(axis, theta, "composite").matrix
    if chosen == "frame":
        rotation = frame_rotation(axis.direction, theta)
        u = axis.point
        return homogeneous(rotation, u - rotation @ u)
    return transform_about_axis(axis, theta)


def rotate_points(
    points: Any,
    axis: Axis,
    angle: Any,
    method: str = "closed_form",
    out: FloatArray | None = None,
    *,
    degrees: bool = False,
) -> FloatArray:
    """Rotate points about ``axis``: p′ = R(p − u) + u.

    Parameters
    ----------
    points : array-like, shape (3,) or (N, 3)
    axis : Axis
    angle : float
    method : {"closed_form", "composite", "frame", "cylindrical"}, default "closed_form"
        A matrix method, or §3's per-point cylindrical coordinates.
    out : ndarray of float64, shape of ``points``, optional
        Where to write the result; it may be ``points`` itself.
    degrees : bool, default False

    Returns
    -------
    rotated : ndarray, shape of ``points``
        ``out`` when given.
    """
    check_axis(axis)
    theta = check_angle(angle, degrees=degrees)
    chosen = _check_method(method, POINT_METHODS)
    array = as_real_array(points, "points")
    if array.shape != (3,) and (array.ndim != 2 or array.shape[1] != 3):
        check_points(array, "points")  # raises, naming the shape
    if out is not None:
        _check_out(out, array.shape)
    rows = array.reshape(-1, 3)
    kernels = _fast.kernels() if len(rows) >= _fast.THRESHOLD and chosen != "cylindrical" else None
    if kernels is None:
        check_points(array, "points")
    if chosen == "cylindrical":
        rotated = rotate_cylindrical(rows, axis.direction, axis.point, theta).reshape(array.shape)
        if out is None:
            return rotated
        out[...] = rotated
        return out
    matrix = derive(axis, theta, chosen)
    rotation, offset = matrix[:3, :3], matrix[:3, 3]
    if kernels is not None:
        # One pass reads each point, checks it and writes it. In place, a bad row
        # found half-way would leave the input half rotated, so check first.
        target = np.empty_like(rows) if out is None else out.reshape(-1, 3)
        in_place = out is not None and np.shares_memory(out, array)
        if in_place and kernels.first_bad_row(rows, MAX_COORDINATE) >= 0:
            check_points(array, "points")  # raises, naming what is wrong
        rotate = (
            kernels.rotate_rows_parallel
            if len(rows) >= _fast.PARALLEL_THRESHOLD
            else kernels.rotate_rows
        )
        # Contiguous copies of the 3x3 and the offset let numba compile for plain C arrays.
        rotation, offset = np.ascontiguousarray(rotation), np.ascontiguousarray(offset)
        if rotate(rows, rotation, offset, MAX_COORDINATE, target) >= 0:
            check_points(array, "points")
        return target.reshape(array.shape) if out is None else out
    if out is None:
        result: FloatArray = rows @ rotation.T
        result += offset
        return result.reshape(array.shape)
    target = out.reshape(-1, 3)
    np.matmul(rows, rotation.T, out=target)
    target += offset
    return out


def _check_out(out: Any, shape: tuple[int, ...]) -> None:
    if not isinstance(out, np.ndarray) or out.dtype != np.float64 or out.shape != shape:
        got = (
            f"an array of shape {out.shape} and dtype {out.dtype}"
            if isinstance(out, np.ndarray)
            else describe(out)
        )
        raise ValueError(f"out: expected a float64 array of shape {shape}, got {got}")
    if not out.flags.writeable:
        raise ValueError("out: expected a writeable array, got a read-only one")
    if not out.flags.c_contiguous:
        raise ValueError("out: expected a C-contiguous array, got a strided view")
