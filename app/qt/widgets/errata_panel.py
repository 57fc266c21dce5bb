"""The errata panel: the paper's three printing errors, printed and corrected, with numbers."""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import QEvent, QSignalBlocker, Qt
from PySide6.QtWidgets import QCheckBox, QFrame, QGridLayout, QLabel, QVBoxLayout, QWidget

import freerot as fr
from app.core.lesson import Lesson
from app.core.palette import Palette
from app.core.placement import printed_matrix
from app.qt import theme
from app.qt.colours import Colours
from app.qt.controls.formula import FormulaLabel
from app.qt.controls.labels import heading
from app.qt.controls.matrix_view import MatrixView
from app.qt.controls.numbers import EPS, number, vector
from app.qt.controls.updates import ShownUpdates
from app.qt.i18n import library_text, tr_args
from app.qt.state import RotationState

#: Beside the words "Printed" and "Correct", so that the two differ by more than their ink.
PRINTED_MARK = "✗"
CORRECTED_MARK = "✓"


def inks(scheme: Palette) -> tuple[str, str]:
    """The printed and the corrected ink for the current theme and the palette ``scheme``."""
    return scheme.inks(theme.is_dark())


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


def _ink_formulas(box: QWidget, colour: str) -> None:
    """Draw the formulas of a :func:`_formula_lines` box in ``colour``."""
    for label in box.findChildren(FormulaLabel):
        label.set_colour(colour)


class ErratumView(QWidget):
    """One erratum: where it is, the printed and the corrected formula, and why."""

    def __init__(
        self, erratum: fr.Erratum, colours: Colours, parent: QWidget | None = None
    ) -> None:
        super().__init__(parent)
        self.colours = colours
        layout = QGridLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        title = QLabel(f"<b>{library_text(erratum.section)}</b>: {library_text(erratum.title)}")
        title.setWordWrap(True)
        layout.addWidget(title, 0, 0, 1, 2)
        printed_ink, corrected_ink = inks(colours.current)
        #: The word and mark before each formula: what tells them apart without colour.
        self.printed_word = QLabel()
        layout.addWidget(self.printed_word, 1, 0)
        self.printed = _formula_lines(erratum.printed_latex, printed_ink)
        layout.addWidget(self.printed, 1, 1)
        self.corrected_word = QLabel()
        layout.addWidget(self.corrected_word, 2, 0)
        self.corrected = _formula_lines(erratum.corrected_latex, corrected_ink)
        layout.addWidget(self.corrected, 2, 1)
        why = QLabel(library_text(erratum.explanation))
        why.setWordWrap(True)
        layout.addWidget(why, 3, 0, 1, 2)
        layout.setColumnStretch(1, 1)
        self.restyle()
        colours.changed.connect(self.restyle)

    def restyle(self, *_: object) -> None:
        """Ink the words and formulas in the current theme's and palette's colours."""
        printed_ink, corrected_ink = inks(self.colours.current)
        printed, correct = self.tr("Printed"), self.tr("Correct")
        # The printed word is struck through as well as marked, as in a proof correction.
        self.printed_word.setText(
            f"<span style='color:{printed_ink}'><b>{PRINTED_MARK} <s>{printed}</s></b></span>"
        )
        self.corrected_word.setText(
            f"<span style='color:{corrected_ink}'><b>{CORRECTED_MARK} {correct}</b></span>"
        )
        _ink_formulas(self.printed, printed_ink)
        _ink_formulas(self.corrected, corrected_ink)

    def changeEvent(self, event: QEvent) -> None:  # noqa: N802 - Qt's name
        """Ink again for a new theme."""
        super().changeEvent(event)
        if event.type() == QEvent.Type.PaletteChange and hasattr(self, "corrected"):
            self.restyle()


