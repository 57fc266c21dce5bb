"""The paper run backwards in the Practice panel: its fields, its loan of the lesson, its scene.

*Where does it land* asks for a point's three coordinates; *find the turn* is
answered with the window's own axis and angle controls, so it takes over the
lesson; *which step is wrong* shows the seven step matrices, one of them
changed, and asks which. Not a view of its own: the Practice panel holds
these pieces, and the window hands the scene's side to :class:`BackwardsScene`.
"""

from __future__ import annotations

import dataclasses
import html
import random
import re
from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import NDArray
from PySide6.QtCore import QT_TRANSLATE_NOOP, QObject, QSize, Signal, Slot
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

from app.core import mistakes
from app.core.answers import parse_number
from app.core.backwards import (
    LAND_TOLERANCE,
    STEP_NAMES,
    BackwardsExercise,
    Judgement,
    check_landing,
    check_step,
    check_turn,
    new_backwards_exercise,
    step_changes,
)
from app.core.formatting import TRUE_MINUS, number, shortest
from app.core.lesson import Lesson
from app.core.palette import Palette
from app.core.practice import Score
from app.qt import theme
from app.qt.colours import Colours
from app.qt.controls import accessible
from app.qt.controls.labels import heading, monospace
from app.qt.controls.matrix_view import MatrixView
from app.qt.i18n import library_text, tr_args
from app.qt.state import RotationState
from app.qt.texts import verdict_text
from app.scene.parts.backwards import BackwardsWords
from app.scene.scene import Scene

FloatArray = NDArray[np.float64]

#: The core's sentences with their numbers taken out, for the translation
#: (:func:`app.qt.i18n.library_text` puts the numbers back).
BACKWARDS_STRINGS = (
    QT_TRANSLATE_NOOP(
        "freerot",
        "You turned about the origin, not about the axis through u = (%1, %2, %3): the "
        "attitude is right, the position is not.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot",
        "You turned about another line: the axis is parallel to yours but passes through "
        "u = (%1, %2, %3).",
    ),
    QT_TRANSLATE_NOOP(
        "freerot",
        "You turned the other way round the axis: the inverse rotation (Rᵀ, or θ's sign "
        "flipped). Flip the sign of θ, or of c.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot", "That is no turn at all: θ is %1 (or a whole number of turns). Set θ too."
    ),
    QT_TRANSLATE_NOOP(
        "freerot",
        "That does not reach the end pose: your angle is %1° off and your direction %2° off.",
    ),
    QT_TRANSLATE_NOOP(
        "freerot", "Step %1 is right: it is T(−u), the translation by −u = (%2, %3, %4)."
    ),
    QT_TRANSLATE_NOOP("freerot", "Step %1 is right: it is Rx(α) with α = %2°."),
    QT_TRANSLATE_NOOP("freerot", "Step %1 is right: it is Ry(β) with β = %2°."),
    QT_TRANSLATE_NOOP("freerot", "Step %1 is right: it is Rz(θ) with θ = %2°."),
    QT_TRANSLATE_NOOP("freerot", "Step %1 is right: it is Ry(−β) with β = %2°."),
    QT_TRANSLATE_NOOP("freerot", "Step %1 is right: it is Rx(−α) with α = %2°."),
    QT_TRANSLATE_NOOP(
        "freerot", "Step %1 is right: it is T(u), the translation by u = (%2, %3, %4)."
    ),
    QT_TRANSLATE_NOOP("freerot", "T in place of T⁻¹ (or the reverse): the sign of u flipped"),
    QT_TRANSLATE_NOOP("freerot", "its angle's sign flipped"),
    QT_TRANSLATE_NOOP("freerot", "the sign of its sine terms flipped, the classic slip in R_y"),
    QT_TRANSLATE_NOOP(
        "freerot", "its neighbour's matrix in its place: Rx and Ry taken in the wrong order"
    ),
    QT_TRANSLATE_NOOP("freerot", "θ in degrees read as radians"),
)
#: A coordinate left empty, as the core says it.
_NOTHING = re.compile(r"^(?P<name>\S+): expected a number, got nothing$")

