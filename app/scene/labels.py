"""The scene's labels as screen text, placed after projection at every render. No Qt.

Each label belongs to a 3D point (an axis tip, an angle's arc). Before each
frame the points are projected to pixels and :func:`app.core.label_layout.place_labels`
finds each label the free box nearest its point, apart from the others, off
the lines and arcs drawn, off the caption and the handles the user grabs, and
inside the view. Where a place a little further is off the model, found from
sample points of its surface, the label takes that. A label that had to go
further than a short distance is joined to its point by a thin leader line
in its own colour.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np
import pyvista as pv
from numpy.typing import NDArray
from vtkmodules.vtkCommonCore import VTK_FONT_FILE, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkRenderingCore import vtkActor2D, vtkPolyDataMapper2D, vtkTextActor

from app.core.label_layout import Box, Occupancy, distance_to, needs_leader, place_labels

FloatArray = NDArray[np.float64]

#: Bold DejaVu Sans: it has θ, α, β and the primes that VTK's own fonts lack.
LABEL_FONT = str(Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSans-Bold.ttf")

#: Kept between labels, in lines: two words a few pixels apart read as one phrase
#: ("start fixed"), and letters as one word ("cZ").
GAP = 0.5
#: The side of the cells that mark where lines are drawn, in pixels.
LINE_CELL = 4.0


@dataclass
class _Label:
    actor: vtkTextActor
    base: FloatArray
    matrix: FloatArray
    priority: int
    leader: _Leader


class _Leader:
    """A thin line on the screen from a label's anchor to its box, hidden until needed."""

    def __init__(self, renderer: Any) -> None:
        self.points = vtkPoints()
        self.points.SetNumberOfPoints(2)
        lines = vtkCellArray()
        lines.InsertNextCell(2, [0, 1])
        data = vtkPolyData()
        data.SetPoints(self.points)
        data.SetLines(lines)
        mapper = vtkPolyDataMapper2D()
        mapper.SetInputData(data)
        self.actor = vtkActor2D()
        self.actor.SetMapper(mapper)
        self.actor.GetPositionCoordinate().SetCoordinateSystemToViewport()
        self.actor.SetVisibility(False)
        renderer.AddActor(self.actor)
        #: The line's ends in the renderer's pixels while shown, else None.
        self.ends: tuple[tuple[float, float], tuple[float, float]] | None = None

    def show(
        self, anchor: tuple[float, float], box: Box, colour: tuple[float, ...], width: float
    ) -> None:
        """Join ``anchor`` to the nearest point of ``box``, a few pixels short of each."""
        x, y = anchor
        end = np.array([min(max(x, box.x0), box.x1), min(max(y, box.y0), box.y1)])
        start = np.array([x, y], dtype=np.float64)
        length = float(np.linalg.norm(end - start))
        along = (end - start) / max(length, 1e-9)
        # Short of the point, which stays in sight, and of the letters.
        start, end = start + min(3.0, length / 3) * along, end - min(2.0, length / 3) * along
        self.points.SetPoint(0, float(start[0]), float(start[1]), 0.0)
        self.points.SetPoint(1, float(end[0]), float(end[1]), 0.0)
        self.points.Modified()
        prop = self.actor.GetProperty()
        prop.SetColor(*colour[:3])
        prop.SetLineWidth(width)
        prop.SetOpacity(0.85)
        self.actor.SetVisibility(True)
        self.ends = ((float(start[0]), float(start[1])), (float(end[0]), float(end[1])))

    def hide(self) -> None:
        """Draw no line."""
        self.actor.SetVisibility(False)
        self.ends = None


