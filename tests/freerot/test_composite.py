import contextlib
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import freerot as fr
from freerot import _fast
from freerot._fast import numpy_only

EPS = float(np.finfo(np.float64).eps)


def _aligned(direction):
    """Where steps 2 and 3 take the axis direction."""
    decomposition = fr.decompose(fr.Axis((0, 0, 0), direction), 0.5)
    return decomposition.product(3)[:3, :3] @ decomposition.axis.direction


@pytest.mark.parametrize(
    "direction",
    [
        (1, 2, 3),
        (0, 1, 1),
        (1, 0, 0),
        (-1, 0, 0),
        (0, 0, 1),
        (0, 0, -1),
        (0, 1, 0),
        (0, -1, 0),
        (1, 0, -1),
        (0, 1, -1),
        (-3, 2, -1),
        (1e-13, 1e-13, 1),
        (1, 1e-13, 1e-13),
    ],
)
def test_steps_2_and_3_bring_the_axis_onto_plus_z(direction):
    np.testing.assert_allclose(_aligned(direction), [0, 0, 1], atol=4e-16)


def test_step_2_puts_the_axis_in_the_xz_plane():
    axis = fr.Axis((0, 0, 0), (1, 2, 3))
    after = fr.decompose(axis, 0.5).product(2)[:3, :3] @ axis.direction
    assert abs(after[1]) < 1e-16


def test_alpha_and_beta_follow_their_formulas():
    c = np.array([1.0, 2.0, 3.0]) / math.sqrt(14)
    angles = fr.composite_angles(c)
    assert angles.alpha == pytest.approx(math.atan(c[1] / c[2]))
    assert angles.beta == pytest.approx(math.atan2(-c[0], math.hypot(c[1], c[2])))


def test_alpha_is_the_smallest_turn():
    angles = fr.composite_angles(np.array([0.0, 0.6, -0.8]))
    assert abs(angles.alpha) <= math.pi / 2


def test_axis_along_x_has_an_identity_x_step_with_its_reason():
    steps = fr.decompose(fr.Axis((0, 0, 0), (1, 0, 0)), 0.5).steps
    assert steps[1].degenerate
    np.testing.assert_array_equal(steps[1].matrix, np.eye(4))
    assert "α is undefined" in steps[1].explanation
    assert steps[2].angle == pytest.approx(-math.pi / 2)


def test_axis_along_z_has_identity_alignments():
    steps = fr.decompose(fr.Axis((0, 0, 0), (0, 0, 1)), 0.5).steps
    for index in (1, 2, 4, 5):
        assert steps[index].degenerate
        np.testing.assert_array_equal(steps[index].matrix, np.eye(4))
    assert "along +Z" in steps[2].explanation


def test_axis_along_minus_z_turns_a_half_turn_about_y():
    steps = fr.decompose(fr.Axis((0, 0, 0), (0, 0, -1)), 0.5).steps
    assert steps[1].degenerate and not steps[2].degenerate
    assert steps[2].angle is not None and abs(steps[2].angle) == pytest.approx(math.pi)


def test_zero_angle_and_origin_are_explained():
    steps = fr.decompose(fr.Axis((0, 0, 0), (1, 2, 3)), 0.0).steps
    assert steps[0].degenerate and steps[6].degenerate and steps[3].degenerate
    assert "u = 0" in steps[0].explanation
    assert "θ = 0" in steps[3].explanation


def test_half_turn_is_explained():
    steps = fr.decompose(fr.Axis((0, 0, 0), (1, 2, 3)), math.pi).steps
    assert "half turn" in steps[3].explanation


# Axes whose other components are subnormal (below 2.2e-308), tiny or huge
# beside the largest: c2, c3 and √(c2² + c3²) may carry a single significant bit.
EXTREME_DIRECTIONS = [
    (1.0, 2.2e-313, 2.2e-313),
    (1.0, 5e-324, 5e-324),
    (-1.0, 5e-324, -1e-323),
    (1.0, 2.2e-313, -3.3e-320),
    (1.0, 0.0, 2.2e-313),
    (1.0, 1e-300, 1e-300),
    (1.0, 1e-160, -1e-160),
    (1e300, 1.0, 1.0),
    (1e300, 1e300, 1.0),
    (2.2e-313, 1.0, 2.2e-313),
    (5e-324, 5e-324, -1.0),
    (1e-300, 1e-160, 1e300),
]


