import math

import numpy as np
import pytest

import freerot as fr


def test_quarter_turn_takes_x_to_y():
    x, y = fr.rotate_2d(1.0, 0.0, 90, degrees=True)
    assert (x, y) == (0.0, 1.0)


def test_matches_the_angle_sum_formulas_of_section_1():
    r, alpha, theta = 2.5, 0.7, 0.4
    x, y = fr.rotate_2d(r * math.cos(alpha), r * math.sin(alpha), theta)
    assert x == pytest.approx(r * math.cos(theta + alpha), abs=1e-15)
    assert y == pytest.approx(r * math.sin(theta + alpha), abs=1e-15)


def test_arrays_rotate_elementwise_and_keep_length():
    xs, ys = np.array([1.0, 0.0, 3.0]), np.array([0.0, 2.0, 4.0])
    rx, ry = fr.rotate_2d(xs, ys, 1.2)
    np.testing.assert_allclose(np.hypot(rx, ry), np.hypot(xs, ys), rtol=1e-15)


def test_mismatched_shapes_are_refused():
    with pytest.raises(ValueError, match=r"y: expected the shape of x, \(2,\)"):
        fr.rotate_2d([1.0, 2.0], [1.0], 0.5)
    with pytest.raises(ValueError, match="x: expected finite values"):
        fr.rotate_2d(math.nan, 0.0, 0.5)
