"""Picking points on the model's surface with the mouse: u, the orbit point, p, or two points."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QEvent, QObject, QPointF, Qt
from PySide6.QtGui import QMouseEvent
from PySide6.QtWidgets import QWidget

# One VTK class, from a module pyvista has loaded already: `import vtk` would load
# every VTK module, a quarter of a second at start.
from vtkmodules.vtkRenderingCore import vtkCellPicker

from app.core.placement import model_matrix
from app.scene.scene import Scene

MODES = {
    "point": QT_TRANSLATE_NOOP(
        "SurfacePicker", "Click on the model to put the axis point u there (Esc cancels)."
    ),
    "orbit": QT_TRANSLATE_NOOP(
        "SurfacePicker",
        "Click on the model to choose the point whose orbit is drawn (Esc cancels).",
    ),
    "probe": QT_TRANSLATE_NOOP(
        "SurfacePicker",
        "Click on the model to choose the point p that §1 and §4 follow (Esc cancels).",
    ),
    "two": QT_TRANSLATE_NOOP(
        "SurfacePicker", "Click on the model at the first point of the axis (Esc cancels)."
    ),
}
SECOND_PROMPT = QT_TRANSLATE_NOOP(
    "SurfacePicker",
    "Click on the model at the second point; the axis goes from the first towards it.",
)


def display_point(widget: QWidget, position: QPointF) -> tuple[float, float]:
    """A position in the widget's logical pixels as VTK's display coordinates.

    VTK counts device pixels from the bottom left; on a high-DPI screen one
    logical pixel is ``devicePixelRatioF()`` of them, so the widget's own
    ratio is used, not the screen's.
    """
    ratio = widget.devicePixelRatioF()
    return position.x() * ratio, (widget.height() - position.y()) * ratio


class SurfacePicker:
    """Picks on the model actor only, in a mode, and reports model coordinates.

    Parameters
    ----------
    scene : Scene
    on_pick : callable
        ``on_pick(mode, points)``: one point in the model's own coordinates
        (undoing what the scene shows it turned by), or two for ``"two"``.
    on_prompt : callable
        ``on_prompt(text)`` with what to do next; "" when no mode is on.
    """

    def __init__(
        self,
        scene: Scene,
        widget: QWidget,
        on_pick: Callable[[str, list[tuple[float, float, float]]], None],
        on_prompt: Callable[[str], None],
    ) -> None:
        self.scene = scene
        self.widget = widget
        self.on_pick = on_pick
        self.on_prompt = on_prompt
        self.mode = ""
        self._first: tuple[float, float, float] | None = None
        self._picker = vtkCellPicker()
        self._picker.SetTolerance(0.0005)
        self._picker.PickFromListOn()
        # Clicks are taken from Qt, not from VTK: VTK's Qt interactor scales by the
        # ratio of the screen under the cursor, which is wrong on mixed-DPI desks.
        self._filter = _ClickFilter(self)
        widget.installEventFilter(self._filter)

    def start(self, mode: str) -> None:
        """Wait for clicks in ``mode``: ``"point"``, ``"orbit"``, ``"probe"`` or ``"two"``."""
        if mode not in MODES:
            raise ValueError(f"mode: expected one of {sorted(MODES)}, got {mode!r}")
        self.mode = mode
        self._first = None
        self.on_prompt(QCoreApplication.translate("SurfacePicker", str(MODES[mode])))

    def cancel(self) -> None:
        """Leave the picking mode."""
        self.mode = ""
        self._first = None
        self.on_prompt("")

    def pick_at(self, x: float, y: float) -> np.ndarray | None:
        """The world point of the model under display position (x, y), or None."""
        model = self.scene.actors.get("model")
        if model is None:
            return None
        self._picker.InitializePickList()
        self._picker.AddPickList(model)
        if not self._picker.Pick(x, y, 0.0, self.scene.plotter.renderer):
            return None
        return np.array(self._picker.GetPickPosition(), dtype=np.float64)

    def click(self, x: float, y: float) -> bool:
        """Handle a click at display position (x, y); whether it landed on the model."""
        world = self.pick_at(x, y)
        if world is None:
            return False
        self.scene.mark(world)
        lesson = self.scene.lesson
        # The lesson's own matrix, not one read back from the actor.
        matrix = np.eye(4) if lesson is None else model_matrix(lesson)
        rest = np.linalg.solve(matrix, np.append(world, 1.0))[:3]
        point = (float(rest[0]), float(rest[1]), float(rest[2]))
        if self.mode == "two" and self._first is None:
            self._first = point
            self.on_prompt(QCoreApplication.translate("SurfacePicker", str(SECOND_PROMPT)))
            return True
        mode, points = self.mode, [point] if self._first is None else [self._first, point]
        self.mode, self._first = "", None
        self.on_prompt("")
        self.on_pick(mode, points)
        return True


class _ClickFilter(QObject):
    """Takes a left click on the scene while a picking mode is on, before the camera sees it."""

    def __init__(self, picker: SurfacePicker) -> None:
        super().__init__(picker.widget)
        self.picker = picker

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        """Pick at a left click in picking mode; let everything else through."""
        if (
            self.picker.mode
            and event.type() == QEvent.Type.MouseButtonPress
            and isinstance(event, QMouseEvent)
            and event.button() == Qt.MouseButton.LeftButton
        ):
            self.picker.click(*display_point(self.picker.widget, event.position()))
            return True
        return False
