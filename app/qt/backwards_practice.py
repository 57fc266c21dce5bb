"""The paper run backwards in the Practice panel: its fields, its loan of the lesson, its scene.

*Where does it land* asks for a point's three coordinates; *find the turn* is
answered with the window's own axis and angle controls, so it takes over the
lesson; *which step is wrong* shows the seven step matrices, one of them
changed, and asks which. Not a view of its own: the Practice panel holds
these pieces, and the window hands the scene's side to :class:`BackwardsScene`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import NDArray
from PySide6.QtCore import QObject, Signal
from PySide6.QtWidgets import (
    QButtonGroup,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QSizePolicy,
    QVBoxLayout,
    QWidget,
)

from app.core.lesson import Lesson
from app.core.practice import parse_number
from app.qt.controls import accessible
from app.qt.controls.labels import heading, monospace
from app.qt.controls.matrix_view import MatrixView
from app.qt.i18n import tr_args
from app.qt.state import RotationState
from app.scene.parts.backwards import BackwardsWords
from app.scene.scene import Scene

FloatArray = NDArray[np.float64]

#: What an answer field holds, as the panel's other fields (``FIELD_LIMIT`` there).
LAND_FIELD_LIMIT = 400
#: The steps of the composite, as many as the step kind shows.
STEP_COUNT = 7


class LessonLoan:
    """The lesson put aside while an exercise takes over the axis, and given back after.

    The exercise's lesson goes through the state, one undo step like any other,
    so Edit ▸ Undo also brings the lesson back; :meth:`give_back` does so in one.

    Parameters
    ----------
    state : RotationState
    """

    def __init__(self, state: RotationState) -> None:
        self.state = state
        #: The lesson as it was before the first exercise took it over, or None.
        self.saved: Lesson | None = None

    @property
    def on_loan(self) -> bool:
        """Whether an exercise has the lesson now."""
        return self.saved is not None

    def lend(self, lesson: Lesson) -> None:
        """Show ``lesson``, keeping the one it replaces unless an exercise already had it."""
        if self.saved is None:
            self.saved = self.state.lesson
        self.state.set_lesson(lesson)

    def give_back(self) -> None:
        """Show the lesson put aside again, if any."""
        saved, self.saved = self.saved, None
        if saved is not None:
            self.state.set_lesson(saved)


class LandFields(QWidget):
    """The three coordinates of where p lands, each read as the other answers are.

    Signals
    -------
    typed(object)
        The point as typed, a tuple of 3 floats, or None while a field cannot be read.
    """

    typed = Signal(object)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        grid = QGridLayout(self)
        grid.setContentsMargins(0, 0, 0, 0)
        self.fields: list[QLineEdit] = []
        for index, name in enumerate("xyz"):
            field = QLineEdit()
            field.setMaxLength(LAND_FIELD_LIMIT)
            field.setFont(monospace())
            field.setPlaceholderText(name)
            accessible.name(
                field,
                tr_args(self.tr("Where p lands, %1"), name),
                self.tr("A number, a fraction or a root; Enter checks"),
            )
            field.textChanged.connect(lambda _text: self.typed.emit(self.point()))
            grid.addWidget(QLabel(f"{name}′"), 0, 2 * index)
            grid.addWidget(field, 0, 2 * index + 1)
            grid.setColumnStretch(2 * index + 1, 1)
            self.fields.append(field)

    def texts(self) -> list[str]:
        """What is typed, x, y and z."""
        return [field.text() for field in self.fields]

    def point(self) -> tuple[float, float, float] | None:
        """The point typed, or None while a field is empty or cannot be read."""
        try:
            x, y, z = (parse_number(text, "p′") for text in self.texts())
        except ValueError:
            return None
        return (x, y, z)

    def fill(self, point: Sequence[float], decimals: int = 4) -> None:
        """Type ``point`` into the fields."""
        for field, value in zip(self.fields, point, strict=True):
            field.setText(f"{float(value):.{decimals}f}".rstrip("0").rstrip(".") or "0")


class StepChoice(QWidget):
    """The seven step matrices, in the order they act, and a button for each to name it.

    Signals
    -------
    chosen(int)
        The step picked, 1 to 7.
    """

    chosen = Signal(int)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(QLabel(self.tr("The wrong step is:")))
        row = QHBoxLayout()
        self.group = QButtonGroup(self)
        self.group.setExclusive(True)
        self.buttons: list[QPushButton] = []
        for step in range(1, STEP_COUNT + 1):
            button = QPushButton(str(step))
            button.setCheckable(True)
            button.setSizePolicy(QSizePolicy.Policy.Minimum, QSizePolicy.Policy.Fixed)
            button.setMinimumWidth(2 * button.fontMetrics().horizontalAdvance("00"))
            accessible.name(
                button, tr_args(self.tr("Step %1"), step), self.tr("Names this step as the wrong one")
            )
            self.group.addButton(button, step)
            row.addWidget(button)
            self.buttons.append(button)
        self.group.idClicked.connect(self.chosen.emit)
        layout.addLayout(row)
        self.headings: list[QLabel] = []
        self.matrices: list[MatrixView] = []
        for step in range(1, STEP_COUNT + 1):
            title = heading("", wrap=True)
            matrix = MatrixView(4, 4, name=tr_args(self.tr("Step %1"), step))
            layout.addWidget(title)
            layout.addWidget(matrix)
            self.headings.append(title)
            self.matrices.append(matrix)

    def show_steps(self, factors: Sequence[FloatArray], names: Sequence[str]) -> None:
        """Show each step's matrix under its number and name; none picked."""
        for step, (title, matrix, factor, name) in enumerate(
            zip(self.headings, self.matrices, factors, names, strict=True), start=1
        ):
            title.setText(f"<b>{tr_args(self.tr('Step %1: %2'), step, name)}</b>")
            matrix.set_matrix(np.asarray(factor, dtype=np.float64))
        self.group.setExclusive(False)
        for button in self.buttons:
            button.setChecked(False)
        self.group.setExclusive(True)

    def step(self) -> int | None:
        """The step picked, or None."""
        picked = self.group.checkedId()
        return picked if picked > 0 else None


class BackwardsScene(QObject):
    """What the scene shows of the backwards exercise posed in the panel.

    Parameters
    ----------
    scene : Scene
    render : callable
        Asks for the scene to be drawn again, soon.
    parent : QObject, optional
    """

    def __init__(
        self, scene: Scene, render: Callable[[], None], parent: QObject | None = None
    ) -> None:
        super().__init__(parent)
        self.scene, self.render = scene, render
        scene.backwards.words = BackwardsWords(
            marked=self.tr("p"), landing=self.tr("your p′"), target=self.tr("target")
        )

    def show_exercise(self, kind: str | None, marked: Sequence[float], target: FloatArray) -> None:
        """Draw what ``kind`` shows (None for nothing), p at ``marked``, the pose M = ``target``."""
        self.scene.backwards.show_exercise(kind, marked, target)
        self.render()

    def show_landing(self, point: Sequence[float] | None) -> None:
        """Put the typed landing in the scene, or take it away."""
        self.scene.backwards.set_landing(point)
        self.render()
