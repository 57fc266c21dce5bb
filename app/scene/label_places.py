"""Where the scene's labels were put, and the leader lines that join them to their points. No Qt.

:class:`app.scene.labels.ScreenLabels` keeps a :class:`Placed` for each label
it laid out, so that a new angle, which moves a few points and nothing else,
carries those labels by as much as their points moved on the screen instead
of laying every label out again.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkRenderingCore import vtkActor2D, vtkPolyDataMapper2D

from app.core.label_layout import Box

FloatArray = NDArray[np.float64]


@dataclass
class Placed:
    """Where the last layout put a label, and what it was given.

    Attributes
    ----------
    anchor : ndarray, shape (3,)
        The label's point in the world.
    screen : (x, y)
        That point on the screen as projected, not moved into the view.
    text : str
    size : (width, height)
        The text's size in pixels.
    offset : (x, y)
        Where the text starts relative to the actor's position (a veil's margin).
    box : Box or None
        None for a label left out, its point well out of view.
    """

    anchor: FloatArray
    screen: tuple[float, float]
    text: str
    size: tuple[float, float]
    offset: tuple[float, float]
    box: Box | None


class Leader:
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


def show_words(actor: Any, veil: float, shown: bool) -> None:
    """Draw a text actor's words and the veil of opacity ``veil`` behind them, or neither.

    A label out of view is left out by making its words clear: its veil must go with them,
    or an empty box would stand at the view's edge.
    """
    prop = actor.GetTextProperty()
    prop.SetOpacity(1.0 if shown else 0.0)
    prop.SetBackgroundOpacity(veil if shown else 0.0)


def away(point: FloatArray | tuple[float, float], line: float, width: int, height: int) -> bool:
    """Whether a label's ``point`` on the screen is behind the camera or well out of view.

    ``line`` is the label's height: a label whose point is within two of them of the
    view is still drawn, at the edge.
    """
    x, y = point
    reach = 2 * line
    return not (-reach <= x <= width + reach and -reach <= y <= height + reach)
