import math

import numpy as np
import pytest

import freerot as fr

AXIS = fr.Axis((1, 2, 3), (0, 1, 1))


def test_all_methods_give_the_same_matrix():
    reference = fr.transform_about_axis(AXIS, 0.7)
    for method in fr.METHODS:
        np.testing.assert_allclose(fr.derive(AXIS, 0.7, method), reference, atol=1e-15)


def test_derive_checks_its_method():
    with pytest.raises(
        ValueError, match="method: expected one of 'composite', 'frame', 'closed_form', got 'euler'"
    ):
        fr.derive(AXIS, 0.5, "euler")


@pytest.mark.parametrize("method", fr.POINT_METHODS)
def test_rotate_points_agrees_for_every_method(method):
    rng = np.random.default_rng(1)
    points = rng.normal(size=(100, 3)) * 10
    expected = (points - AXIS.point) @ fr.matrix_from_axis_angle(AXIS.direction, 1.1).T + AXIS.point
    np.testing.assert_allclose(fr.rotate_points(points, AXIS, 1.1, method), expected, atol=1e-13)


@pytest.mark.parametrize("method", fr.POINT_METHODS)
def test_rotate_points_into_out_and_in_place(method):
    points = np.random.default_rng(2).normal(size=(20, 3))
    expected = fr.rotate_points(points, AXIS, 0.4)
    out = np.empty_like(points)
    assert fr.rotate_points(points, AXIS, 0.4, method, out=out) is out
    np.testing.assert_allclose(out, expected, atol=1e-14)
    in_place = points.copy()
    fr.rotate_points(in_place, AXIS, 0.4, method, out=in_place)
    np.testing.assert_allclose(in_place, expected, atol=1e-14)


def test_rotate_one_point():
    rotated = fr.rotate_points([1.0, 2.0, 4.0], AXIS, math.pi)
    assert rotated.shape == (3,)
    # The axis point (1, 2, 3) plus c·√2... (0, 1, 1) is on the axis, so (1, 2, 4) is not:
    np.testing.assert_allclose(rotated, [1.0, 2.5, 3.5] + np.array([0.0, 0.5, -0.5]), atol=1e-15)


def test_points_on_the_axis_stay():
    on_axis = AXIS.point + np.outer([-3.0, 0.0, 2.5], AXIS.direction)
    for method in fr.POINT_METHODS:
        np.testing.assert_allclose(
            fr.rotate_points(on_axis, AXIS, 2.0, method), on_axis, atol=1e-14
        )


def test_out_is_checked():
    points = np.zeros((4, 3))
    with pytest.raises(
        ValueError,
        match=r"out: expected a float64 array of shape \(4, 3\), got an array of shape \(3, 3\)",
    ):
        fr.rotate_points(points, AXIS, 0.1, out=np.zeros((3, 3)))
    with pytest.raises(ValueError, match="out: expected a float64 array"):
        fr.rotate_points(points, AXIS, 0.1, out=np.zeros((4, 3), dtype=np.float32))
    with pytest.raises(ValueError, match="out: expected a C-contiguous array"):
        fr.rotate_points(points, AXIS, 0.1, out=np.zeros((3, 4)).T)


def test_rotate_points_checks_its_points():
    with pytest.raises(ValueError, match=r"points: expected shape \(3,\) or \(N, 3\)"):
        fr.rotate_points(np.zeros((4, 2)), AXIS, 0.1)
    with pytest.raises(ValueError, match="method: expected one of"):
        fr.rotate_points(np.zeros((4, 3)), AXIS, 0.1, method="quaternion")
