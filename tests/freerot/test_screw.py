import math

import numpy as np
import pytest

import freerot as fr

EPS = np.finfo(float).eps


def _turn(point, direction, angle):
    return fr.transform_about_axis(fr.Axis(point, direction), angle)


def _motion(rotation, translation):
    matrix = np.eye(4)
    matrix[:3, :3] = rotation
    matrix[:3, 3] = translation
    return matrix


def _assert_screw(screw, point, direction, angle, slide, atol=4 * EPS):
    np.testing.assert_allclose(screw.axis.point, point, rtol=0, atol=atol)
    np.testing.assert_allclose(screw.axis.direction, direction, rtol=0, atol=atol)
    assert screw.angle == pytest.approx(angle, rel=0, abs=atol)
    assert screw.slide == pytest.approx(slide, rel=0, abs=atol)


def test_a_turn_is_a_screw_without_slide_through_the_nearest_point():
    screw = fr.screw_from_matrix(_turn((3, 1, 2), (0, 0, 5), 0.5))
    _assert_screw(screw, (3, 1, 0), (0, 0, 1), 0.5, 0.0)


def test_two_quarter_turns_about_parallel_axes_make_a_half_turn():
    # Rz(90°) about the z axis, then about the line through (1, 0, 0): p -> R²p + e1 - e2,
    # a half turn about the line through (1/2, -1/2, 0).
    first = fr.transform_about_axis(fr.Axis((0, 0, 0), (0, 0, 1)), 90, degrees=True)
    second = fr.transform_about_axis(fr.Axis((1, 0, 0), (0, 0, 1)), 90, degrees=True)
    screw = fr.screw_from_matrix(second @ first)
    _assert_screw(screw, (0.5, -0.5, 0), (0, 0, 1), math.pi, 0.0)


def test_two_turns_about_parallel_axes_add_their_angles():
    first = _turn((0, 0, 0), (1, 2, 2), 0.4)
    second = _turn((1, -1, 0.5), (1, 2, 2), 0.9)
    screw = fr.screw_from_matrix(second @ first)
    _assert_screw(screw, screw.axis.point, np.array([1, 2, 2]) / 3, 1.3, 0.0, atol=8 * EPS)
    assert float(screw.axis.point @ screw.axis.direction) == pytest.approx(0, abs=4 * EPS)


def test_turns_that_cancel_about_parallel_axes_make_a_translation():
    # R⁻¹(Rp − e1) + e1 = p + e1 − R⁻¹e1; with R = Rz(90°), t = (1, 1, 0).
    first = _turn((0, 0, 0), (0, 0, 1), math.pi / 2)
    second = _turn((1, 0, 0), (0, 0, 1), -math.pi / 2)
    screw = fr.screw_from_matrix(second @ first)
    _assert_screw(screw, (0, 0, 0), np.array([1, 1, 0]) / math.sqrt(2), 0.0, math.sqrt(2))


def test_inexact_cancelling_turns_count_as_no_turn():
    first = _turn((0, 0, 0), (0.3, -0.2, 0.9), 0.7)
    second = _turn((1, 2, 3), (0.3, -0.2, 0.9), -0.7)
    product = second @ first
    assert not np.array_equal(product[:3, :3], np.eye(3))  # rounding is left
    screw = fr.screw_from_matrix(product)
    t = product[:3, 3]
    assert screw.angle == 0.0
    assert screw.slide == pytest.approx(np.linalg.norm(t), rel=4 * EPS)
    np.testing.assert_allclose(screw.axis.direction, t / np.linalg.norm(t), atol=4 * EPS)


def test_half_turns_about_skew_perpendicular_lines_make_a_screw():
    # Half turns about the z axis and about the line through (1, 0, 0) along y: the
    # product is diag(1, −1, −1)p + (2, 0, 0), a half turn about x sliding by twice
    # the lines' distance along their common perpendicular.
    first = _turn((0, 0, 0), (0, 0, 1), math.pi)
    second = _turn((1, 0, 0), (0, 1, 0), math.pi)
    product = second @ first
    np.testing.assert_array_equal(product, _motion(np.diag([1.0, -1.0, -1.0]), (2, 0, 0)))
    _assert_screw(fr.screw_from_matrix(product), (0, 0, 0), (1, 0, 0), math.pi, 2.0)


