r"""Rich displays of the steps for notebooks: an HTML table and LaTeX with pmatrix.

Jupyter shows ``_repr_html_`` where it can and ``_repr_latex_`` (through
MathJax) elsewhere, such as in a LaTeX export. Both show each step's name,
its angle in degrees and its 4x4 matrix, and the product M.
"""

from __future__ import annotations

import html
from collections.abc import Sequence
from typing import TYPE_CHECKING, Protocol

import numpy as np

from freerot._format import degrees, vector

if TYPE_CHECKING:
    from freerot._axis import Axis
    from freerot._validation import FloatArray


# What the displays read of a step and of a decomposition. ``freerot._steps`` imports this
# module for the steps' own ``_repr_html_``; naming its classes here would close a circle.


class Step(Protocol):
    """What a display reads of a :class:`freerot.Step`."""

    @property
    def name(self) -> str: ...

    @property
    def matrix(self) -> FloatArray: ...

    @property
    def angle(self) -> float | None: ...

    @property
    def explanation(self) -> str: ...

    @property
    def formula(self) -> str: ...

    @property
    def degenerate(self) -> bool: ...


class Decomposition(Protocol):
    """What a display reads of a :class:`freerot.Decomposition`."""

    @property
    def method(self) -> str: ...

    @property
    def axis(self) -> Axis: ...

    @property
    def angle(self) -> float: ...

    @property
    def steps(self) -> Sequence[Step]: ...

    @property
    def matrix(self) -> FloatArray: ...


#: Significant digits of a matrix entry: enough to check a product by hand
#: or against another tool, few enough that a 4x4 matrix stays narrow.
DIGITS = 6

_CELL = "padding:0 0.4em;text-align:right;font-family:monospace;white-space:nowrap"
# Colours and sizes come from the notebook's theme, dark or light.
_TABLE = "color:inherit;font-size:inherit"
_BORDER = "border-left:1px solid currentColor;border-right:1px solid currentColor"


def entry(value: float, scale: float) -> str:
    """One matrix entry with ``DIGITS`` significant digits.

    A value below 1e-12 of the matrix's largest entry is what rounding left of
    a zero (cos 90° is 6e-17), so it is shown as 0; so is a negative zero.
    """
    if abs(value) < 1e-12 * scale:
        value = 0.0
    text = f"{value + 0.0:.{DIGITS}g}"
    return "0" if text == "-0" else text


def _cells(matrix: FloatArray) -> list[list[str]]:
    scale = float(np.max(np.abs(matrix))) if matrix.size else 0.0
    return [[entry(float(v), scale) for v in row] for row in matrix.tolist()]


def _angle(angle: float | None) -> str:
    return "—" if angle is None else degrees(angle)


# HTML --------------------------------------------------------------------------------------


def _matrix_html(matrix: FloatArray) -> str:
    rows = "".join(
        "<tr>" + "".join(f'<td style="{_CELL}">{cell}</td>' for cell in row) + "</tr>"
        for row in _cells(matrix)
    )
    return f'<table style="border-collapse:collapse;{_TABLE};{_BORDER}">{rows}</table>'


def _step_row(number: int | None, step: Step) -> str:
    name = html.escape(step.name)
    if step.degenerate:
        name += " <em>(identity)</em>"
    # An undo step's formula (−β) is already its name's end.
    shown = step.formula and step.formula not in step.name
    formula = f"<br><code>{html.escape(step.formula)}</code>" if shown else ""
    return (
        f'<tr><td style="text-align:right">{"" if number is None else number}</td>'
        f'<td style="text-align:left">{name}{formula}</td>'
        f'<td style="{_CELL}">{html.escape(_angle(step.angle))}</td>'
        f"<td>{_matrix_html(step.matrix)}</td>"
        f'<td style="text-align:left;max-width:28em">{html.escape(step.explanation)}</td></tr>'
    )


_HEAD = (
    "<thead><tr><th>#</th><th>step</th><th>angle</th><th>matrix</th>"
    "<th>what it does</th></tr></thead>"
)


def step_html(step: Step) -> str:
    """An HTML table of one step: its name, angle in degrees, matrix and explanation.

    Parameters
    ----------
    step : Step

    Returns
    -------
    text : str
        A ``<table>``; every text from the step is escaped.
    """
    return f'<table style="{_TABLE}">{_HEAD}<tbody>{_step_row(None, step)}</tbody></table>'


