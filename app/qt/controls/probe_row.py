"""The point p of §4 and §1 as a row of its own: typed, picked, or the orbit point."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray
from PySide6.QtCore import QSignalBlocker, Signal
from PySide6.QtWidgets import QGridLayout, QHBoxLayout, QLabel, QPushButton, QWidget

import freerot as fr
from app.core.lesson import Lesson
from app.qt.controls import accessible
from app.qt.controls.exact import ExactSpinBox
from app.qt.i18n import tr_args
from app.qt.state import RotationState

#: The key that starts picking p on the model, as the window's Model menu gives it.
PICK_KEY = "K"


def default_point(lesson: Lesson) -> NDArray[np.float64]:
    """The point p without a model at hand: the lesson's own, its orbit point, or u + a.

    The window passes the panels the orbit point the scene finds on the model instead.
    """
    for point in (lesson.probe_point, lesson.orbit_point):
        if point is not None:
            return np.array(point, dtype=np.float64)
    axis = lesson.axis
    return axis.point + fr.frame_from_axis(axis.direction)[:, 0]


class ProbePointRow(QWidget):
    """p's three coordinates, a button to pick it on the model and one to follow the orbit point.

    A typed coordinate becomes the lesson's own p at once; until one is typed or
    picked, p is the orbit point and the fields show it.

    Parameters
    ----------
    state : RotationState
        Asked for the changes; each is one undo step.

    Signals
    -------
    pick_requested()
        The user asked to pick p on the model; the window starts the picking.
    """

    pick_requested = Signal()

    def __init__(self, state: RotationState, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.state = state
        layout = QGridLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(QLabel("p ="), 0, 0)
        fields = QHBoxLayout()
        self.boxes = [ExactSpinBox() for _ in range(3)]
        for box in self.boxes:
            box.valueChanged.connect(self._on_edit)
            fields.addWidget(box)
        layout.addLayout(fields, 0, 1)
        accessible.name_components(
            self.boxes,
            self.tr("Point p"),
            self.tr("The point of §1 and §4; typing one makes it the lesson's own"),
        )
        buttons = QHBoxLayout()
        self.pick = QPushButton(tr_args(self.tr("Pick on the model (%1)"), PICK_KEY))
        self.pick.clicked.connect(self.pick_requested)
        buttons.addWidget(self.pick)
        self.follow = QPushButton(self.tr("Use the orbit point"))
        self.follow.clicked.connect(lambda: self.state.set_probe_point(None))
        buttons.addWidget(self.follow)
        buttons.addStretch(1)
        layout.addLayout(buttons, 1, 1)
        self.note = QLabel()
        self.note.setWordWrap(True)
        layout.addWidget(self.note, 2, 0, 1, 2)

    def value(self) -> tuple[float, float, float]:
        """The three coordinates shown."""
        x, y, z = (box.value() for box in self.boxes)
        return x, y, z

    def show_point(self, lesson: Lesson, p: NDArray[np.float64] | Sequence[float]) -> None:
        """Show ``p``, the lesson's own point or its orbit point, without asking for a change."""
        for box, value in zip(self.boxes, p, strict=True):
            if box.value() != float(value):
                with QSignalBlocker(box):
                    box.setValue(float(value))
        own = lesson.probe_point is not None
        self.follow.setEnabled(own)
        self.note.setText(
            self.tr("p is a point of its own, drawn in the scene with its letter.")
            if own
            else self.tr("p is the orbit point; type or pick another.")
        )

    def _on_edit(self) -> None:
        try:
            self.state.set_probe_point(self.value())
        except ValueError as error:
            self.note.setText(tr_args(self.tr("Not changed: %1"), str(error)))
