"""Exact entries of R, as a teacher writes them: √3/2, 1/3, (2 + √2)/4. No Qt.

When the direction has small whole components and θ is a multiple of 15°,
every entry of formula (3) is a sum of square roots over a whole number, and
sympy, imported only here and only when exact entries are asked for, finds
it. Exact trigonometric values and the simplification of the sums are what
sympy is built for; our own code keeps to writing them out.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

import freerot as fr
from app.core import formatting

#: Three numbers, as a tuple or an array.
Vector = Sequence[float] | NDArray[np.float64]

#: The largest whole component a direction may have for exact entries: beyond it the
#: roots are long, and a teacher would not ask for them.
LARGEST_COMPONENT = 12
#: θ must be a multiple of this, in degrees: the angles whose sines are roots of whole numbers.
ANGLE_STEP = 15
#: A point u with at most this many decimals is read as the fraction it spells.
POINT_DECIMALS = 3
POINT_LIMIT = 1000


class NotExactError(ValueError):
    """The rotation has no short exact form; the message says why, for a note."""


@dataclass(frozen=True)
class ExactEntry:
    r"""One exact value in three spellings.

    Attributes
    ----------
    text : str
        For reading back or pasting, with ``-`` and ``√``: ``(2 + √2)/4``.
    display : str
        For the screen, with a true minus sign: ``−√3/2``.
    latex : str
        ``\frac{2 + \sqrt{2}}{4}``.
    value : float
    """

    text: str
    display: str
    latex: str
    value: float


def whole_direction(direction: Vector) -> tuple[int, int, int]:
    """``direction`` as three whole numbers, or :class:`NotExactError` saying why not."""
    components = [float(v) for v in direction]
    if not all(v.is_integer() and abs(v) <= LARGEST_COMPONENT for v in components):
        shown = ", ".join(f"{v:g}" for v in components)
        raise NotExactError(
            f"not exact: the direction ({shown}) is not made of whole numbers from "
            f"−{LARGEST_COMPONENT} to {LARGEST_COMPONENT}"
        )
    x, y, z = (int(v) for v in components)
    return x, y, z


def whole_angle(degrees: float) -> int:
    """θ in whole degrees when it is a multiple of :data:`ANGLE_STEP`, else NotExactError."""
    steps = degrees / ANGLE_STEP
    if not math.isfinite(steps) or abs(steps - round(steps)) > 1e-9:
        raise NotExactError(f"not exact: θ = {degrees:g}° is not a multiple of {ANGLE_STEP}°")
    return round(steps) * ANGLE_STEP


def exact_rotation(direction: Vector, degrees: float) -> list[list[ExactEntry]]:
    """R of formula (3) with exact entries.

    Parameters
    ----------
    direction : 3 floats
        Whole numbers from −12 to 12, not all 0; need not be unit.
    degrees : float
        θ, a multiple of 15°.

    Raises
    ------
    NotExactError
        When the rotation has no short exact form, saying why.
    ImportError
        When sympy, the ``exact`` extra, is not installed.
    """
    x, y, z = whole_direction(direction)
    angle = whole_angle(degrees)
    if not (x or y or z):
        raise NotExactError("not exact: the direction is zero")
    return [[_entry(value) for value in row] for row in _rotation(x, y, z, angle)]


def exact_motion(point: Vector, direction: Vector, degrees: float) -> list[list[ExactEntry]]:
    """The 4x4 matrix M = [R, u − R·u; 0, 1] with exact entries.

    Raises
    ------
    NotExactError
        As :func:`exact_rotation`, and when u is not a short decimal.
    """
    import sympy

    x, y, z = whole_direction(direction)
    angle = whole_angle(degrees)
    if not (x or y or z):
        raise NotExactError("not exact: the direction is zero")
    u = sympy.Matrix([_short_decimal(value) for value in point])
    rotation = sympy.Matrix(_rotation(x, y, z, angle))
    offset = u - rotation * u
    rows = [[*rotation.row(i), offset[i]] for i in range(3)] + [[0, 0, 0, 1]]
    return [[_entry(sympy.sympify(value)) for value in row] for row in rows]


def _short_decimal(value: float) -> Any:
    import sympy

    text = formatting.number(value, POINT_DECIMALS)
    if abs(value) > POINT_LIMIT or float(text) != float(value):
        raise NotExactError(
            f"not exact: u has {float(value)!r}, not a number of at most {POINT_DECIMALS} decimals "
            f"within ±{POINT_LIMIT}"
        )
    return sympy.Rational(text)


def _rotation(x: int, y: int, z: int, angle: int) -> list[list[Any]]:
    """Formula (3) in sympy: cos θ·I + (1 − cos θ)·c·cᵀ + sin θ·[c]×, each entry simplified."""
    import sympy

    c = sympy.Matrix([x, y, z]) / sympy.sqrt(x * x + y * y + z * z)
    theta = sympy.Rational(angle, 180) * sympy.pi
    cos, sin = sympy.cos(theta), sympy.sin(theta)
    cross = sympy.Matrix([[0, -c[2], c[1]], [c[2], 0, -c[0]], [-c[1], c[0], 0]])
    matrix = cos * sympy.eye(3) + (1 - cos) * c * c.T + sin * cross
    return [[sympy.expand(matrix[i, j]) for j in range(3)] for i in range(3)]


def _entry(value: Any) -> ExactEntry:
    """One sympy value written out as :func:`_roots` does, or else in sympy's own spelling."""
    entry = _roots(value)
    return entry if entry is not None else _as_sympy_writes(value)


