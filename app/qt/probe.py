"""The point p that the §1 and §4 panels follow: the lesson's own p, or its orbit point.

When the lesson names no orbit point, the orbit point is the model's vertex
farthest from the axis, as the scene draws it; it is found once per model and axis.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from app.core.lesson import Lesson
from app.core.placement import Vertices, placement

FloatArray = NDArray[np.float64]


class ProbePoint:
    """The point p of a lesson, and its orbit point as the scene finds it.

    Parameters
    ----------
    vertices_for : callable
        The :class:`Vertices` of the mesh the scene shows for a model's name, the
        scene's own, or None for a mesh without any.
    """

    def __init__(self, vertices_for: Callable[[str], Vertices | None]) -> None:
        self._vertices_for = vertices_for
        self._key: tuple[object, ...] | None = None
        self._point = np.zeros(3)

    def __call__(self, lesson: Lesson) -> FloatArray:
        """The point p for ``lesson``, shape (3,): its own, or else its orbit point."""
        if lesson.probe_point is not None:
            return np.array(lesson.probe_point, dtype=np.float64)
        return self.orbit(lesson)

    def orbit(self, lesson: Lesson) -> FloatArray:
        """The orbit point for ``lesson``, shape (3,)."""
        if lesson.orbit_point is not None:
            return np.array(lesson.orbit_point, dtype=np.float64)
        key = (lesson.model, lesson.point, lesson.direction)
        if key != self._key:
            vertices = self._vertices_for(lesson.model)
            if vertices is None:
                raise ValueError(f"model {lesson.model!r}: expected vertices, got none")
            self._point = placement(vertices, lesson).orbit_point
            self._key = key
        result: FloatArray = self._point.copy()
        return result
