"""The axis editor: point u and direction c, presets, and the unit direction."""

from __future__ import annotations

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
from app.qt.controls.common import heading, vector
from app.qt.controls.exact import ExactSpinBox
from app.qt.i18n import tr_args
from app.qt.state import RotationState

PRESETS = (
    ("X", (1.0, 0.0, 0.0)),
    ("Y", (0.0, 1.0, 0.0)),
    ("Z", (0.0, 0.0, 1.0)),
    ("(1, 1, 1)", (1.0, 1.0, 1.0)),
)
ERROR_STYLE = "color: #b00020; font-weight: bold;"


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
        self.message = QLabel("")
        self.message.setStyleSheet(ERROR_STYLE)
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
    """Type the orbit point p, for a keyboard or a screen where the axis panel has no room."""

    def __init__(self, point: Sequence[float], parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle(self.tr("Orbit point p"))
        form = QFormLayout(self)
        self.point = VectorEdit()
        self.point.set_value(point)
        accessible.name_components(self.point.boxes, self.tr("Orbit point p"))
        form.addRow(self.tr("p:"), self.point)
        buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel
        )
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form.addRow(buttons)


class AxisEditor(QWidget):
    """Edit the axis: u and c as three fields each, with inline validation.

    A direction that cannot be an axis (all zeros) is refused with a message,
    and the last good axis stays in the state.
    """

    def set_compact(self, compact: bool) -> None:
        """Leave out the unit direction and the orbit point, to save rows on a projector."""
        self.unit.setVisible(not compact)
        for widget in (self.orbit_label, self.orbit, self.farthest):
            widget.setVisible(not compact)

    def __init__(self, state: RotationState, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.state = state
        layout = QVBoxLayout(self)
        grid = QGridLayout()
        self.point = VectorEdit()
        self.direction = VectorEdit()
        grid.addWidget(heading(self.tr("Point u")), 0, 0)
        grid.addWidget(self.point, 0, 1)
        grid.addWidget(heading(self.tr("Direction c")), 1, 0)
        grid.addWidget(self.direction, 1, 1)
        self.orbit = VectorEdit()
        self.orbit_label = heading(self.tr("Orbit point p"))
        grid.addWidget(self.orbit_label, 2, 0)
        grid.addWidget(self.orbit, 2, 1)
        self.farthest = QPushButton(self.tr("Farthest"))
        self.farthest.setToolTip(
            self.tr("Follow the model's vertex farthest from the axis, as at the start")
        )
        accessible.name(
            self.farthest,
            self.tr("Orbit point: the farthest vertex"),
            self.tr("Follow the model's vertex farthest from the axis, as at the start"),
        )
        self.farthest.clicked.connect(lambda: self._set_orbit(None))
        grid.addWidget(self.farthest, 2, 2)
        accessible.name_components(
            self.orbit.boxes,
            self.tr("Orbit point p"),
            self.tr("The point whose circle about the axis is drawn, picked with O or typed"),
        )
        # Shown by set_compact(False) only: on a small screen the row would cost the scene a row.
        for widget in (self.orbit_label, self.orbit, self.farthest):
            widget.setVisible(False)
        #: The orbit point the scene draws for a lesson; set by the window, which knows the model.
        self.orbit_of: Callable[[Lesson], NDArray[np.float64]] | None = None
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
        layout.addLayout(grid)
        self.unit = QLabel()
        self.unit.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        layout.addWidget(self.unit)
        self.message = QLabel("")
        self.message.setWordWrap(True)
        self.message.setStyleSheet(ERROR_STYLE)
        self.message.hide()
        layout.addWidget(self.message)
        presets = QHBoxLayout()
        presets.addWidget(QLabel(self.tr("Along:")))
        self.preset_buttons: dict[str, QPushButton] = {}
        for name_text, direction in PRESETS:
            button = QPushButton(name_text)
            button.setToolTip(
                tr_args(self.tr("Direction c = %1, through the current u"), vector(direction, 0))
            )
            accessible.name(button, tr_args(self.tr("Direction along %1"), name_text))
            button.clicked.connect(lambda _=False, d=direction: self.apply(self.point.value(), d))
            presets.addWidget(button)
            self.preset_buttons[name_text] = button
        self.two_points = QPushButton(self.tr("Through two points…"))
        self.two_points.clicked.connect(self._ask_two_points)
        presets.addWidget(self.two_points)
        layout.addLayout(presets)
        for box in (*self.point.boxes, *self.direction.boxes):
            box.valueChanged.connect(self._on_edit)
        for box in self.orbit.boxes:
            box.valueChanged.connect(lambda _: self._set_orbit(self.orbit.value()))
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
        """Ask for the orbit point in a dialog; whether one was set."""
        dialog = OrbitPointDialog(self.orbit.value(), self)
        if not dialog.exec():
            return False
        return self._set_orbit(dialog.point.value())

    def _set_orbit(self, point: Sequence[float] | None) -> bool:
        try:
            self.state.set_orbit_point(point)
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
        self.unit.setText(tr_args(self.tr("unit c = %1"), vector(lesson.axis.direction)))
        self.refresh_orbit(lesson)

    def refresh_orbit(self, lesson: Lesson | None = None) -> None:
        """Show the orbit point the scene draws, as when the model has been read."""
        lesson = lesson if lesson is not None else self.state.lesson
        if lesson.orbit_point is not None:
            point = tuple(lesson.orbit_point)
        elif self.orbit_of is not None:
            try:
                point = tuple(float(v) for v in self.orbit_of(lesson))
            except ModelLoadError:
                return  # the model is being read: shown once it is
        else:
            point = self.orbit.value()
        if self.orbit.value() != point:
            self.orbit.set_value(point)
        self.farthest.setEnabled(lesson.orbit_point is not None)