@pytest.mark.parametrize("direction", EXTREME_DIRECTIONS)
@pytest.mark.parametrize("backend", [numpy_only, contextlib.nullcontext])
def test_axes_near_a_world_axis_agree_on_every_path(direction, backend):
    axis = fr.Axis((1.0, -2.0, 3.0), direction)
    angles = fr.composite_angles(axis.direction)
    cos_alpha, sin_alpha = angles.cos_alpha, angles.sin_alpha
    assert abs(math.hypot(cos_alpha, sin_alpha) - 1.0) <= 2 * EPS
    points = np.resize(np.array([[4.0, 5.0, -6.0], [0.5, -0.25, 2.0]]), (_fast.THRESHOLD, 3))
    with backend():
        for angle in (0.7, -2.5, math.pi):
            reference = fr.transform_about_axis(axis, angle)
            expected = points @ reference[:3, :3].T + reference[:3, 3]
            for method in fr.METHODS:
                assert np.abs(fr.derive(axis, angle, method) - reference).max() <= 16 * EPS
                moved = fr.rotate_points(points, axis, angle, method)
                assert np.abs(moved - expected).max() <= 64 * EPS
            moved = fr.rotate_points(points[:2], axis, angle, "cylindrical")
            assert np.abs(moved - expected[:2]).max() <= 64 * EPS
            for count in (3, _fast.THRESHOLD):
                batch = fr.matrix_from_axis_angle(
                    np.tile(direction, (count, 1)), np.full(count, angle)
                )
                assert np.abs(batch - reference[:3, :3]).max() <= 4 * EPS


# As c turns towards ±X, √(c2² + c3²) vanishes and α = atan(c2 / c3) is a ratio of
# two vanishing numbers: the gimbal of the composite itself.
TOWARDS_X = [
    (1.0, 1e-12, 0.0),
    (1.0, 0.0, 1e-300),
    (1.0, 0.0, 0.0),
    (-1.0, 0.0, 0.0),
    (1.0, 1e-6, 1e-6),
    (1.0, -1e-9, 3e-9),
    (1.0, 1e-100, -1e-100),
    (-1.0, 1e-200, 0.0),
    (1.0, 5e-324, 0.0),
    (1.0, 1e-170, 1e-170),
]


def _within_8_eps(product, reference):
    """Each entry within 8 ε, relative to the entry where it is larger than 1."""
    tolerance = 8 * EPS * np.maximum(1.0, np.abs(reference))
    return bool(np.all(np.abs(product - reference) <= tolerance))


def _seven_steps_match_formula_3(direction, angle):
    """α finite and the 7 steps' product equal to formula (3), through O and off it."""
    for point in ((0.0, 0.0, 0.0), (1.0, -2.0, 3.0)):
        axis = fr.Axis(point, direction)
        angles = fr.composite_angles(axis.direction)
        assert math.isfinite(angles.alpha) and math.isfinite(angles.beta)
        decomposition = fr.decompose(axis, angle)
        assert all(np.isfinite(step.matrix).all() for step in decomposition.steps)
        alpha = decomposition.steps[1].angle
        assert alpha is not None and math.isfinite(alpha)
        product = decomposition.matrix
        assert _within_8_eps(product[:3, :3], fr.matrix_from_axis_angle(direction, angle))
        assert _within_8_eps(product, fr.transform_about_axis(axis, angle))


@pytest.mark.parametrize("direction", TOWARDS_X)
@pytest.mark.parametrize("angle", [0.7, -2.5, math.pi, 1e-9])
def test_composite_stays_formula_3_as_c_turns_to_x(direction, angle):
    _seven_steps_match_formula_3(direction, angle)


def test_alpha_jumps_with_the_direction_of_c2_c3_not_its_size():
    # Three axes within 1e-12 of X: α is whatever angle (c2, c3) makes, and on X itself 0.
    alphas = {
        direction: math.degrees(fr.composite_angles(fr.Axis((0, 0, 0), direction).direction).alpha)
        for direction in [(1, 1e-12, 0), (1, 0, 1e-12), (1, 1e-12, 1e-12), (1, 0, 0)]
    }
    assert alphas == {
        (1, 1e-12, 0): 90.0,
        (1, 0, 1e-12): 0.0,
        (1, 1e-12, 1e-12): pytest.approx(45.0, abs=1e-12),
        (1, 0, 0): 0.0,
    }
    step = fr.decompose(fr.Axis((0, 0, 0), (1, 0, 0)), 0.5).steps[1]
    assert step.degenerate and "undefined" in step.explanation


@given(
    sign=st.sampled_from([-1.0, 1.0]),
    size=st.floats(0.0, 1e-6),
    turn=st.floats(-math.pi, math.pi),
    angle=st.floats(-math.pi, math.pi),
)
@settings(max_examples=60, deadline=None)
def test_composite_stays_formula_3_anywhere_near_x(sign, size, turn, angle):
    # c2 and c3 of every size below 1e-6, in every direction about X.
    _seven_steps_match_formula_3((sign, size * math.cos(turn), size * math.sin(turn)), angle)
