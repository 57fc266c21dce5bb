"""Two neighbouring steps swapped: the product they make instead, and what it is."""

from __future__ import annotations

import math

import numpy as np
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt
from PySide6.QtWidgets import QLabel, QVBoxLayout, QWidget

import freerot as fr
from app.core import palette
from app.core.lesson import Lesson
from app.core.step_order import SwappedOrder, swapped_order
from app.qt.controls.labels import heading
from app.qt.controls.matrix_view import MatrixView
from app.qt.controls.numbers import number, vector
from app.qt.i18n import tr_args

#: Why two steps commute here, by :data:`app.core.step_order.COMMUTING_CASES`.
CASE_TEXTS = {
    "identity": QT_TRANSLATE_NOOP(
        "StepSwap", "one of them is the identity for this axis, and commutes with any step"
    ),
    "translations": QT_TRANSLATE_NOOP("StepSwap", "both are translations, which commute"),
    "along the axis": QT_TRANSLATE_NOOP(
        "StepSwap",
        "the translation runs along the turn's own axis (u lies on it), so the turn leaves it be",
    ),
    "same axis": QT_TRANSLATE_NOOP("StepSwap", "both turn about the same line through O"),
    "half turns": QT_TRANSLATE_NOOP(
        "StepSwap", "both are half turns about perpendicular lines through O, which commute"
    ),
}


def verdict(swapped: SwappedOrder, theta_degrees: float) -> str:
    """One or two sentences on what the product with the steps swapped is."""
    first, second = swapped.first, swapped.first + 1
    if swapped.is_the_rotation:
        return tr_args(
            QCoreApplication.translate(
                "StepSwap",
                "<b>Still the rotation</b> by θ about the axis: steps %1 and %2 commute "
                "here, because %3.",
            ),
            first,
            second,
            QCoreApplication.translate("StepSwap", str(CASE_TEXTS.get(swapped.case, ""))),
        )
    return tr_args(
        QCoreApplication.translate(
            "StepSwap",
            "<b>Not the rotation by θ about the axis</b>: with step %2 acting before step %1, "
            "the steps make %3. S<sub>%1</sub>·S<sub>%2</sub> ≠ S<sub>%2</sub>·S<sub>%1</sub>: "
            "order matters.",
        ),
        first,
        second,
        motion_text(swapped, theta_degrees),
    )


def motion_text(swapped: SwappedOrder, theta_degrees: float) -> str:
    """What the swapped steps make instead, such as "a turn by 50° about another line …"."""
    reading = swapped.reading
    line = reading.screw.axis
    if swapped.fixes_axis:
        what = tr_args(
            QCoreApplication.translate(
                "StepSwap", "a turn about the axis, but by %1° instead of θ = %2°"
            ),
            number(math.degrees(swapped.turn), 2),
            number(theta_degrees, 2),
        )
    elif reading.kind == "rotation":
        what = tr_args(
            QCoreApplication.translate(
                "StepSwap", "a turn by %1° about another line, through %2 along %3"
            ),
            number(reading.angle_degrees, 2),
            vector(line.point),
            vector(line.direction),
        )
    elif reading.kind == "screw":
        what = tr_args(
            QCoreApplication.translate(
                "StepSwap",
                "a screw: a turn by %1° about the line through %2 along %3 and a slide of %4",
            ),
            number(reading.angle_degrees, 2),
            vector(line.point),
            vector(line.direction),
            number(reading.screw.slide),
        )
    elif reading.kind == "translation":
        what = tr_args(
            QCoreApplication.translate("StepSwap", "a translation by %1, with no turn"),
            vector(swapped.matrix[:3, 3]),
        )
    else:
        what = QCoreApplication.translate("StepSwap", "no motion at all")
    return what


class StepSwapView(QWidget):
    """What the steps make with two neighbours swapped: the product M′ and a verdict.

    Hidden while the steps are in the paper's order.
    """

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        self.heading = heading("", wrap=True)
        layout.addWidget(self.heading)
        self.matrix = MatrixView(4, 4, name="M′")
        layout.addWidget(self.matrix)
        self.verdict = QLabel()
        self.verdict.setWordWrap(True)
        self.verdict.setTextFormat(Qt.TextFormat.RichText)
        self.verdict.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        layout.addWidget(self.verdict)
        self.cases = QLabel(
            self.tr(
                "Swapped steps give the same rotation only in special cases: a step that is "
                "the identity for this axis, two translations, a translation along a turn's "
                "own axis, turns about one line, or half turns about perpendicular lines."
            )
        )
        self.cases.setWordWrap(True)
        layout.addWidget(self.cases)
        self.hide()

    def show_lesson(self, lesson: Lesson, decomposition: fr.Decomposition) -> None:
        """Show the swapped product of ``lesson``'s steps, or hide while there is none."""
        if not lesson.swapped:
            self.hide()
            return
        swapped = swapped_order(decomposition, lesson.swapped)
        order = " → ".join(str(step) for step in swapped.order)
        self.heading.setText(
            tr_args(
                self.tr(
                    "<b>M′, steps %1 and %2 swapped</b>: the steps act in the order %3; "
                    "the entries that differ from M are shaded"
                ),
                swapped.first,
                swapped.first + 1,
                order,
            )
        )
        self.matrix.set_matrix(swapped.matrix)
        rows, columns = np.nonzero(np.abs(swapped.matrix - decomposition.matrix) > 1e-9)
        self.matrix.highlight(
            {(int(i), int(j)) for i, j in zip(rows, columns, strict=True)}, palette.CHANGED_ACCENT
        )
        self.verdict.setText(verdict(swapped, lesson.angle))
        self.show()
