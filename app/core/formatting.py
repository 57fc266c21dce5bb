"""Matrices and vectors as text: plain, LaTeX, NumPy and JSON-ready lists. No Qt."""

from __future__ import annotations

import json
import re
from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray


def clean(value: float) -> float:
    """Return ``value`` with a negative zero made positive."""
    return float(value) + 0.0


#: A value below this fraction of the largest shown with it is what rounding left of a zero,
#: such as the 2.2e-16 in a permutation matrix; the library's step texts use the same bound.
NOISE = 1e-12


def without_noise(
    values: Sequence[float] | NDArray[np.float64], scale: float | None = None
) -> NDArray[np.float64]:
    """``values`` with rounding residue and negative zeros made 0, for showing.

    Parameters
    ----------
    values : array_like
        A number, a vector or a matrix.
    scale : float, optional
        The size the residue is measured against; by default the largest of
        ``values``. A translation t = u − R·u passes |u|, since its residue
        comes from u's.

    Returns
    -------
    shown : ndarray of float
        A copy; JSON output keeps the full values instead.
    """
    array = np.array(values, dtype=np.float64)
    finite = np.abs(array[np.isfinite(array)])
    size = float(finite.max(initial=0.0)) if scale is None else max(float(scale), 0.0)
    array[np.abs(array) < NOISE * size] = 0.0
    cleaned: NDArray[np.float64] = array + 0.0
    return cleaned


#: The minus sign for reading on screen; "-" is kept where text is read back or pasted.
TRUE_MINUS = "−"


def number(
    value: float,
    decimals: int | None = None,
    *,
    minus: str = "-",
    significant: int | None = None,
) -> str:
    """Format one number, without a negative zero.

    This is the app's one number formatter: the reports, the command line,
    the fields and the panels all call it (or :func:`vector`, :func:`shortest`
    and :func:`in_eps`, which call it), and differ only in the parameters they
    pass. A value that rounds to zero at the shown precision is shown as 0,
    never −0.

    Parameters
    ----------
    value : float
    decimals : int, optional
        Digits after the point; by default the shortest text that reads back
        as the same float.
    minus : str
        The minus sign: ``"-"`` for text that is read back, :data:`TRUE_MINUS`
        for display.
    significant : int, optional
        Significant digits instead, as ``format(value, ".{significant}g")``:
        for sizes and distances whose scale is not known, 0.0123 or 1.23e+04.

    Returns
    -------
    text : str
    """
    value = clean(value)
    if significant is not None:
        text = f"{value:.{significant}g}"
    elif decimals is None:
        text = repr(value)
    else:
        text = f"{value:.{decimals}f}"
    if text.startswith("-") and float(text) == 0.0:
        text = text[1:]
    return text if minus == "-" else text.replace("-", minus)


def shortest(value: float, *, minus: str = TRUE_MINUS) -> str:
    """The shortest text that reads back as exactly ``value``, as a field shows what was typed.

    Examples: 1e-9, 0.1, 2, −0.30000000000000004; a negative zero is 0.
    """
    text = number(value)
    text = re.sub(r"e([+-])0*(\d)", lambda m: "e" + m.group(1).replace("+", "") + m.group(2), text)
    text = text.removesuffix(".0")
    return text if minus == "-" else text.replace("-", minus)


#: Machine epsilon of a double, the unit of the small errors shown: 2.2e-16.
EPS = float(np.finfo(np.float64).eps)


def in_eps(value: float, *, minus: str = TRUE_MINUS) -> str:
    """A small error with its size in units of machine epsilon, such as ``2.2e-16 (1.0 ε)``."""
    return f"{number(value, significant=2, minus=minus)} ({epsilons(value, minus=minus)})"


def epsilons(value: float, *, minus: str = TRUE_MINUS) -> str:
    """An error in units of machine epsilon, to a tenth: ``value`` 4.4e-16 is ``2.0 ε``."""
    return f"{number(value / EPS, 1, minus=minus)} ε"