def test_turns_about_general_skew_axes_make_a_screw_with_slide():
    first = _turn((0, 0, 0), (0, 0, 1), 0.5)
    second = _turn((0, 1, 0), (1, 0, 0), 0.8)
    product = second @ first
    screw = fr.screw_from_matrix(product)
    c, q, d = screw.axis.direction, screw.axis.point, screw.slide
    assert abs(d) > 0.1
    np.testing.assert_allclose(product[:3, :3] @ c, c, atol=4 * EPS)  # c is R's axis
    moved = product @ np.append(q + 2.5 * c, 1.0)
    np.testing.assert_allclose(moved[:3], q + (2.5 + d) * c, atol=8 * EPS)  # the line slides
    assert float(q @ c) == pytest.approx(0.0, abs=4 * EPS)  # q is nearest the origin
    np.testing.assert_allclose(fr.matrix_from_screw(screw), product, atol=8 * EPS)


def test_angles_beyond_a_half_turn_flip_the_direction():
    screw = fr.screw_from_matrix(_turn((0, 0, 0), (1, 0, 0), 4.0))
    _assert_screw(screw, (0, 0, 0), (-1, 0, 0), 2 * math.pi - 4.0, 0.0, atol=8 * EPS)


def test_a_half_turn_takes_its_axis_from_the_symmetric_part():
    c = np.array([2.0, -3.0, 6.0]) / 7.0
    u = np.array([1.0, 4.0, -2.0])
    for angle in (math.pi, math.pi - 1e-9, math.pi - 1e-15):
        screw = fr.screw_from_matrix(fr.transform_about_axis(fr.Axis(u, c), angle))
        nearest = u - (u @ c) * c
        _assert_screw(screw, nearest, c, angle, 0.0, atol=16 * EPS)


def test_a_half_turn_direction_has_its_largest_component_positive():
    screw = fr.screw_from_matrix(_turn((0, 0, 0), (0.1, -0.9, 0.2), math.pi))
    assert screw.angle == math.pi
    unit = np.array([0.1, -0.9, 0.2]) / np.linalg.norm([0.1, -0.9, 0.2])
    np.testing.assert_allclose(screw.axis.direction, -unit, atol=4 * EPS)
    screw = fr.screw_from_matrix(_turn((0, 0, 0), (-0.1, 0.9, -0.2), math.pi))
    np.testing.assert_allclose(screw.axis.direction, -unit, atol=4 * EPS)


def test_a_tiny_turn_keeps_its_angle_and_its_far_axis():
    u = np.array([1.0, 2.0, 3.0])
    c = np.array([0.0, 0.6, 0.8])
    angle = 1e-9
    matrix = fr.transform_about_axis(fr.Axis(u, c), angle)
    screw = fr.screw_from_matrix(matrix)
    # R's entries carry ε of rounding, so the angle's relative accuracy is about ε/θ.
    assert screw.angle == pytest.approx(angle, rel=1e-6)
    np.testing.assert_allclose(screw.axis.direction, c, atol=1e-6)
    np.testing.assert_allclose(screw.axis.point, u - (u @ c) * c, atol=1e-5)
    assert abs(screw.slide) < 1e-15
    np.testing.assert_allclose(fr.matrix_from_screw(screw), matrix, rtol=0, atol=16 * EPS)


def test_a_pure_translation_slides_along_itself():
    screw = fr.screw_from_matrix(fr.translation((0, 3, -4)))
    assert screw == fr.Screw(fr.Axis((0, 0, 0), (0, 0.6, -0.8)), 0.0, 5.0)
    np.testing.assert_allclose(
        fr.matrix_from_screw(screw), fr.translation((0, 3, -4)), rtol=0, atol=4 * EPS
    )


def test_the_identity_has_the_default_axis():
    screw = fr.screw_from_matrix(np.eye(4))
    assert screw == fr.Screw(fr.Axis((0, 0, 0), (0, 0, 1)), 0.0, 0.0)
    np.testing.assert_array_equal(fr.matrix_from_screw(screw), np.eye(4))


def test_rotation_and_translation_give_the_same_screw_as_the_matrix():
    matrix = _turn((0, 1, 0), (1, 0, 0), 0.8) @ _turn((0, 0, 0), (0, 0, 1), 0.5)
    assert fr.screw_from_rotation(matrix[:3, :3], matrix[:3, 3]) == fr.screw_from_matrix(matrix)


def test_matrix_from_screw_slides_along_the_turned_axis():
    screw = fr.Screw(fr.Axis((1, 0, 0), (0, 0, 1)), math.pi / 2, 2.0)
    expected = _motion(fr.rot_z(math.pi / 2), (1, -1, 2))
    np.testing.assert_array_equal(fr.matrix_from_screw(screw), expected)


def test_matrix_from_screw_takes_any_point_on_the_axis():
    near = fr.Screw(fr.Axis((1, 2, 0), (0, 0, 1)), 0.7, -0.3)
    far = fr.Screw(fr.Axis((1, 2, 40), (0, 0, 1)), 0.7, -0.3)
    np.testing.assert_allclose(fr.matrix_from_screw(far), fr.matrix_from_screw(near), atol=4 * EPS)