class ErrataPanel(QWidget):
    """The three errata, each with what it does for the current axis and angle.

    Parameters
    ----------
    state : RotationState
    parent : QWidget, optional
    colours : Colours, optional
        The window's palette, which the panel follows; by default one of its own.
    """

    def __init__(
        self,
        state: RotationState,
        parent: QWidget | None = None,
        *,
        colours: Colours | None = None,
    ) -> None:
        super().__init__(parent)
        self.state = state
        self.colours = colours if colours is not None else Colours(parent=self)
        layout = QVBoxLayout(self)
        formula_3, composite_order, gram_schmidt = fr.ERRATA

        layout.addWidget(ErratumView(formula_3, self.colours))
        layout.addWidget(
            heading(self.tr("Formula (3) as printed, for this axis and angle"), wrap=True)
        )
        self.printed = MatrixView(3, 3, name=self.tr("P, formula (3) as printed"))
        layout.addWidget(self.printed)
        layout.addWidget(heading(self.tr("Its PᵀP, which a rotation has equal to I"), wrap=True))
        self.gram = MatrixView(3, 3, name=self.tr("P transposed times P"))
        layout.addWidget(self.gram)
        self.printed_checks = QLabel()
        self.printed_checks.setWordWrap(True)
        self.printed_checks.setTextFormat(Qt.TextFormat.RichText)
        layout.addWidget(self.printed_checks)
        self.wrong_ghost = QCheckBox(self.tr("Show the ghost of P: the model as P moves it"))
        self.wrong_ghost.setStyleSheet(f"color: {inks(self.colours.current)[0]};")
        self.wrong_ghost.setAccessibleName(self.tr("Show the ghost moved by the printed P"))
        self.wrong_ghost.toggled.connect(lambda on: self.state.set_view(wrong_ghost=on))
        layout.addWidget(self.wrong_ghost)

        layout.addWidget(_rule())
        layout.addWidget(ErratumView(composite_order, self.colours))
        layout.addWidget(heading(self.tr("X·Y·Z·Z⁻¹·Y⁻¹·X⁻¹ for this axis")))
        self.cancelled = MatrixView(3, 3, name=self.tr("The printed composite"))
        layout.addWidget(self.cancelled)
        self.cancelled_check = QLabel()
        self.cancelled_check.setWordWrap(True)
        layout.addWidget(self.cancelled_check)

        layout.addWidget(_rule())
        layout.addWidget(ErratumView(gram_schmidt, self.colours))
        self.gram_schmidt = QLabel()
        self.gram_schmidt.setWordWrap(True)
        self.gram_schmidt.setTextFormat(Qt.TextFormat.RichText)
        layout.addWidget(self.gram_schmidt)
        layout.addStretch(1)

        self._shown: tuple[object, ...] = ()
        self.updates = ShownUpdates(self, state, self._on_lesson_change)
        self.colours.changed.connect(self.restyle)

    def restyle(self, *_: object) -> None:
        """Mark again in the current theme's and palette's colours."""
        self.wrong_ghost.setStyleSheet(f"color: {inks(self.colours.current)[0]};")
        self._shown = ()
        self.updates.request(self.state.lesson)

    def changeEvent(self, event: QEvent) -> None:  # noqa: N802 - Qt's name
        """Mark again for a new theme."""
        super().changeEvent(event)
        if event.type() == QEvent.Type.PaletteChange and hasattr(self, "updates"):
            self.restyle()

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
        self.printed.highlight(set(fr.ERRATA[0].entries), self.colours.current.wrong_accent)
        gram = printed.T @ printed
        self.gram.set_matrix(gram)
        off_identity = {(int(i), int(j)) for i, j in np.argwhere(np.abs(gram - np.eye(3)) > 1e-9)}
        self.gram.highlight(off_identity, self.colours.current.wrong_accent)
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
                number(residue / EPS, 1),
            )
        )

        construction = fr.frame_construction(c)
        wrong = fr.printed_gram_schmidt(c, construction.helper)
        self.gram_schmidt.setText(
            tr_args(
                self.tr(
                    "With v<sub>1</sub> = c and the helper v<sub>2</sub> = %1:<br>"
                    "<span style='color:%2'>✗ printed v<sub>2</sub>′ = %3, "
                    "v<sub>1</sub>·v<sub>2</sub>′ = %4</span> — it should be 0;<br>"
                    "<span style='color:%5'>✓ correct v<sub>2</sub>′ = %6, "
                    "v<sub>1</sub>·v<sub>2</sub>′ = %7</span>."
                ),
                vector(construction.helper, 0),
                inks(self.colours.current)[0],
                vector(wrong),
                number(float(c @ wrong)),
                inks(self.colours.current)[1],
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
