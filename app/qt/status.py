"""The window's status line: the axis, the angle, the model and the renderer, in one line."""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication, QObject
from PySide6.QtWidgets import QStatusBar

from app.core.lesson import Lesson
from app.qt.controls.labels import ElidedLabel
from app.qt.controls.numbers import number, vector
from app.qt.controls.updates import ShownUpdates
from app.qt.i18n import tr_args
from app.qt.model_library import ModelLibrary
from app.qt.state import RotationState


class StatusLine(QObject):
    """The lesson in one line at the foot of the window, cut to fit with its whole in a tip.

    Parameters
    ----------
    status_bar : QStatusBar
    state : RotationState
    library : ModelLibrary
        Which describes the model.

    Attributes
    ----------
    label : ElidedLabel
    updates : ShownUpdates
        Brings the line up to date with the lesson, once per shown change.
    """

    def __init__(self, status_bar: QStatusBar, state: RotationState, library: ModelLibrary) -> None:
        super().__init__(status_bar)
        self.state = state
        self.library = library
        self._renderer = "unknown"
        self.label = ElidedLabel()
        status_bar.addPermanentWidget(self.label, 1)
        self.updates = ShownUpdates(self.label, state, self._show)

    @property
    def renderer(self) -> str:
        """The OpenGL renderer's description, "unknown" until the first frame."""
        return self._renderer

    def set_renderer(self, description: str) -> None:
        """Name the OpenGL renderer, once the first frame has found it, in the line."""
        self._renderer = description
        self.updates.request(self.state.lesson)

    def _show(self, lesson: Lesson) -> None:
        axis = lesson.axis
        model = self.library.description(lesson.model)
        text = QCoreApplication.translate(
            "MainWindow", "Axis through u = %1 along c = %2   ·   θ = %3°   ·   model: %4"
        )
        self.label.set_full_text(
            tr_args(
                text,
                vector(axis.point, 3),
                vector(axis.direction, 3),
                number(lesson.angle, 1),
                model,
            )
            + f"   ·   OpenGL: {self._renderer}"
        )