#: What an answer field holds, as the panel's other fields (``FIELD_LIMIT`` there).
LAND_FIELD_LIMIT = 400
#: The steps of the composite, as many as the step kind shows.
STEP_COUNT = 7
#: The room between the step matrices' columns and at their brackets, in pixels.
STEP_SPACING, STEP_MARGIN = 10, 8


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

    def forget(self) -> None:
        """Keep nothing put aside: a lesson was opened, and it is the one to show from now on."""
        self.saved = None

    def give_back(self) -> None:
        """Show the lesson put aside again, if any, unless another lesson was opened since.

        An exercise's lessons keep the title of the lesson put aside; a lesson of
        another title was opened from a file meanwhile, and stays.
        """
        saved, self.saved = self.saved, None
        if saved is not None and self.state.lesson.title == saved.title:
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
            field.setText(number(float(value), decimals).rstrip("0").rstrip(".") or "0")


class StepButton(QPushButton):
    """A button as narrow as its digit allows, so that seven fit across a narrow dock."""

    def minimumSizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        """The digit and a line height of room."""
        metrics = self.fontMetrics()
        width = metrics.horizontalAdvance(self.text()) + metrics.height()
        return QSize(width, super().sizeHint().height())

    def sizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        """As wide as the row gives it, from :meth:`minimumSizeHint` up."""
        return QSize(self.minimumSizeHint().width() * 2, super().sizeHint().height())


class StepChoice(QWidget):
    """The seven step matrices, in the order they act, and a button for each to name it.

    The buttons are :attr:`picker`, a widget of its own, which the panel lays out
    above its Check button and the verdict, so that both stay in view above the
    matrices' long column.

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
        self.picker = QWidget()
        column = QVBoxLayout(self.picker)
        column.setContentsMargins(0, 0, 0, 0)
        column.addWidget(QLabel(self.tr("The wrong step is:")))
        row = QHBoxLayout()
        column.addLayout(row)
        self.group = QButtonGroup(self)
        self.group.setExclusive(True)
        self.buttons: list[QPushButton] = []
        for step in range(1, STEP_COUNT + 1):
            button = StepButton(str(step))
            button.setCheckable(True)
            # Preferred, not a button's Minimum: the row may give it less than its hint.
            button.setSizePolicy(QSizePolicy.Policy.Preferred, QSizePolicy.Policy.Fixed)
            accessible.name(
                button,
                tr_args(self.tr("Step %1"), step),
                self.tr("Names this step as the wrong one"),
            )
            self.group.addButton(button, step)
            row.addWidget(button)
            self.buttons.append(button)
        self.group.idClicked.connect(self.chosen.emit)
        self.headings: list[QLabel] = []
        self.matrices: list[MatrixView] = []
        for step in range(1, STEP_COUNT + 1):
            title = heading("", wrap=True)
            # Two decimals, which every change shows in (the core makes none smaller), and
            # close columns: seven 4 × 4 matrices in a side dock as narrow as a projector's.
            matrix = MatrixView(4, 4, decimals=2, name=tr_args(self.tr("Step %1"), step))
            matrix.set_room(STEP_SPACING, STEP_MARGIN)
            layout.addWidget(title)
            layout.addWidget(matrix)
            self.headings.append(title)
            self.matrices.append(matrix)

    def show_steps(self, factors: Sequence[FloatArray], names: Sequence[str]) -> None:
        """Show each step's matrix under its number and name; none picked."""
        for step, (title, matrix, factor, name) in enumerate(
            zip(self.headings, self.matrices, factors, names, strict=True), start=1
        ):
            words = tr_args(self.tr("Step %1: %2"), step, name)
            title.setText(f"<b>{html.escape(words)}</b>")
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
        if self.scene.backwards.kind is not None:
            # A new axis, and a pose to reach that may stand far from the model: framed anew.
            self.scene.fit_camera(render=False)
        self.render()

    def show_landing(self, point: Sequence[float] | None) -> None:
        """Put the typed landing in the scene, or take it away."""
        self.scene.backwards.set_landing(point)
        self.render()


