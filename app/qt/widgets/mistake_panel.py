# ruff: noqa: E501 - each English text is one source string, as the translation holds it.
"""Beyond the paper: a common mistake's matrix beside the right one, and why it is wrong.

The panel shows the lesson's mistake (``Lesson.mistake``); choosing one here or
in the menu goes through the state, so it is undone and saved like any change.
The scene draws the mistake's ghost; where the mistake gives the right matrix
for this axis, the panel says so and the scene draws none.
"""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import QT_TRANSLATE_NOOP, QEvent, QSignalBlocker, Qt
from PySide6.QtWidgets import (
    QComboBox,
    QDockWidget,
    QGridLayout,
    QLabel,
    QMainWindow,
    QVBoxLayout,
    QWidget,
)

from app.core import mistakes
from app.core.lesson import Lesson
from app.qt.colours import Colours
from app.qt.controls.labels import heading
from app.qt.controls.matrix_view import MatrixView
from app.qt.controls.updates import ShownUpdates
from app.qt.i18n import library_text, tr_args
from app.qt.state import RotationState
from app.qt.two_turns import ScrollingBody

#: The mistakes' English texts with their numbers taken out, for the translation.
MISTAKE_STRINGS = (
    QT_TRANSLATE_NOOP("freerot", "rotating about the origin instead of about the axis through u"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "Without T(−u) first and T(u) last the model turns about the parallel line through the origin. In the picture the ghost has the right attitude but stands shifted sideways, off the orbit circle around the drawn axis.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot", "u lies on the line through the origin along c (u is %1 or parallel to c)."
    ),
    QT_TRANSLATE_NOOP("freerot", "W = Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)   (T(u) and T(−u) left out)"),
    QT_TRANSLATE_NOOP("freerot", "T and T⁻¹ swapped"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "Moving by +u first carries the axis to %1u instead of to the origin, so the turn is about the parallel line through −u. The ghost has the right attitude but is shifted twice as far as in the origin mistake, to the other side of the origin.",
    ),
    QT_TRANSLATE_NOOP("freerot", "W = T(−u)·Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)·T(u)"),
    QT_TRANSLATE_NOOP("freerot", "the inverse rotation (Rᵀ, or θ's sign flipped)"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "Rz(−θ), or R transposed, turns the other way round the same axis: by the left-hand rule instead of the right-hand rule. The ghost lies on the orbit circle, as far from the start as the model but on the other side.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot", "θ is %1° or a half turn (±%2°), where a turn and its inverse agree."
    ),
    QT_TRANSLATE_NOOP("freerot", "W = T(u)·Rx(−α)·Ry(−β)·Rz(−θ)·Ry(β)·Rx(α)·T(−u) = M⁻¹"),
    QT_TRANSLATE_NOOP("freerot", "the sine signs in R_y flipped"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "R_y is the one elementary rotation with +sin above the diagonal; written like R_x and R_z it turns the other way, so Ry does not bring c onto Z and the turn is about another line. The ghost is turned about an axis tilted away from the drawn one.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot", "β is %1 (c1 = %2: c already lies in the YZ plane), so that R_y is the identity."
    ),
    QT_TRANSLATE_NOOP(
        "freerot", "W = T(u)·Rx(−α)·Ry(β)·Rz(θ)·Ry(−β)·Rx(α)·T(−u)   (Ry written as Ry(−β))"
    ),
    QT_TRANSLATE_NOOP("freerot", "degrees passed where radians are meant"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "cos and sin take radians: %1 read as radians is about %2°, i.e. %3° after whole turns. The ghost turns about the right axis but by an angle that looks unrelated to θ, often far round the orbit circle.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot", "θ in degrees, read as radians, is the same turn (as for θ = %1)."
    ),
    QT_TRANSLATE_NOOP("freerot", "W = T(u)·Rx(−α)·Ry(−β)·Rz(θ° read as radians)·Ry(β)·Rx(α)·T(−u)"),
    QT_TRANSLATE_NOOP("freerot", "c not made a unit vector before formula (%1)"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "Formula (%1) holds only for |c| = %2; with a longer c the matrix stretches along the axis and is not a rotation. The ghost is scaled, larger or smaller than the model, and no longer a rigid copy of it.",
    ),
    QT_TRANSLATE_NOOP("freerot", "the typed c already has length %1 (or θ is %2)."),
    QT_TRANSLATE_NOOP(
        "freerot", "W = T(u)·((%1−cosθ)·c·cᵀ + cosθ·I + sinθ·[c]ₓ)·T(−u) with the typed, non-unit c"
    ),
    QT_TRANSLATE_NOOP("freerot", "α and β undone in the wrong order (Rx⁻¹ before Ry⁻¹)"),
    QT_TRANSLATE_NOOP(
        "freerot",
        "The alignments must be undone last-in first-out: Ry⁻¹ then Rx⁻¹. In the other order the model is not brought back to the axis's own frame, so the ghost is turned and tipped away from both the start and the right pose.",
    ),
    QT_TRANSLATE_NOOP("freerot", "α or β is %1, so that the two undoing turns commute."),
    QT_TRANSLATE_NOOP("freerot", "W = T(u)·Ry(−β)·Rx(−α)·Rz(θ)·Ry(β)·Rx(α)·T(−u)"),
    QT_TRANSLATE_NOOP(
        "freerot", "two turns composed in the wrong order (M₁·M₂ for “first M₁, then M₂”)"
    ),
    QT_TRANSLATE_NOOP(
        "freerot",
        "With column vectors the matrix nearest the point acts first, so M₁·M₂ does the second turn first. Turns about different axes do not commute: the ghost ends in another pose than the model after both turns.",
    ),
    QT_TRANSLATE_NOOP("freerot", "the two turns commute (the same axis line, or either angle %1)."),
    QT_TRANSLATE_NOOP(
        "freerot", "W = M₁·M₂ instead of M₂·M₁   (column vectors: the first turn stands rightmost)"
    ),
    QT_TRANSLATE_NOOP(
        "freerot",
        "the two turns commute: one of them is by %1° (or whole turns) and leaves every point where it is.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot",
        "the two turns commute: they are about the same line, and turns about one line add up in either order.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot",
        "the two turns commute: both are half turns (%1°) about lines that meet at right angles, and each carries the other's line onto itself.",
    ),
)


