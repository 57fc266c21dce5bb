"""§2 of the paper: rotations about X, Y and Z, and translations.

§2 applies §1's plane rotation in the YZ, XZ and XY planes. Each matrix is
the identity with §1's 2x2 block placed in the plane that the rotation turns.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from freerot._validation import FloatArray, check_angle, check_vector, cos_sin


def rot_x(angle: Any, *, degrees: bool = False) -> FloatArray:
    r"""Rotation about the X axis, turning Y towards Z.

    .. math::

        R_x(\theta) = \begin{pmatrix} 1 & 0 & 0 \\
        0 & \cos\theta & -\sin\theta \\ 0 & \sin\theta & \cos\theta \end{pmatrix}

    The floats nearest ±90° and ±180° give exact quarter and half turns.

    Parameters
    ----------
    angle : float
        θ, positive by the right-hand rule about +X.
    degrees : bool, default False

    Returns
    -------
    R : ndarray, shape (3, 3)
    """
    theta = check_angle(angle, degrees=degrees)
    c, s = cos_sin(theta)
    return np.array(((1.0, 0.0, 0.0), (0.0, c, -s), (0.0, s, c)))


def rot_y(angle: Any, *, degrees: bool = False) -> FloatArray:
    r"""Rotation about the Y axis, turning Z towards X.

    .. math::

        R_y(\theta) = \begin{pmatrix} \cos\theta & 0 & \sin\theta \\
        0 & 1 & 0 \\ -\sin\theta & 0 & \cos\theta \end{pmatrix}

    Parameters
    ----------
    angle : float
        θ, positive by the right-hand rule about +Y.
    degrees : bool, default False

    Returns
    -------
    R : ndarray, shape (3, 3)
    """
    theta = check_angle(angle, degrees=degrees)
    c, s = cos_sin(theta)
    return np.array(((c, 0.0, s), (0.0, 1.0, 0.0), (-s, 0.0, c)))


def rot_z(angle: Any, *, degrees: bool = False) -> FloatArray:
    r"""Rotation about the Z axis, turning X towards Y.

    .. math::

        R_z(\theta) = \begin{pmatrix} \cos\theta & -\sin\theta & 0 \\
        \sin\theta & \cos\theta & 0 \\ 0 & 0 & 1 \end{pmatrix}

    Parameters
    ----------
    angle : float
        θ, positive by the right-hand rule about +Z.
    degrees : bool, default False

    Returns
    -------
    R : ndarray, shape (3, 3)
    """
    theta = check_angle(angle, degrees=degrees)
    c, s = cos_sin(theta)
    return np.array(((c, -s, 0.0), (s, c, 0.0), (0.0, 0.0, 1.0)))


def translation(t: Any) -> FloatArray:
    r"""Homogeneous translation by the vector t.

    .. math::

        T(t) = \begin{pmatrix} I & t \\ 0 & 1 \end{pmatrix}

    Parameters
    ----------
    t : array-like, shape (3,)

    Returns
    -------
    T : ndarray, shape (4, 4)
    """
    offset = check_vector(t, "t")
    matrix = np.eye(4)
    matrix[:3, 3] = offset
    return matrix


def homogeneous(rotation: FloatArray, offset: FloatArray | None = None) -> FloatArray:
    """Embed a 3x3 matrix, and optionally a translation, in a 4x4 matrix.

    Parameters
    ----------
    rotation : ndarray, shape (3, 3)
    offset : ndarray, shape (3,), optional

    Returns
    -------
    M : ndarray, shape (4, 4)
    """
    matrix = np.eye(4)
    matrix[:3, :3] = rotation
    if offset is not None:
        matrix[:3, 3] = offset
    return matrix