class ScoreKeeper:
    """Counts a backwards exercise into the session's score, as the session counts its own.

    Parameters
    ----------
    score : Score
        The session's tally, shared with the matrix and angle exercises.
    """

    def __init__(self, score: Score) -> None:
        self.score = score
        self._checks = 0
        # Solved or given up: later checks no longer count.
        self._closed = False

    def start(self) -> None:
        """A new exercise: nothing counted of it yet."""
        self._checks, self._closed = 0, False

    def submit(self, right: bool) -> None:
        """Count one check of the exercise."""
        if self._closed:
            return
        if self._checks == 0:
            self.score.exercises += 1
        self._checks += 1
        if right:
            self._closed = True
            self.score.solved += 1
            self.score.first_try += self._checks == 1

    def give_up(self) -> None:
        """Count the exercise as answered and not solved."""
        if self._closed:
            return
        if self._checks == 0:
            self.score.exercises += 1
        self._checks += 1
        self._closed = True


def step_mistake(exercise: BackwardsExercise) -> str | None:
    """The gallery mistake whose wrong matrix the shown steps make, if any (Rz(−θ): ``inverse``).

    The steps act from the first to the seventh, so their product is step 7 · … · step 1.
    """
    if exercise.kind != "step":
        return None
    product = np.linalg.multi_dot(exercise.factors()[::-1])
    for each in mistakes.MISTAKES:
        if not each.second_turn and np.allclose(
            mistakes.wrong_matrix(each.name, exercise.turn), product, atol=1e-9
        ):
            return each.name
    return None


def vector_text(vector: Sequence[float]) -> str:
    """A vector as the panel writes it: (1, −1, 0.5)."""
    return "(" + ", ".join(shortest(float(v)) for v in vector) + ")"


def exercise_lesson(base: Lesson, exercise: BackwardsExercise, angle: float) -> Lesson:
    """``base`` turned about the exercise's axis by ``angle``: the whole turn, no mistake shown."""
    x, y, z = (float(v) for v in exercise.point)
    a, b, c = (float(v) for v in exercise.direction)
    return base.replace(
        point=(x, y, z),
        direction=(a, b, c),
        angle=angle,
        step=0,
        fraction=1.0,
        swapped=0,
        orbit_point=None,
        probe_point=None,
        mistake=None,
        camera=None,
        camera_view=None,
    )


def start_lesson(base: Lesson) -> Lesson:
    """``base`` at rest about Z through the origin, with the start ghost: where *turn* begins."""
    lesson = exercise_lesson(base, _AT_REST, 0.0)
    return lesson.replace(view=dataclasses.replace(base.view, ghost=True))


#: The exercise a *turn* starts from: no turn at all, about Z through the origin.
_AT_REST = BackwardsExercise("turn", (0, 0, 0), (0, 0, 1), 0.0)


