"""Exact entries of R: the forms a teacher writes, and the reasons a rotation has none."""

import re

import numpy as np
import pytest

import freerot as fr
from app.core.exact import NotExactError, exact_motion, exact_rotation, exact_steps
from tests.app.core.exact_text import value_of


@pytest.mark.parametrize(
    ("direction", "degrees", "first_row"),
    [
        ((1, 1, 1), 120, ["0", "0", "1"]),
        ((0, 0, 1), 30, ["√3/2", "-1/2", "0"]),
        ((1, 1, 0), 45, ["(2 + √2)/4", "(2 - √2)/4", "1/2"]),
        ((1, 2, 2), 90, ["1/9", "-4/9", "8/9"]),
        ((1, 1, 1), 15, ["(2 + √2 + √6)/6", "(1 - √2)/3", "(2 + √2 - √6)/6"]),
    ],
)
def test_exact_entries_are_written_as_a_teacher_writes_them(direction, degrees, first_row):
    rows = exact_rotation(direction, degrees)
    assert [entry.text for entry in rows[0]] == first_row
    values = [[entry.value for entry in row] for row in rows]
    np.testing.assert_allclose(
        values, fr.matrix_from_axis_angle(direction, degrees, degrees=True), atol=1e-15
    )


def test_the_spellings_for_latex_and_the_screen():
    entry = exact_rotation((0, 0, 1), 30)[0][1]
    assert (entry.text, entry.display, entry.latex) == ("-1/2", "−1/2", "-\\frac{1}{2}")
    entry = exact_rotation((1, 1, 0), 45)[0][1]
    assert entry.latex == "\\frac{2 - \\sqrt{2}}{4}"


def test_the_motion_with_a_point_of_few_decimals_is_exact_too():
    rows = exact_motion((1, 0.5, 0), (0, 0, 1), 90)
    assert [row[3].text for row in rows] == ["3/2", "-1/2", "0", "1"]


@pytest.mark.parametrize(
    ("direction", "degrees", "reason"),
    [
        ((0.3, 0.1, 2), 30, "the direction (0.3, 0.1, 2) is not made of whole numbers"),
        ((13, 0, 0), 30, "from −12 to 12"),
        ((0, 0, 1), 37, "θ = 37° is not a multiple of 15°"),
        ((0, 0, 0), 30, "the direction is zero"),
    ],
)
def test_a_rotation_without_a_short_exact_form_says_why(direction, degrees, reason):
    with pytest.raises(NotExactError, match=re.escape(reason)):
        exact_rotation(direction, degrees)
    with pytest.raises(NotExactError, match=r"u has 0\.1234"):
        exact_motion((0.1234, 0, 0), (0, 0, 1), 30)


#: The directions of the exact steps' test: along an axis, in a plane, and two of length 3.
STEP_DIRECTIONS = [(1, 0, 0), (0, 0, 1), (1, 1, 0), (1, 1, 1), (1, 2, 2), (2, -1, 2)]


@pytest.mark.parametrize("method", ["frame", "composite"])
@pytest.mark.parametrize("direction", STEP_DIRECTIONS)
def test_each_exact_step_entry_reads_back_as_freerots_own(method, direction):
    point = (0.2, -1.5, 0)
    for degrees in range(0, 360, 15):
        steps, products = exact_steps(point, direction, degrees, method)
        numeric = fr.decompose(fr.Axis(point, direction), degrees, method, degrees=True)
        expected = [step.matrix for step in numeric.steps]
        expected += [numeric.product(k) for k in range(1, len(numeric.steps) + 1)]
        for matrix, values in zip(steps + products, expected, strict=True):
            for row, value_row in zip(matrix, values, strict=True):
                for entry, value in zip(row, value_row, strict=True):
                    assert entry is not None, (method, direction, degrees, value)
                    assert abs(value_of(entry.text) - value) < 1e-12, (entry.text, value)
                    assert abs(value_of(entry.display) - value) < 1e-12, (entry.display, value)


def test_the_frame_methods_first_step_into_the_frame_is_written_as_a_teacher_writes_it():
    steps, _ = exact_steps((0, 0, 0), (1, 2, 2), 30, "frame")
    # Aᵀ: a = (4, −1, −1)/(3√2), b = c × a = (0, 1, −1)/√2, c = (1, 2, 2)/3, on its rows.
    assert [[entry.text for entry in row[:3]] for row in steps[1][:3]] == [
        ["2√2/3", "-√2/6", "-√2/6"],
        ["0", "√2/2", "-√2/2"],
        ["1/3", "2/3", "2/3"],
    ]


def test_an_entry_that_differs_from_freerots_is_left_to_decimals(monkeypatch):
    import app.core.exact as exact

    # A frame other than freerot's, as a mistake in the written-out steps would give.
    built = exact._frame_matrices

    def other_frame(x, y, z, angle, u):
        return built(y, x, z, angle, u)

    monkeypatch.setattr(exact, "_frame_matrices", other_frame)
    steps, _ = exact_steps((0, 0, 0), (1, 2, 2), 30, "frame")
    numeric = fr.decompose(fr.Axis((0, 0, 0), (1, 2, 2)), 30, "frame", degrees=True)
    for row, values in zip(steps[1], numeric.steps[1].matrix, strict=True):
        for entry, value in zip(row, values, strict=True):
            assert entry is None or abs(entry.value - value) < 1e-12
    assert any(entry is None for row in steps[1] for entry in row)
