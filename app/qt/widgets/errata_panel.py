"""The errata panel: the paper's three printing errors, printed and corrected, with numbers."""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import QSignalBlocker, Qt
from PySide6.QtWidgets import QCheckBox, QFrame, QGridLayout, QLabel, QVBoxLayout, QWidget

import freerot as fr
from app.core.lesson import Lesson
from app.core.palette import WRONG_COLOUR
from app.core.placement import printed_matrix
from app.qt import theme
from app.qt.controls.common import EPS, MatrixView, heading, number, vector
from app.qt.controls.formula import FormulaLabel
from app.qt.controls.updates import ShownUpdates
from app.qt.i18n import library_text, tr_args
from app.qt.state import RotationState

PRINTED_INK = "#b03020"
CORRECTED_INK = "#1d7a33"
#: The same inks on a dark theme, with a contrast of at least 4.5:1 there.
DARK_PRINTED_INK = "#ff8a7a"
DARK_CORRECTED_INK = "#6fd08c"


def inks() -> tuple[str, str]:
    """The printed and the corrected ink for the current theme."""
    if theme.is_dark():
        return DARK_PRINTED_INK, DARK_CORRECTED_INK
    return PRINTED_INK, CORRECTED_INK


WRONG_ENTRY = "#f6c9c2"


def _rule() -> QFrame:
    line = QFrame()
    line.setFrameShape(QFrame.Shape.HLine)
    line.setFrameShadow(QFrame.Shadow.Sunken)
    return line


def _formula_lines(latex: str, colour: str) -> QWidget:
    """A formula of several equations, one per line, so that it fits a narrow panel."""
    box = QWidget()
    lines = QVBoxLayout(box)
    lines.setContentsMargins(0, 0, 0, 0)
    for part in latex.strip("$").split(r",\quad "):
        lines.addWidget(FormulaLabel(f"${part.strip()}$", scale=1.3, colour=colour))
    return box


