"""The printing errors of the paper, each beside its correction, as data.

The app shows them and the tests pin them; the printed forms are quoted from
the paper's text.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from freerot._composite import composite_angles
from freerot._elementary import rot_x, rot_y, rot_z
from freerot._validation import FloatArray, check_angle, check_vector, unit_components


@dataclass(frozen=True)
class Erratum:
    """One printing error of the paper.

    Attributes
    ----------
    key : str
        A stable identifier, such as ``"formula-3"``.
    section : str
        Where the paper prints it.
    title : str
        A few words on what is wrong.
    printed : str
        The formula as printed, in plain text.
    corrected : str
        The correct formula, in plain text.
    explanation : str
        One sentence on why the printed form is wrong.
    printed_latex, corrected_latex : str
        The same two formulas in LaTeX (matplotlib mathtext subset).
    entries : tuple of (int, int)
        For a matrix erratum, the zero-based (row, column) of the wrong entries.
    """

    key: str
    section: str
    title: str
    printed: str
    corrected: str
    explanation: str
    printed_latex: str
    corrected_latex: str
    entries: tuple[tuple[int, int], ...] = ()


FORMULA_3 = Erratum(
    key="formula-3",
    section="§6, formula (3)",
    title="r23 and r32: a plus sign where a product belongs",
    printed="r23 = −sinθ·c1 + (1−cosθ)·c2 + c3,  r32 = sinθ·c1 + (1−cosθ)·c2 + c3",
    corrected="r23 = −sinθ·c1 + (1−cosθ)·c2·c3,  r32 = sinθ·c1 + (1−cosθ)·c2·c3",
    explanation=(
        "Every off-diagonal entry has the form ±sinθ·ck + (1−cosθ)·ci·cj, as r21 and r31 "
        "in the paper's own working show; with + c3 the printed matrix is not orthogonal."
    ),
    printed_latex=(
        r"$r_{23} = -\sin\theta\,c_1 + (1-\cos\theta)\,c_2 + c_3,\quad "
        r"r_{32} = \sin\theta\,c_1 + (1-\cos\theta)\,c_2 + c_3$"
    ),
    corrected_latex=(
        r"$r_{23} = -\sin\theta\,c_1 + (1-\cos\theta)\,c_2 c_3,\quad "
        r"r_{32} = \sin\theta\,c_1 + (1-\cos\theta)\,c_2 c_3$"
    ),
    entries=((1, 2), (2, 1)),
)

COMPOSITE_ORDER = Erratum(
    key="composite-order",
    section="§5, the composite of §2",
    title="the product X Y Z Z⁻¹ Y⁻¹ X⁻¹ cancels to the identity",
    printed="x = X Y Z Z⁻¹ Y⁻¹ X⁻¹ (p − u) + u",
    corrected="x = Rx⁻¹ Ry⁻¹ Rz(θ) Ry Rx (p − u) + u,  i.e. M = T⁻¹·Rx⁻¹·Ry⁻¹·Rz(θ)·Ry·Rx·T",
    explanation=(
        "In the printed order Z·Z⁻¹, then Y·Y⁻¹ and X·X⁻¹ cancel, so it rotates nothing; the "
        "alignments Rx, Ry act first, Rz(θ) turns, and their inverses act last."
    ),
    printed_latex=r"$x = X\,Y\,Z\,Z^{-1}\,Y^{-1}\,X^{-1}\,(p - u) + u$",
    corrected_latex=(r"$x = R_x^{-1}\,R_y^{-1}\,R_z(\theta)\,R_y\,R_x\,(p - u) + u$"),
)

GRAM_SCHMIDT = Erratum(
    key="gram-schmidt",
    section="§3, step 1 and step 2",
    title="the Gram–Schmidt step and the projection are garbled",
    printed="v2′ = v − v·(v1·v2)/(|v1||v2|),  v0′ = v0 − (v0·(v0′·v3)/(|v0′||v3|))",
    corrected="v2′ = v2 − (v1·v2)·v1 for a unit v1,  v0′ = v0 − (v0·v3)·v3 for a unit v3",
    explanation=(
        "Gram–Schmidt subtracts from v2 its component along v1, (v1·v2)·v1, and the projection "
        "onto the plane subtracts from v0 its component along the unit axis v3; the printed "
        "forms subtract a scaled copy of the vector itself and use v0′ before it is defined."
    ),
    printed_latex=(
        r"$v_2' = v - v\cdot\frac{v_1 \cdot v_2}{|v_1||v_2|},\quad "
        r"v_0' = v_0 - \left(v_0 \cdot \frac{v_0' \cdot v_3}{|v_0'||v_3|}\right)$"
    ),
    corrected_latex=(
        r"$v_2' = v_2 - (v_1 \cdot v_2)\,v_1,\quad v_0' = v_0 - (v_0 \cdot v_3)\,v_3$"
    ),
)

#: The paper's three printing errors, in the order DESIGN and the app list them.
ERRATA: tuple[Erratum, ...] = (FORMULA_3, COMPOSITE_ORDER, GRAM_SCHMIDT)


def printed_composite_product(direction: Any, angle: Any, *, degrees: bool = False) -> FloatArray:
    """§5's composite in the printed order, X·Y·Z·Z⁻¹·Y⁻¹·X⁻¹, for an axis direction.

    X = Rx(α), Y = Ry(β) and Z = Rz(θ) are the composite's own rotations; in
    this order each meets its inverse, so the product is the identity up to
    rounding whatever the axis and the angle.

    Parameters
    ----------
    direction : array-like, shape (3,)
    angle : float
    degrees : bool, default False

    Returns
    -------
    P : ndarray, shape (3, 3)
    """
    c = np.array(unit_components(direction))
    theta = check_angle(angle, degrees=degrees)
    angles = composite_angles(c)
    x, y, z = rot_x(angles.alpha), rot_y(angles.beta), rot_z(theta)
    product: FloatArray = x @ y @ z @ z.T @ y.T @ x.T
    return product


def printed_gram_schmidt(v1: Any, v2: Any) -> FloatArray:
    r"""§3's step 1 as printed, :math:`v_2' = v_2 - v_2\,(v_1 \cdot v_2)/(|v_1||v_2|)`.

    It scales v2 instead of removing its component along v1, so the result
    is still parallel to v2 and, unless v2 ⟂ v1 already, not perpendicular to v1.

    Parameters
    ----------
    v1, v2 : array-like, shape (3,)
        The axis direction and the helper vector.

    Returns
    -------
    v2_printed : ndarray, shape (3,)
    """
    first = check_vector(v1, "v1")
    second = check_vector(v2, "v2")
    unit_components(first, "v1")  # refuses a zero vector, naming it
    unit_components(second, "v2")
    cosine = float(first @ second) / float(np.linalg.norm(first) * np.linalg.norm(second))
    result: FloatArray = second - second * cosine
    return result
