import contextlib
import math

import numpy as np
import pytest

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
