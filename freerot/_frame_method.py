"""§5 of the paper: rotate in the axis frame, R = A·Rz(θ)·Aᵀ.

A point's coordinates in the frame (A, u) are x′ = Aᵀ(p − u) (eq. 1). The
axis is the frame's Z axis, so the rotation there is Rz(θ); eq. (2) brings the
result back: p′ = A·Rz(θ)·Aᵀ(p − u) + u.
"""

from __future__ import annotations

import numpy as np

from freerot import _format as fmt
from freerot._axis import Axis
from freerot._closed_form import matrix_from_axis_angle
from freerot._conversions import axis_angle_from_matrix
from freerot._elementary import homogeneous, rot_z
from freerot._frame import frame_construction
from freerot._steps import Step, translation_step
from freerot._validation import FloatArray, cos_sin


def frame_rotation(direction: FloatArray, theta: float) -> FloatArray:
    """R = A·Rz(θ)·Aᵀ with the default frame A of ``direction``.

    Parameters
    ----------
    direction : ndarray, shape (3,)
    theta : float
        Radians.

    Returns
    -------
    R : ndarray, shape (3, 3)
    """
    frame = frame_construction(direction).matrix
    result: FloatArray = frame @ rot_z(theta) @ frame.T
    return result


def _turn(axis_direction: FloatArray, angle: float, t: float) -> FloatArray:
    """The 4x4 rotation by t·angle about a direction through the origin."""
    return homogeneous(matrix_from_axis_angle(axis_direction, t * angle))


def frame_steps(axis: Axis, theta: float) -> tuple[Step, ...]:
    """The frame method's 5 steps: translate, Aᵀ, Rz(θ), A, translate back.

    Parameters
    ----------
    axis : Axis
    theta : float
        θ in radians, already reduced to [-π, π].

    Returns
    -------
    steps : tuple of 5 Step
    """
    u = axis.point
    construction = frame_construction(axis.direction)
    frame = construction.matrix
    turn_axis, turn_angle = axis_angle_from_matrix(frame.T)
    identity_frame = bool(np.array_equal(frame, np.eye(3)))
    columns = (
        f"a = {fmt.vector(construction.a)}, b = {fmt.vector(construction.b)}, "
        f"c = {fmt.vector(construction.c)}"
    )
    frame_reason = (
        "The axis is +Z, so A = I and this step is the identity." if identity_frame else ""
    )
    _, sin = cos_sin(theta)
    steps = (
        translation_step(
            "Translate by −u",
            -u,
            f"Move the scene by −u = {fmt.vector(-u)}, so that the frame's origin "
            f"u = {fmt.vector(u)} comes to O: the p − u of equation (1).",
            "The origin is already on the axis (u = 0), so nothing moves.",
        ),
        Step(
            name="Into the axis frame: Aᵀ",
            matrix=homogeneous(frame.T),
            angle=None,
            explanation=frame_reason
            or f"Apply Aᵀ, equation (1): the frame A ({columns}) is carried onto the world "
            "axes, a onto X, b onto Y and the rotation axis c onto Z.",
            formula="A = (a b c), a ⟂ c, b = c × a",
            formula_latex=r"$A = (a\ b\ c),\quad a \perp c,\quad b = c \times a$",
            degenerate=bool(frame_reason),
            partial=lambda t: _turn(turn_axis, turn_angle, t),
        ),
        Step(
            name="Rotate about Z by θ",
            matrix=homogeneous(rot_z(theta)),
            angle=theta,
            explanation=(
                "θ = 0, so nothing turns: this step is the identity."
                if theta == 0.0
                else f"In the axis frame the axis is Z: turn by θ = {fmt.degrees(theta)} with "
                "Rz(θ)" + ("; a half turn." if sin == 0.0 else ".")
            ),
            degenerate=theta == 0.0,
            partial=lambda t: homogeneous(rot_z(t * theta)),
        ),
        Step(
            name="Back to the world: A",
            matrix=homogeneous(frame),
            angle=None,
            explanation=(frame_reason and "A = I, so this step is the identity too.")
            or "Apply A, equation (2): the world axes go back onto a, b, c, and the "
            "rotation axis is along c again.",
            degenerate=bool(frame_reason),
            partial=lambda t: _turn(turn_axis, -turn_angle, t),
        ),
        translation_step(
            "Translate back by +u",
            u,
            f"Add u = {fmt.vector(u)} back, the + u of equation (2): the point has "
            "turned by θ about the axis through u.",
            "u = 0, so nothing moves: the rotation is complete.",
        ),
    )
    return steps
