"""The §1 panel: the turn about the axis seen as a turn of the plane, with live numbers."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray
from PySide6.QtCore import QPointF, QRectF, QSize, Qt
from PySide6.QtGui import QColor, QPainter, QPaintEvent, QPen
from PySide6.QtWidgets import QLabel, QSizePolicy, QVBoxLayout, QWidget

from app.core.lesson import Lesson
from app.core.sections import PlaneTurn, plane_turn
from app.qt.colours import Colours
from app.qt.controls.formula import FormulaLabel
from app.qt.controls.labels import heading, monospace
from app.qt.controls.numbers import in_eps, number, vector
from app.qt.controls.probe_row import ProbePointRow, default_point
from app.qt.controls.updates import ShownUpdates
from app.qt.i18n import tr_args
from app.qt.state import RotationState

FloatArray = NDArray[np.float64]
PointOf = Callable[[Lesson], FloatArray]


class PlaneDrawing(QWidget):
    """The plane through p's foot perpendicular to c, as seen down the axis from c's tip.

    a points right and b up, as X and Y in §1; the circle is p's orbit, the
    arc θ, and the two dots p before and after, in the colours of ``colours``.
    """

    def __init__(self, colours: Colours, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.colours = colours
        self.turn: PlaneTurn | None = None
        self.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Fixed)
        self.setMinimumHeight(220)
        # A bound slot, not a lambda: Qt disconnects it when the drawing is deleted.
        colours.changed.connect(self._on_colours_change)

    def _on_colours_change(self, _colours: object) -> None:
        self.update()

    def sizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        """Square enough to read the angle."""
        return QSize(260, 240)

    def set_turn(self, turn: PlaneTurn) -> None:
        """Draw this turn."""
        self.turn = turn
        self.update()

    def paintEvent(self, event: QPaintEvent) -> None:  # noqa: N802 - Qt's name
        """The frame's a and b, the orbit, θ's arc and p, p′."""
        if self.turn is None:
            return
        painter = QPainter(self)
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        side = min(self.width(), self.height())
        centre = QPointF(self.width() / 2, self.height() / 2)
        reach = 0.38 * side
        radius = self.turn.radius
        scale = reach / radius if radius > 0 else reach

        def screen(x: float, y: float) -> QPointF:
            return QPointF(centre.x() + scale * x, centre.y() - scale * y)

        ink = self.palette().windowText().color()
        scheme = self.colours.current
        for index, (dx, dy, name) in enumerate(((1.0, 0.0, "a (X)"), (0.0, 1.0, "b (Y)"))):
            painter.setPen(QPen(QColor(scheme.frame[index]), 2))
            tip = QPointF(centre.x() + 1.15 * reach * dx, centre.y() - 1.15 * reach * dy)
            painter.drawLine(centre, tip)
            painter.drawText(tip + QPointF(-30 * dx + 4, 14 * dx - 4), name)
        painter.setPen(QPen(QColor(scheme.orbit), 2))
        painter.drawEllipse(centre, scale * radius, scale * radius)
        start = math.degrees(math.atan2(*self.turn.xy[::-1]))
        arc = QRectF(centre.x() - 0.45 * reach, centre.y() - 0.45 * reach, 0.9 * reach, 0.9 * reach)
        painter.setPen(QPen(QColor(scheme.axis), 2.5))
        # Qt's angles are in 1/16 degree, counter-clockwise on the screen as θ is.
        painter.drawArc(arc, round(16 * start), round(16 * self.turn.angle))
        middle = math.radians(start + self.turn.angle / 2)
        painter.drawText(
            QPointF(
                centre.x() + 0.55 * reach * math.cos(middle) - 8,
                centre.y() - 0.55 * reach * math.sin(middle) + 5,
            ),
            "θ",
        )
        for (x, y), name, colour in (
            (self.turn.xy, "p", ink),
            (self.turn.turned, "p′", QColor(scheme.model)),
        ):
            point = screen(float(x), float(y))
            painter.setPen(QPen(colour, 1.5))
            painter.drawLine(centre, point)
            painter.setBrush(colour)
            painter.drawEllipse(point, 4.5, 4.5)
            painter.drawText(point + QPointF(7, -7), name)
        painter.setBrush(QColor(scheme.axis))
        painter.setPen(QPen(QColor(scheme.axis), 1))
        painter.drawEllipse(centre, 4, 4)
        painter.end()


class PlanePanel(QWidget):
    """§1: the turn about the axis is a turn of each plane perpendicular to c.

    Parameters
    ----------
    state : RotationState
    point_of : callable, optional
        The point p to follow for a lesson; by default its own, or its orbit point.
    parent : QWidget, optional
    colours : Colours, optional
        The window's palette, which the drawing follows; by default one of its own.
    """

    def __init__(
        self,
        state: RotationState,
        point_of: PointOf = default_point,
        parent: QWidget | None = None,
        *,
        colours: Colours | None = None,
    ) -> None:
        super().__init__(parent)
        self.state = state
        self.colours = colours if colours is not None else Colours(parent=self)
        self.point_of = point_of
        layout = QVBoxLayout(self)
        layout.addWidget(heading(self.tr("§1: the turn in the plane perpendicular to c")))
        intro = QLabel(
            self.tr(
                "Looking down the axis (View ▸ Look along the axis, key A), every point turns "
                "in its own plane, through its foot on the axis and perpendicular to c. "
                "In the frame (a, b) of that plane the turn is §1's rotation of a point in a "
                "plane; the third coordinate Z, along c, does not change."
            )
        )
        intro.setWordWrap(True)
        layout.addWidget(intro)
        self.probe_row = ProbePointRow(state)
        layout.addWidget(self.probe_row)
        self.drawing = PlaneDrawing(self.colours)
        layout.addWidget(self.drawing)
        self.point = QLabel()
        self.point.setWordWrap(True)
        self.point.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        layout.addWidget(self.point)
        # The formulas are set once by mathtext; the numbers change with every frame
        # of a play, so they are rich text, which costs nothing to set.
        layout.addWidget(
            FormulaLabel(
                r"$X' = X\cos\theta - Y\sin\theta,\qquad Y' = X\sin\theta + Y\cos\theta$",
                scale=1.25,
            )
        )
        self.numbers = QLabel()
        self.numbers.setTextFormat(Qt.TextFormat.RichText)
        self.numbers.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.numbers.setFont(monospace())
        self.numbers.setWordWrap(True)
        layout.addWidget(self.numbers)
        self.check = QLabel()
        self.check.setWordWrap(True)
        layout.addWidget(self.check)
        layout.addStretch(1)
        self.turn: PlaneTurn | None = None
        # A tab behind another still reports isVisible(): it computed on every frame.
        self.updates = ShownUpdates(self, state, self._on_lesson_change)

    def refresh(self) -> None:
        """Show the current lesson again, as when the point p has moved."""
        self._on_lesson_change(self.state.lesson)

    def _on_lesson_change(self, lesson: Lesson) -> None:
        turn = plane_turn(lesson, self.point_of(lesson))
        self.turn = turn
        self.probe_row.show_point(lesson, turn.coordinates.p)
        big_x, big_y, big_z = (float(v) for v in turn.coordinates.x)
        x_turned, y_turned = (float(v) for v in turn.turned)
        theta = lesson.angle
        self.point.setText(
            tr_args(
                self.tr(
                    "p = %1, in the frame (a, b, c) at u: (X, Y, Z) = %2; "
                    "its distance from the axis r = %3."
                ),
                vector(turn.coordinates.p, 3),
                vector(turn.coordinates.x, 4),
                number(turn.radius, 4),
            )
        )
        cos_t, sin_t = math.cos(math.radians(theta)), math.sin(math.radians(theta))
        self.numbers.setText(
            f"X′ = {number(big_x, 3)}·{number(cos_t, 3)} − ({number(big_y, 3)})·{number(sin_t, 3)}"
            f" = <b>{number(x_turned)}</b><br>"
            f"Y′ = {number(big_x, 3)}·{number(sin_t, 3)} + ({number(big_y, 3)})·{number(cos_t, 3)}"
            f" = <b>{number(y_turned)}</b>"
        )
        self.check.setText(
            tr_args(
                self.tr(
                    "θ = %1°, Z = %2 kept. Back in the world, A·(X′, Y′, Z) + u = %3, "
                    "and the 4×4 matrix M moves p to %4: they differ by %5."
                ),
                number(theta, 1),
                number(big_z, 4),
                vector(turn.image, 4),
                vector(turn.by_matrix, 4),
                in_eps(turn.difference),
            )
        )
        self.drawing.set_turn(turn)
