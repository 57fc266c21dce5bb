"""Exact numbers: NaN refused on every path, angles reduced modulo the exact 2π,
quarter turns in degrees bit-exact, and object arrays refused everywhere.

Across modules: ``freerot._validation`` and ``freerot._fast`` behind every public
function.
"""

import contextlib
import math

import mpmath
import numpy as np
import pytest

import freerot as fr
from freerot import _fast
from freerot._fast import numpy_only
from freerot._validation import (
    _TAU_1,
    _TAU_2,
    _TAU_3,
    _TAU_BITS,
    _scaled_tau,
    check_angle,
    check_angles,
    reduce_radians,
)
from tests.freerot import exact

EPS = exact.EPS
N = _fast.THRESHOLD  # the compiled path's smallest batch


def _backends():
    return [numpy_only, contextlib.nullcontext]


@pytest.mark.skipif(_fast.load() is None, reason="numba is not installed")
@pytest.mark.parametrize("column", [0, 1, 2])
@pytest.mark.parametrize("backend", _backends())
@pytest.mark.parametrize("count", [N, _fast.PARALLEL_THRESHOLD])
def test_a_nan_in_any_component_of_a_direction_is_refused(column, backend, count):
    directions = np.ones((count, 3))
    directions[count - 7, column] = np.nan
    with (
        backend(),
        pytest.raises(ValueError, match="direction: expected directions with finite values"),
    ):
        fr.matrix_from_axis_angle(directions, np.zeros(count))


@pytest.mark.skipif(_fast.load() is None, reason="numba is not installed")
@pytest.mark.parametrize("column", [0, 1, 2])
@pytest.mark.parametrize("count", [N, _fast.PARALLEL_THRESHOLD])
def test_a_nan_in_any_component_of_a_point_is_refused(column, count):
    points = np.ones((count, 3))
    points[count - 7, column] = np.nan
    for backend in _backends():
        with backend(), pytest.raises(ValueError, match="points: expected points with finite"):
            fr.rotate_points(points, fr.Axis((0, 0, 0), (0, 0, 1)), 1.0)


def test_the_split_of_two_pi_and_its_integer_form_are_exact():
    with mpmath.workprec(_TAU_BITS + 100):
        tau = 2 * mpmath.pi
        assert abs(mpmath.mpf(_TAU_1) + _TAU_2 + _TAU_3 - tau) < mpmath.mpf(1e-32)
        assert 0 <= tau * mpmath.mpf(2) ** _TAU_BITS - _scaled_tau() < 1
    for part in (_TAU_1, _TAU_2):  # at most 25 significant bits, so k·part is exact
        mantissa = part.as_integer_ratio()[0]
        assert mantissa.bit_length() <= 25


@pytest.mark.parametrize("magnitude", [4.0, 1e3, 1e6, 1e9, 2e9, 1e15, 1e300, 1.7e308])
def test_radians_are_reduced_modulo_the_exact_two_pi(magnitude):
    rng = np.random.default_rng(int(math.log10(magnitude)))
    angles = [float(v) for v in magnitude * rng.uniform(0.5, 1.0, 50) * rng.choice([-1, 1], 50)]
    batch = check_angles(np.array(angles), len(angles))
    with mpmath.workprec(_TAU_BITS + 100):
        tau = 2 * mpmath.pi
        for angle, vectorised in zip(angles, batch.tolist(), strict=True):
            x = mpmath.mpf(angle)
            want = x - mpmath.nint(x / tau) * tau
            for got in (reduce_radians(angle), check_angle(angle), vectorised):
                assert abs(mpmath.mpf(got) - want) <= EPS  # half an ulp of π is ε
                assert -math.pi <= got <= math.pi


def test_odd_multiples_of_pi_stay_within_a_half_turn():
    # θ/2π of these rounds to a half-integer, so the first guess of k can be wrong.
    angles = [k * math.pi for k in (3, -3, 5, 7, -9, 1001, 123456789)]
    batch = check_angles(np.array(angles), len(angles)).tolist()
    with mpmath.workdps(60):
        for angle, vectorised in zip(angles, batch, strict=True):
            x = mpmath.mpf(angle)
            want = x - mpmath.nint(x / (2 * mpmath.pi)) * 2 * mpmath.pi
            for got in (reduce_radians(angle), vectorised):
                assert -math.pi <= got <= math.pi
                # cos and sin are what matter: ±π are the same turn.
                assert abs(mpmath.cos(got) - mpmath.cos(want)) <= EPS
                assert abs(mpmath.sin(got) - mpmath.sin(want)) <= 2 * EPS


def test_angles_within_a_half_turn_are_not_touched():
    for angle in (0.0, -0.0, 1e-300, 1.0, -math.pi, math.pi, math.nextafter(math.pi, 0)):
        assert reduce_radians(angle) == angle
        assert math.copysign(1, reduce_radians(angle)) == math.copysign(1, angle)