class BackwardsPractice(QObject):
    """A backwards exercise posed in the Practice panel: its fields, its check and its lesson.

    The panel lays out :attr:`land`, :attr:`steps`, :attr:`mistake_button` and
    :attr:`leave_button`, and hands the statement's and the verdict's labels over.

    Parameters
    ----------
    state : RotationState
    score : Score
        The session's tally.
    statement, feedback : QLabel
        The panel's, which the exercise writes in.
    colours : Colours
    field_style : callable
        ``field_style(correct, palette)``: the style of a checked answer field, as the panel's.
    parent : QObject, optional

    Signals
    -------
    shown(object, object, object)
        The kind shown (None for none), p and M, for the scene.
    landing_typed(object)
        The landing typed, or None.
    mistake_requested(str)
        A gallery mistake whose ghost was turned on, for its panel.
    """

    shown = Signal(object, object, object)
    landing_typed = Signal(object)
    mistake_requested = Signal(str)

    def __init__(
        self,
        state: RotationState,
        score: Score,
        statement: QLabel,
        feedback: QLabel,
        colours: Colours,
        field_style: Callable[[bool, Palette], str],
        parent: QObject | None = None,
    ) -> None:
        super().__init__(parent)
        self.state, self.statement, self.feedback, self.colours = (
            state,
            statement,
            feedback,
            colours,
        )
        self.field_style = field_style
        self.keeper = ScoreKeeper(score)
        self.loan = LessonLoan(state)
        self.exercise: BackwardsExercise | None = None
        self.judgement: Judgement | None = None
        #: The gallery mistake offered now by Show this mistake, or None.
        self.mistake: str | None = None
        #: Gives the point the next *land* exercise marks (a vertex of the model), or None.
        self.marked_point: Callable[[], tuple[float, float, float] | None] = lambda: None
        self.land = LandFields()
        self.land.typed.connect(self.landing_typed.emit)
        self.steps = StepChoice()
        self.mistake_button = QPushButton(self.tr("Show this mistake"))
        self.mistake_button.setToolTip(
            self.tr("Turn on this mistake's ghost in the scene, beside the right turn")
        )
        self.mistake_button.clicked.connect(self.show_mistake)
        self.leave_button = QPushButton(self.tr("Give the lesson back"))
        self.leave_button.setToolTip(self.tr("Leave the exercise and show the lesson it put aside"))
        self.leave_button.clicked.connect(self.leave)
        self.loan_note = QLabel()
        self.loan_note.setWordWrap(True)
        for widget in (
            self.land,
            self.steps,
            self.mistake_button,
            self.leave_button,
            self.loan_note,
            self.steps.picker,
        ):
            widget.hide()

    def new(self, kind: str, rng: random.Random) -> BackwardsExercise:
        """Pose a new exercise of ``kind``, drawn with ``rng``."""
        marked = self.marked_point() if kind == "land" else None
        exercise = new_backwards_exercise(kind, rng, marked)
        self.pose(exercise)
        return exercise

    def pose(self, exercise: BackwardsExercise) -> None:
        """Show ``exercise``: its statement, its fields, its lesson and its scene."""
        self.exercise, self.judgement, self.mistake = exercise, None, None
        self.keeper.start()
        kind = exercise.kind
        base = self.loan.saved if self.loan.saved is not None else self.state.lesson
        # A zero-width space after each dot: the long product may break there in a narrow dock.
        self.statement.setText(self._statement(exercise).replace("·", "·\u200b"))
        self.land.setVisible(kind == "land")
        self.steps.setVisible(kind == "step")
        self.steps.picker.setVisible(kind == "step")
        for field in self.land.fields:
            field.clear()
            field.setStyleSheet("")
            field.setToolTip("")
        if kind == "step":
            self.steps.show_steps(exercise.factors(), STEP_NAMES)
        self.mistake_button.hide()
        self.feedback.setText("")
        if kind == "land":
            # At rest: turned by θ, p would stand where it lands and give the answer away.
            self.loan.lend(exercise_lesson(base, exercise, 0.0))
        elif kind == "turn":
            self.loan.lend(start_lesson(base))
        else:
            self.loan.give_back()
        self.shown.emit(kind, exercise.marked, exercise.transform())
        self._show_loan()

    def _statement(self, exercise: BackwardsExercise) -> str:
        u, c = vector_text(exercise.point), vector_text(exercise.direction)
        if exercise.kind == "land":
            return tr_args(
                self.tr(
                    "Turn by θ = %1° about the axis through u = %2 along c = %3. Where does "
                    "the marked point p = %4 land? Type x, y and z of M·p: right within %5 of "
                    "where it lands. The model is shown at rest."
                ),
                f"{exercise.angle:g}",
                u,
                c,
                vector_text(exercise.marked),
                f"{LAND_TOLERANCE:g}",
            )
        if exercise.kind == "turn":
            return self.tr(
                "The grey ghost is the start pose and the ghost marked “target” the end pose. "
                "Find the turn from one to the other: set u, c and θ with the window's axis and "
                "angle controls until the model covers the target, then Check. Any u on the "
                "axis, −c with −θ, and θ + 360° are right."
            )
        return tr_args(
            self.tr(
                "The turn by θ = %1° about the axis through u = %2 along c = %3 is "
                "M = T(u)·Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)·T(−u), seven steps applied from "
                "step 1, T(−u), to step 7, T(u). One step's matrix below is wrong: which?"
            ),
            f"{exercise.angle:g}",
            u,
            c,
        )

    def _show_loan(self) -> None:
        on_loan = self.loan.on_loan
        self.leave_button.setVisible(on_loan)
        self.loan_note.setVisible(on_loan)
        self.loan_note.setText(
            self.tr(
                "Your lesson is put aside while you practise: Give the lesson back, or an "
                "exercise of the matrix or the angles, shows it again."
            )
        )

    @Slot()
    def lesson_opened(self) -> None:
        """A lesson opened from a file: nothing is given back over it, by title or otherwise."""
        self.loan.forget()
        self._show_loan()

    def leave(self) -> None:
        """End the exercise: the scene shows none of it, and the lesson put aside comes back."""
        self.exercise, self.judgement, self.mistake = None, None, None
        self.shown.emit(None, (0.0, 0.0, 0.0), np.eye(4))
        self.loan.give_back()
        self._show_loan()
        self.mistake_button.hide()

    def check(self) -> None:
        """Judge the answer: the typed landing, the window's u, c and θ, or the step picked."""
        exercise = self.exercise
        if exercise is None:
            return
        if exercise.kind == "land":
            judgement = check_landing(exercise, self.land.texts())
        elif exercise.kind == "turn":
            lesson = self.state.lesson
            judgement = check_turn(exercise, lesson.point, lesson.direction, lesson.angle)
        else:
            step = self.steps.step()
            if step is None:
                self.feedback.setText(self.tr("Pick the step you think is wrong, then Check."))
                return
            judgement = check_step(exercise, step)
        self.judgement = judgement
        self.mistake = judgement.mistake if not judgement.correct else None
        if judgement.correct and exercise.kind == "step":
            self.mistake = step_mistake(exercise)
        self.keeper.submit(judgement.correct)
        if exercise.kind == "land":
            self.landing_typed.emit(self.land.point())
            if judgement.correct:
                # p now travels to where it lands, onto the student's marker.
                self.state.set_angle(exercise.angle)
        self.mistake_button.setVisible(self.mistake is not None)
        self.restyle()

    def restyle(self) -> None:
        """Write the verdict and mark the landing's fields in the theme's and palette's colours."""
        exercise, judgement = self.exercise, self.judgement
        if exercise is None or judgement is None:
            return
        wrong_ink, right_ink = self.colours.current.inks(theme.is_dark())
        if exercise.kind == "land":
            for field in self.land.fields:
                field.setStyleSheet(self.field_style(judgement.correct, self.colours.current))
        if not judgement.correct:
            message = html.escape(self._wrong_text(exercise, judgement))
            head = tr_args(self.tr("<b style='color:%1'>✗ Not right yet.</b>"), wrong_ink)
            self.feedback.setText(f"{head} {message}")
            return
        self.feedback.setText(
            tr_args(
                self.tr("<b style='color:%1'>✓ Right.</b> %2"), right_ink, self._right(exercise)
            )
        )

    def _wrong_text(self, exercise: BackwardsExercise, judgement: Judgement) -> str:
        """What is wrong, in the interface's language."""
        if exercise.kind == "land" and judgement.distance is not None:
            text = tr_args(
                self.tr(
                    "p does not land there: your point is %1 from where it lands, and within "
                    "%2 counts."
                ),
                number(judgement.distance, 3, minus=TRUE_MINUS),
                f"{LAND_TOLERANCE:g}",
            )
            if judgement.mistake is not None:
                chosen = mistakes.mistake(judgement.mistake)
                # Its title only: the Mistakes panel, a click away, says why.
                text += " " + tr_args(
                    self.tr("That is where p lands with a common mistake: %1."),
                    library_text(chosen.title),
                )
            return text
        empty = _NOTHING.match(judgement.message)
        if empty is not None:
            return tr_args(self.tr("%1: expected a number, got nothing"), empty["name"])
        return verdict_text(judgement.message)

    def _right(self, exercise: BackwardsExercise) -> str:
        if exercise.kind == "land":
            return tr_args(
                self.tr("p lands at %1: the scene now turns the model onto your point."),
                vector_text([round(float(v), 4) for v in exercise.landing()]),
            )
        if exercise.kind == "turn":
            return self.tr("Your turn takes the model onto the target.")
        return self._changed_step(exercise)

    def _changed_step(self, exercise: BackwardsExercise) -> str:
        change = step_changes().get(exercise.wrong_change, "")
        text = tr_args(
            self.tr("Step %1 was changed: %2."), exercise.wrong_step, library_text(change)
        )
        matched = step_mistake(exercise)
        if matched is not None:
            text += " " + tr_args(
                self.tr("The seven steps then make a common mistake's matrix: %1."),
                library_text(mistakes.mistake(matched).title),
            )
        return html.escape(text)

    def reveal(self) -> None:
        """Give the answer in the fields or the window's controls; the exercise no longer counts."""
        exercise = self.exercise
        if exercise is None:
            return
        self.keeper.give_up()
        self.judgement = None
        if exercise.kind == "land":
            self.land.fill(exercise.landing().tolist())
            self.landing_typed.emit(self.land.point())
            self.state.set_angle(exercise.angle)
            text = self.tr("The answer is filled in, and the model turned: p is on it.")
        elif exercise.kind == "turn":
            self.loan.lend(self._answer_lesson(exercise))
            text = tr_args(
                self.tr(
                    "The answer is set in the axis and angle controls: u = %1, c = %2, θ = %3°."
                ),
                vector_text(exercise.point),
                vector_text(exercise.direction),
                f"{exercise.angle:g}",
            )
        else:
            self.steps.buttons[exercise.wrong_step - 1].setChecked(True)
            text = self._changed_step(exercise)
            self.mistake = step_mistake(exercise)
            self.mistake_button.setVisible(self.mistake is not None)
        self.feedback.setText(text)

    def _answer_lesson(self, exercise: BackwardsExercise) -> Lesson:
        base = self.loan.saved if self.loan.saved is not None else self.state.lesson
        view = dataclasses.replace(self.state.lesson.view, ghost=True)
        return exercise_lesson(base, exercise, exercise.angle).replace(view=view)

    def show_in_scene(self) -> None:
        """Show the exercise's turn whole: the model where M puts it."""
        exercise = self.exercise
        if exercise is None:
            return
        if exercise.kind == "land":
            self.state.set_angle(exercise.angle)
        else:
            self.loan.lend(self._answer_lesson(exercise))
        self._show_loan()

    def show_mistake(self) -> None:
        """Turn on the ghost of the mistake the answer matched, beside the exercise's right turn.

        The right turn then shows, so the exercise no longer counts.
        """
        exercise, name = self.exercise, self.mistake
        if exercise is None or name is None:
            return
        self.keeper.give_up()
        self.loan.lend(self._answer_lesson(exercise).replace(mistake=name))
        self._show_loan()
        self.mistake_button.hide()
        self.mistake_requested.emit(name)
        self.feedback.setText(
            self.feedback.text()
            + "<br>"
            + html.escape(
                self.tr(
                    "The scene shows the mistake's ghost beside the right turn, so this "
                    "exercise no longer counts."
                )
            )
        )