def _title(decomposition: Decomposition) -> str:
    axis = decomposition.axis
    count = len(decomposition.steps)
    return (
        f"Rotation by θ = {degrees(decomposition.angle)} about the axis through "
        f"u = {vector(axis.point)} along c = {vector(axis.direction)}: "
        f'the "{decomposition.method}" derivation, {count} steps, M = S{count}···S2·S1'
    )


def decomposition_html(decomposition: Decomposition) -> str:
    """An HTML table of every step, in the order they act, and then their product M.

    Parameters
    ----------
    decomposition : Decomposition

    Returns
    -------
    text : str
        A ``<table>`` with a caption; every text is escaped.
    """
    rows = "".join(
        _step_row(number, step) for number, step in enumerate(decomposition.steps, start=1)
    )
    product = (
        '<tr><td></td><td style="text-align:left"><strong>M, the product</strong></td>'
        f'<td style="{_CELL}">{html.escape(_angle(decomposition.angle))}</td>'
        f"<td>{_matrix_html(decomposition.matrix)}</td>"
        '<td style="text-align:left">Equals transform_about_axis(axis, θ).</td></tr>'
    )
    caption = f'<caption style="text-align:left">{html.escape(_title(decomposition))}</caption>'
    return f'<table style="{_TABLE}">{caption}{_HEAD}<tbody>{rows}{product}</tbody></table>'


# LaTeX -------------------------------------------------------------------------------------

_LATEX_SPECIALS = {
    "\\": r"\textbackslash{}",
    "{": r"\{",
    "}": r"\}",
    "#": r"\#",
    "$": r"\$",
    "%": r"\%",
    "&": r"\&",
    "_": r"\_",
    "^": r"\^{}",
    "~": r"\~{}",
}


def latex_text(text: str) -> str:
    r"""``text`` escaped for ``\text{…}``, so that no character of it is read as LaTeX."""
    return "".join(_LATEX_SPECIALS.get(character, character) for character in text)


def _matrix_latex(matrix: FloatArray) -> str:
    rows = r" \\ ".join(" & ".join(row) for row in _cells(matrix))
    return rf"\begin{{pmatrix}} {rows} \end{{pmatrix}}"


def _angle_latex(angle: float | None) -> str:
    if angle is None:
        return ""
    return rf",\ {degrees(angle).removesuffix('°')}^\circ"


def _step_line(symbol: str, label: str, step: Step) -> str:
    name = latex_text(label + step.name + (" (identity)" if step.degenerate else ""))
    return (
        rf"{symbol} &= {_matrix_latex(step.matrix)}"
        rf" && \text{{{name}}}{_angle_latex(step.angle)}"
    )


def step_latex(step: Step) -> str:
    r"""One step as display LaTeX: ``S = \begin{pmatrix}…\end{pmatrix}`` with its name and angle.

    Parameters
    ----------
    step : Step

    Returns
    -------
    text : str
        Between ``$$`` delimiters.
    """
    return rf"$$\begin{{aligned}} {_step_line('S', '', step)} \end{{aligned}}$$"


def decomposition_latex(decomposition: Decomposition) -> str:
    r"""Every step and the product M as display LaTeX, one aligned line each.

    Parameters
    ----------
    decomposition : Decomposition

    Returns
    -------
    text : str
        Between ``$$`` delimiters: ``S_1 = …`` to ``S_n = …`` and
        ``M = S_n\cdots S_1 = …``.
    """
    count = len(decomposition.steps)
    lines = [
        _step_line(f"S_{{{number}}}", f"{number}. ", step)
        for number, step in enumerate(decomposition.steps, 1)
    ]
    theta = degrees(decomposition.angle).removesuffix("°")
    lines.append(
        rf"M = S_{{{count}}} \cdots S_{{1}} &= {_matrix_latex(decomposition.matrix)}"
        rf" && \theta = {theta}^\circ"
    )
    title = latex_text(_title(decomposition))
    body = r" \\[4pt] ".join(lines)
    return rf"$$\begin{{aligned}} &\text{{{title}}} \\[4pt] {body} \end{{aligned}}$$"
