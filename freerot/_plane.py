"""§1 of the paper: rotating a point in a plane."""

from __future__ import annotations

from typing import Any

import numpy as np

from freerot._validation import as_real_array, check_angle, cos_sin, describe


def rotate_2d(x: Any, y: Any, angle: Any, *, degrees: bool = False) -> tuple[Any, Any]:
    r"""Rotate the point (x, y) counter-clockwise about the origin.

    The paper's §1 writes the point as r(cos α, sin α) and expands
    r·cos(θ + α) and r·sin(θ + α):

    .. math::

        X' = X\cos\theta - Y\sin\theta, \qquad
        Y' = X\sin\theta + Y\cos\theta

    Parameters
    ----------
    x, y : float or array-like, shape (N,)
        Coordinates of the point or points.
    angle : float
        θ, positive counter-clockwise.
    degrees : bool, default False
        Whether ``angle`` is in degrees.

    Returns
    -------
    x_rotated, y_rotated : float or ndarray, shape (N,)
        Floats for scalar input, arrays otherwise.
    """
    theta = check_angle(angle, degrees=degrees)
    cos, sin = cos_sin(theta)
    xs, ys = as_real_array(x, "x"), as_real_array(y, "y")
    if xs.shape != ys.shape:
        raise ValueError(f"y: expected the shape of x, {xs.shape}, got {describe(y)}")
    for name, value in (("x", xs), ("y", ys)):
        if not np.isfinite(value).all():
            raise ValueError(f"{name}: expected finite values, got {describe(value)}")
    x_rotated = xs * cos - ys * sin
    y_rotated = xs * sin + ys * cos
    if xs.ndim == 0:
        return float(x_rotated), float(y_rotated)
    return x_rotated, y_rotated
