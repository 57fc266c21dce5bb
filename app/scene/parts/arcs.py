"""The arcs of θ, α and β, a faint sector under each, and their values. No Qt.

An angle change moves the arcs' points in place: the meshes stay, and only
their points are uploaded again. A new θ alone redraws θ's arc alone: α and β
depend on the axis and the step, and stay as drawn.
"""

from __future__ import annotations

import numpy as np
import pyvista as pv

import freerot as fr
from app.core.angles import ARC_POINTS, AngleMark, angle_marks, theta_mark, theta_step
from app.core.lesson import Lesson
from app.core.palette import Palette
from app.core.placement import Placement
from app.scene.parts.base import Part, Stage

#: The angles in the order of their labels' keys, ``angle_0`` … ``angle_2``.
ANGLES = ("theta", "alpha", "beta")


class ArcsPart(Part):
    """θ turns with the triad (it is measured about c); α and β stand in the world."""

    roles = (
        *(f"arc_{name}" for name in ANGLES),
        *(f"sector_{name}" for name in ANGLES),
        *(f"label_angle_{index}" for index in range(3)),
    )

    def __init__(self, stage: Stage) -> None:
        super().__init__(stage)
        #: Each arc's and sector's mesh, whose points an angle change moves.
        self._meshes: dict[str, pv.PolyData] = {}
        self._views: dict[str, np.ndarray] = {}
        #: What the arcs were last drawn for: the lesson, its placement, the step that turns by θ.
        self._drawn: tuple[Lesson, Placement, int] | None = None

    def _marks(self, lesson: Lesson, place: Placement) -> dict[str, AngleMark]:
        """The marks to draw anew: θ's alone when only the angle changed."""
        drawn = self._drawn
        if (
            drawn is not None
            and drawn[1] is place
            and lesson.replace(angle=drawn[0].angle) == drawn[0]
        ):
            # α and β depend on the axis and the step alone: a new θ leaves them drawn.
            self._drawn = (lesson, place, drawn[2])
            return {"theta": theta_mark(lesson, place, drawn[2])}
        decomposition = fr.decompose(lesson.axis, lesson.angle, lesson.method, degrees=True)
        self._drawn = (lesson, place, theta_step(decomposition))
        return angle_marks(lesson, place, decomposition)

    def update(self, lesson: Lesson, place: Placement, palette: Palette) -> None:
        """Draw the arcs for the lesson's angle and step."""
        actors = self.stage.actors
        labels = self.stage.labels
        for name, mark in self._marks(lesson, place).items():
            index = ANGLES.index(name)
            role, key = f"arc_{name}", f"angle_{index}"
            if not mark.visible and role in actors:
                # α and β are hidden but in their own steps: a play moves nothing of theirs.
                for hidden in (role, f"sector_{name}", f"label_{key}"):
                    actors[hidden].SetVisibility(False)
                continue
            # The arc's line, and a faint sector from the centre so that the angle reads
            # at a glance; both keep their meshes and only move their points.
            sector_points = np.vstack((mark.centre[None, :], mark.points))
            if role not in actors:
                self._build(name, mark.points, sector_points, palette.angles[name])
            else:
                for part, points in ((role, mark.points), (f"sector_{name}", sector_points)):
                    mesh = self._meshes[part]
                    # The points' array itself, kept: pyvista's wrapper costs more than the copy.
                    view = self._views.get(part)
                    if view is None:
                        view = self._views[part] = np.asarray(mesh.points)
                    view[:] = points
                    # The points' time as well as the mesh's, so that the mapper uploads them.
                    mesh.GetPoints().Modified()
                    mesh.Modified()
            for part in (role, f"sector_{name}"):
                actors[part].SetVisibility(mark.visible)
            label = labels.set(key, mark.label_point, mark.text, palette.angles[name], 0)
            actors[f"label_{key}"] = label
            group = "triad" if name == "theta" else None
            labels.move(key, np.eye(4) if group is None else self.stage.motion.array(group))
            label.SetVisibility(mark.visible)

    def _build(self, name: str, points: np.ndarray, sector_points: np.ndarray, colour: str) -> None:
        group = "triad" if name == "theta" else None
        arc = self._meshes[f"arc_{name}"] = pv.lines_from_points(points)
        self.add(f"arc_{name}", arc, colour, group, line_width=5.0)
        fan = np.array([(3, 0, i, i + 1) for i in range(1, ARC_POINTS)], dtype=np.int64).ravel()
        sector = self._meshes[f"sector_{name}"] = pv.PolyData(sector_points, faces=fan)
        self.add(f"sector_{name}", sector, colour, group, opacity=0.25, lighting=False)

    def colours(self, palette: Palette) -> dict[str, str]:
        """Each arc and its sector in its angle's colour."""
        roles = {}
        for name, colour in palette.angles.items():
            roles[f"arc_{name}"] = roles[f"sector_{name}"] = colour
        return roles
