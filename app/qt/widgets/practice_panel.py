"""Practice mode: work out R, or α and β, by hand, and have each entry checked."""

from __future__ import annotations

import html

from PySide6.QtCore import QT_TRANSLATE_NOOP, QEvent, QObject, QSignalBlocker, QSize, Qt
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QSizePolicy,
    QVBoxLayout,
    QWidget,
)

from app.core.backwards import BACKWARDS_KINDS, BackwardsExercise
from app.core.formatting import number
from app.core.palette import DEFAULT, Palette
from app.core.practice import (
    ANSWER_LIMIT,
    ENTRY_DECIMALS,
    INPUT_HELP,
    Exercise,
    PracticeSession,
    Verdict,
    check_angles,
    check_matrix,
)
from app.qt import theme
from app.qt.backwards_practice import BackwardsPractice
from app.qt.colours import Colours
from app.qt.controls import accessible
from app.qt.controls.labels import heading, monospace
from app.qt.controls.narrow import cut_titles
from app.qt.i18n import library_text, tr_args
from app.qt.state import RotationState
from app.qt.texts import verdict_text


def field_style(correct: bool, palette: Palette = DEFAULT) -> str:
    """The style of a checked answer field: shaded, and framed solid (right) or dashed (wrong).

    The frame's line tells right from wrong where its colour cannot; the field's
    tooltip and the feedback say which in words.
    """
    accent = palette.right_accent if correct else palette.wrong_accent
    background, text = theme.shade(accent)
    wrong_ink, right_ink = palette.inks(theme.is_dark())
    border = f"2px solid {right_ink}" if correct else f"2px dashed {wrong_ink}"
    return f"background: {background}; color: {text}; border: {border};"


#: What an answer field holds: more than is read, so that a long answer is refused by its
#: length rather than cut to one that reads, and little enough that Qt lays out a pasted page,
#: cut to it, at once (32 767 characters, Qt's default, took 100 ms a field to draw).
FIELD_LIMIT = 4 * ANSWER_LIMIT

KIND_TITLES = {
    "matrix": QT_TRANSLATE_NOOP("PracticePanel", "the matrix R"),
    "angles": QT_TRANSLATE_NOOP("PracticePanel", "the composite's α and β"),
    "land": QT_TRANSLATE_NOOP("PracticePanel", "where does it land"),
    "turn": QT_TRANSLATE_NOOP("PracticePanel", "the turn, from two poses"),
    "step": QT_TRANSLATE_NOOP("PracticePanel", "which step is wrong"),
}


class NarrowButton(QPushButton):
    """A button as wide as its sign and a little room, in whatever type it is set.

    A fixed width measured once was too narrow for its sign in presentation's larger type.
    """

    def __init__(self, text: str, parent: QWidget | None = None) -> None:
        super().__init__(text, parent)
        self.setSizePolicy(QSizePolicy.Policy.Fixed, QSizePolicy.Policy.Fixed)

    def sizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        """The sign's width and three line heights, at the button's type now."""
        metrics = self.fontMetrics()
        width = metrics.horizontalAdvance(self.text()) + 3 * metrics.height()
        return QSize(width, super().sizeHint().height())

    def minimumSizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        """No narrower than :meth:`sizeHint`."""
        return self.sizeHint()


