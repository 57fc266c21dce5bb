"""The point p that the §1 and §4 panels follow: the lesson's own p, or its orbit point.

When the lesson names no orbit point, the orbit point is the model's vertex
farthest from the axis, as the scene draws it; it is found once per model and axis.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pyvista as pv
from numpy.typing import NDArray

from app.core.lesson import Lesson
from app.core.placement import Vertices, placement

FloatArray = NDArray[np.float64]


class ProbePoint:
    """The point p of a lesson, and its orbit point as the scene finds it.

    Parameters
    ----------
    mesh_for : callable
        The mesh the scene shows for a model's name.
    """

    def __init__(self, mesh_for: Callable[[str], pv.PolyData]) -> None:
        self._mesh_for = mesh_for
        self._key: tuple[object, ...] | None = None
        self._point = np.zeros(3)
        self._vertices: tuple[pv.PolyData, Vertices] | None = None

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
            mesh = self._mesh_for(lesson.model)
            if self._vertices is None or self._vertices[0] is not mesh:
                self._vertices = (mesh, Vertices(mesh.points))
            self._point = placement(self._vertices[1], lesson).orbit_point
            self._key = key
        return self._point.copy()