@pytest.mark.parametrize("magnitude", [1.0, 1e6, 1e9])
def test_every_method_is_within_8_eps_of_the_exact_matrix(magnitude):
    rng = np.random.default_rng(14)
    for _ in range(12):
        direction = rng.normal(size=3)
        point = rng.uniform(-1, 1, size=3)
        angle = float(magnitude * rng.uniform(0.5, 1.0) * rng.choice([-1, 1]))
        axis = fr.Axis(point, direction)
        want = exact.transform(point, direction, angle)
        for method in fr.METHODS:
            assert exact.error_in_eps(fr.derive(axis, angle, method), want) <= 8, method
        points = rng.uniform(-1, 1, size=(3, 3))
        moved = exact.moved(points, point, direction, angle)
        for method in fr.POINT_METHODS:
            got = fr.rotate_points(points, axis, angle, method)
            assert exact.error_in_eps(got, moved) <= 8, method
        rotation = exact.rotation(direction, angle)
        for backend in _backends():
            with backend():
                batch = fr.matrix_from_axis_angle(np.tile(direction, (N, 1)), np.full(N, angle))
            assert exact.error_in_eps(batch[-1], rotation) <= 8
        assert exact.error_in_eps(fr.matrix_from_axis_angle(direction, angle), rotation) <= 8


def test_huge_angles_give_the_matrix_of_the_exact_reduction():
    # 1e9 rad is 159154943 turns and 0.0918... rad; the float 2π's shortfall of
    # 2.4e-16 per turn would add 3.9e-8 rad.
    with mpmath.workdps(50):
        rest = float(
            mpmath.mpf(1e9) - mpmath.nint(mpmath.mpf(1e9) / (2 * mpmath.pi)) * 2 * mpmath.pi
        )
    np.testing.assert_allclose(
        fr.matrix_from_axis_angle((0.0, 0.0, 1.0), 1e9), fr.rot_z(rest), rtol=0, atol=EPS
    )


@pytest.mark.parametrize("degrees", [90.0, -90.0, 180.0, -180.0, 270.0, 450.0, -630.0, 3690.0])
def test_quarter_turns_in_degrees_are_bit_exact(degrees):
    quarter = round(degrees / 90.0) % 4
    cos, sin = ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))[quarter]
    rz = np.array([[cos, -sin, 0.0], [sin, cos, 0.0], [0.0, 0.0, 1.0]])
    np.testing.assert_array_equal(fr.rot_z(degrees, degrees=True), rz)
    np.testing.assert_array_equal(fr.matrix_from_axis_angle((0, 0, 1), degrees, degrees=True), rz)
    for backend in _backends():
        with backend():
            batch = fr.matrix_from_axis_angle(
                np.tile((0.0, 0.0, 1.0), (N, 1)), np.full(N, degrees), degrees=True
            )
        np.testing.assert_array_equal(batch[-1], rz)
    axis = fr.Axis((1.0, 0.0, 0.0), (0.0, 0.0, 1.0))
    for method in fr.METHODS:
        np.testing.assert_array_equal(fr.derive(axis, degrees, method, degrees=True)[:3, :3], rz)


_OBJECT_VECTOR = np.array([0.0, 0.0, 1.0], dtype=object)
_AXIS = fr.Axis((0, 0, 0), (0, 0, 1))


@pytest.mark.parametrize(
    "call",
    [
        lambda: fr.matrix_from_axis_angle(_OBJECT_VECTOR, 0.5),
        lambda: fr.matrix_from_axis_angle(np.array([1, 2, 3], dtype=object), 0.5),
        lambda: fr.matrix_from_axis_angle(np.ones((N, 3), dtype=object), np.zeros(N)),
        lambda: fr.matrix_from_axis_angle(np.ones((N, 3)), np.zeros(N, dtype=object)),
        lambda: fr.matrix_from_axis_angle((0.0, 0.0, 1.0), np.array(0.5, dtype=object)),
        lambda: fr.Axis(_OBJECT_VECTOR, (0, 0, 1)),
        lambda: fr.Axis((0, 0, 0), _OBJECT_VECTOR),
        lambda: fr.frame_from_axis(_OBJECT_VECTOR),
        lambda: fr.frame_from_axis((0, 0, 1), helper=np.array([1.0, 0, 0], dtype=object)),
        lambda: fr.closed_form_terms(_OBJECT_VECTOR, 0.5),
        lambda: fr.paper_formula_as_printed(_OBJECT_VECTOR, 0.5),
        lambda: fr.rotate_points(np.zeros((4, 3), dtype=object), _AXIS, 0.5),
        lambda: fr.rotate_points(np.zeros((N, 3), dtype=object), _AXIS, 0.5),
        lambda: fr.to_frame(np.eye(3), _OBJECT_VECTOR, (1.0, 2.0, 3.0)),
        lambda: fr.from_frame(np.eye(3), (0.0, 0.0, 0.0), _OBJECT_VECTOR),
        lambda: fr.translation(_OBJECT_VECTOR),
        lambda: fr.rot_x(np.array(0.5, dtype=object)),
        lambda: fr.quaternion_from_matrix(np.eye(3, dtype=object)),
        lambda: fr.screw_from_matrix(np.eye(4, dtype=object)),
    ],
)
def test_object_arrays_are_refused_everywhere(call):
    with pytest.raises(ValueError, match=r"expected .*, got .*dtype object"):
        call()