class PracticePanel(QWidget):
    """An exercise, the fields for the answer, the verdicts and the session's score.

    The exercise does not change the lesson, so the matrix panel does not give
    the answer away; "Show in the scene" opens it as the lesson after a check.
    The paper run backwards (:class:`~app.qt.backwards_practice.BackwardsPractice`)
    puts the lesson aside where it needs the scene, and gives it back after.

    Parameters
    ----------
    state : RotationState
    session : PracticeSession, optional
        The series of exercises; pass a seeded one for a repeatable series.
    parent : QWidget, optional
    colours : Colours, optional
        The window's palette, which the panel follows; by default one of its own.
    """

    def __init__(
        self,
        state: RotationState,
        session: PracticeSession | None = None,
        parent: QWidget | None = None,
        *,
        colours: Colours | None = None,
    ) -> None:
        super().__init__(parent)
        self.state = state
        self.colours = colours if colours is not None else Colours(parent=self)
        self.session = session if session is not None else PracticeSession()
        layout = QVBoxLayout(self)
        layout.addLayout(self._kind_row())
        layout.addLayout(self._start_row())
        layout.addWidget(self._statement_label())
        layout.addWidget(self._matrix_fields())
        layout.addWidget(self._angle_fields())
        self.feedback = QLabel()
        self.backwards = BackwardsPractice(
            state,
            self.session.score,
            self.statement,
            self.feedback,
            self.colours,
            field_style,
            self,
        )
        layout.addWidget(self.backwards.land)
        layout.addWidget(self.backwards.steps.picker)
        actions = self._action_buttons()
        layout.addLayout(self._degree_row())
        layout.addLayout(actions)
        self._add_messages(layout)

        self._checked: list[tuple[QLineEdit, bool]] = []
        self._wrong: list[str] = []
        self._last_field: QLineEdit | None = None
        self.backwards.mistake_requested.connect(lambda _name: self._show_score())
        for field in [self.alpha, self.beta, *(f for row in self.entries for f in row)]:
            field.installEventFilter(self)
        for field in self.backwards.land.fields:
            field.returnPressed.connect(self.check)
        self.kind.currentIndexChanged.connect(lambda _: self.new_exercise())
        self.new_exercise()
        self.colours.changed.connect(self.restyle)

    def _kind_row(self) -> QHBoxLayout:
        """What to find: the matrix R, or the composite's α and β."""
        row = QHBoxLayout()
        row.addWidget(QLabel(self.tr("Find")))
        self.kind = QComboBox()
        for kind, title in KIND_TITLES.items():
            self.kind.addItem(self.tr(str(title)), kind)
        row.addWidget(cut_titles(self.kind), 1)
        accessible.name(self.kind, self.tr("Find"), self.tr("What the exercise asks for"))
        return row

    def _start_row(self) -> QHBoxLayout:
        """Whether exercises use round numbers, and the button that poses the next one."""
        row = QHBoxLayout()
        self.presets = QCheckBox(self.tr("Round numbers"))
        self.presets.setToolTip(
            self.tr("Axes such as (1, 2, 2) and (2, 3, 6), whose lengths are whole")
        )
        self.presets.setChecked(True)
        row.addWidget(self.presets)
        self.new_button = QPushButton(self.tr("New exercise"))
        self.new_button.clicked.connect(self.new_exercise)
        row.addWidget(self.new_button)
        return row

    def _statement_label(self) -> QLabel:
        """The exercise's statement, a little larger than the text around it."""
        self.statement = QLabel()
        self.statement.setWordWrap(True)
        font = self.statement.font()
        font.setPointSizeF(font.pointSizeF() * 1.1)
        self.statement.setFont(font)
        return self.statement

    def _matrix_fields(self) -> QWidget:
        """The 3 × 3 fields of the answer R, row by row, each checked by Enter."""
        self.matrix_box = QWidget()
        grid = QGridLayout(self.matrix_box)
        grid.setContentsMargins(0, 0, 0, 0)
        self.entries: list[list[QLineEdit]] = []
        for i in range(3):
            row = []
            for j in range(3):
                field = QLineEdit()
                field.setMaxLength(FIELD_LIMIT)
                field.setFont(monospace())
                field.setPlaceholderText(f"r{i + 1}{j + 1}")
                accessible.name(
                    field,
                    tr_args(self.tr("Your R, row %1, column %2"), i + 1, j + 1),
                    self.tr("A number, a fraction or a root; Enter checks"),
                )
                field.returnPressed.connect(self.check)
                grid.addWidget(field, i, j)
                row.append(field)
            self.entries.append(row)
        return self.matrix_box

    def _angle_fields(self) -> QWidget:
        """The fields of the answers α and β, each beside its name."""
        self.angles_box = QWidget()
        angles = QGridLayout(self.angles_box)
        angles.setContentsMargins(0, 0, 0, 0)
        self.alpha = QLineEdit()
        self.beta = QLineEdit()
        named = ((self.tr("α (degrees)"), self.alpha), (self.tr("β (degrees)"), self.beta))
        for index, (name, angle_field) in enumerate(named):
            angle_field.setMaxLength(FIELD_LIMIT)
            angles.addWidget(QLabel(name), index, 0)
            angle_field.setFont(monospace())
            accessible.name(angle_field, name, self.tr("Enter checks"))
            angle_field.returnPressed.connect(self.check)
            angles.addWidget(angle_field, index, 1)
        return self.angles_box

    def _action_buttons(self) -> QGridLayout:
        """Check, Reveal the answer and Show in the scene."""
        # Two rows: three buttons in one are wider than a side dock on a 1024-pixel projector.
        actions = QGridLayout()
        self.check_button = QPushButton(self.tr("Check"))
        self.check_button.setDefault(True)
        self.check_button.clicked.connect(self.check)
        self.reveal_button = QPushButton(self.tr("Reveal the answer"))
        self.reveal_button.clicked.connect(self.reveal)
        self.show_button = QPushButton(self.tr("Show in the scene"))
        self.show_button.setToolTip(
            self.tr("Open this exercise as the lesson: the panels then show R")
        )
        self.show_button.clicked.connect(self.show_in_scene)
        actions.addWidget(self.check_button, 0, 0)
        actions.addWidget(self.reveal_button, 0, 1)
        actions.addWidget(self.show_button, 1, 0, 1, 2)
        return actions

    def _add_messages(self, layout: QVBoxLayout) -> None:
        """What may be typed, the verdicts, and the session's score, at the foot of the panel."""
        self.tolerance = QLabel()
        self.tolerance.setWordWrap(True)
        layout.addWidget(self.tolerance)
        self.input_help = QLabel(library_text(INPUT_HELP))
        self.input_help.setWordWrap(True)
        self.input_help.setTextFormat(Qt.TextFormat.PlainText)
        layout.addWidget(self.input_help)
        self.feedback.setWordWrap(True)
        self.feedback.setTextFormat(Qt.TextFormat.RichText)
        layout.addWidget(self.feedback)
        layout.addWidget(self.backwards.mistake_button)
        layout.addWidget(self.backwards.loan_note)
        layout.addWidget(self.backwards.leave_button)
        self.backwards.leave_button.clicked.connect(self._after_leaving)
        layout.addWidget(self.backwards.steps)
        layout.addWidget(heading(self.tr("This session")))
        self.score = QLabel(library_text(self.session.score.text()))
        layout.addWidget(self.score)
        layout.addStretch(1)

    def _degree_row(self) -> QHBoxLayout:
        """The ° button, for keyboards without the sign, and what it does."""
        row = QHBoxLayout()
        self.degree_button = NarrowButton("°")
        self.degree_note = QLabel(self.tr("types °, as in cos(30°)"))
        # It leaves the focus in the answer field, where the sign goes.
        self.degree_button.setFocusPolicy(Qt.FocusPolicy.NoFocus)
        self.degree_button.setToolTip(self.tr("Type ° into the answer field; deg does the same"))
        accessible.name(
            self.degree_button,
            self.tr("Degree sign"),
            self.tr("Types ° at the cursor of the answer field last used"),
        )
        self.degree_button.clicked.connect(self.type_degree)
        row.addWidget(self.degree_button)
        row.addWidget(self.degree_note, 1)
        return row

    def type_degree(self) -> None:
        """Type ° at the cursor of the answer field that had the focus last, or the first."""
        fields = self.fields
        if not fields:
            return
        field = self._last_field if self._last_field in fields else fields[0]
        field.insert("°")
        field.setFocus()

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        """Remember the answer field last focused, for the ° button."""
        if event.type() == QEvent.Type.FocusIn and isinstance(watched, QLineEdit):
            self._last_field = watched
        return super().eventFilter(watched, event)

    @property
    def fields(self) -> list[QLineEdit]:
        """The answer fields of the current kind of exercise."""
        backwards = self.backwards.exercise
        if backwards is not None:
            return list(self.backwards.land.fields) if backwards.kind == "land" else []
        exercise = self.session.exercise
        if exercise is not None and exercise.kind == "angles":
            return [self.alpha, self.beta]
        return [field for row in self.entries for field in row]

    def new_exercise(self) -> None:
        """Pose the next exercise of the chosen kind."""
        kind = self.kind.currentData()
        if kind in BACKWARDS_KINDS:
            self.backwards.new(kind, self.session.rng)
            self._show_kind(kind)
            return
        self.pose(self.session.new(kind, self.presets.isChecked()))

    def _show_kind(self, kind: str) -> None:
        """The fields, buttons and notes of ``kind``, and no others."""
        with QSignalBlocker(self.kind):
            self.kind.setCurrentIndex(self.kind.findData(kind))
        forwards = kind not in BACKWARDS_KINDS
        self.matrix_box.setVisible(kind == "matrix")
        self.angles_box.setVisible(kind == "angles")
        self.backwards.land.setVisible(kind == "land")
        self.backwards.steps.setVisible(kind == "step")
        self.backwards.steps.picker.setVisible(kind == "step")
        self.presets.setVisible(forwards)
        self.degree_button.setVisible(forwards)
        self.degree_note.setVisible(forwards)
        self.input_help.setVisible(kind in ("matrix", "angles", "land"))
        self.show_button.setVisible(kind != "turn")
        self.tolerance.setVisible(kind == "matrix")
        self._checked = []
        fields = self.fields
        (fields[0] if fields else self.check_button).setFocus()

    def _after_leaving(self) -> None:
        # The lesson is back: what is posed now is a matrix to find, as at the start.
        self.kind.setCurrentIndex(self.kind.findData("matrix"))

    def pose(self, exercise: Exercise | BackwardsExercise) -> None:
        """Show ``exercise`` as the current one, with empty answer fields."""
        if isinstance(exercise, BackwardsExercise):
            self.backwards.pose(exercise)
            self._show_kind(exercise.kind)
            return
        if self.backwards.exercise is not None or self.backwards.loan.on_loan:
            self.backwards.leave()
        self.session.start(exercise)
        kind = exercise.kind
        self.statement.setText(library_text(exercise.statement()))
        self._show_kind(kind)
        for field in [*self.alpha_beta(), *(f for row in self.entries for f in row)]:
            field.clear()
            field.setStyleSheet("")
            field.setToolTip("")
        # The statement says how close an answer must be; this, what may be typed.
        self.tolerance.setText(
            self.tr(
                "Fractions and roots are fine: 1/3, -2/3, sqrt(3)/2, √2/2, ½; "
                "so is a decimal comma (0,5)."
            )
        )
        self.feedback.setText("")

    def alpha_beta(self) -> tuple[QLineEdit, QLineEdit]:
        """The two angle fields."""
        return self.alpha, self.beta

    def check(self) -> None:
        """Check the typed answer, colour each field and count the try."""
        if self.backwards.exercise is not None:
            self.backwards.check()
            self._show_score()
            return
        exercise = self.session.exercise
        if exercise is None:
            return
        verdicts: tuple[Verdict, ...]
        if exercise.kind == "angles":
            verdicts = check_angles(exercise, self.alpha.text(), self.beta.text())
        else:
            verdicts = check_matrix(exercise, [[f.text() for f in row] for row in self.entries])
        for field, verdict in zip(self.fields, verdicts, strict=True):
            # Rich text, so that Qt does not guess: what was typed is escaped, never markup.
            message = verdict_text(verdict.message) if verdict.message else ""
            field.setToolTip(f"<p>{html.escape(message)}</p>" if message else "")
        self._checked = [(field, v.correct) for field, v in zip(self.fields, verdicts, strict=True)]
        self.session.submit(verdicts)
        self._wrong = [
            html.escape(verdict_text(verdict.message))
            for verdict in verdicts
            if not verdict.correct
        ]
        self.restyle()
        self._show_score()

    def _show_score(self) -> None:
        self.score.setText(library_text(self.session.score.text()))

    def restyle(self, *_: object) -> None:
        """Mark the checked fields and the verdict in the current theme's and palette's colours."""
        backwards = getattr(self, "backwards", None)
        if backwards is not None and backwards.exercise is not None:
            backwards.restyle()
            return
        checked = getattr(self, "_checked", [])
        for field, correct in checked:
            field.setStyleSheet(field_style(correct, self.colours.current))
        if not checked:
            return
        wrong_ink, right_ink = self.colours.current.inks(theme.is_dark())
        if not self._wrong:
            self.feedback.setText(
                tr_args(
                    self.tr("<b style='color:%1'>✓ All right.</b> Try a new exercise."), right_ink
                )
            )
        else:
            self.feedback.setText(
                tr_args(
                    self.tr("<b style='color:%1'>✗ %2 not right yet:</b><br>"),
                    wrong_ink,
                    len(self._wrong),
                )
                + "<br>".join(self._wrong)
            )

    def changeEvent(self, event: QEvent) -> None:  # noqa: N802 - Qt's name
        """Mark again for a new theme."""
        super().changeEvent(event)
        if event.type() == QEvent.Type.PaletteChange:
            self.restyle()

    def reveal(self) -> None:
        """Fill in the answer; the exercise then no longer counts as solved."""
        if self.backwards.exercise is not None:
            self.backwards.reveal()
            self._show_score()
            return
        exercise = self.session.exercise
        if exercise is None:
            return
        self.session.give_up()
        if exercise.kind == "angles":
            for field, value in zip(self.alpha_beta(), exercise.alignment_angles, strict=True):
                field.setText(number(value, 2))
        else:
            answer = exercise.rotation
            for i, row in enumerate(self.entries):
                for j, field in enumerate(row):
                    field.setText(number(answer[i, j], ENTRY_DECIMALS))
        self._checked = []
        for field in self.fields:
            field.setStyleSheet("")
        self.feedback.setText(
            self.tr("The answer is filled in. Step through it in the Steps panel.")
        )
        self.score.setText(library_text(self.session.score.text()))

    def show_in_scene(self) -> None:
        """Open the exercise as the lesson, at the whole rotation."""
        if self.backwards.exercise is not None:
            self.backwards.show_in_scene()
            return
        exercise = self.session.exercise
        if exercise is None:
            return
        x, y, z = (float(v) for v in exercise.direction)
        self.state.set_lesson(
            self.state.lesson.replace(
                point=(0.0, 0.0, 0.0),
                direction=(x, y, z),
                angle=exercise.angle,
                step=0,
                fraction=1.0,
                orbit_point=None,
            )
        )