def _roots(value: Any) -> ExactEntry | None:
    """A sum of roots with fractions before them, whole terms first, then by radicand; or None."""
    import sympy

    terms = []
    for term in sympy.Add.make_args(sympy.expand(value)):
        coefficient, radical = term.as_coeff_Mul()
        radicand = _radicand(radical)
        if radicand is None or not coefficient.is_Rational:
            return None
        if coefficient != 0:
            terms.append((radicand, coefficient))
    # Over one denominator, as a teacher writes (2 + √2)/4 rather than 1/2 + √2/4.
    denominator = math.lcm(*(int(coefficient.q) for _, coefficient in terms)) if terms else 1
    terms = [(radicand, coefficient * denominator) for radicand, coefficient in terms]
    terms.sort(key=lambda term: (term[0] != 1, term[0]))
    text = _joined(terms, denominator, latex=False)
    latex = _joined(terms, denominator, latex=True)
    return ExactEntry(text, text.replace("-", "−"), latex, float(value))


def _radicand(radical: Any) -> int | None:
    """The n of √n (1 for no root), or None for anything else."""
    import sympy

    if radical == 1:
        return 1
    if isinstance(radical, sympy.Pow) and radical.exp == sympy.Rational(1, 2):
        base = radical.base
        return int(base) if base.is_Integer and base > 0 else None
    return None


def _term(radicand: int, coefficient: Any, latex: bool) -> str:
    r"""|coefficient|·√radicand, such as ``3√2`` or ``3\sqrt{2}``; the sign is the caller's."""
    size = abs(coefficient)
    if radicand == 1:
        return str(size)
    root = f"\\sqrt{{{radicand}}}" if latex else f"√{radicand}"
    return root if size == 1 else f"{size}{root}"


def _joined(terms: list[tuple[int, Any]], denominator: int, latex: bool) -> str:
    if not terms:
        return "0"
    pieces = []
    for index, (radicand, coefficient) in enumerate(terms):
        negative = coefficient < 0
        body = _term(radicand, coefficient, latex)
        if index == 0:
            pieces.append(f"-{body}" if negative else body)
        else:
            pieces.append(f" - {body}" if negative else f" + {body}")
    numerator = "".join(pieces)
    if denominator == 1:
        return numerator
    if latex:
        if len(terms) == 1 and numerator.startswith("-"):
            return f"-\\frac{{{numerator[1:]}}}{{{denominator}}}"
        return f"\\frac{{{numerator}}}{{{denominator}}}"
    return f"{numerator}/{denominator}" if len(terms) == 1 else f"({numerator})/{denominator}"


def _as_sympy_writes(value: Any) -> ExactEntry:
    import sympy

    text = sympy.sstr(value).replace("sqrt", "√")
    return ExactEntry(text, text.replace("-", "−"), sympy.latex(value), float(value))


#: Seven (or five) matrices of exact entries; None where an entry has no short exact form.
ExactMatrices = list[list[list["ExactEntry | None"]]]


def exact_steps(
    point: Vector, direction: Vector, degrees: float, method: str = "composite"
) -> tuple[ExactMatrices, ExactMatrices]:
    """A derivation's step matrices and their products, exactly.

    For the composite (§2), α and β come from c's components (cos α = c3/d,
    sin α = c2/d with d = √(c2² + c3²); cos β = d, sin β = −c1). For the
    change of frame (§5), A's columns are Gram–Schmidt's from the same helper
    as freerot's, so each is a fraction times a root. Either way they are exact
    wherever R is. Each entry is checked against freerot's own steps; one that
    differs, or is not a sum of roots over a whole number, is None, for the
    caller to show in decimals: an entry is never shown wrong.

    Parameters
    ----------
    point, direction : 3 floats
    degrees : float
    method : {"composite", "frame"}

    Returns
    -------
    steps, products : lists of 7 (composite) or 5 (frame) 4x4 matrices of ExactEntry or None

    Raises
    ------
    NotExactError
        As :func:`exact_motion`.
    """
    import sympy

    x, y, z = whole_direction(direction)
    angle = whole_angle(degrees)
    if not (x or y or z):
        raise NotExactError("not exact: the direction is zero")
    u = sympy.Matrix([_short_decimal(value) for value in point])
    build = _frame_matrices if method == "frame" else _composite_matrices
    matrices = build(x, y, z, angle, u)
    products = []
    product = sympy.eye(4)
    for matrix in matrices:
        product = (matrix * product).applyfunc(sympy.expand)
        products.append(product)
    numeric = fr.decompose(fr.Axis(point, direction), float(degrees), method, degrees=True)
    return (
        [_checked(m, step.matrix) for m, step in zip(matrices, numeric.steps, strict=True)],
        [_checked(p, numeric.product(k)) for k, p in enumerate(products, 1)],
    )


