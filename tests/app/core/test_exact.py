"""Exact entries of R: the forms a teacher writes, and the reasons a rotation has none."""

import re

import numpy as np
import pytest

import freerot as fr
from app.core.exact import NotExactError, exact_motion, exact_rotation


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
