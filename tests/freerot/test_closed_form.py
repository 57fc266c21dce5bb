import math

import numpy as np
import pytest

import freerot as fr
from freerot import _closed_form
from freerot._fast import numpy_only

EPS = np.finfo(float).eps


def test_about_z_is_rot_z():
    np.testing.assert_allclose(fr.matrix_from_axis_angle((0, 0, 1), 0.3), fr.rot_z(0.3), atol=1e-16)


def test_hand_worked_case_about_one_one_one():
    # A third of a turn about (1, 1, 1) permutes the axes: x -> y -> z -> x.
    matrix = fr.matrix_from_axis_angle((1, 1, 1), 120, degrees=True)
    np.testing.assert_allclose(matrix, [[0, 0, 1], [1, 0, 0], [0, 1, 0]], atol=4 * EPS)


def test_entries_are_those_of_formula_3_corrected():
    c = np.array([2.0, -3.0, 6.0]) / 7.0
    theta = 0.9
    C, S = math.cos(theta), math.sin(theta)
    c1, c2, c3 = c
    expected = [
        [(1 - C) * c1 * c1 + C, -S * c3 + (1 - C) * c1 * c2, S * c2 + (1 - C) * c1 * c3],
        [S * c3 + (1 - C) * c1 * c2, (1 - C) * c2 * c2 + C, -S * c1 + (1 - C) * c2 * c3],
        [-S * c2 + (1 - C) * c1 * c3, S * c1 + (1 - C) * c2 * c3, (1 - C) * c3 * c3 + C],
    ]
    np.testing.assert_allclose(fr.matrix_from_axis_angle(c * 5, theta), expected, atol=2 * EPS)


def test_paper_working_for_the_first_column():
    # §6 works r11, r21, r31 out from A·Rz·Aᵀ with c = (c1, c2, c3) the third column.
    c = np.array([1.0, 2.0, 2.0]) / 3.0
    theta = 0.6
    C, S = math.cos(theta), math.sin(theta)
    matrix = fr.matrix_from_axis_angle(c, theta)
    assert matrix[0, 0] == pytest.approx((1 - C) * c[0] ** 2 + C, abs=2 * EPS)
    assert matrix[1, 0] == pytest.approx(S * c[2] + (1 - C) * c[0] * c[1], abs=2 * EPS)
    assert matrix[2, 0] == pytest.approx(-S * c[1] + (1 - C) * c[0] * c[2], abs=2 * EPS)


def test_half_turn_is_exactly_symmetric():
    matrix = fr.matrix_from_axis_angle((1, 2, 3), 180, degrees=True)
    np.testing.assert_array_equal(matrix, matrix.T)


def test_zero_angle_is_the_identity():
    np.testing.assert_array_equal(fr.matrix_from_axis_angle((3, -1, 2), 0.0), np.eye(3))


def test_huge_angles_are_reduced():
    matrix = fr.matrix_from_axis_angle((1, 2, 3), 1e300)
    np.testing.assert_allclose(matrix.T @ matrix, np.eye(3), atol=16 * EPS)
    np.testing.assert_allclose(
        fr.matrix_from_axis_angle((1, 2, 3), 720 + 30, degrees=True),
        fr.matrix_from_axis_angle((1, 2, 3), 30, degrees=True),
        atol=0,
    )


@pytest.mark.parametrize(
    "direction",
    [(1, 2, 3), [1, 2, 3], np.array([1, 2, 3]), np.array([1.0, 2.0, 3.0]), (np.float32(1), 2.0, 3)],
)
def test_every_kind_of_vector_gives_the_same_matrix(direction):
    np.testing.assert_array_equal(
        fr.matrix_from_axis_angle(direction, 0.5), fr.matrix_from_axis_angle((1.0, 2.0, 3.0), 0.5)
    )


def test_batch_equals_the_single_calls():
    rng = np.random.default_rng(0)
    directions = rng.normal(size=(50, 3))
    angles = rng.uniform(-10, 10, size=50)
    angles[:4] = [math.pi, -math.pi, math.pi / 2, 0.0]
    batch = fr.matrix_from_axis_angle(directions, angles)
    assert batch.shape == (50, 3, 3)
    for k in range(50):
        np.testing.assert_allclose(
            batch[k], fr.matrix_from_axis_angle(directions[k], angles[k]), atol=4 * EPS
        )


def test_batch_accepts_lists_and_degrees():
    batch = fr.matrix_from_axis_angle([[0, 0, 1], [1, 0, 0]], [90, 180], degrees=True)
    np.testing.assert_array_equal(batch[0], fr.rot_z(90, degrees=True))
    np.testing.assert_array_equal(batch[1], fr.rot_x(180, degrees=True))


