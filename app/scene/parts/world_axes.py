"""The world's X, Y and Z axes through the origin, with their letters. No Qt.

A line through the camera has one end behind it. OpenGL's wide lines are
widened on the screen before they are clipped, and an end behind the camera
(w < 0) projects to the wrong side, so the line was drawn as a band across the
view. Before each render the part of each axis behind the camera is cut off,
so that every end sent to OpenGL stands in front of it.
"""

from __future__ import annotations

import numpy as np
import pyvista as pv
from numpy.typing import NDArray

from app.core.palette import Palette
from app.scene.parts.base import Part, Stage

FloatArray = NDArray[np.float64]

#: The axes' widths in pixels, usually and on a projector.
LINE_WIDTH = 2.0
PRESENTATION_LINE_WIDTH = 5.0
#: The least depth in front of the camera of an end of a line, as a share of the distance
#: from the camera to its focal point: nearer ends are moved along the line to it.
NEAREST = 1e-4


def in_front(
    start: FloatArray, end: FloatArray, eye: FloatArray, forward: FloatArray, near: float
) -> FloatArray:
    """The segment from ``start`` to ``end`` cut to depth ``near`` or more in front of ``eye``.

    ``forward`` is the camera's unit direction of view. Returns the ends, shape (2, 3): the
    segment itself when it lies in front, the part in front when it crosses the plane at
    depth ``near``, and the segment unchanged when it lies wholly behind (OpenGL draws
    nothing of a line with both ends behind the camera).
    """
    ends = np.array([start, end], dtype=np.float64)
    depth = (ends - eye) @ forward
    if np.all(depth >= near) or np.all(depth < near):
        return ends
    behind = int(np.argmin(depth))
    share = (near - depth[behind]) / (depth[1 - behind] - depth[behind])
    ends[behind] = ends[behind] + share * (ends[1 - behind] - ends[behind])
    return ends


class WorldAxesPart(Part):
    """X, Y and Z as thin lines 1.25 times as long as the model reaches from O."""

    roles = (
        *(f"world_{name}" for name in "xyz"),
        *(f"label_world_{index}" for index in range(3)),
    )

    def __init__(self, stage: Stage) -> None:
        super().__init__(stage)
        self.line_width = LINE_WIDTH
        #: Each axis's ends in full, and its mesh, whose ends the view may cut.
        self._ends: dict[str, FloatArray] = {}
        self._meshes: dict[str, pv.PolyData] = {}
        #: The camera the lines were last cut for: a redraw from the same camera cuts nothing.
        self._cut_for: tuple[object, ...] | None = None
        # Before the labels' layout (priority 0), which reads where the lines are drawn.
        stage.plotter.renderer.AddObserver("StartEvent", self._cut_to_view, 1.0)

    def build(self, reach: float, palette: Palette) -> None:
        """Make the three lines from −``reach`` to ``reach`` along each axis."""
        self._cut_for = None
        tips = []
        for index, name in enumerate("xyz"):
            direction = np.zeros(3)
            direction[index] = 1.0
            tips.append(reach * direction)
            line = pv.Line(-reach * direction, reach * direction)
            self._ends[f"world_{name}"] = np.array([-reach * direction, reach * direction])
            self._meshes[f"world_{name}"] = line
            self.add(
                f"world_{name}",
                line,
                palette.world[index],
                line_width=self.line_width,
                opacity=0.7,
            )
        self.set_labels("world", np.array(tips), ["X", "Y", "Z"], palette.world)

    def _cut_to_view(self, *_: object) -> None:
        """Cut each axis to the part in front of the camera, as the view is about to be drawn."""
        camera = self.stage.plotter.renderer.GetActiveCamera()
        eye = np.array(camera.GetPosition(), dtype=np.float64)
        forward = np.array(camera.GetDirectionOfProjection(), dtype=np.float64)
        near = max(camera.GetClippingRange()[0], NEAREST * camera.GetDistance())
        seen_from = (*eye, *forward, near, camera.GetParallelProjection())
        if seen_from == self._cut_for:
            return
        self._cut_for = seen_from
        for role, (start, end) in self._ends.items():
            # In parallel projection nothing stands behind the camera: w is always 1.
            ends = (
                np.array([start, end])
                if camera.GetParallelProjection()
                else in_front(start, end, eye, forward, near)
            )
            points = np.asarray(self._meshes[role].points)
            shown = ends.astype(points.dtype)
            if not np.array_equal(points, shown):
                points[:] = shown
                self._meshes[role].GetPoints().Modified()
                self._meshes[role].Modified()

    def set_presentation(self, on: bool) -> None:
        """Thick lines for a projector, or the usual ones."""
        self.line_width = PRESENTATION_LINE_WIDTH if on else LINE_WIDTH
        for name in "xyz":
            actor = self.stage.actors.get(f"world_{name}")
            if actor is not None:
                actor.GetProperty().SetLineWidth(self.line_width)

    def colours(self, palette: Palette) -> dict[str, str]:
        """X, Y and Z in the world's colours."""
        return {f"world_{name}": palette.world[index] for index, name in enumerate("xyz")}
