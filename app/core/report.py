"""The rotation matrix and the steps of a derivation as text, JSON, LaTeX or NumPy. No Qt.

The command line prints these and the app's Copy buttons copy them, so a
matrix pasted from either is the same text.
"""

from __future__ import annotations

import json
import math

import numpy as np
from numpy.typing import NDArray

import freerot as fr
from app.core import exact as exact_values
from app.core import formatting as fmt

FORMATS = ("text", "json", "latex", "numpy")
#: The formats that can show exact entries.
EXACT_FORMATS = ("text", "latex")
STEPS_FORMATS = ("text", "json", "latex")


def header(axis: fr.Axis, degrees: float) -> str:
    """One line naming the rotation."""
    return (
        f"Rotation by {fmt.number(degrees)}° about the axis through u = {fmt.vector(axis.point)} "
        f"along c = {fmt.vector(axis.direction)}"
    )


def matrix_report(
    axis: fr.Axis,
    degrees: float,
    method: str = "closed_form",
    format: str = "text",
    precision: int | None = None,
    exact: bool = False,
    direction: tuple[float, float, float] | None = None,
) -> str:
    """R, the 4x4 matrix M and t = u − R·u in one of :data:`FORMATS`.

    Parameters
    ----------
    axis : freerot.Axis
    degrees : float
        θ in degrees.
    method : str
        One of ``freerot.METHODS``.
    format : {"text", "json", "latex", "numpy"}
    precision : int, optional
        Digits after the point; every digit by default (6 for LaTeX).
    exact : bool
        Exact entries such as √3/2 where the rotation has them (see
        :mod:`app.core.exact`; needs sympy), in text or LaTeX; otherwise the
        decimals, with a note that says why.
    direction : 3 floats, optional
        c as given, for the exact entries: ``axis`` keeps it unit.
    """
    if format not in FORMATS:
        raise ValueError(f"format: expected one of {FORMATS}, got {format!r}")
    if exact and format not in EXACT_FORMATS:
        raise ValueError(f"exact: expected format text or latex, got {format}")
    if exact:
        given = axis.direction if direction is None else direction
        return _exact_matrix_report(axis, degrees, given, method, format, precision)
    matrix = fr.derive(axis, degrees, method, degrees=True)
    rotation, offset = matrix[:3, :3], matrix[:3, 3]
    # t = u − R·u keeps the residue of u's size: measured against it, a t that is
    # zero (u on an axis through the origin) shows as zero.
    size = max(1.0, float(np.max(np.abs(axis.point))), float(np.max(np.abs(offset))))
    if format == "json":
        return fmt.json_document(
            {
                "rotation": fmt.as_lists(rotation),
                "matrix": fmt.as_lists(matrix),
                "translation": fmt.as_lists(offset),
                "point": fmt.as_lists(axis.point),
                "direction": fmt.as_lists(axis.direction),
                "angle_degrees": degrees,
                "method": method,
            }
        )
    if format == "latex":
        digits = 6 if precision is None else precision
        return (
            f"% {header(axis, degrees)}\n"
            f"R = {fmt.latex_matrix(rotation, digits)}\n\n"
            f"M = {fmt.latex_matrix(matrix, digits, size)}\n\n"
            f"t = {fmt.latex_matrix(offset[:, None], digits, size)}"
        )
    if format == "numpy":
        return (
            f"# {header(axis, degrees)}\n"
            f"R = {fmt.numpy_matrix(rotation, precision)}\n"
            f"M = {fmt.numpy_matrix(matrix, precision, size)}\n"
            f"t = np.array({fmt.as_lists(fmt.without_noise(offset, size))})"
        )
    return (
        f"{header(axis, degrees)}\n"
        f"method: {method}; a point p goes to R·(p − u) + u = M·(p, 1)\n\n"
        f"R (3x3):\n{fmt.plain_matrix(rotation, precision)}\n\n"
        f"M (4x4):\n{fmt.plain_matrix(matrix, precision, scale=size)}\n\n"
        f"t = u − R·u:\n  {fmt.vector(offset, precision, scale=size)}"
    )


def _exact_matrix_report(
    axis: fr.Axis,
    degrees: float,
    direction: tuple[float, float, float] | NDArray[np.float64],
    method: str,
    format: str,
    precision: int | None,
) -> str:
    """The matrix report with exact entries, or with decimals and a note on why not."""
    try:
        rotation = exact_values.exact_rotation(direction, degrees)
    except exact_values.NotExactError as error:
        decimals = matrix_report(axis, degrees, method, format, precision)
        return _with_note(decimals, f"{error}; the entries are decimals.", format)
    try:
        motion = exact_values.exact_motion(axis.point, direction, degrees)
    except exact_values.NotExactError as error:
        decimals = matrix_report(axis, degrees, method, format, precision)
        note = f"R is exact: {_flat(rotation)}. M and t: {error}; they are decimals."
        return _with_note(decimals, note, format)
    offset = [[row[3]] for row in motion[:3]]
    if format == "latex":
        return (
            f"% {header(axis, degrees)}; exact entries\n"
            f"R = {_latex_cells(rotation)}\n\n"
            f"M = {_latex_cells(motion)}\n\n"
            f"t = {_latex_cells(offset)}"
        )
    return (
        f"{header(axis, degrees)}\n"
        "exact entries; a point p goes to R·(p − u) + u = M·(p, 1)\n\n"
        f"R (3x3):\n{_plain_cells(rotation)}\n\n"
        f"M (4x4):\n{_plain_cells(motion)}\n\n"
        f"t = u − R·u:\n  ({', '.join(row[0].text for row in offset)})"
    )


