import math

import numpy as np
import pytest

from freerot._validation import (
    check_angle,
    check_angles,
    check_direction,
    check_directions,
    check_frame,
    check_points,
    cos_sin,
    unit_components,
)


@pytest.mark.parametrize(
    ("direction", "message"),
    [
        ((0, 0, 0), "direction: expected a nonzero vector, got"),
        ((0.0, 0.0, 0.0), "direction: expected a nonzero vector, got"),
        ((1.0, math.nan, 0.0), "direction: expected a vector with finite values"),
        ((math.inf, 0.0, 0.0), "direction: expected a vector with finite values"),
        (np.array([1.0, -math.inf, 0.0]), "direction: expected a vector with finite values"),
        ((1.0, 2.0), r"direction: expected a vector of shape \(3,\)"),
        (np.zeros((2, 2)), r"direction: expected a vector of shape \(3,\)"),
        (("1", "2", "3"), "direction: expected real numbers"),
        ((1j, 0, 0), "direction: expected real numbers"),
        ((True, False, False), "direction: expected real numbers"),
        ("abc", "direction: expected real numbers"),
    ],
)
def test_bad_directions_are_named(direction, message):
    with pytest.raises(ValueError, match=message):
        unit_components(direction)


def test_nan_is_caught_in_every_position():
    for index in range(3):
        vector = [1.0, 1.0, 1.0]
        vector[index] = math.nan
        with pytest.raises(ValueError, match="finite"):
            unit_components(tuple(vector))


@pytest.mark.parametrize("scale", [1e-308, 1e-300, 1e-200, 1.0, 1e200, 1e300, 1.7e308])
def test_extreme_magnitudes_normalise_without_overflow(scale):
    c = check_direction((scale, scale, 0.0))
    np.testing.assert_allclose(c, [math.sqrt(0.5), math.sqrt(0.5), 0.0], rtol=0, atol=2e-16)


def test_subnormal_direction_is_valid():
    c = check_direction((5e-324, 0.0, 0.0))
    assert c.tolist() == [1.0, 0.0, 0.0]


def test_directions_batch_rejects_a_zero_row_by_index():
    with pytest.raises(ValueError, match="zero vector in row 1"):
        check_directions([[1.0, 0.0, 0.0], [0.0, 0.0, 0.0]])


def test_directions_batch_normalises_extremes():
    units = check_directions([[1e300, 1e300, 0.0], [1e-300, 0.0, 1e-300]])
    np.testing.assert_allclose(np.linalg.norm(units, axis=1), 1.0, rtol=0, atol=4e-16)


@pytest.mark.parametrize(
    ("angle", "message"),
    [
        (math.nan, "angle: expected a finite number, got nan"),
        (math.inf, "angle: expected a finite number, got inf"),
        ("30", "angle: expected a real number, got '30'"),
        (True, "angle: expected a real number, got True"),
        (None, "angle: expected a real number, got None"),
        (np.array([1.0, 2.0]), "angle: expected a real number"),
    ],
)
def test_bad_angles_are_named(angle, message):
    with pytest.raises(ValueError, match=message):
        check_angle(angle)


def test_angles_reduce_into_minus_pi_to_pi():
    assert abs(check_angle(3 * math.pi)) == pytest.approx(math.pi)
    assert check_angle(450.0, degrees=True) == math.radians(90.0)
    assert check_angle(-270.0, degrees=True) == math.radians(90.0)
    huge = check_angle(1e300)
    assert -math.pi <= huge <= math.pi
    assert check_angle(np.float32(1.5)) == 1.5
    assert check_angle(np.array(2.0)) == 2.0


def test_batch_angles_reduce_like_the_scalar_ones():
    values = np.array([0.0, 1.0, -7.0, 1e300, 3 * math.pi, -math.pi])
    reduced = check_angles(values, len(values))
    expected = np.array([check_angle(float(v)) for v in values])
    # ±π are the same turn; compare where the angles point.
    np.testing.assert_allclose(np.cos(reduced), np.cos(expected), rtol=0, atol=1e-15)
    np.testing.assert_allclose(np.sin(reduced), np.sin(expected), rtol=0, atol=1e-15)
    assert np.all(np.abs(reduced) <= math.pi)
    np.testing.assert_array_equal(check_angles([450.0, -270.0], 2, degrees=True), [math.pi / 2] * 2)


def test_batch_angles_must_match_the_directions():
    with pytest.raises(ValueError, match=r"angle: expected shape \(3,\) to match the directions"):
        check_angles([1.0, 2.0], 3)
    with pytest.raises(ValueError, match="angle: expected angles with finite values"):
        check_angles([1.0, math.nan], 2)


def test_exact_quarter_and_half_turns():
    assert cos_sin(math.pi) == (-1.0, 0.0)
    assert cos_sin(-math.pi) == (-1.0, 0.0)
    assert cos_sin(math.pi / 2) == (0.0, 1.0)
    assert cos_sin(-math.pi / 2) == (0.0, -1.0)
    assert cos_sin(0.3) == (math.cos(0.3), math.sin(0.3))


def test_points_are_bounded_so_nothing_overflows():
    with pytest.raises(ValueError, match="points: expected coordinates of magnitude at most 1e"):
        check_points([1e301, 0.0, 0.0], "points")
    with pytest.raises(ValueError, match=r"points: expected shape \(3,\) or \(N, 3\)"):
        check_points(np.zeros((4, 2)), "points")
    with pytest.raises(ValueError, match="points: expected points with finite values"):
        check_points([[0.0, math.nan, 0.0]], "points")
    assert check_points(np.zeros((0, 3)), "points").shape == (0, 3)


def test_frame_must_be_orthonormal():
    with pytest.raises(ValueError, match=r"A: expected an orthonormal matrix \(AᵀA = I\)"):
        check_frame(2 * np.eye(3))
    with pytest.raises(ValueError, match="A: expected a 3x3 matrix"):
        check_frame(np.eye(4))