def _random_rigid_motions(count, seed):
    rng = np.random.default_rng(seed)
    quaternions = rng.normal(size=(count, 4))
    quaternions /= np.linalg.norm(quaternions, axis=1, keepdims=True)
    w, x, y, z = quaternions.T
    rotations = np.stack(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    ).transpose(2, 0, 1)
    motions = np.zeros((count, 4, 4))
    motions[:, :3, :3] = rotations
    motions[:, :3, 3] = rng.uniform(-1, 1, size=(count, 3))
    motions[:, 3, 3] = 1.0
    return motions


def test_round_trip_of_ten_thousand_random_rigid_motions():
    worst = 0.0
    for matrix in _random_rigid_motions(10_000, seed=15):
        screw = fr.screw_from_matrix(matrix)
        assert 0.0 <= screw.angle <= math.pi
        worst = max(worst, float(np.max(np.abs(fr.matrix_from_screw(screw) - matrix))))
    assert worst / EPS <= 16


@pytest.mark.parametrize(
    ("matrix", "reason", "message"),
    [
        (np.eye(3), "shape", r"M: expected a rigid motion of shape \(4, 4\), got"),
        (np.full((4, 4), np.nan), "finite", "M: expected finite values, got"),
        (
            np.vstack([np.eye(4)[:3], [0, 0, 1, 1]]),
            "bottom_row",
            r"M: expected the bottom row \(0, 0, 0, 1\) of a rigid motion, got \(0, 0, 1, 1\)",
        ),
        (
            np.diag([1.0, 1.1, 1.0, 1.0]),
            "orthogonal",
            r"M: expected an orthogonal rotation part, max \|RᵀR − I\| ≤ 1e-06, "
            r"got max \|RᵀR − I\| = 0\.21",
        ),
        (
            np.diag([1.0, 1.0, -1.0, 1.0]),
            "reflection",
            r"M: expected a rotation \(det R = \+1\), got det R = -1: a reflection",
        ),
        (fr.translation((1e300, 0, 0)), "range", "t: expected translation components"),
        (np.eye(4).astype(object), "shape", "M: expected real numbers, got"),
        ([[1, 0, 0, "0"]] * 4, "shape", "M: expected real numbers, got"),
    ],
)
def test_what_is_not_a_rigid_motion_is_refused_with_its_reason(matrix, reason, message):
    with pytest.raises(fr.NotRigidMotionError, match=message) as caught:
        fr.screw_from_matrix(matrix)
    assert caught.value.reason == reason
    assert isinstance(caught.value, ValueError)


def test_the_tolerance_can_be_widened_for_typed_matrices():
    typed = np.round(_turn((1, 0, 0), (0, 0, 1), math.pi / 4), 4)
    with pytest.raises(fr.NotRigidMotionError, match="max"):
        fr.screw_from_matrix(typed)
    screw = fr.screw_from_matrix(typed, tolerance=1e-3)
    assert screw.angle == pytest.approx(math.pi / 4, abs=1e-4)


def test_rotation_and_translation_are_checked_by_name():
    with pytest.raises(fr.NotRigidMotionError, match=r"R: expected a rotation of shape \(3, 3\)"):
        fr.screw_from_rotation(np.eye(4), (0, 0, 0))
    with pytest.raises(fr.NotRigidMotionError, match=r"t: expected a translation of shape"):
        fr.screw_from_rotation(np.eye(3), (0, 0))
    with pytest.raises(fr.NotRigidMotionError, match=r"R: expected a rotation \(det R = \+1\)"):
        fr.screw_from_rotation(-np.eye(3), (0, 0, 0))


def test_a_screw_checks_its_fields():
    axis = fr.Axis((0, 0, 0), (0, 0, 1))
    with pytest.raises(ValueError, match=r"axis: expected a freerot.Axis"):
        fr.Screw((0, 0, 1), 0.0, 0.0)  # type: ignore[arg-type]  # the wrong type is the test
    with pytest.raises(ValueError, match="angle: expected a finite number, got nan"):
        fr.Screw(axis, math.nan, 0.0)
    with pytest.raises(ValueError, match="slide: expected a real number, got '1'"):
        fr.Screw(axis, 0.0, "1")  # type: ignore[arg-type]  # the wrong type is the test
    with pytest.raises(ValueError, match=r"screw: expected a freerot.Screw"):
        fr.matrix_from_screw(np.eye(4))  # type: ignore[arg-type]  # the wrong type is the test
    with pytest.raises(AttributeError):
        fr.Screw(axis, 0.0, 0.0).angle = 1.0  # type: ignore[misc]