def plain_matrix(
    matrix: NDArray[np.float64],
    precision: int | None = None,
    indent: str = "  ",
    scale: float | None = None,
) -> str:
    """Rows of numbers aligned on their columns, residue below ``scale``'s shown as 0."""
    shown = without_noise(np.atleast_2d(matrix), scale)
    cells = [[number(v, precision) for v in row] for row in shown]
    widths = [max(len(row[j]) for row in cells) for j in range(len(cells[0]))]
    return "\n".join(
        indent + "  ".join(cell.rjust(width) for cell, width in zip(row, widths, strict=True))
        for row in cells
    )


def latex_matrix(
    matrix: NDArray[np.float64], precision: int | None = 6, scale: float | None = None
) -> str:
    r"""A ``pmatrix`` environment to paste into LaTeX, residue below ``scale``'s shown as 0."""
    shown = without_noise(np.atleast_2d(matrix), scale)
    rows = [" & ".join(number(v, precision) for v in row) for row in shown]
    return "\\begin{pmatrix}\n" + " \\\\\n".join("  " + row for row in rows) + "\n\\end{pmatrix}"


def numpy_matrix(
    matrix: NDArray[np.float64], precision: int | None = None, scale: float | None = None
) -> str:
    """An ``np.array([...])`` expression to paste into Python, residue shown as 0."""
    rows = [
        "[" + ", ".join(number(v, precision) for v in row) + "]"
        for row in without_noise(np.atleast_2d(matrix), scale)
    ]
    return "np.array([\n    " + ",\n    ".join(rows) + ",\n])"


def vector(
    values: Sequence[float] | NDArray[np.float64],
    decimals: int | None = None,
    *,
    minus: str = "-",
    scale: float | None = None,
) -> str:
    """A vector as ``(x, y, z)``, each component as :func:`number` formats it.

    Rounding residue, measured against ``scale`` (by default the largest
    component; see :func:`without_noise`), is shown as 0.
    """
    shown = without_noise(values, scale)
    return "(" + ", ".join(number(v, decimals, minus=minus) for v in shown) + ")"


def as_lists(matrix: NDArray[np.float64]) -> list[list[float]] | list[float]:
    """The matrix as nested lists of floats, for JSON, without negative zeros."""
    result: list[list[float]] | list[float] = (np.asarray(matrix, dtype=float) + 0.0).tolist()
    return result


def json_document(fields: dict[str, Any]) -> str:
    """A JSON object with one key a line and each matrix row on a line of its own."""
    lines = []
    for key, value in fields.items():
        if isinstance(value, list) and value and isinstance(value[0], list):
            rows = ",\n".join("    " + json.dumps(row) for row in value)
            text = "[\n" + rows + "\n  ]"
        else:
            text = json.dumps(value, ensure_ascii=False)
        lines.append(f"  {json.dumps(key)}: {text}")
    return "{\n" + ",\n".join(lines) + "\n}"


def formula_3_entry(row: int, column: int, *, rich: bool = False) -> str:
    """Entry (row, column), zero-based, of formula (3) corrected, in c1, c2, c3, cos θ and sin θ.

    Parameters
    ----------
    row, column : int
    rich : bool
        Qt rich text with sub- and superscripts, instead of plain text.

    Returns
    -------
    text : str
        Such as ``"(1−cos θ)·c2·c3 − sin θ·c1"`` for (1, 2).
    """

    def c(index: int) -> str:
        return f"c<sub>{index + 1}</sub>" if rich else f"c{index + 1}"

    times = "" if rich else "·"
    if row == column:
        square = "<sup>2</sup>" if rich else "²"
        return f"(1−cos θ){times}{c(row)}{square} + cos θ"
    k = 3 - row - column  # the index not in (row, column)
    sign = "+" if (column - row) % 3 == 2 else "−"
    low, high = sorted((row, column))
    return f"(1−cos θ){times}{c(low)}{times}{c(high)} {sign} sin θ·{c(k)}"
