import pickle

import numpy as np
import pytest

import freerot as fr


def test_direction_is_stored_as_a_unit_vector():
    axis = fr.Axis((1, 2, 3), (0, 0, 5))
    assert axis.direction.tolist() == [0.0, 0.0, 1.0]
    assert axis.point.tolist() == [1.0, 2.0, 3.0]


def test_axis_is_frozen_and_its_arrays_read_only():
    axis = fr.Axis((0, 0, 0), (1, 0, 0))
    with pytest.raises(AttributeError):
        axis.point = np.ones(3)  # type: ignore[misc]  # the assignment is the test
    with pytest.raises(ValueError, match="read-only"):
        axis.direction[0] = 2.0


def test_input_arrays_are_copied():
    point = np.array([1.0, 2.0, 3.0])
    axis = fr.Axis(point, (0, 0, 1))
    point[0] = 99.0
    assert axis.point[0] == 1.0


def test_equal_axes_are_equal_and_hash_alike():
    a, b = fr.Axis((1, 2, 3), (0, 0, 2)), fr.Axis([1.0, 2.0, 3.0], [0, 0, 1])
    assert a == b and hash(a) == hash(b)
    assert a != fr.Axis((1, 2, 3), (0, 0, -1))


def test_through_points_from_p_towards_q():
    axis = fr.Axis.through((1, 1, 1), (1, 1, 4))
    assert axis.point.tolist() == [1.0, 1.0, 1.0]
    assert axis.direction.tolist() == [0.0, 0.0, 1.0]


def test_through_the_same_point_twice_is_refused():
    with pytest.raises(ValueError, match="q: expected a point different from p"):
        fr.Axis.through((1, 2, 3), (1, 2, 3))


@pytest.mark.parametrize(
    ("point", "direction", "message"),
    [
        ((0, 0), (0, 0, 1), r"point: expected a vector of shape \(3,\)"),
        ((0, 0, np.nan), (0, 0, 1), "point: expected a vector with finite values"),
        ((0, 0, 0), (0, 0, 0), "direction: expected a nonzero vector"),
        ((0, 0, 0), (np.inf, 0, 0), "direction: expected a vector with finite values"),
    ],
)
def test_bad_axes_name_the_argument(point, direction, message):
    with pytest.raises(ValueError, match=message):
        fr.Axis(point, direction)


def test_repr_and_pickle():
    axis = fr.Axis((1, 2, 3), (0, 1, 0))
    assert repr(axis) == "Axis(point=(1, 2, 3), direction=(0, 1, 0))"
    assert pickle.loads(pickle.dumps(axis)) == axis
