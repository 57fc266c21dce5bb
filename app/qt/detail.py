"""Level of detail while moving: the lighter model during a play or a drag, the full one at rest.

A big mesh (a million triangles) takes most of a frame to draw on a software
renderer, so while anything moves the scene draws the model's lighter copy, and
once nothing has moved for :data:`SETTLE_MS` it draws the full model again.
Movement is any lesson change but a new model (an angle, a step, an axis being
dragged) and any camera interaction (a drag of the view, the mouse wheel). A
new model arrives light too: its first frame draws the lighter copy and the
full one follows once the window has shown it, so that opening a big model
does not wait for a frame of the full mesh. A model without a lighter copy is
always drawn whole, so this costs nothing then.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QObject, QTimer

from app.core.lesson import Lesson
from app.qt.state import RotationState
from app.scene.scene import Scene

#: How long nothing must move before the full model is drawn again.
SETTLE_MS = 150


class MotionDetail(QObject):
    """Switches ``scene`` to its lighter model while things move and back when they stop.

    Parameters
    ----------
    scene : Scene
        Its plotter is rendered when the full model comes back.
    state : RotationState
        Connect this before anything that renders on ``changed``, so that the
        frame of a change already draws the lighter model.
    parent : QObject, optional
    playing : callable, optional
        Whether an animation plays: while it does, the full model waits even if
        a frame takes longer than :data:`SETTLE_MS`, as a big mesh may on a slow
        renderer, so that a play never falls back to full frames.
    """

    def __init__(
        self,
        scene: Scene,
        state: RotationState,
        parent: QObject | None = None,
        playing: Callable[[], bool] = lambda: False,
    ) -> None:
        super().__init__(parent)
        self.scene = scene
        self._playing = playing
        self._model: str | None = state.lesson.model
        self._dragging = False
        self._settle = QTimer(self)
        self._settle.setSingleShot(True)
        self._settle.setInterval(SETTLE_MS)
        self._settle.timeout.connect(self.settle)
        state.changed.connect(self._on_lesson_change)
        interactor = getattr(scene.plotter, "iren", None)
        if interactor is not None:
            interactor.add_observer("StartInteractionEvent", self._on_drag_start)
            interactor.add_observer("EndInteractionEvent", self._on_drag_end)
            for event in ("MouseWheelForwardEvent", "MouseWheelBackwardEvent"):
                interactor.add_observer(event, lambda *_: self.moved())

    @property
    def settling(self) -> bool:
        """Whether the full model is due back once nothing moves for :data:`SETTLE_MS`."""
        return self._settle.isActive()

    def moved(self) -> None:
        """Something moved: draw the lighter model, and the full one when it settles."""
        if not self.scene.has_light_copy:
            return
        if not self.scene.moving:
            self.scene.set_moving(True)
        self._settle.start()

    def arrive(self) -> None:
        """A new model is about to be shown: draw its lighter copy first, the full one after."""
        self.scene.set_moving(True)
        self._settle.start()

    def settle(self) -> None:
        """Draw the full model now, unless the camera is still being dragged."""
        self._settle.stop()
        if self._dragging:
            return
        if self._playing():
            self._settle.start()
            return
        if self.scene.moving:
            self.scene.set_moving(False)
            if self.scene.has_light_copy:
                self.scene.plotter.render()

    def _on_lesson_change(self, lesson: Lesson) -> None:
        model, self._model = self._model, lesson.model
        if model == lesson.model:
            self.moved()
        else:
            self.arrive()

    def _on_drag_start(self, *_: Any) -> None:
        self._dragging = True
        self.moved()

    def _on_drag_end(self, *_: Any) -> None:
        self._dragging = False
        if self.scene.moving:
            self._settle.start()
