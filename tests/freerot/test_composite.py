import math

import numpy as np
import pytest

import freerot as fr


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
    assert abs(steps[2].angle) == pytest.approx(math.pi)


def test_zero_angle_and_origin_are_explained():
    steps = fr.decompose(fr.Axis((0, 0, 0), (1, 2, 3)), 0.0).steps
    assert steps[0].degenerate and steps[6].degenerate and steps[3].degenerate
    assert "u = 0" in steps[0].explanation
    assert "θ = 0" in steps[3].explanation


def test_half_turn_is_explained():
    steps = fr.decompose(fr.Axis((0, 0, 0), (1, 2, 3)), math.pi).steps
    assert "half turn" in steps[3].explanation
