"""Other ways to read a rotation matrix: quaternion, axis-angle, rotation vector, Euler angles."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from freerot._validation import FloatArray, as_real_array, describe


def _check_rotation(matrix: Any, name: str = "R") -> FloatArray:
    array = as_real_array(matrix, name)
    if array.shape != (3, 3):
        raise ValueError(f"{name}: expected a 3x3 matrix, got {describe(matrix)}")
    if not np.isfinite(array).all():
        raise ValueError(f"{name}: expected finite values, got {describe(matrix)}")
    error = float(np.max(np.abs(array.T @ array - np.eye(3))))
    if error > 1e-6 or np.linalg.det(array) < 0.0:
        raise ValueError(
            f"{name}: expected a rotation matrix (RᵀR = I, det R = +1), got one with "
            f"max |RᵀR − I| = {error:.3g} and det R = {np.linalg.det(array):.6g}"
        )
    return array


def quaternion_from_matrix(matrix: Any) -> FloatArray:
    """The unit quaternion of a rotation matrix, scalar first, with w ≥ 0.

    Shepperd's method: it divides by the largest of 1 + trace and the
    diagonal terms, so it is accurate for every angle, half turns included.

    Parameters
    ----------
    matrix : array-like, shape (3, 3)
        A rotation matrix.

    Returns
    -------
    q : ndarray, shape (4,)
        (w, x, y, z) with R = rotation by 2·acos(w) about (x, y, z).
    """
    r = _check_rotation(matrix)
    trace = r[0, 0] + r[1, 1] + r[2, 2]
    candidates = (trace, r[0, 0], r[1, 1], r[2, 2])
    largest = int(np.argmax(candidates))
    if largest == 0:
        s = 2.0 * math.sqrt(1.0 + trace)
        q = (s / 4, (r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s)
    elif largest == 1:
        s = 2.0 * math.sqrt(1.0 + r[0, 0] - r[1, 1] - r[2, 2])
        q = ((r[2, 1] - r[1, 2]) / s, s / 4, (r[0, 1] + r[1, 0]) / s, (r[0, 2] + r[2, 0]) / s)
    elif largest == 2:
        s = 2.0 * math.sqrt(1.0 - r[0, 0] + r[1, 1] - r[2, 2])
        q = ((r[0, 2] - r[2, 0]) / s, (r[0, 1] + r[1, 0]) / s, s / 4, (r[1, 2] + r[2, 1]) / s)
    else:
        s = 2.0 * math.sqrt(1.0 - r[0, 0] - r[1, 1] + r[2, 2])
        q = ((r[1, 0] - r[0, 1]) / s, (r[0, 2] + r[2, 0]) / s, (r[1, 2] + r[2, 1]) / s, s / 4)
    quaternion = np.array(q, dtype=np.float64)
    quaternion /= np.linalg.norm(quaternion)
    if quaternion[0] < 0.0:
        quaternion = -quaternion
    return quaternion + 0.0  # no negative zeros


def axis_angle_from_matrix(matrix: Any) -> tuple[FloatArray, float]:
    """The axis and angle of a rotation matrix, with the angle in [0, π].

    Parameters
    ----------
    matrix : array-like, shape (3, 3)
        A rotation matrix.

    Returns
    -------
    direction : ndarray, shape (3,)
        The unit axis; (0, 0, 1) for the identity, where any axis would do.
    angle : float
        In radians, in [0, π].
    """
    w, x, y, z = quaternion_from_matrix(matrix).tolist()
    sine = math.sqrt(x * x + y * y + z * z)
    if sine == 0.0:
        return np.array([0.0, 0.0, 1.0]), 0.0
    return np.array([x, y, z]) / sine, 2.0 * math.atan2(sine, w)


def rotation_vector_from_matrix(matrix: Any) -> FloatArray:
    """The rotation vector θ·c of a rotation matrix, with θ in [0, π].

    Parameters
    ----------
    matrix : array-like, shape (3, 3)

    Returns
    -------
    rotvec : ndarray, shape (3,)
        In radians.
    """
    direction, angle = axis_angle_from_matrix(matrix)
    return direction * angle + 0.0


@dataclass(frozen=True)
class EulerAngles:
    """Extrinsic X, then Y, then Z angles: R = Rz(z)·Ry(y)·Rx(x).

    Attributes
    ----------
    x, y, z : float
        In radians; y in [-π/2, π/2].
    gimbal_lock : bool
        True where y = ±90°: then only x − z (or x + z) is defined, and x is
        set to 0.
    """

    x: float
    y: float
    z: float
    gimbal_lock: bool


#: Where |cos y| falls below this, x and z are no longer separable.
GIMBAL_TOLERANCE = 1e-9


def euler_xyz_from_matrix(matrix: Any) -> EulerAngles:
    """Extrinsic XYZ Euler angles (scipy's ``"xyz"``) of a rotation matrix.

    Parameters
    ----------
    matrix : array-like, shape (3, 3)

    Returns
    -------
    angles : EulerAngles
    """
    r = _check_rotation(matrix)
    cos_y = math.hypot(r[0, 0], r[1, 0])
    y = math.atan2(-r[2, 0], cos_y)
    if cos_y < GIMBAL_TOLERANCE:
        # Rz(z)Ry(±90°)Rx(x) depends on z ∓ x only; put it all in z.
        z = math.atan2(-r[0, 1], r[1, 1])
        return EulerAngles(0.0, y, z + 0.0, True)
    x = math.atan2(r[2, 1], r[2, 2])
    z = math.atan2(r[1, 0], r[0, 0])
    return EulerAngles(x + 0.0, y + 0.0, z + 0.0, False)