class ScreenLabels:
    """Labels at 3D points, laid out on the screen before each render.

    Parameters
    ----------
    plotter : pyvista.BasePlotter
    font_size : int
        In pixels at the renderer's DPI.
    """

    def __init__(self, plotter: pv.BasePlotter, font_size: int = 22) -> None:
        self.plotter = plotter
        self.font_size = font_size
        #: The font for labels in a CJK script (the caption's, when the language needs one).
        self.wide_font: str | None = None
        self._labels: dict[str, _Label] = {}
        self._boxes: dict[str, Box] = {}
        #: The places no label may cover (a caption), in the renderer's pixels, asked at layout.
        self.keep_clear: Callable[[], list[Box]] | None = None
        #: Points of the model's surface as shown (world, shape (N, 3)), asked at layout;
        #: labels keep off where they fall when there is room. None for no model.
        self.avoid: Callable[[], FloatArray | None] | None = None
        #: Where the model was on the screen at the last layout, or None.
        self.occupancy: Occupancy | None = None
        #: Spheres the user grabs (the axis handles), as (centre in the world, shape (3,),
        #: radius) pairs, asked at layout: labels keep off their footprint on the screen.
        self.grips: Callable[[], list[tuple[FloatArray, float]]] | None = None
        #: Points along the thin lines shown (world, shape (N, 3)), asked at layout: labels
        #: keep off the pixels they fall in where there is room. None for no lines.
        self.lines: Callable[[], FloatArray | None] | None = None
        #: Where those lines were on the screen at the last layout, or None.
        self.line_cells: Occupancy | None = None
        self._observer = plotter.renderer.AddObserver("StartEvent", self._on_render)

    def set(
        self, key: str, point: FloatArray, text: str, colour: str, priority: int = 5
    ) -> Any:  # a vtkTextActor, which the scene keeps among its actors by role
        """Add or move the label ``key`` at ``point`` (world, before its matrix), showing ``text``.

        Lower ``priority`` labels are placed first and so stay nearest their points.
        """
        label = self._labels.get(key)
        if label is None:
            actor = vtkTextActor()
            prop = actor.GetTextProperty()
            prop.SetFontFamily(VTK_FONT_FILE)
            prop.SetFontSize(self.font_size)
            prop.SetColor(pv.Color(colour).float_rgb)
            prop.SetJustificationToLeft()
            prop.SetVerticalJustificationToBottom()
            self.plotter.renderer.AddActor(actor)
            label = _Label(actor, np.zeros(3), np.eye(4), priority, _Leader(self.plotter.renderer))
            self._labels[key] = label
        # DejaVu has the Greek letters and primes but no Chinese: a word in a CJK
        # script is set in the font the interface's language chose.
        wide = any(ord(letter) >= 0x2E80 for letter in text)
        label.actor.GetTextProperty().SetFontFile(
            self.wide_font if wide and self.wide_font else LABEL_FONT
        )
        if label.actor.GetInput() != text:
            label.actor.SetInput(text)
        label.base = np.asarray(point, dtype=np.float64).copy()
        label.priority = priority
        return label.actor

    def actor(self, key: str) -> Any:
        """The text actor of one label."""
        return self._labels[key].actor

    def move(self, prefix: str, matrix: FloatArray) -> None:
        """Carry the labels whose keys start with ``prefix`` by the 4x4 ``matrix``."""
        for key, label in self._labels.items():
            if key.startswith(prefix):
                label.matrix = matrix

    def set_font_size(self, size: int) -> None:
        """One size for every label, as for a projector."""
        self.font_size = size
        for label in self._labels.values():
            label.actor.GetTextProperty().SetFontSize(size)

    def boxes(self) -> dict[str, Box]:
        """The screen box of each label shown at the last render, by key.

        A label whose point was well out of view is not drawn and has no box.
        """
        return dict(self._boxes)

    def anchor(self, key: str) -> FloatArray:
        """Where the label ``key``'s point is now, in the world."""
        label = self._labels[key]
        return label.matrix[:3, :3] @ label.base + label.matrix[:3, 3]

    def layout(self) -> None:
        """Place every visible label for the camera as it is now."""
        renderer = self.plotter.renderer
        width, height = (int(v) for v in renderer.GetSize())
        if width <= 0 or height <= 0:
            return
        for label in self._labels.values():
            label.leader.hide()
        visible = sorted(
            (item for item in self._labels.items() if item[1].actor.GetVisibility()),
            key=lambda item: item[1].priority,
        )
        shown, anchors, sizes, offsets = [], [], [], []
        origin_x, origin_y = renderer.GetOrigin()
        extent = [0.0] * 4
        points = self.project(np.array([self.anchor(key) for key, _ in visible]).reshape(-1, 3))
        for (key, label), (x, y) in zip(visible, points, strict=True):
            # A label's text may start left of or below its position (a veil's margin).
            label.actor.GetBoundingBox(renderer, extent)
            x0, x1, y0, y1 = extent
            # A label whose point is behind the camera or well out of view (a far u) would
            # stand at the edge beside nothing of its own: it is left out until it comes back.
            reach = 2 * (y1 - y0)
            away = not (-reach <= x <= width + reach and -reach <= y <= height + reach)
            label.actor.GetTextProperty().SetOpacity(0.0 if away else 1.0)
            if away:
                continue
            shown.append((key, label))
            anchors.append((float(x), float(y)))
            sizes.append((x1 - x0, y1 - y0))
            offsets.append((x0, y0))
        clear = [] if self.keep_clear is None else self.keep_clear()
        clear += self.grip_boxes()
        surface = None if self.avoid is None else self.avoid()
        self.occupancy = (
            None
            if surface is None or not len(surface)
            else Occupancy.from_points(self.project(surface), (width, height))
        )
        drawn = None if self.lines is None else self.lines()
        # Cells of a fixed size: thin lines are no surface whose spread sets the cells.
        self.line_cells = (
            None
            if drawn is None or not len(drawn)
            else Occupancy.from_points(self.project(drawn), (width, height), LINE_CELL, LINE_CELL)
        )
        line = max((h for _, h in sizes), default=0.0)
        boxes = place_labels(
            anchors,
            sizes,
            (width, height),
            gap=max(2.0, GAP * line),
            keep_clear=clear,
            avoid=self.occupancy,
            lines=self.line_cells,
        )
        self._boxes = {}
        for (key, label), box, (dx, dy), anchor in zip(shown, boxes, offsets, anchors, strict=True):
            label.actor.SetDisplayPosition(
                round(box.x0 - dx + origin_x), round(box.y0 - dy + origin_y)
            )
            self._boxes[key] = box
            # The anchor as the layout took it: moved inside the view.
            point = (min(max(anchor[0], 0.0), width), min(max(anchor[1], 0.0), height))
            if needs_leader(box, point):
                colour = label.actor.GetTextProperty().GetColor()
                label.leader.show(point, box, colour, max(1.0, self.font_size / 14))

    def leaders(self) -> dict[str, tuple[tuple[float, float], tuple[float, float]]]:
        """The leader lines drawn at the last render, by label key: their ends in pixels.

        A label is joined to its point by a leader when the layout had to put it
        further than :data:`app.core.label_layout.LEADER_AT` of its height away.
        """
        return {
            key: label.leader.ends
            for key, label in self._labels.items()
            if label.leader.ends is not None
        }

    def distances(self) -> dict[str, float]:
        """How far each label's box drawn at the last render is from its point, in pixels."""
        points = self.project(np.array([self.anchor(key) for key in self._boxes]).reshape(-1, 3))
        return {
            key: distance_to(box, (float(x), float(y)))
            for (key, box), (x, y) in zip(self._boxes.items(), points, strict=True)
        }

    def grip_boxes(self) -> list[Box]:
        """The squares about the grips' footprints on the screen, in the renderer's pixels."""
        if self.grips is None:
            return []
        grips = self.grips()
        if not grips:
            return []
        camera = self.plotter.renderer.GetActiveCamera()
        up = np.asarray(camera.GetViewUp(), dtype=np.float64)
        centres = np.array([centre for centre, _ in grips], dtype=np.float64).reshape(-1, 3)
        radii = np.array([radius for _, radius in grips], dtype=np.float64)
        # A sphere's outline on the screen is about as wide as a radius across the view.
        middle = self.project(centres)
        rim = self.project(centres + radii[:, None] * up)
        reach = np.linalg.norm(rim - middle, axis=1)
        return [
            Box(x - r, y - r, x + r, y + r)
            for (x, y), r in zip(middle, reach, strict=True)
            if np.isfinite([x, y, r]).all()
        ]

    def project(self, points: FloatArray) -> FloatArray:
        """World points as the renderer's pixels from its bottom left, shape (N, 2).

        Points behind the camera come out as NaN.
        """
        renderer = self.plotter.renderer
        width, height = (int(v) for v in renderer.GetSize())
        matrix = renderer.GetActiveCamera().GetCompositeProjectionTransformMatrix(
            renderer.GetTiledAspectRatio(), -1.0, 1.0
        )
        composite = np.array([[matrix.GetElement(i, j) for j in range(4)] for i in range(4)])
        points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        clip = points @ composite[:3, :3].T + composite[:3, 3]
        w = points @ composite[3, :3] + composite[3, 3]
        with np.errstate(divide="ignore", invalid="ignore"):
            x = (clip[:, 0] / w + 1.0) * width / 2
            y = (clip[:, 1] / w + 1.0) * height / 2
        behind = w <= 0
        x[behind] = np.nan
        y[behind] = np.nan
        return np.column_stack((x, y))

    def _on_render(self, *_: object) -> None:
        self.layout()