def _checked(matrix: Any, numeric: NDArray[np.float64]) -> list[list[ExactEntry | None]]:
    """The entries of a sympy matrix written out, None where one is not freerot's or not roots."""
    rows: list[list[ExactEntry | None]] = []
    for i in range(matrix.rows):
        row: list[ExactEntry | None] = []
        for j in range(matrix.cols):
            entry = _roots(matrix[i, j])
            if entry is not None and abs(entry.value - float(numeric[i, j])) > 1e-9:
                entry = None
            row.append(entry)
        rows.append(row)
    return rows


def _frame_matrices(x: int, y: int, z: int, angle: int, u: Any) -> list[Any]:
    """T(−u), Aᵀ, Rz(θ), A, T(u) of §5, in sympy, with freerot's frame A.

    The helper is the world axis most nearly perpendicular to c, the first of
    equals, as :func:`freerot.frame_from_axis` chooses it; then a = v2′/|v2′|
    with v2′ = v2 − (c·v2)·c, and b = c × a.
    """
    import sympy

    components = (x, y, z)
    helper_index = min(range(3), key=lambda i: abs(components[i]))
    c = sympy.Matrix(components) / sympy.sqrt(x * x + y * y + z * z)
    helper = sympy.Matrix([1 if i == helper_index else 0 for i in range(3)])
    projection = helper - c[helper_index] * c
    a = (projection / sympy.sqrt(projection.dot(projection))).applyfunc(sympy.radsimp)
    b = c.cross(a).applyfunc(sympy.radsimp)
    frame = sympy.Matrix.hstack(a, b, c)
    theta = sympy.Rational(angle, 180) * sympy.pi
    cos_t, sin_t = sympy.cos(theta), sympy.sin(theta)
    turn = sympy.Matrix([[cos_t, -sin_t, 0], [sin_t, cos_t, 0], [0, 0, 1]])
    return [
        _shift(-u),
        _block(frame.T),
        _block(turn),
        _block(frame),
        _shift(u),
    ]


def _block(rotation: Any) -> Any:
    """A 3x3 sympy rotation as a 4x4 motion."""
    import sympy

    matrix = sympy.eye(4)
    matrix[:3, :3] = rotation
    return matrix


def _shift(offset: Any) -> Any:
    """The 4x4 translation by a sympy column."""
    import sympy

    matrix = sympy.eye(4)
    matrix[:3, 3] = offset
    return matrix


def _composite_matrices(x: int, y: int, z: int, angle: int, u: Any) -> list[Any]:
    """T(−u), Rx(α), Ry(β), Rz(θ), Ry(−β), Rx(−α), T(u) of §2, in sympy."""
    import sympy

    length = sympy.sqrt(x * x + y * y + z * z)
    c1, c2, c3 = x / length, y / length, z / length
    d = sympy.sqrt(c2**2 + c3**2)
    # An axis along X needs no turn about X: that step is the identity.
    cos_a, sin_a = (c3 / d, c2 / d) if d != 0 else (sympy.Integer(1), sympy.Integer(0))
    cos_b, sin_b = d, -c1
    theta = sympy.Rational(angle, 180) * sympy.pi
    cos_t, sin_t = sympy.cos(theta), sympy.sin(theta)

    def about_x(cos: Any, sin: Any) -> Any:
        return _block(sympy.Matrix([[1, 0, 0], [0, cos, -sin], [0, sin, cos]]))

    def about_y(cos: Any, sin: Any) -> Any:
        return _block(sympy.Matrix([[cos, 0, sin], [0, 1, 0], [-sin, 0, cos]]))

    turn = _block(sympy.Matrix([[cos_t, -sin_t, 0], [sin_t, cos_t, 0], [0, 0, 1]]))
    return [
        _shift(-u),
        about_x(cos_a, sin_a),
        about_y(cos_b, sin_b),
        turn,
        about_y(cos_b, -sin_b),
        about_x(cos_a, -sin_a),
        _shift(u),
    ]