class MistakePanel(QWidget):
    """The lesson's common mistake: its wrong matrix W beside the right M, marked where they differ.

    Parameters
    ----------
    state : RotationState
        Changed by the chooser, in one undo step.
    parent : QWidget, optional
    colours : Colours, optional
        The window's palette, whose wrong accent marks the entries; by default one of its own.
    second_turn : callable, optional
        The two-turns view's M₂ as a :class:`app.core.mistakes.Turn`, or None
        while there is none; "turn-order" needs it.
    """

    def __init__(
        self,
        state: RotationState,
        parent: QWidget | None = None,
        *,
        colours: Colours | None = None,
        second_turn: Callable[[], mistakes.Turn | None] = lambda: None,
    ) -> None:
        super().__init__(parent)
        self.state = state
        self.colours = colours if colours is not None else Colours(parent=self)
        self.second_turn = second_turn
        layout = QVBoxLayout(self)
        layout.addWidget(self._chooser_row())
        self.title = QLabel()
        self.title.setWordWrap(True)
        self.title.setTextFormat(Qt.TextFormat.RichText)
        layout.addWidget(self.title)
        self.formula = QLabel()
        self.formula.setWordWrap(True)
        self.formula.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        layout.addWidget(self.formula)
        self.explanation = QLabel()
        self.explanation.setWordWrap(True)
        layout.addWidget(self.explanation)
        self.matrices = self._matrices()
        layout.addWidget(self.matrices)
        self.verdict = QLabel()
        self.verdict.setWordWrap(True)
        self.verdict.setTextFormat(Qt.TextFormat.RichText)
        layout.addWidget(self.verdict)
        layout.addStretch(1)
        #: The reading shown now, or None without a mistake (or without its second turn).
        self.reading: mistakes.MistakeReading | None = None
        self.updates = ShownUpdates(self, state, self._on_lesson_change)
        self.colours.changed.connect(self.restyle)

    def _chooser_row(self) -> QWidget:
        row = QWidget()
        grid = QGridLayout(row)
        grid.setContentsMargins(0, 0, 0, 0)
        label = QLabel(self.tr("Mistake:"))
        self.chooser = QComboBox()
        self.chooser.setAccessibleName(self.tr("The common mistake shown"))
        self.chooser.addItem(self.tr("None"), None)
        for each in mistakes.MISTAKES:
            self.chooser.addItem(mistakes.standalone_title(library_text(each.title)), each.name)
        # The titles are long: the box keeps to the dock's width and the list shows them whole.
        self.chooser.setSizeAdjustPolicy(
            QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon
        )
        self.chooser.setMinimumContentsLength(12)
        label.setBuddy(self.chooser)
        self.chooser.activated.connect(
            lambda index: self.state.set_mistake(self.chooser.itemData(index))
        )
        grid.addWidget(label, 0, 0)
        grid.addWidget(self.chooser, 0, 1)
        grid.setColumnStretch(1, 1)
        return row

    def _matrices(self) -> QWidget:
        box = QWidget()
        grid = QVBoxLayout(box)
        grid.setContentsMargins(0, 0, 0, 0)
        grid.addWidget(
            heading(self.tr("W, the mistake's matrix (marked where it differs)"), wrap=True)
        )
        self.wrong = MatrixView(4, 4, name=self.tr("W, the mistake's matrix"))
        grid.addWidget(self.wrong)
        grid.addWidget(heading(self.tr("M, the right matrix"), wrap=True))
        self.right = MatrixView(4, 4, name=self.tr("M, the right matrix"))
        grid.addWidget(self.right)
        return box

    def restyle(self, *_: object) -> None:
        """Mark again in the current theme's and palette's colours."""
        self._show(self.state.lesson)

    def changeEvent(self, event: QEvent) -> None:  # noqa: N802 - Qt's name
        """Mark again for a new theme."""
        super().changeEvent(event)
        if event.type() == QEvent.Type.PaletteChange and hasattr(self, "updates"):
            self.restyle()

    def _on_lesson_change(self, lesson: Lesson) -> None:
        self._show(lesson)

    def _show(self, lesson: Lesson) -> None:
        with QSignalBlocker(self.chooser):
            self.chooser.setCurrentIndex(max(0, self.chooser.findData(lesson.mistake)))
        self.reading = None
        if lesson.mistake is None:
            self._say_none()
            return
        chosen = mistakes.mistake(lesson.mistake)
        self.title.setText(f"<b>{mistakes.standalone_title(library_text(chosen.title))}</b>")
        self.formula.setText(library_text(chosen.formula))
        self.explanation.setText(library_text(chosen.explanation))
        second = self.second_turn() if chosen.second_turn else None
        if chosen.second_turn and second is None:
            self.matrices.hide()
            self.verdict.setText(
                self.tr(
                    "This mistake needs a second turn: open Beyond the paper ▸ Two turns make one, "
                    "whose M₂ follows the lesson's turn M₁."
                )
            )
            return
        turn = mistakes.Turn(lesson.point, lesson.direction, lesson.angle)
        self.reading = mistakes.read_mistake(chosen.name, turn, second)
        self._show_reading(self.reading, mistakes.same_when_text(chosen.name, turn, second))

    def _show_reading(self, reading: mistakes.MistakeReading, same_when: str) -> None:
        if reading.same_as_right:
            self.matrices.hide()
            self.verdict.setText(
                tr_args(
                    self.tr("For this axis this mistake gives the right matrix: %1"),
                    library_text(same_when),
                )
            )
            return
        accent = self.colours.current.wrong_accent
        self.wrong.set_matrix(reading.wrong)
        self.right.set_matrix(reading.right)
        self.wrong.highlight(set(reading.differing), accent)
        self.right.highlight(set(reading.differing), accent)
        self.matrices.show()
        self.verdict.setText(
            tr_args(
                self.tr(
                    "%1 of the 16 entries differ: the ghost in the scene is where W puts the model."
                ),
                str(len(reading.differing)),
            )
        )

    def _say_none(self) -> None:
        self.title.setText(f"<b>{self.tr('No mistake shown')}</b>")
        self.formula.setText("")
        self.explanation.setText(
            self.tr(
                "Choose a common mistake to see its wrong matrix beside the right one, and its "
                "pose as a second ghost in the scene."
            )
        )
        self.matrices.hide()
        self.verdict.setText("")


def mistake_dock(
    panel: MistakePanel, window: QMainWindow, beside: QDockWidget, title: str
) -> QDockWidget:
    """``panel`` in a dock of ``window`` called ``title``, tabbed with ``beside`` and hidden."""
    dock = QDockWidget(title, window)
    dock.setObjectName("dock_mistakes")
    dock.setWidget(ScrollingBody(panel))
    window.addDockWidget(window.dockWidgetArea(beside), dock)
    window.tabifyDockWidget(beside, dock)
    dock.hide()
    return dock
