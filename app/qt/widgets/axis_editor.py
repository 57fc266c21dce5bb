"""The axis editor: point u and direction c, presets, and the unit direction."""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import NDArray
from PySide6.QtCore import QSignalBlocker, Qt
from PySide6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QDoubleSpinBox,
    QFormLayout,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from app.core.lesson import Lesson
from app.io.models import ModelLoadError
from app.qt.controls import accessible
from app.qt.controls.exact import ExactSpinBox
from app.qt.controls.labels import ErrorLabel, heading
from app.qt.controls.narrow import snug
from app.qt.controls.numbers import vector
from app.qt.i18n import tr_args
from app.qt.state import RotationState

PRESETS = (
    ("X", (1.0, 0.0, 0.0)),
    ("Y", (0.0, 1.0, 0.0)),
    ("Z", (0.0, 0.0, 1.0)),
    ("(1, 1, 1)", (1.0, 1.0, 1.0)),
)


def _spin_box() -> QDoubleSpinBox:
    return ExactSpinBox()


class VectorEdit(QWidget):
    """Three spin boxes for x, y and z."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        layout = QHBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        self.boxes = [_spin_box() for _ in range(3)]
        for box in self.boxes:
            layout.addWidget(box)

    def value(self) -> tuple[float, float, float]:
        """The three values."""
        x, y, z = (box.value() for box in self.boxes)
        return x, y, z

    def set_value(self, values: Sequence[float]) -> None:
        """Show values without announcing a change."""
        for box, value in zip(self.boxes, values, strict=True):
            with QSignalBlocker(box):
                box.setValue(float(value))


class TwoPointsDialog(QDialog):
    """Ask for two points p and q; the axis goes through p towards q."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle(self.tr("Axis through two points"))
        form = QFormLayout(self)
        self.p = VectorEdit()
        self.q = VectorEdit()
        self.q.set_value((0.0, 0.0, 1.0))
        accessible.name_components(self.p.boxes, self.tr("Point p"))
        accessible.name_components(self.q.boxes, self.tr("Point q"))
        form.addRow(self.tr("From p:"), self.p)
        form.addRow(self.tr("Towards q:"), self.q)
        self.message = ErrorLabel()
        form.addRow(self.message)
        buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel
        )
        buttons.accepted.connect(self._check)
        buttons.rejected.connect(self.reject)
        form.addRow(buttons)

    def _check(self) -> None:
        if self.p.value() == self.q.value():
            self.message.setText(self.tr("q must differ from p: they are the same point."))
            return
        self.accept()


class OrbitPointDialog(QDialog):
    """Type the orbit point p, whose circle about the axis the scene draws.

    Picking it on the model (O) needs a mouse; here three fields do, and
    "Farthest vertex" goes back to the point the scene chooses by itself.

    Attributes
    ----------
    farthest : bool
        Whether the dialog was left with "Farthest vertex".
    """

    def __init__(self, point: Sequence[float], parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle(self.tr("Orbit point p"))
        self.farthest = False
        form = QFormLayout(self)
        self.point = VectorEdit()
        self.point.set_value(point)
        accessible.name_components(
            self.point.boxes,
            self.tr("Orbit point p"),
            self.tr("The arrow keys move it by 0.1"),
        )
        form.addRow(self.tr("p:"), self.point)
        buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel
        )
        self.farthest_button = buttons.addButton(
            self.tr("Farthest vertex"), QDialogButtonBox.ButtonRole.ResetRole
        )
        self.farthest_button.setToolTip(
            self.tr("Follow the model's vertex farthest from the axis, as at the start")
        )
        self.farthest_button.clicked.connect(self._choose_farthest)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form.addRow(buttons)

    def _choose_farthest(self) -> None:
        self.farthest = True
        self.accept()


