"""Properties every rotation about an axis has, over random axes and angles.

Across modules: the public functions of ``freerot``, checked against each other.
"""

import numpy as np
from hypothesis import example, given, settings
from hypothesis import strategies as st

import freerot as fr
from tests.freerot.strategies import EPS, angles, axes, directions, points

settings.register_profile("freerot", max_examples=200, deadline=None)
settings.load_profile("freerot")

# Directions once drawn here: beside the largest component the others are
# subnormal, tiny or huge, and √(c2² + c3²) may be subnormal too.
EXTREME_AXES = [
    fr.Axis((0.0, 0.0, 0.0), (1.0, 2.2e-313, 2.2e-313)),
    fr.Axis((1.0, -2.0, 3.0), (-1.0, 5e-324, 5e-324)),
    fr.Axis((0.0, 0.0, 0.0), (1.0, 1e-300, -1e-300)),
    fr.Axis((50.0, 0.0, -50.0), (1.0, 1e-160, 1e-160)),
    fr.Axis((0.0, 0.0, 0.0), (1e300, 1.0, 1e300)),
]


@given(directions(), angles)
def test_orthogonal_with_determinant_one(direction, angle):
    matrix = fr.matrix_from_axis_angle(direction, angle)
    assert np.abs(matrix.T @ matrix - np.eye(3)).max() <= 16 * EPS
    assert abs(np.linalg.det(matrix) - 1.0) <= 16 * EPS


@given(directions(), angles)
def test_inverse_is_transpose_and_minus_angle(direction, angle):
    matrix = fr.matrix_from_axis_angle(direction, angle)
    np.testing.assert_allclose(fr.matrix_from_axis_angle(direction, -angle), matrix.T, atol=4 * EPS)


@given(directions(), angles, angles)
def test_angles_compose(direction, a, b):
    np.testing.assert_allclose(
        fr.matrix_from_axis_angle(direction, a) @ fr.matrix_from_axis_angle(direction, b),
        fr.matrix_from_axis_angle(direction, a + b),
        atol=32 * EPS,
    )


@given(directions(), angles)
def test_the_direction_itself_is_fixed(direction, angle):
    c = fr.Axis((0, 0, 0), direction).direction
    np.testing.assert_allclose(fr.matrix_from_axis_angle(direction, angle) @ c, c, atol=8 * EPS)


@given(axes(), angles, st.floats(-50, 50))
@example(EXTREME_AXES[0], 1.0, 3.0)
@example(EXTREME_AXES[1], -2.5, -40.0)
def test_points_on_the_axis_are_fixed(axis, angle, s):
    on_axis = axis.point + s * axis.direction
    scale = max(1.0, np.abs(on_axis).max())
    for method in fr.POINT_METHODS:
        moved = fr.rotate_points(on_axis, axis, angle, method)
        assert np.abs(moved - on_axis).max() <= 1e-12 * scale


@given(axes(), angles, points())
@example(EXTREME_AXES[0], 1.0, np.array([1.0, 2.0, 3.0]))
@example(EXTREME_AXES[1], -2.5, np.array([-7.0, 0.5, 2.0]))
@example(EXTREME_AXES[2], np.pi, np.array([0.0, 1.0, 0.0]))
@example(EXTREME_AXES[3], 0.3, np.array([100.0, -100.0, 100.0]))
@example(EXTREME_AXES[4], -0.7, np.array([1.0, 1.0, 1.0]))
def test_all_methods_agree(axis, angle, point):
    scale = max(1.0, np.abs(point).max(), np.abs(axis.point).max())
    reference = fr.transform_about_axis(axis, angle)
    for method in fr.METHODS:
        matrix = fr.derive(axis, angle, method)
        assert np.abs(matrix[:3, :3] - reference[:3, :3]).max() <= 1e-12
        assert np.abs(matrix[:3, 3] - reference[:3, 3]).max() <= 1e-12 * scale
    expected = reference[:3, :3] @ point + reference[:3, 3]
    for method in fr.POINT_METHODS:
        assert (
            np.abs(fr.rotate_points(point, axis, angle, method) - expected).max() <= 1e-12 * scale
        )


@given(axes(), angles, st.sampled_from(fr.DECOMPOSITIONS))
@example(EXTREME_AXES[0], 1.0, "composite")
@example(EXTREME_AXES[1], -2.5, "composite")
@example(EXTREME_AXES[3], 0.3, "frame")
def test_decomposition_product_is_the_transform(axis, angle, method):
    decomposition = fr.decompose(axis, angle, method)
    scale = max(1.0, np.abs(axis.point).max())
    reference = fr.transform_about_axis(axis, angle)
    assert np.abs(decomposition.matrix[:3, :3] - reference[:3, :3]).max() <= 1e-12
    assert np.abs(decomposition.matrix[:3, 3] - reference[:3, 3]).max() <= 1e-12 * scale
    for step in decomposition.steps:
        assert np.all(np.isfinite(step.matrix))
        np.testing.assert_array_equal(step.at(0), np.eye(4))
        np.testing.assert_array_equal(step.at(1), step.matrix)


@given(axes(), angles, st.floats(0, 1))
@example(EXTREME_AXES[1], -2.5, 0.5)
def test_partial_steps_are_rigid_motions(axis, angle, t):
    for method in fr.DECOMPOSITIONS:
        for step in fr.decompose(axis, angle, method).steps:
            part = step.at(t)[:3, :3]
            assert np.abs(part.T @ part - np.eye(3)).max() <= 16 * EPS


@given(directions(), angles)
def test_frame_method_equals_closed_form(direction, angle):
    frame = fr.frame_from_axis(direction)
    assert np.abs(frame.T @ frame - np.eye(3)).max() <= 16 * EPS
    assert abs(np.linalg.det(frame) - 1.0) <= 16 * EPS
    np.testing.assert_allclose(
        frame @ fr.rot_z(angle) @ frame.T, fr.matrix_from_axis_angle(direction, angle), atol=1e-14
    )


@given(st.lists(st.tuples(directions(), angles), min_size=1, max_size=20))
def test_batch_matches_single(pairs):
    directions_array = np.array([d for d, _ in pairs])
    angles_array = np.array([a for _, a in pairs])
    batch = fr.matrix_from_axis_angle(directions_array, angles_array)
    for k, (d, a) in enumerate(pairs):
        np.testing.assert_allclose(batch[k], fr.matrix_from_axis_angle(d, a), atol=4 * EPS)
        assert np.abs(batch[k].T @ batch[k] - np.eye(3)).max() <= 16 * EPS


@given(directions(), st.floats(-1e300, 1e300))
def test_no_finite_input_gives_nan(direction, angle):
    assert np.all(np.isfinite(fr.matrix_from_axis_angle(direction, angle)))
    assert np.all(np.isfinite(fr.paper_formula_as_printed(direction, angle)))