class ErratumView(QWidget):
    """One erratum: where it is, the printed and the corrected formula, and why."""

    def __init__(self, erratum: fr.Erratum, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        layout = QGridLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        title = QLabel(f"<b>{library_text(erratum.section)}</b>: {library_text(erratum.title)}")
        title.setWordWrap(True)
        layout.addWidget(title, 0, 0, 1, 2)
        printed = self.tr("Printed")
        printed_ink, corrected_ink = inks()
        layout.addWidget(QLabel(f"<span style='color:{printed_ink}'><b>{printed}</b></span>"), 1, 0)
        self.printed = _formula_lines(erratum.printed_latex, printed_ink)
        layout.addWidget(self.printed, 1, 1)
        correct = self.tr("Correct")
        layout.addWidget(
            QLabel(f"<span style='color:{corrected_ink}'><b>{correct}</b></span>"), 2, 0
        )
        self.corrected = _formula_lines(erratum.corrected_latex, corrected_ink)
        layout.addWidget(self.corrected, 2, 1)
        why = QLabel(library_text(erratum.explanation))
        why.setWordWrap(True)
        layout.addWidget(why, 3, 0, 1, 2)
        layout.setColumnStretch(1, 1)


class ErrataPanel(QWidget):
    """The three errata, each with what it does for the current axis and angle."""

    def __init__(self, state: RotationState, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.state = state
        layout = QVBoxLayout(self)
        formula_3, composite_order, gram_schmidt = fr.ERRATA

        layout.addWidget(ErratumView(formula_3))
        layout.addWidget(heading(self.tr("Formula (3) as printed, for this axis and angle")))
        self.printed = MatrixView(3, 3, name=self.tr("P, formula (3) as printed"))
        layout.addWidget(self.printed)
        layout.addWidget(heading(self.tr("Its PᵀP, which a rotation has equal to I")))
        self.gram = MatrixView(3, 3, name=self.tr("P transposed times P"))
        layout.addWidget(self.gram)
        self.printed_checks = QLabel()
        self.printed_checks.setWordWrap(True)
        self.printed_checks.setTextFormat(Qt.TextFormat.RichText)
        layout.addWidget(self.printed_checks)
        self.wrong_ghost = QCheckBox(self.tr("Show the red ghost: the model moved by P"))
        self.wrong_ghost.setStyleSheet(f"color: {WRONG_COLOUR};")
        self.wrong_ghost.setAccessibleName(self.tr("Show the ghost moved by the printed P"))
        self.wrong_ghost.toggled.connect(lambda on: self.state.set_view(wrong_ghost=on))
        layout.addWidget(self.wrong_ghost)

        layout.addWidget(_rule())
        layout.addWidget(ErratumView(composite_order))
        layout.addWidget(heading(self.tr("X·Y·Z·Z⁻¹·Y⁻¹·X⁻¹ for this axis")))
        self.cancelled = MatrixView(3, 3, name=self.tr("The printed composite"))
        layout.addWidget(self.cancelled)
        self.cancelled_check = QLabel()
        self.cancelled_check.setWordWrap(True)
        layout.addWidget(self.cancelled_check)

        layout.addWidget(_rule())
        layout.addWidget(ErratumView(gram_schmidt))
        self.gram_schmidt = QLabel()
        self.gram_schmidt.setWordWrap(True)
        self.gram_schmidt.setTextFormat(Qt.TextFormat.RichText)
        layout.addWidget(self.gram_schmidt)
        layout.addStretch(1)

        self._shown: tuple[object, ...] = ()
        self.updates = ShownUpdates(self, state, self._on_lesson_change)

    def _on_lesson_change(self, lesson: Lesson) -> None:
        with QSignalBlocker(self.wrong_ghost):
            self.wrong_ghost.setChecked(lesson.view.wrong_ghost)
        key = (lesson.point, lesson.direction, lesson.angle)
        if key == self._shown:
            return
        self._shown = key
        axis = lesson.axis
        c = axis.direction
        printed = fr.paper_formula_as_printed(c, lesson.angle, degrees=True)
        self.printed.set_matrix(printed)
        self.printed.highlight(set(fr.ERRATA[0].entries), WRONG_ENTRY)
        gram = printed.T @ printed
        self.gram.set_matrix(gram)
        off_identity = {(int(i), int(j)) for i, j in np.argwhere(np.abs(gram - np.eye(3)) > 1e-9)}
        self.gram.highlight(off_identity, WRONG_ENTRY)
        self.printed_checks.setText(self._printed_effect(lesson, printed, gram))

        cancelled = fr.printed_composite_product(c, lesson.angle, degrees=True)
        self.cancelled.set_matrix(cancelled)
        residue = float(np.max(np.abs(cancelled - np.eye(3))))
        self.cancelled_check.setText(
            tr_args(
                self.tr(
                    "max |product − I| = %1 ε: every point stays where it is, "
                    "so the printed order rotates nothing, whatever θ."
                ),
                f"{residue / EPS:.1f}",
            )
        )

        construction = fr.frame_construction(c)
        wrong = fr.printed_gram_schmidt(c, construction.helper)
        self.gram_schmidt.setText(
            tr_args(
                self.tr(
                    "With v<sub>1</sub> = c and the helper v<sub>2</sub> = %1:<br>"
                    "<span style='color:%2'>printed v<sub>2</sub>′ = %3, "
                    "v<sub>1</sub>·v<sub>2</sub>′ = %4</span> — it should be 0;<br>"
                    "<span style='color:%5'>correct v<sub>2</sub>′ = %6, "
                    "v<sub>1</sub>·v<sub>2</sub>′ = %7</span>."
                ),
                vector(construction.helper, 0),
                inks()[0],
                vector(wrong),
                number(float(c @ wrong)),
                inks()[1],
                vector(construction.projection),
                number(float(c @ construction.projection)),
            )
        )

    def _printed_effect(self, lesson: Lesson, printed: np.ndarray, gram: np.ndarray) -> str:
        """What the printed matrix does to lengths: a point 1 from the axis should stay 1 away."""
        error = float(np.max(np.abs(gram - np.eye(3))))
        det = float(np.linalg.det(printed))
        axis = lesson.axis
        verdict = (
            self.tr("P is not a rotation: it stretches and shears the model.")
            if error > 1e-9
            else self.tr("for this axis the misprint happens to vanish (c2·c3 = c2 + c3).")
        )
        a = fr.frame_from_axis(axis.direction)[:, 0]
        point = axis.point + a
        wrong = printed_matrix(lesson)
        moved = wrong[:3, :3] @ point + wrong[:3, 3]
        relative = moved - axis.point
        distance = float(np.linalg.norm(relative - (relative @ axis.direction) * axis.direction))
        return tr_args(
            self.tr(
                "max |PᵀP − I| = %1 and det P = %2: %3<br>"
                "The point p = u + a = %4 is 1 from the axis, and a rotation "
                "keeps it 1 away; the printed formula moves it to %5, "
                "<b>%6</b> from the axis."
            ),
            number(error),
            number(det),
            verdict,
            vector(point, 3),
            vector(moved, 3),
            number(distance, 3),
        )