def test_batch_of_none():
    assert fr.matrix_from_axis_angle(np.zeros((0, 3)), np.zeros(0)).shape == (0, 3, 3)


def test_batch_errors_name_the_argument():
    with pytest.raises(ValueError, match=r"angle: expected shape \(2,\) to match the directions"):
        fr.matrix_from_axis_angle(np.ones((2, 3)), 0.5)
    with pytest.raises(
        ValueError, match="direction: expected nonzero vectors, got a zero vector in row 0"
    ):
        fr.matrix_from_axis_angle(np.zeros((2, 3)), np.ones(2))
    with pytest.raises(ValueError, match=r"direction: expected shape \(3,\) or \(N, 3\)"):
        fr.matrix_from_axis_angle(np.ones((2, 4)), np.ones(2))


def test_transform_about_axis_fixes_the_axis_point():
    axis = fr.Axis((1, 2, 3), (0, 1, 1))
    matrix = fr.transform_about_axis(axis, 30, degrees=True)
    np.testing.assert_allclose(matrix @ [1, 2, 3, 1], [1, 2, 3, 1], atol=1e-15)
    np.testing.assert_array_equal(matrix[3], [0, 0, 0, 1])


def test_transform_about_axis_wants_an_axis():
    with pytest.raises(ValueError, match=r"axis: expected a freerot.Axis"):
        fr.transform_about_axis(((0, 0, 0), (0, 0, 1)), 1.0)  # type: ignore[arg-type]  # the test


def test_paper_formula_differs_in_exactly_r23_and_r32():
    direction, theta = (1.0, 2.0, 3.0), 0.7
    printed = fr.paper_formula_as_printed(direction, theta)
    correct = fr.matrix_from_axis_angle(direction, theta)
    differs = printed != correct
    assert {tuple(index) for index in np.argwhere(differs)} == {(1, 2), (2, 1)}
    assert np.abs(printed.T @ printed - np.eye(3)).max() > 0.1
    c1, c2, c3 = np.array(direction) / np.linalg.norm(direction)
    assert printed[1, 2] == pytest.approx(-math.sin(theta) * c1 + (1 - math.cos(theta)) * c2 + c3)
    assert printed[2, 1] == pytest.approx(math.sin(theta) * c1 + (1 - math.cos(theta)) * c2 + c3)


def test_closed_form_terms_add_up_to_the_matrix():
    terms = fr.closed_form_terms((1, 2, 3), 0.8)
    np.testing.assert_allclose(
        terms.sum(axis=2), fr.matrix_from_axis_angle((1, 2, 3), 0.8), atol=4 * EPS
    )
    c = np.array([1, 2, 3]) / np.sqrt(14)
    assert terms[1, 2, 0] == pytest.approx((1 - math.cos(0.8)) * c[1] * c[2])
    assert terms[1, 2, 1] == pytest.approx(-math.sin(0.8) * c[0])


@pytest.mark.parametrize("count", [1, 7, _closed_form._FEW - 1, _closed_form._FEW])
def test_the_small_batch_loop_and_the_block_path_agree_within_4_eps(count, monkeypatch):
    # Up to _FEW rows are done by a loop over floats, more by numpy blocks: the same rows
    # must give the same matrices either way, at the threshold too.
    rng = np.random.default_rng(count)
    directions = rng.normal(size=(count + 40, 3)) * rng.choice([1e-3, 1.0, 1e3], (count + 40, 1))
    angles = rng.uniform(-math.pi, math.pi, count + 40)
    angles[: min(count, 4)] = (math.pi / 2, -math.pi, 0.0, math.pi)[: min(count, 4)]
    loops: list[int] = []
    few = _closed_form._few_matrices

    def counted_few(directions: np.ndarray, angles: np.ndarray) -> np.ndarray | None:
        loops.append(len(angles))
        return few(directions, angles)

    monkeypatch.setattr(_closed_form, "_few_matrices", counted_few)
    with numpy_only():
        small = fr.matrix_from_axis_angle(directions[:count], angles[:count])
        large = fr.matrix_from_axis_angle(
            directions[: _closed_form._FEW + 1], angles[: _closed_form._FEW + 1]
        )
        larger = fr.matrix_from_axis_angle(directions, angles)
    assert loops == [count]  # the loop made the small batch and neither of the others
    np.testing.assert_allclose(small, large[:count], rtol=0, atol=4 * EPS)
    np.testing.assert_allclose(small, larger[:count], rtol=0, atol=4 * EPS)
    np.testing.assert_array_equal(small[: min(count, 4)], large[: min(count, 4)])
