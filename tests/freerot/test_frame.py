import numpy as np
import pytest

import freerot as fr

EPS = np.finfo(float).eps


def test_axis_along_z_gives_the_identity_frame():
    np.testing.assert_array_equal(fr.frame_from_axis((0, 0, 1)), np.eye(3))


def test_axis_along_x_gives_a_cyclic_frame():
    np.testing.assert_array_equal(fr.frame_from_axis((1, 0, 0)), [[0, 0, 1], [1, 0, 0], [0, 1, 0]])


@pytest.mark.parametrize(
    "direction",
    [(1, 2, 3), (0, 1, 1), (-1, 0, 0), (0, 0, -1), (1e-300, 1e-300, 0), (1e300, 0, -1e300)],
)
def test_frame_is_orthonormal_right_handed_with_c_last(direction):
    frame = fr.frame_from_axis(direction)
    np.testing.assert_allclose(frame.T @ frame, np.eye(3), atol=4 * EPS)
    assert np.linalg.det(frame) == pytest.approx(1.0, abs=4 * EPS)
    scaled = np.array(direction) / np.max(np.abs(direction))
    np.testing.assert_allclose(frame[:, 2], scaled / np.linalg.norm(scaled), atol=2 * EPS)


def test_given_helper_sets_the_first_column():
    frame = fr.frame_from_axis((0, 0, 1), helper=(1, 1, 5))
    np.testing.assert_allclose(frame[:, 0], np.array([1, 1, 0]) / np.sqrt(2), atol=EPS)


def test_nearly_parallel_helper_still_gives_an_orthonormal_frame():
    frame = fr.frame_from_axis((0, 0, 1), helper=(1e-7, 0, 1))
    np.testing.assert_allclose(frame.T @ frame, np.eye(3), atol=4 * EPS)


def test_parallel_helper_is_refused():
    with pytest.raises(ValueError, match="helper: expected a vector not parallel to the direction"):
        fr.frame_from_axis((0, 0, 1), helper=(0, 0, -3))
    with pytest.raises(ValueError, match="helper: expected a nonzero vector"):
        fr.frame_from_axis((0, 0, 1), helper=(0, 0, 0))


def test_construction_records_the_gram_schmidt_steps():
    construction = fr.frame_construction((1, 1, 0))
    assert construction.helper.tolist() == [0.0, 0.0, 1.0]
    assert "Z was chosen" in construction.helper_reason
    assert construction.dot == 0.0
    np.testing.assert_array_equal(construction.projection, [0, 0, 1])
    np.testing.assert_allclose(construction.b, np.cross(construction.c, construction.a))


def test_to_and_from_frame_are_equations_1_and_2():
    frame = fr.frame_from_axis((1, 2, 3))
    u = np.array([4.0, -1.0, 2.0])
    p = np.array([[1.0, 2.0, 3.0], [0.0, 0.0, 0.0]])
    x = fr.to_frame(frame, u, p)
    np.testing.assert_allclose(x, (p - u) @ frame, atol=1e-15)
    np.testing.assert_allclose(fr.from_frame(frame, u, x), p, atol=1e-14)
    np.testing.assert_allclose(fr.to_frame(frame, u, p[0]), frame.T @ (p[0] - u), atol=1e-15)


def test_axis_point_is_the_frame_origin_and_c_its_z():
    frame = fr.frame_from_axis((0, 1, 1))
    u = np.array([1.0, 2.0, 3.0])
    np.testing.assert_allclose(fr.to_frame(frame, u, u + 2 * frame[:, 2]), [0, 0, 2], atol=1e-15)


def test_frame_functions_check_their_arguments():
    with pytest.raises(ValueError, match=r"u: expected a point of shape \(3,\)"):
        fr.to_frame(np.eye(3), np.zeros((2, 3)), np.zeros(3))
    with pytest.raises(ValueError, match="A: expected an orthonormal matrix"):
        fr.from_frame(np.ones((3, 3)), np.zeros(3), np.zeros(3))
    with pytest.raises(ValueError, match=r"x: expected shape \(3,\) or \(N, 3\)"):
        fr.from_frame(np.eye(3), np.zeros(3), np.zeros(4))
