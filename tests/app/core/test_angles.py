"""The arcs that mark θ, α and β: circles about an axis, in the right-hand sense."""

import numpy as np
import pytest

import freerot as fr
from app.core.angles import arc


@pytest.mark.parametrize("sweep", [-2.0, 0.0, 0.7, np.pi, 5.5])
def test_an_arc_turns_its_start_about_its_axis_by_freerots_rotation(sweep):
    axis = np.array([1.0, 2.0, 2.0]) / 3.0
    start = np.array([2.0, -1.0, 0.0]) / np.sqrt(5.0)
    centre = np.array([0.5, -1.0, 2.0])
    points = arc(centre, axis, start, sweep, 1.5, count=9)
    assert points.shape == (9, 3)
    np.testing.assert_allclose(points[0], centre + 1.5 * start, atol=1e-14)
    for fraction, point in zip(np.linspace(0.0, 1.0, 9), points, strict=True):
        turned = fr.matrix_from_axis_angle(axis, sweep * fraction) @ start
        np.testing.assert_allclose(point, centre + 1.5 * turned, atol=1e-12)