class AxisEditor(QWidget):
    """Edit the axis: u and c as three fields each, with inline validation.

    A direction that cannot be an axis (all zeros) is refused with a message,
    and the last good axis stays in the state.

    Parameters
    ----------
    state : RotationState
    orbit_of : callable, optional
        The orbit point the scene draws for a lesson, offered when the orbit point is
        typed; the window's, which knows the model.
    parent : QWidget, optional
    """

    def set_compact(self, compact: bool) -> None:
        """Leave out the unit direction, which the status bar also shows, to save a row."""
        self.unit.setVisible(not compact)

    def __init__(
        self,
        state: RotationState,
        parent: QWidget | None = None,
        orbit_of: Callable[[Lesson], NDArray[np.float64]] | None = None,
    ) -> None:
        super().__init__(parent)
        self.state = state
        layout = QVBoxLayout(self)
        # The bar around it keeps the margin; every pixel of height here is taken from the scene.
        layout.setContentsMargins(0, 0, 0, 0)
        layout.setSpacing(4)
        grid = QGridLayout()
        grid.setVerticalSpacing(4)
        self.point = VectorEdit()
        self.direction = VectorEdit()
        grid.addWidget(heading(self.tr("Point u")), 0, 0)
        grid.addWidget(self.point, 0, 1)
        grid.addWidget(heading(self.tr("Direction c")), 1, 0)
        grid.addWidget(self.direction, 1, 1)
        accessible.name_components(
            self.point.boxes,
            self.tr("Point u"),
            self.tr("A point on the axis; the arrow keys move it by 0.1"),
        )
        accessible.name_components(
            self.direction.boxes,
            self.tr("Direction c"),
            self.tr("The axis direction; any length but zero"),
        )
        self.orbit_of = orbit_of
        layout.addLayout(grid)
        self.unit = QLabel()
        #: The direction whose unit vector the label shows.
        self._unit_of: tuple[float, ...] | None = None
        self.unit.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        layout.addWidget(self.unit)
        self.message = ErrorLabel()
        self.message.setWordWrap(True)
        self.message.hide()
        layout.addWidget(self.message)
        presets = QHBoxLayout()
        presets.addWidget(QLabel(self.tr("Along:")))
        self.preset_buttons: dict[str, QPushButton] = {}
        for name, direction in PRESETS:
            button = snug(QPushButton(name))
            accessible.name(button, tr_args(self.tr("Direction along %1"), name))
            button.setToolTip(
                tr_args(self.tr("Direction c = %1, through the current u"), vector(direction, 0))
            )
            button.clicked.connect(lambda _=False, d=direction: self.apply(self.point.value(), d))
            presets.addWidget(button)
            self.preset_buttons[name] = button
        self.two_points = QPushButton(self.tr("Through two points…"))
        self.two_points.clicked.connect(self._ask_two_points)
        presets.addWidget(self.two_points)
        layout.addLayout(presets)
        for box in (*self.point.boxes, *self.direction.boxes):
            box.valueChanged.connect(self._on_edit)
        state.changed.connect(self._on_lesson_change)
        self._on_lesson_change(state.lesson)

    def apply(self, point: Sequence[float], direction: Sequence[float]) -> bool:
        """Ask the state for this axis; show why if it is refused."""
        return self._ask(self.state.set_axis, point, direction)

    def apply_two_points(self, p: Sequence[float], q: Sequence[float]) -> bool:
        """Ask the state for the axis through p towards q."""
        return self._ask(self.state.set_axis_through, p, q)

    def _ask(
        self, change: Callable[[Sequence[float], Sequence[float]], None], *args: Sequence[float]
    ) -> bool:
        try:
            change(*args)
        except ValueError as error:
            self.show_error(str(error))
            return False
        self.message.hide()
        return True

    def show_error(self, text: str) -> None:
        """Show why an edit was refused, and that the last good axis is kept."""
        name, _, reason = text.partition(": ")
        readable = {
            "direction": self.tr("Direction c"),
            "point": self.tr("Point u"),
            "q": self.tr("Point q"),
            "orbit point": self.tr("Orbit point p"),
        }.get(name, name)
        self.message.setText(
            tr_args(self.tr("%1: %2. The last valid axis is kept."), readable, reason)
        )
        self.message.show()

    def ask_orbit_point(self) -> bool:
        """Ask for the orbit point in a dialog, from the one drawn now; whether it changed."""
        lesson = self.state.lesson
        point: Sequence[float] = (0.0, 0.0, 0.0)
        if lesson.orbit_point is not None:
            point = lesson.orbit_point
        elif self.orbit_of is not None:
            # While the model is being read, start from the origin.
            with contextlib.suppress(ModelLoadError):
                point = tuple(float(v) for v in self.orbit_of(lesson))
        dialog = OrbitPointDialog(point, self)
        if not dialog.exec():
            return False
        try:
            self.state.set_orbit_point(None if dialog.farthest else dialog.point.value())
        except ValueError as error:
            self.show_error(str(error))
            return False
        self.message.hide()
        return True

    def _on_edit(self) -> None:
        self.apply(self.point.value(), self.direction.value())

    def _ask_two_points(self) -> None:
        dialog = TwoPointsDialog(self)
        dialog.p.set_value(self.state.lesson.point)
        if dialog.exec():
            self.apply_two_points(dialog.p.value(), dialog.q.value())

    def _on_lesson_change(self, lesson: Lesson) -> None:
        if self.point.value() != tuple(lesson.point):
            self.point.set_value(lesson.point)
        if self.direction.value() != tuple(lesson.direction):
            self.direction.set_value(lesson.direction)
        if lesson.direction != self._unit_of:
            # Every frame of a drag of the angle comes here: c's text is made when c changes.
            self._unit_of = lesson.direction
            self.unit.setText(tr_args(self.tr("unit c = %1"), vector(lesson.axis.direction)))
