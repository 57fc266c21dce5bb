"""The notebook displays of Step and Decomposition: HTML tables and LaTeX pmatrix."""

import html
import math
import re
from html.parser import HTMLParser

import numpy as np
import pytest

import freerot as fr
from freerot._display import latex_text

AXIS = fr.Axis((1, -2, 0.5), (1, 2, 3))


class _Tables(HTMLParser):
    """Checks that tags nest and close, and collects the matrices' cells."""

    VOID = frozenset({"br", "hr", "img", "meta"})

    def __init__(self):
        super().__init__()
        self.open = []
        self.matrices = []
        self._cell = None

    def handle_starttag(self, tag, attrs):
        if tag in self.VOID:
            return
        style = dict(attrs).get("style") or ""
        if tag == "table" and "border-left" in style:
            self.matrices.append([])
        if tag == "tr" and self.open and self.open[-1][1]:
            self.matrices[-1].append([])
        if tag == "td" and self.open and len(self.open) >= 2 and self.open[-2][1]:
            self._cell = ""
        self.open.append((tag, tag == "table" and "border-left" in style))

    def handle_endtag(self, tag):
        assert self.open and self.open[-1][0] == tag, f"</{tag}> closes {self.open[-1:]}"
        if tag == "td" and self._cell is not None:
            self.matrices[-1][-1].append(float(self._cell))
            self._cell = None
        self.open.pop()

    def handle_data(self, data):
        if self._cell is not None:
            self._cell += data


def _parse(text):
    parser = _Tables()
    parser.feed(text)
    parser.close()
    assert not parser.open, f"left open: {parser.open}"
    return parser


def _latex_matrices(text):
    bodies = re.findall(r"\\begin\{pmatrix\}(.*?)\\end\{pmatrix\}", text)
    return [
        np.array([[float(v) for v in row.split("&")] for row in body.split(r"\\")])
        for body in bodies
    ]


@pytest.mark.parametrize("method", fr.DECOMPOSITIONS)
def test_the_html_table_shows_every_step_and_the_product(method):
    decomposition = fr.decompose(AXIS, 2.0, method)
    text = decomposition._repr_html_()
    parsed = _parse(text)
    expected = [step.matrix for step in decomposition.steps] + [decomposition.matrix]
    assert len(parsed.matrices) == len(expected)
    for shown, matrix in zip(parsed.matrices, expected, strict=True):
        np.testing.assert_allclose(shown, matrix, rtol=1e-5, atol=1e-12)
    for step in decomposition.steps:
        assert html.escape(step.name) in text
        assert html.escape(step.explanation) in text
    assert "114.6°" in text  # θ = 2 rad, in degrees
    assert text.count("<tr><td") >= len(decomposition.steps) + 1


def test_the_html_marks_identity_steps_and_angles_in_degrees():
    decomposition = fr.decompose(fr.Axis((0, 0, 0), (0, 1, 1)), math.pi / 6)
    text = decomposition._repr_html_()
    # u = 0: both translations; c in the YZ plane: β = 0, step 3 and its undoing.
    assert text.count("(identity)") == 4
    assert ">45°<" in text and ">-45°<" in text and ">30°<" in text


def test_a_step_shows_alone_in_html_and_latex():
    step = fr.decompose(AXIS, 0.8).steps[3]
    parsed = _parse(step._repr_html_())
    np.testing.assert_allclose(parsed.matrices[0], step.matrix, rtol=1e-5, atol=1e-12)
    latex = step._repr_latex_()
    assert latex.startswith("$$") and latex.endswith("$$")
    (shown,) = _latex_matrices(latex)
    np.testing.assert_allclose(shown, step.matrix, rtol=1e-5, atol=1e-12)
    assert r"\text{Rotate about Z by θ},\ 45.84^\circ" in latex


@pytest.mark.parametrize("method", fr.DECOMPOSITIONS)
def test_the_latex_has_a_pmatrix_per_step_and_the_product(method):
    decomposition = fr.decompose(AXIS, 2.0, method)
    latex = decomposition._repr_latex_()
    assert latex.startswith(r"$$\begin{aligned}") and latex.endswith(r"\end{aligned}$$")
    shown = _latex_matrices(latex)
    expected = [step.matrix for step in decomposition.steps] + [decomposition.matrix]
    assert len(shown) == len(expected)
    for matrix, want in zip(shown, expected, strict=True):
        np.testing.assert_allclose(matrix, want, rtol=1e-5, atol=1e-12)
    count = len(decomposition.steps)
    assert rf"M = S_{{{count}}} \cdots S_{{1}}" in latex
    assert latex.count(r"\begin{") == latex.count(r"\end{")
    assert latex.count("{") == latex.count("}") + latex.count(r"\}") - latex.count(r"\{")


def test_rounding_residue_and_negative_zero_show_as_zero():
    step = fr.decompose(AXIS, math.pi / 2).steps[3]  # Rz(90°): cos is exactly 0 here
    residue = fr.Step("Residue", np.diag([1.0, -0.0, 6e-17, 1.0]), None, "x")
    assert "-0" not in residue._repr_latex_() and "e-17" not in residue._repr_latex_()
    assert _latex_matrices(step._repr_latex_())[0][0, 0] == 0.0


def test_text_is_escaped_in_both():
    hostile = fr.Step("<script>alert(1)</script> & 100% of $x_1^2$ {}", np.eye(4), None, "<b>")
    text = hostile._repr_html_()
    assert "<script>" not in text and "<b>" not in text
    assert "&lt;script&gt;" in text and "&lt;b&gt;" in text
    _parse(text)
    latex = hostile._repr_latex_()
    assert r"\& 100\% of \$x\_1\^{}2\$ \{\}" in latex
    assert latex_text("a\\b~") == r"a\textbackslash{}b\~{}"
