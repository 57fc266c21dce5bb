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
    rx = _rx(angles.cos_alpha, angles.sin_alpha)
    ry = _ry(angles.cos_beta, angles.sin_beta)
    alpha_reason = _alpha_identity_reason(c, angles)
    beta_reason = _beta_identity_reason(c, angles)
    return (
        _translate_to_origin(u),
        _align_about_x(rx, angles.alpha, rx @ c, alpha_reason),
        _align_about_y(ry, angles.beta, beta_reason),
        _turn_about_z(theta),
        _undo_about_y(ry, angles.beta, beta_reason),
        _undo_about_x(rx, angles.alpha, alpha_reason),
        _translate_back(u),
    )


def _alpha_identity_reason(c: FloatArray, angles: CompositeAngles) -> str:
    """Why step 2 (about X by α) is the identity for the direction c, or "" if it is not."""
    if angles.cos_beta == 0.0 and c[1] == 0.0 and c[2] == 0.0:
        return (
            "The axis lies along ±X, so a turn about X cannot move it: α is undefined and "
            "this step is the identity (α = 0)."
        )
    if c[1] == 0.0:
        return "The axis already lies in the XZ plane (c2 = 0), so this step is the identity."
    return ""


def _beta_identity_reason(c: FloatArray, angles: CompositeAngles) -> str:
    """Why step 3 (about Y by β) is the identity for the direction c, or "" if it is not."""
    if not (angles.sin_beta == 0.0 and angles.cos_beta > 0.0):
        return ""
    if c[0] == 0.0 and c[1] == 0.0 and c[2] > 0.0:
        return "The axis already lies along +Z (c1 = 0), so this step is the identity."
    return "After step 2 the axis already lies along +Z (c1 = 0): this step is the identity."


def _translate_to_origin(u: FloatArray) -> Step:
    """Step 1: the translation by −u."""
    return translation_step(
        "Translate by −u",
        -u,
        f"Move the whole scene by −u = {fmt.vector(-u)}, so that the axis point "
        f"u = {fmt.vector(u)} comes to the origin and the axis passes through O.",
        "The origin is already on the axis (u = 0), so nothing moves.",
    )


def _align_about_x(rx: FloatArray, alpha: float, aligned: FloatArray, reason: str) -> Step:
    """Step 2: about X by α, which takes the direction to ``aligned`` in the XZ plane."""
    return Step(
        name="Rotate about X by α",
        matrix=homogeneous(rx),
        angle=alpha,
        explanation=reason
        or f"Turn about the X axis by α = {fmt.degrees(alpha)}, until the axis lies in the "
        f"XZ plane: c becomes {fmt.vector(aligned)}.",
        formula=ALPHA_FORMULA,
        formula_latex=ALPHA_LATEX,
        degenerate=bool(reason),
        partial=lambda t: homogeneous(rot_x(t * alpha)),
    )


def _align_about_y(ry: FloatArray, beta: float, reason: str) -> Step:
    """Step 3: about Y by β, which takes the direction onto +Z."""
    return Step(
        name="Rotate about Y by β",
        matrix=homogeneous(ry),
        angle=beta,
        explanation=reason
        or f"Turn about the Y axis by β = {fmt.degrees(beta)}, until the axis lies along +Z: "
        "the rotation axis is now the Z axis.",
        formula=BETA_FORMULA,
        formula_latex=BETA_LATEX,
        degenerate=bool(reason),
        partial=lambda t: homogeneous(rot_y(t * beta)),
    )


def _turn_about_z(theta: float) -> Step:
    """Step 4: the rotation itself, by θ about Z."""
    if theta == 0.0:
        explanation = "θ = 0, so nothing turns: this step is the identity."
    elif abs(theta) == math.pi:
        explanation = (
            "The rotation itself: a half turn (θ = 180°) about Z, which is now the "
            "rotation axis; every point goes to the opposite side of it."
        )
    else:
        explanation = (
            f"The rotation itself: turn by θ = {fmt.degrees(theta)} about Z, which is "
            "now the rotation axis (§1's plane rotation in the XY plane)."
        )
    return Step(
        name="Rotate about Z by θ",
        matrix=homogeneous(rot_z(theta)),
        angle=theta,
        explanation=explanation,
        degenerate=theta == 0.0,
        partial=lambda t: homogeneous(rot_z(t * theta)),
    )


def _undo_about_y(ry: FloatArray, beta: float, reason: str) -> Step:
    """Step 5: back about Y by −β, the inverse of step 3."""
    return Step(
        name="Undo the Y rotation: −β",
        matrix=homogeneous(ry.T),
        angle=-beta + 0.0,
        explanation=(reason and "Step 3 was the identity, so is its inverse.")
        or f"Turn back about Y by −β = {fmt.degrees(-beta)}; Ry(−β) = Ry(β)ᵀ.",
        formula="−β",
        formula_latex=r"$-\beta$",
        degenerate=bool(reason),
        partial=lambda t: homogeneous(rot_y(-t * beta)),
    )


def _undo_about_x(rx: FloatArray, alpha: float, reason: str) -> Step:
    """Step 6: back about X by −α, the inverse of step 2."""
    return Step(
        name="Undo the X rotation: −α",
        matrix=homogeneous(rx.T),
        angle=-alpha + 0.0,
        explanation=(reason and "Step 2 was the identity, so is its inverse.")
        or f"Turn back about X by −α = {fmt.degrees(-alpha)}; the axis has its own "
        "direction c again.",
        formula="−α",
        formula_latex=r"$-\alpha$",
        degenerate=bool(reason),
        partial=lambda t: homogeneous(rot_x(-t * alpha)),
    )


def _translate_back(u: FloatArray) -> Step:
    """Step 7: the translation by +u, which puts the axis back where it was."""
    return translation_step(
        "Translate back by +u",
        u,
        f"Move everything back by +u = {fmt.vector(u)}: the axis is where it started, "
        "and the object has turned by θ about it.",
        "u = 0, so nothing moves: the rotation is complete.",
    )
