"""What the pointer does on the scene: drag the axis by its handles, or pick points on the model."""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication, QObject, QTimer
from PySide6.QtWidgets import QStatusBar
from pyvistaqt import QtInteractor

from app.qt.i18n import tr_args
from app.qt.picking import SurfacePicker
from app.qt.state import RotationState
from app.scene.handles import AxisHandles
from app.scene.scene import Scene

#: How often a drag of a handle is applied at most: once a frame.
DRAG_INTERVAL_MS = 16


class SceneInput(QObject):
    """The axis handles and the picker on the scene, and what they change in the lesson.

    Parameters
    ----------
    state : RotationState
    scene : Scene
    view : QtInteractor
        The scene's widget, whose interactor says whether Shift is held.
    status_bar : QStatusBar
        Where a refusal and the picker's prompt are shown.

    Attributes
    ----------
    handles : AxisHandles
    picker : SurfacePicker
    """

    def __init__(
        self, state: RotationState, scene: Scene, view: QtInteractor, status_bar: QStatusBar
    ) -> None:
        super().__init__(view)
        self.state = state
        self.view = view
        self.status_bar = status_bar
        self.handles = AxisHandles(view, self._request_axis, self.shift_pressed)
        # The scene's own attribute, which it reads when it places its labels.
        scene.labels.grips = self.handles.footprint
        self.picker = SurfacePicker(scene, view, self._on_pick, self._on_prompt)
        # Drags come faster than frames: keep the last one and apply it once per frame.
        self.pending_axis: tuple[tuple[float, ...], tuple[float, ...]] | None = None
        self._axis_timer = QTimer(self)
        self._axis_timer.setSingleShot(True)
        self._axis_timer.setInterval(DRAG_INTERVAL_MS)
        self._axis_timer.timeout.connect(self.apply_pending_axis)

    def shift_pressed(self) -> bool:
        """Whether Shift is held on the scene, which snaps a handle's drag."""
        interactor = self.view.iren.interactor if self.view.iren is not None else None
        return bool(interactor is not None and interactor.GetShiftKey())

    def _request_axis(self, point: tuple[float, ...], direction: tuple[float, ...]) -> None:
        self.pending_axis = (point, direction)
        if not self._axis_timer.isActive():
            self._axis_timer.start()

    def apply_pending_axis(self) -> None:
        """Apply the last axis a handle asked for."""
        if self.pending_axis is None:
            return
        point, direction = self.pending_axis
        self.pending_axis = None
        try:
            self.state.set_axis(point, direction)
        except ValueError as error:
            self.status_bar.showMessage(str(error), 4000)

    def _on_pick(self, mode: str, points: list[tuple[float, float, float]]) -> None:
        try:
            if mode == "point":
                self.state.set_axis(points[0], self.state.lesson.direction)
            elif mode == "orbit":
                self.state.set_orbit_point(points[0])
            elif mode == "probe":
                self.state.set_probe_point(points[0])
            else:
                self.state.set_axis_through(points[0], points[1])
        except ValueError as error:
            refused = QCoreApplication.translate("MainWindow", "Not changed: %1")
            self.status_bar.showMessage(tr_args(refused, error), 6000)

    def _on_prompt(self, text: str) -> None:
        if text:
            self.status_bar.showMessage(text)
        else:
            self.status_bar.clearMessage()

    def show_handles(self, on: bool) -> None:
        """Show the axis handles, or hide them."""
        self.handles.set_enabled(on, self.state.lesson)
        self.view.render()
