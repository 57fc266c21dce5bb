"""The rotation axis: a point u and a unit direction c."""

from __future__ import annotations

from typing import Any

import numpy as np

from freerot._validation import FloatArray, check_direction, check_point, describe


class Axis:
    """A line in space through ``point`` along ``direction``, as a frozen value.

    Parameters
    ----------
    point : array-like, shape (3,)
        u, any point on the axis.
    direction : array-like, shape (3,)
        c, any nonzero vector along the axis; it is stored scaled to unit
        length, and its sign sets the positive sense of rotation (right-hand
        rule: the thumb along c).

    Attributes
    ----------
    point : ndarray, shape (3,)
        u, read-only.
    direction : ndarray, shape (3,)
        The unit vector c, read-only.

    Examples
    --------
    >>> import freerot as fr
    >>> fr.Axis((1, 2, 3), (0, 0, 2)).direction
    array([0., 0., 1.])
    """

    __slots__ = ("_direction", "_point")
    _point: FloatArray
    _direction: FloatArray

    def __init__(self, point: Any, direction: Any) -> None:
        point_array = np.array(check_point(point, "point"))
        direction_array = check_direction(direction, "direction")
        point_array.flags.writeable = False
        direction_array.flags.writeable = False
        object.__setattr__(self, "_point", point_array)
        object.__setattr__(self, "_direction", direction_array)

    @classmethod
    def through(cls, p: Any, q: Any) -> Axis:
        """The axis through ``p``, pointing from ``p`` towards ``q``.

        Parameters
        ----------
        p, q : array-like, shape (3,)
            Two different points.

        Returns
        -------
        axis : Axis
            With ``point`` p and ``direction`` (q − p)/|q − p|.
        """
        start = check_point(p, "p")
        end = check_point(q, "q")
        if np.array_equal(start, end):
            raise ValueError(
                f"q: expected a point different from p, got the same point {describe(end)}"
            )
        return cls(start, end - start)

    @property
    def point(self) -> FloatArray:
        """U, a point on the axis, shape (3,)."""
        return self._point

    @property
    def direction(self) -> FloatArray:
        """C, the unit direction of the axis, shape (3,)."""
        return self._direction

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("Axis is frozen; make a new one")

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Axis):
            return NotImplemented
        return bool(
            np.array_equal(self._point, other._point)
            and np.array_equal(self._direction, other._direction)
        )

    def __hash__(self) -> int:
        return hash((tuple(self._point.tolist()), tuple(self._direction.tolist())))

    def __repr__(self) -> str:
        point = ", ".join(f"{v:.6g}" for v in self._point.tolist())
        direction = ", ".join(f"{v:.6g}" for v in self._direction.tolist())
        return f"Axis(point=({point}), direction=({direction}))"

    def __reduce__(self) -> tuple[Any, ...]:
        return (Axis, (self._point.tolist(), self._direction.tolist()))
