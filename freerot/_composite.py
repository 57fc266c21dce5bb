"""§2 of the paper: the rotation as a composite of 7 elementary steps.

Translate u to the origin; rotate about X by α so that the axis lies in the
XZ plane; rotate about Y by β so that it lies along +Z; rotate by θ about Z;
then undo the Y rotation, the X rotation and the translation:

    M = T(u) · Rx(−α) · Ry(−β) · Rz(θ) · Ry(β) · Rx(α) · T(−u)

(§5 prints this product as X Y Z Z⁻¹ Y⁻¹ X⁻¹, an erratum.)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from freerot import _format as fmt
from freerot._axis import Axis
from freerot._elementary import homogeneous, rot_x, rot_y, rot_z
from freerot._steps import Step, translation_step
from freerot._validation import FloatArray


@dataclass(frozen=True)
class CompositeAngles:
    """The two alignment angles of the composite, exactly as cosines and sines.

    α turns the axis about X into the XZ plane; β then turns it about Y onto +Z.

    Attributes
    ----------
    cos_alpha, sin_alpha : float
        cos α = |c3|/d and sin α = sgn(c3)·c2/d with d = √(c2² + c3²) and
        sgn(0) = +1: the smallest turn, |α| ≤ 90°. When d = 0 (axis along ±X)
        α is undefined and 0 is taken.
    cos_beta, sin_beta : float
        cos β = sgn(c3)·d and sin β = −c1.
    """

    cos_alpha: float
    sin_alpha: float
    cos_beta: float
    sin_beta: float

    @property
    def alpha(self) -> float:
        """α in radians, in [-π/2, π/2]."""
        return math.atan2(self.sin_alpha, self.cos_alpha) + 0.0

    @property
    def beta(self) -> float:
        """β in radians, in [-π, π]."""
        return math.atan2(self.sin_beta, self.cos_beta) + 0.0


ALPHA_FORMULA = "α = atan(c2 / c3)"
BETA_FORMULA = "β = atan2(−c1, sgn(c3)·√(c2² + c3²))"
ALPHA_LATEX = r"$\alpha = \arctan(c_2 / c_3)$"
BETA_LATEX = r"$\beta = \mathrm{atan2}\left(-c_1,\ \mathrm{sgn}(c_3)\sqrt{c_2^2 + c_3^2}\right)$"


def composite_angles(direction: FloatArray) -> CompositeAngles:
    """The alignment angles α and β for a unit axis direction.

    Parameters
    ----------
    direction : ndarray, shape (3,)
        A unit vector c.

    Returns
    -------
    angles : CompositeAngles
    """
    c1, c2, c3 = (float(v) for v in direction)
    sign = -1.0 if c3 < 0.0 else 1.0
    largest = max(abs(c2), abs(c3))
    if largest == 0.0:
        return CompositeAngles(1.0, 0.0, 0.0, -c1)
    # α depends only on the ratio c2 : c3. For an axis within 1e-308 of ±X,
    # c2, c3 and d are subnormal and carry as few as one significant bit, so
    # c2/d and c3/d would be a rotation by a wrong angle or no rotation at
    # all. Divided by the larger of them first, both are normal numbers
    # (the division is exact or correctly rounded) and d lies in [1, √2].
    y, z = c2 / largest, c3 / largest
    d = math.hypot(y, z)
    return CompositeAngles(abs(z) / d, sign * y / d, sign * largest * d, -c1)


def _rx(cos: float, sin: float) -> FloatArray:
    return np.array(((1.0, 0.0, 0.0), (0.0, cos, -sin), (0.0, sin, cos)))


def _ry(cos: float, sin: float) -> FloatArray:
    return np.array(((cos, 0.0, sin), (0.0, 1.0, 0.0), (-sin, 0.0, cos)))


def composite_steps(axis: Axis, theta: float) -> tuple[Step, ...]:
    """The paper's 7 steps for a rotation by ``theta`` about ``axis``.

    Parameters
    ----------
    axis : Axis
    theta : float
        θ in radians, already reduced to [-π, π].

    Returns
    -------
    steps : tuple of 7 Step
    """
    u = axis.point
    c = axis.direction
    angles = composite_angles(c)
    alpha, beta = angles.alpha, angles.beta
    rx = _rx(angles.cos_alpha, angles.sin_alpha)
    ry = _ry(angles.cos_beta, angles.sin_beta)
    along_x = angles.cos_beta == 0.0 and c[1] == 0.0 and c[2] == 0.0
    in_xz = c[1] == 0.0
    along_z = c[0] == 0.0 and c[1] == 0.0 and c[2] > 0.0
    no_turn = theta == 0.0

    if along_x:
        alpha_reason = (
            "The axis lies along ±X, so a turn about X cannot move it: α is undefined and "
            "this step is the identity (α = 0)."
        )
    elif in_xz:
        alpha_reason = (
            "The axis already lies in the XZ plane (c2 = 0), so this step is the identity."
        )
    else:
        alpha_reason = ""
    if angles.sin_beta == 0.0 and angles.cos_beta > 0.0:
        beta_reason = (
            "The axis already lies along +Z (c1 = 0), so this step is the identity."
            if along_z
            else "After step 2 the axis already lies along +Z (c1 = 0): this step is the identity."
        )
    else:
        beta_reason = ""
    half_turn = abs(theta) == math.pi
    shown_u = fmt.vector(u)
    aligned = rx @ c
    steps = (
        translation_step(
            "Translate by −u",
            -u,
            f"Move the whole scene by −u = {fmt.vector(-u)}, so that the axis point "
            f"u = {shown_u} comes to the origin and the axis passes through O.",
            "The origin is already on the axis (u = 0), so nothing moves.",
        ),
        Step(
            name="Rotate about X by α",
            matrix=homogeneous(rx),
            angle=alpha,
            explanation=alpha_reason
            or f"Turn about the X axis by α = {fmt.degrees(alpha)}, until the axis lies in the "
            f"XZ plane: c becomes {fmt.vector(aligned)}.",
            formula=ALPHA_FORMULA,
            formula_latex=ALPHA_LATEX,
            degenerate=bool(alpha_reason),
            partial=lambda t: homogeneous(rot_x(t * alpha)),
        ),
        Step(
            name="Rotate about Y by β",
            matrix=homogeneous(ry),
            angle=beta,
            explanation=beta_reason
            or f"Turn about the Y axis by β = {fmt.degrees(beta)}, until the axis lies along +Z: "
            "the rotation axis is now the Z axis.",
            formula=BETA_FORMULA,
            formula_latex=BETA_LATEX,
            degenerate=bool(beta_reason),
            partial=lambda t: homogeneous(rot_y(t * beta)),
        ),
        Step(
            name="Rotate about Z by θ",
            matrix=homogeneous(rot_z(theta)),
            angle=theta,
            explanation=(
                "θ = 0, so nothing turns: this step is the identity."
                if no_turn
                else "The rotation itself: a half turn (θ = 180°) about Z, which is now the "
                "rotation axis; every point goes to the opposite side of it."
                if half_turn
                else f"The rotation itself: turn by θ = {fmt.degrees(theta)} about Z, which is "
                "now the rotation axis (§1's plane rotation in the XY plane)."
            ),
            degenerate=no_turn,
            partial=lambda t: homogeneous(rot_z(t * theta)),
        ),
        Step(
            name="Undo the Y rotation: −β",
            matrix=homogeneous(ry.T),
            angle=-beta + 0.0,
            explanation=(beta_reason and "Step 3 was the identity, so is its inverse.")
            or f"Turn back about Y by −β = {fmt.degrees(-beta)}; Ry(−β) = Ry(β)ᵀ.",
            formula="−β",
            formula_latex=r"$-\beta$",
            degenerate=bool(beta_reason),
            partial=lambda t: homogeneous(rot_y(-t * beta)),
        ),
        Step(
            name="Undo the X rotation: −α",
            matrix=homogeneous(rx.T),
            angle=-alpha + 0.0,
            explanation=(alpha_reason and "Step 2 was the identity, so is its inverse.")
            or f"Turn back about X by −α = {fmt.degrees(-alpha)}; the axis has its own "
            "direction c again.",
            formula="−α",
            formula_latex=r"$-\alpha$",
            degenerate=bool(alpha_reason),
            partial=lambda t: homogeneous(rot_x(-t * alpha)),
        ),
        translation_step(
            "Translate back by +u",
            u,
            f"Move everything back by +u = {shown_u}: the axis is where it started, "
            "and the object has turned by θ about it.",
            "u = 0, so nothing moves: the rotation is complete.",
        ),
    )
    return steps
