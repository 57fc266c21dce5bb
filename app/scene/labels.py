"""The scene's labels as screen text, placed after projection at every render. No Qt.

Each label belongs to a 3D point (an axis tip, an angle's arc). Before each
frame the points are projected to pixels and :func:`app.core.label_layout.place_labels`
finds each label the free box nearest its point, apart from the others, off
the lines and arcs drawn, off the caption and the handles the user grabs, and
inside the view. Where a place a little further is off the model, found from
sample points of its surface, the label takes that. A label that had to go
further than a short distance is joined to its point by a thin leader line
in its own colour.

A layout is kept while the camera, the view's size and the labels shown stay
the same: when only the points move (a new angle carries the triad's letters
and the θ arc's value), each label that moved is carried by as much on the
screen as its point, without a new search, and a label whose text changed
keeps its corner. Anything else, or :meth:`ScreenLabels.invalidate`, lays every
label out afresh at the next render.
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
from vtkmodules.vtkCommonCore import VTK_FONT_FILE
from vtkmodules.vtkRenderingCore import vtkTextActor

from app.core.label_layout import Box, Occupancy, distance_to, needs_leader, place_labels
from app.scene.label_places import Leader, Placed, away, show_words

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
    leader: Leader
    #: The opacity of the veil behind the words (0 for none), restored when back in view.
    veil: float = 0.0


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
        #: What the last layout placed, by key, and what it was laid out for (None: lay out anew).
        self._placed: dict[str, Placed] = {}
        self._laid_for: tuple[object, ...] | None = None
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
            label = _Label(actor, np.zeros(3), np.eye(4), priority, Leader(self.plotter.renderer))
            self._labels[key] = label
        # DejaVu has the Greek letters and primes but no Chinese: a word in a CJK
        # script is set in the font the interface's language chose.
        wide = any(ord(letter) >= 0x2E80 for letter in text)
        font = self.wide_font if wide and self.wide_font else LABEL_FONT
        if label.actor.GetTextProperty().GetFontFile() != font:
            label.actor.GetTextProperty().SetFontFile(font)
            self.invalidate()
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
        self.invalidate()

    def veil(self, key: str, colour: tuple[float, float, float], opacity: float) -> None:
        """A veil of ``colour`` behind the label ``key``'s words, drawn only while they are."""
        label = self._labels[key]
        label.veil = opacity
        prop = label.actor.GetTextProperty()
        prop.SetBackgroundColor(colour)
        prop.SetBackgroundOpacity(opacity if prop.GetOpacity() > 0 else 0.0)

    def invalidate(self) -> None:
        """Lay every label out afresh at the next render, as after a new lesson or view."""
        self._laid_for = None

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
        """Place every visible label for the camera as it is now, or carry the last layout."""
        renderer = self.plotter.renderer
        width, height = (int(v) for v in renderer.GetSize())
        if width <= 0 or height <= 0:
            return
        clear = [] if self.keep_clear is None else list(self.keep_clear())
        clear += self.grip_boxes()
        laid_for = self._view_of(width, height, clear)
        if laid_for == self._laid_for and self._follow(width, height):
            return
        self._place_all(width, height, clear)
        self._laid_for = laid_for

    def _view_of(self, width: int, height: int, clear: list[Box]) -> tuple[object, ...]:
        """What a layout depends on besides the labels' points and texts."""
        renderer = self.plotter.renderer
        # The rows that give x, y and w: the clipping range, which changes with every
        # frame's reset, moves no label.
        matrix = renderer.GetActiveCamera().GetCompositeProjectionTransformMatrix(
            renderer.GetTiledAspectRatio(), -1.0, 1.0
        )
        rows = tuple(matrix.GetElement(i, j) for i in (0, 1, 3) for j in range(4))
        shown = tuple(key for key, label in self._labels.items() if label.actor.GetVisibility())
        asked = (self.keep_clear, self.avoid, self.lines, self.grips)
        return (width, height, renderer.GetOrigin(), rows, shown, tuple(clear), asked)

    def _place_all(self, width: int, height: int, clear: list[Box]) -> None:
        """Lay every visible label out afresh, and keep where each went."""
        renderer = self.plotter.renderer
        for label in self._labels.values():
            label.leader.hide()
        visible = sorted(
            (item for item in self._labels.items() if item[1].actor.GetVisibility()),
            key=lambda item: item[1].priority,
        )
        shown, anchors, sizes, offsets = [], [], [], []
        extent = [0.0] * 4
        worlds = np.array([self.anchor(key) for key, _ in visible]).reshape(-1, 3)
        self._placed = {}
        for (key, label), world, (x, y) in zip(visible, worlds, self.project(worlds), strict=True):
            # A label's text may start left of or below its position (a veil's margin).
            label.actor.GetBoundingBox(renderer, extent)
            x0, x1, y0, y1 = extent
            size = (x1 - x0, y1 - y0)
            self._placed[key] = Placed(
                world, (float(x), float(y)), label.actor.GetInput(), size, (x0, y0), None
            )
            # A label whose point is behind the camera or well out of view (a far u) would
            # stand at the edge beside nothing of its own: it is left out until it comes back.
            out = away((x, y), size[1], width, height)
            show_words(label.actor, label.veil, not out)
            if out:
                continue
            shown.append((key, label))
            anchors.append((float(x), float(y)))
            sizes.append(size)
            offsets.append((x0, y0))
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
        for (key, label), box, anchor in zip(shown, boxes, anchors, strict=True):
            self._put(key, label, box, anchor, width, height)

    def _put(
        self,
        key: str,
        label: _Label,
        box: Box,
        anchor: tuple[float, float],
        width: int,
        height: int,
    ) -> None:
        """Draw the label ``key`` in ``box``, led to ``anchor`` if it is far from it."""
        dx, dy = self._placed[key].offset
        origin_x, origin_y = self.plotter.renderer.GetOrigin()
        label.actor.SetDisplayPosition(round(box.x0 - dx + origin_x), round(box.y0 - dy + origin_y))
        self._boxes[key] = self._placed[key].box = box
        # The anchor as the layout took it: moved inside the view.
        point = (min(max(anchor[0], 0.0), width), min(max(anchor[1], 0.0), height))
        if needs_leader(box, point):
            colour = label.actor.GetTextProperty().GetColor()
            label.leader.show(point, box, colour, max(1.0, self.font_size / 14))
        else:
            label.leader.hide()

    def _follow(self, width: int, height: int) -> bool:
        """Carry the labels whose points moved, as far as they moved on the screen.

        A label whose text changed keeps its box's corner and takes its new size.
        Returns False, and moves nothing, where a new layout is needed: a label's
        size changed without its text (a new font is measured at the render after
        it is set), or a label went out of view or came back.
        """
        renderer = self.plotter.renderer
        extent = [0.0] * 4
        moved: list[tuple[str, _Label, FloatArray, tuple[float, float]]] = []
        for key, label in self._labels.items():
            if not label.actor.GetVisibility():
                continue
            placed = self._placed[key]
            label.actor.GetBoundingBox(renderer, extent)
            size = (extent[1] - extent[0], extent[3] - extent[2])
            text = label.actor.GetInput()
            if text == placed.text and size != placed.size:
                return False
            world = self.anchor(key)
            if text != placed.text or not np.array_equal(world, placed.anchor):
                placed.text, placed.size, placed.offset = text, size, (extent[0], extent[2])
                moved.append((key, label, world, size))
        if not moved:
            return True
        points = self.project(np.array([world for _, _, world, _ in moved]))
        for (key, _, _, size), point in zip(moved, points, strict=True):
            if (self._placed[key].box is None) != away(point, size[1], width, height):
                return False
        for (key, label, world, size), (x, y) in zip(moved, points, strict=True):
            placed = self._placed[key]
            if placed.box is None:
                placed.anchor, placed.screen = world, (float(x), float(y))
                continue
            x0 = placed.box.x0 + float(x) - placed.screen[0]
            y0 = placed.box.y0 + float(y) - placed.screen[1]
            # Kept inside the view, as a layout keeps it.
            x0 = min(max(x0, 0.0), max(width - size[0], 0.0))
            y0 = min(max(y0, 0.0), max(height - size[1], 0.0))
            placed.anchor, placed.screen = world, (float(x), float(y))
            box = Box(x0, y0, x0 + size[0], y0 + size[1])
            self._put(key, label, box, (float(x), float(y)), width, height)
        return True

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
