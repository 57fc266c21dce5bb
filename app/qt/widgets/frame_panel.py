"""The frame A panel: its columns, the helper vector, the Gram–Schmidt steps and the checks."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QLabel, QVBoxLayout, QWidget

import freerot as fr
from app.core.lesson import Lesson
from app.core.sections import frame_coordinates
from app.qt.colours import Colours
from app.qt.controls.labels import heading
from app.qt.controls.matrix_view import MatrixView
from app.qt.controls.numbers import in_eps, number, vector
from app.qt.controls.point_in_frame import PointInFrame
from app.qt.controls.probe_row import default_point
from app.qt.controls.updates import ShownUpdates
from app.qt.i18n import library_text, tr_args
from app.qt.state import RotationState


class FramePanel(QWidget):
    """How §3 builds the frame A = (a b c) from the axis, and the checks of §5.

    Parameters
    ----------
    state : RotationState
    point_of : callable, optional
    parent : QWidget, optional
    colours : Colours, optional
        The window's palette, whose frame colours head the columns; by default one of its own.
    """

    def __init__(
        self,
        state: RotationState,
        point_of: Callable[[Lesson], NDArray[np.float64]] | None = None,
        parent: QWidget | None = None,
        *,
        colours: Colours | None = None,
    ) -> None:
        super().__init__(parent)
        self.state = state
        self.colours = colours if colours is not None else Colours(parent=self)
        #: The point p of §4 for a lesson; by default its own, the orbit point, or u + a.
        self.point_of = point_of if point_of is not None else default_point
        layout = QVBoxLayout(self)
        layout.addWidget(heading(self.tr("A = (a  b  c), the axis frame")))
        self.frame = MatrixView(3, 3, column_titles=self._titles(), name=self.tr("A"))
        layout.addWidget(self.frame)
        self.colours.changed.connect(self._on_colours_change)
        layout.addWidget(heading(self.tr("Helper vector v2")))
        self.helper = QLabel()
        self.helper.setWordWrap(True)
        layout.addWidget(self.helper)
        layout.addWidget(heading(self.tr("Gram–Schmidt (§3)")))
        self.steps = QLabel()
        self.steps.setTextFormat(Qt.TextFormat.RichText)
        self.steps.setWordWrap(True)
        self.steps.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        layout.addWidget(self.steps)
        layout.addWidget(heading(self.tr("Checks")))
        self.checks = QLabel()
        self.checks.setTextFormat(Qt.TextFormat.RichText)
        self.checks.setWordWrap(True)
        layout.addWidget(self.checks)
        self.point_in_frame = PointInFrame(state)
        self.probe_row = self.point_in_frame.probe_row
        self.point_in_frame.show_in_scene.toggled.connect(
            lambda on: self.state.set_view(coordinates=on)
        )
        layout.addWidget(self.point_in_frame)
        layout.addStretch(1)
        self.updates = ShownUpdates(self, state, self._on_lesson_change)

    def _titles(self) -> tuple[str, ...]:
        """The columns' letters, each in its colour in the scene."""
        return tuple(
            f"<b style='color:{colour}'>{name}</b>"
            for name, colour in zip("abc", self.colours.current.frame, strict=True)
        )

    def _on_colours_change(self, *_: object) -> None:
        self.frame.set_column_titles(self._titles())

    def _on_lesson_change(self, lesson: Lesson) -> None:
        construction = fr.frame_construction(lesson.axis.direction)
        frame = construction.matrix
        self.frame.set_matrix(frame)
        reason = library_text(construction.helper_reason)
        self.helper.setText(
            tr_args(
                self.tr(
                    "v2 = %1: %2. Any v2 not parallel to c gives a frame, and the same R. "
                    "When c moves so that another world axis becomes the most nearly "
                    "perpendicular, v2 switches to it and a, b turn to another pair about c; "
                    "the rotation does not change."
                ),
                vector(construction.helper, 0),
                reason,
            )
        )
        self.steps.setText(
            "<br>".join(
                (
                    f"v1 = c = {vector(construction.c)}",
                    f"v1·v2 = {number(construction.dot)}",
                    f"v2′ = v2 − (v1·v2)·v1 = {vector(construction.projection)}",
                    f"a = v2′ / |v2′| = {vector(construction.a)}",
                    f"b = c × a = {vector(construction.b)}",
                )
            )
        )
        orthogonality = float(np.abs(frame.T @ frame - np.eye(3)).max())
        determinant = float(np.linalg.det(frame))
        closed = fr.matrix_from_axis_angle(lesson.axis.direction, lesson.angle, degrees=True)
        by_frame = frame @ fr.rot_z(lesson.angle, degrees=True) @ frame.T
        difference = float(np.abs(by_frame - closed).max())
        self.checks.setText(
            "<br>".join(
                (
                    f"AᵀA = I: max |AᵀA − I| = {in_eps(orthogonality)}",
                    f"det A = {number(determinant, 12)}: "
                    f"|det A − 1| = {in_eps(abs(determinant - 1.0))}",
                    tr_args(
                        self.tr("A·Rz(θ)·Aᵀ = formula (3): max difference %1"),
                        in_eps(difference),
                    ),
                )
            )
        )
        self.refresh_point(lesson)

    def refresh_point(self, lesson: Lesson | None = None) -> None:
        """Show §4 for the point p again, as when p has moved."""
        lesson = lesson if lesson is not None else self.state.lesson
        self.point_in_frame.show_point(lesson, frame_coordinates(lesson, self.point_of(lesson)))
