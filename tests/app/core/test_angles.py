"""The arcs that mark θ, α and β: circles about an axis, in the right-hand sense."""

import numpy as np
import pytest

import freerot as fr
from app.core.angles import (
    GIMBAL_NEARNESS,
    angle_marks,
    arc,
    shadow_direction,
    x_axis_nearness,
)
from app.core.lesson import Lesson
from app.core.placement import placement

EPS = float(np.finfo(np.float64).eps)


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


NEAR_X = [
    (1.0, 1e-12, 0.0),
    (1.0, 0.0, 1e-300),
    (1.0, 0.0, 0.0),
    (-1.0, 1e-170, 1e-170),
    (1.0, 1e-160, 0.0),
    (1.0, 5e-324, -5e-324),
    (1.0, 0.001, 0.0),
]


@pytest.mark.parametrize("direction", NEAR_X)
def test_alpha_arc_is_finite_and_round_as_c_turns_to_x(direction):
    cube = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    for fraction in (0.0, 0.5, 1.0):
        lesson = Lesson(direction=direction, angle=40.0, step=2, fraction=fraction)
        place = placement(cube, lesson)
        marks = angle_marks(lesson, place)
        for mark in marks.values():
            assert np.isfinite(mark.points).all() and np.isfinite(mark.label_point).all()
        # Every point of α's arc at the arc's own radius from O: no NaN, no huge arc.
        radii = np.linalg.norm(marks["alpha"].points, axis=1)
        np.testing.assert_allclose(radii, 0.8 * place.radius, rtol=4 * EPS)


@pytest.mark.parametrize("direction", NEAR_X)
def test_alpha_arc_starts_on_cs_shadow_and_ends_in_the_xz_plane(direction):
    c = fr.Axis((0, 0, 0), direction).direction
    start = shadow_direction(c)
    assert start[0] == 0.0 and abs(np.linalg.norm(start) - 1.0) <= 2 * EPS
    if c[1] != 0.0 or c[2] != 0.0:
        # Along (0, c2, c3), compared without squaring numbers as small as 1e-300.
        scale = max(abs(c[1]), abs(c[2]))
        shadow = np.array([0.0, c[1] / scale, c[2] / scale])
        np.testing.assert_allclose(start, shadow / np.linalg.norm(shadow), atol=4 * EPS)
    alpha = fr.composite_angles(c).alpha
    turned = fr.matrix_from_axis_angle((1, 0, 0), alpha) @ start
    assert abs(turned[1]) <= 4 * EPS


def test_x_axis_nearness_is_the_sine_from_x_without_underflow():
    assert x_axis_nearness((1.0, 0.0, 0.0)) == 0.0
    assert x_axis_nearness((2.0, 0.0, 1e-300)) == pytest.approx(5e-301, rel=1e-15)
    assert x_axis_nearness((1e300, 1e300, 0.0)) == pytest.approx(np.sqrt(0.5), rel=1e-15)
    assert x_axis_nearness((1.0, 1e-12, 0.0)) < GIMBAL_NEARNESS < x_axis_nearness((1, 1, 1))