def _with_note(report: str, note: str, format: str) -> str:
    """``report`` with ``note`` after its first line, as a comment in LaTeX."""
    first, rest = report.split("\n", 1)
    line = f"% {note[0].upper()}{note[1:]}" if format == "latex" else note[0].upper() + note[1:]
    return f"{first}\n{line}\n{rest}"


def _flat(cells: list[list[exact_values.ExactEntry]]) -> str:
    return "; ".join(", ".join(cell.text for cell in row) for row in cells)


def _plain_cells(cells: list[list[exact_values.ExactEntry]], indent: str = "  ") -> str:
    texts = [[cell.text for cell in row] for row in cells]
    widths = [max(len(row[j]) for row in texts) for j in range(len(texts[0]))]
    return "\n".join(
        indent + "  ".join(text.rjust(width) for text, width in zip(row, widths, strict=True))
        for row in texts
    )


def _latex_cells(cells: list[list[exact_values.ExactEntry]]) -> str:
    rows = [" & ".join(cell.latex for cell in row) for row in cells]
    return "\\begin{pmatrix}\n" + " \\\\\n".join("  " + row for row in rows) + "\n\\end{pmatrix}"


def _step_degrees(step: fr.Step) -> float | None:
    return None if step.angle is None else math.degrees(step.angle) + 0.0


def steps_report(
    axis: fr.Axis,
    degrees: float,
    method: str = "composite",
    format: str = "text",
    precision: int | None = None,
) -> str:
    """The steps of a derivation, each with its matrix, and their product, in text, JSON or LaTeX.

    Parameters
    ----------
    axis : freerot.Axis
    degrees : float
        θ in degrees.
    method : str
        One of ``freerot.DECOMPOSITIONS``.
    format : {"text", "json", "latex"}
    precision : int, optional
        Digits after the point; 6 by default, every digit for JSON.
    """
    if format not in STEPS_FORMATS:
        raise ValueError(f"format: expected one of {STEPS_FORMATS}, got {format!r}")
    decomposition = fr.decompose(axis, degrees, method, degrees=True)
    count = len(decomposition.steps)
    product_name = " · ".join(f"S{k}" for k in range(count, 0, -1))
    if format == "json":
        return json.dumps(
            {
                "method": decomposition.method,
                "point": fmt.as_lists(axis.point),
                "direction": fmt.as_lists(axis.direction),
                "angle_degrees": degrees,
                "steps": [
                    {
                        "index": index,
                        "name": step.name,
                        "angle_degrees": _step_degrees(step),
                        "formula": step.formula,
                        "formula_latex": step.formula_latex,
                        "explanation": step.explanation,
                        "degenerate": step.degenerate,
                        "matrix": fmt.as_lists(step.matrix),
                    }
                    for index, step in enumerate(decomposition.steps, start=1)
                ],
                "matrix": fmt.as_lists(decomposition.matrix),
            },
            indent=2,
        )
    digits = 6 if precision is None else precision
    size = max(1.0, float(np.max(np.abs(axis.point))))
    if format == "latex":
        blocks = [f"% {header(axis, degrees)}; M = {product_name}"]
        for index, step in enumerate(decomposition.steps, start=1):
            matrix = fmt.latex_matrix(step.matrix, digits, size)
            comment = f"% Step {index}: {step.name}"
            if step.formula_latex:
                comment += f"\n% {step.formula_latex}"
            blocks.append(f"{comment}\nS_{{{index}}} = {matrix}")
        blocks.append(f"M = {fmt.latex_matrix(decomposition.matrix, digits, size)}")
        return "\n\n".join(blocks)
    lines = [
        header(axis, degrees),
        f"{method}: {count} steps, M = {product_name}",
        "",
    ]
    for index, step in enumerate(decomposition.steps, start=1):
        angle = _step_degrees(step)
        title = f"Step {index}. {step.name}"
        if angle is not None:
            title += f"  ({fmt.number(angle, 4)}°)"
        lines.append(title)
        lines.append(f"  {step.explanation}")
        if step.formula:
            lines.append(f"  {step.formula}")
        lines.append(fmt.plain_matrix(step.matrix, digits, indent="    ", scale=size))
        lines.append("")
    lines.append(f"Product M = {product_name}:")
    lines.append(fmt.plain_matrix(decomposition.matrix, digits, indent="    ", scale=size))
    return "\n".join(lines)
