"""The printing errors of the paper, each beside its correction, as data.

The app shows them and the tests pin them; the printed forms are quoted from
the paper's text.
"""

from __future__ import annotations

from dataclasses import dataclass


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
