import math

import numpy as np
import pytest

import freerot as fr


def test_rot_z_turns_x_onto_y():
    np.testing.assert_array_equal(fr.rot_z(90, degrees=True) @ [1, 0, 0], [0, 1, 0])


def test_rot_x_turns_y_onto_z():
    np.testing.assert_array_equal(fr.rot_x(90, degrees=True) @ [0, 1, 0], [0, 0, 1])


def test_rot_y_turns_z_onto_x():
    np.testing.assert_array_equal(fr.rot_y(90, degrees=True) @ [0, 0, 1], [1, 0, 0])


def test_half_turn_is_exact():
    np.testing.assert_array_equal(fr.rot_z(math.pi), np.diag([-1.0, -1.0, 1.0]))


@pytest.mark.parametrize("rotation", [fr.rot_x, fr.rot_y, fr.rot_z])
def test_each_is_the_plane_rotation_of_section_1_in_its_plane(rotation):
    theta = 0.37
    matrix = rotation(theta)
    keep = {fr.rot_x: 0, fr.rot_y: 1, fr.rot_z: 2}[rotation]
    assert matrix[keep, keep] == 1.0
    np.testing.assert_allclose(matrix.T @ matrix, np.eye(3), atol=1e-15)
    assert np.linalg.det(matrix) == pytest.approx(1.0, abs=1e-15)


def test_translation_moves_a_homogeneous_point():
    np.testing.assert_array_equal(fr.translation([1, 2, 3]) @ [1, 1, 1, 1], [2, 3, 4, 1])


def test_translation_checks_its_vector():
    with pytest.raises(ValueError, match=r"t: expected a vector of shape \(3,\)"):
        fr.translation([1, 2])
    with pytest.raises(ValueError, match="t: expected a vector with finite values"):
        fr.translation([1, math.inf, 2])
