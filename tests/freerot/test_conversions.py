import math

import numpy as np
import pytest

import freerot as fr


def test_quaternion_of_a_half_turn_about_x():
    np.testing.assert_allclose(
        fr.quaternion_from_matrix(fr.rot_x(math.pi)), [0, 1, 0, 0], atol=1e-16
    )


def test_axis_angle_round_trip():
    c = np.array([1.0, -2.0, 2.0]) / 3.0
    direction, angle = fr.axis_angle_from_matrix(fr.matrix_from_axis_angle(c, 2.0))
    np.testing.assert_allclose(direction, c, atol=1e-15)
    assert angle == pytest.approx(2.0, abs=1e-15)


def test_identity_has_angle_zero():
    direction, angle = fr.axis_angle_from_matrix(np.eye(3))
    assert angle == 0.0 and np.linalg.norm(direction) == 1.0


def test_euler_xyz_is_extrinsic_x_then_y_then_z():
    matrix = fr.rot_z(0.3) @ fr.rot_y(-0.2) @ fr.rot_x(0.1)
    euler = fr.euler_xyz_from_matrix(matrix)
    assert (euler.x, euler.y, euler.z) == pytest.approx((0.1, -0.2, 0.3), abs=1e-15)
    assert not euler.gimbal_lock


def test_gimbal_lock_is_reported():
    matrix = fr.rot_z(0.3) @ fr.rot_y(math.pi / 2) @ fr.rot_x(0.1)
    euler = fr.euler_xyz_from_matrix(matrix)
    assert euler.gimbal_lock
    rebuilt = fr.rot_z(euler.z) @ fr.rot_y(euler.y) @ fr.rot_x(euler.x)
    np.testing.assert_allclose(rebuilt, matrix, atol=1e-12)


def test_not_a_rotation_is_refused():
    with pytest.raises(ValueError, match=r"R: expected a rotation matrix \(RᵀR = I, det R = \+1\)"):
        fr.quaternion_from_matrix(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError, match="R: expected a 3x3 matrix"):
        fr.euler_xyz_from_matrix(np.eye(4))
