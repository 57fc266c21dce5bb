"""scipy's Rotation as an independent reference, in the tests only.

Across modules: the public functions of ``freerot`` against
``scipy.spatial.transform.Rotation``.
"""

import numpy as np
from hypothesis import given
from scipy.spatial.transform import Rotation

import freerot as fr
from tests.freerot.strategies import angles, directions


@given(directions(), angles)
def test_matrix_matches_scipy_rotvec(direction, angle):
    c = fr.Axis((0, 0, 0), direction).direction
    expected = Rotation.from_rotvec(c * angle).as_matrix()
    np.testing.assert_allclose(fr.matrix_from_axis_angle(direction, angle), expected, atol=1e-14)


def test_batch_matches_scipy():
    rng = np.random.default_rng(3)
    directions_array = rng.normal(size=(1000, 3))
    angles_array = rng.uniform(-np.pi, np.pi, 1000)
    units = directions_array / np.linalg.norm(directions_array, axis=1, keepdims=True)
    expected = Rotation.from_rotvec(units * angles_array[:, None]).as_matrix()
    np.testing.assert_allclose(
        fr.matrix_from_axis_angle(directions_array, angles_array), expected, atol=1e-14
    )


@given(directions(), angles)
def test_readouts_match_scipy(direction, angle):
    matrix = fr.matrix_from_axis_angle(direction, angle)
    rotation = Rotation.from_matrix(matrix)
    x, y, z, w = rotation.as_quat(canonical=True)
    np.testing.assert_allclose(fr.quaternion_from_matrix(matrix), [w, x, y, z], atol=1e-12)
    np.testing.assert_allclose(
        fr.rotation_vector_from_matrix(matrix), rotation.as_rotvec(), atol=1e-9
    )
    euler = fr.euler_xyz_from_matrix(matrix)
    if not euler.gimbal_lock:
        rebuilt = Rotation.from_euler("xyz", [euler.x, euler.y, euler.z]).as_matrix()
        np.testing.assert_allclose(rebuilt, matrix, atol=1e-8)
