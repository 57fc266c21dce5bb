"""§3 of the paper, per point: cylindrical coordinates about the axis.

In the frame (a, b, c) at u, a point p has the height z′ = (p − u)·c along the
axis, and its projection v0′ = (p − u) − z′c onto the plane through u
perpendicular to the axis has radius r = |v0′| and angle φ from a. Rotating
adds θ to φ and keeps r and z′:

    p′ = u + r cos(φ + θ)·a + r sin(φ + θ)·b + z′·c

No matrix is formed; the paper notes that this costs more per point than a
matrix and has no inverse transformation of its own.
"""

from __future__ import annotations

import numpy as np

from freerot._frame import frame_construction
from freerot._validation import FloatArray


def cylindrical_coordinates(
    points: FloatArray, frame: FloatArray, origin: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The cylindrical coordinates (r, φ, z′) of points about the frame's Z axis.

    Parameters
    ----------
    points : ndarray, shape (N, 3)
    frame : ndarray, shape (3, 3)
        Columns a, b, c; c is the axis.
    origin : ndarray, shape (3,)
        u.

    Returns
    -------
    r, phi, height : ndarray, shape (N,)
        Radius, angle from a towards b in radians, and height along c.
    """
    relative = points - origin
    x = relative @ frame[:, 0]
    y = relative @ frame[:, 1]
    height = relative @ frame[:, 2]
    return np.hypot(x, y), np.arctan2(y, x), height


def rotate_cylindrical(
    points: FloatArray, direction: FloatArray, origin: FloatArray, theta: float
) -> FloatArray:
    """Rotate points by adding θ to their cylindrical angle about the axis.

    Parameters
    ----------
    points : ndarray, shape (N, 3)
    direction : ndarray, shape (3,)
        The unit axis c.
    origin : ndarray, shape (3,)
        u, on the axis.
    theta : float
        Radians.

    Returns
    -------
    rotated : ndarray, shape (N, 3)
    """
    frame = frame_construction(direction).matrix
    r, phi, height = cylindrical_coordinates(points, frame, origin)
    turned = phi + theta
    local = np.column_stack((r * np.cos(turned), r * np.sin(turned), height))
    result: FloatArray = local @ frame.T + origin
    return result
