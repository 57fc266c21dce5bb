"""Beyond the paper: two turns made one, and a matrix read back as an axis.

A panel beside the scene and a dialog. Each reads a rigid motion as a screw
(``app.core.screws``) and draws its axis in the scene while open; the lesson
changes only when asked ("Use as the lesson's axis").
"""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import QCoreApplication, QEvent, QObject, QSignalBlocker, QSize, Qt, Signal
from PySide6.QtGui import QHideEvent, QShowEvent
from PySide6.QtWidgets import (
    QApplication,
    QCheckBox,
    QDialog,
    QDialogButtonBox,
    QDockWidget,
    QDoubleSpinBox,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QMainWindow,
    QPlainTextEdit,
    QPushButton,
    QScrollArea,
    QSizePolicy,
    QVBoxLayout,
    QWidget,
)

import freerot as fr
from app.core import mistakes
from app.core.formatting import shortest, without_noise
from app.core.lesson import ANGLE_LIMIT, Lesson
from app.core.screws import ScrewReading, TwoTurns, parse_motion, read_motion, two_turns
from app.qt import focus_ring
from app.qt.controls import accessible
from app.qt.controls.exact import ExactSpinBox
from app.qt.controls.labels import ErrorLabel, heading
from app.qt.controls.matrix_view import MatrixView
from app.qt.controls.numbers import number, vector
from app.qt.controls.wheel import scroll_past_fields
from app.qt.i18n import library_text, tr_args
from app.qt.presentation import PUT_AWAY
from app.qt.state import RotationState
from app.scene.screw_display import ScrewDisplay

#: The lines of text kept for the matrix dialog's error or reading: a reading is its summary,
#: three to five lines where the dialog is narrow, a blank line and four of u, c, θ and d.
RESULT_LINES = 11
#: The matrix field's height in lines: a 4x4 matrix, or freerot's NumPy output in part.
MATRIX_LINES = 8


def _reading_text(reading: ScrewReading) -> str:
    screw = reading.screw
    slide = QCoreApplication.translate("TwoTurns", "slide d")
    return (
        f"{library_text(reading.summary())}<br><br>"
        f"u = {vector(screw.axis.point)}<br>c = {vector(screw.axis.direction)}<br>"
        f"θ = {number(reading.angle_degrees, 4)}°<br>{slide} = {number(screw.slide)}"
    )


def _screw_label(kind: str) -> str:
    """What the scene calls the drawn line of a reading of ``kind``."""
    if kind == "translation":
        return QCoreApplication.translate("TwoTurns", "slide direction")
    return QCoreApplication.translate("TwoTurns", "screw axis")


class ReadingView(QWidget):
    """A motion read as a screw, and the button that makes its turn the lesson's.

    Parameters
    ----------
    state : RotationState
        Changed only by the button, in one undo step.

    Attributes
    ----------
    summary : QLabel
    use : QPushButton
        Enabled only for a turn about an axis: a slide cannot be a lesson.
    """

    def __init__(self, state: RotationState, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.state = state
        self.reading: ScrewReading | None = None
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        self.summary = QLabel()
        self.summary.setWordWrap(True)
        self.summary.setTextFormat(Qt.TextFormat.RichText)
        self.summary.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        layout.addWidget(self.summary)
        # Room to spare goes above the button, which then stays where it is as the text changes.
        layout.addStretch(1)
        row = QHBoxLayout()
        self.use = QPushButton(
            QCoreApplication.translate("TwoTurns", "Use as the lesson's axis and angle")
        )
        self.use.setEnabled(False)
        self.use.clicked.connect(self.use_in_lesson)
        row.addWidget(self.use)
        row.addStretch(1)
        layout.addLayout(row)

    def show_reading(self, reading: ScrewReading | None) -> None:
        """Show ``reading``, or nothing."""
        self.reading = reading
        if reading is None:
            self.summary.clear()
            self.use.setEnabled(False)
            return
        self.summary.setText(_reading_text(reading))
        rotation = reading.kind == "rotation"
        self.use.setEnabled(rotation)
        self.use.setToolTip(
            ""
            if rotation
            else QCoreApplication.translate(
                "TwoTurns",
                "A lesson is a turn about an axis: a screw's slide or a translation cannot be one.",
            )
        )

    def use_in_lesson(self) -> None:
        """Make the found turn the lesson's axis and angle, in one undo step."""
        if self.reading is None or self.reading.kind != "rotation":
            return
        screw = self.reading.screw
        # The axis found carries rounding residue, such as a u.y of −5.6e−17 where 0 is
        # meant: the lesson takes the values as they are shown, residue made 0.
        size = max(1.0, float(np.max(np.abs(self.reading.matrix[:3, 3]))))
        point = without_noise(screw.axis.point, max(size, float(np.max(np.abs(screw.axis.point)))))
        direction = without_noise(screw.axis.direction)
        try:
            self.state.set_turn(
                (float(point[0]), float(point[1]), float(point[2])),
                (float(direction[0]), float(direction[1]), float(direction[2])),
                float(np.degrees(screw.angle)),
            )
        except ValueError as error:
            # Nearly opposite turns about nearly parallel axes meet beyond a lesson's limits.
            self.use.setEnabled(False)
            self.use.setToolTip(library_text(str(error)))


def _vector_fields(values: tuple[float, float, float]) -> tuple[QWidget, list[ExactSpinBox]]:
    row = QWidget()
    layout = QHBoxLayout(row)
    layout.setContentsMargins(0, 0, 0, 0)
    boxes = []
    for value in values:
        box = ExactSpinBox()
        box.setValue(value)
        layout.addWidget(box)
        boxes.append(box)
    return row, boxes


class ScrollingBody(QScrollArea):
    """A panel's content, whole where the screen has room and scrolling where it has not.

    The two-turns panel is taller than a 1024×768 projector's screen, or a laptop's at
    150 %: squeezed into it, its matrices' rows would print over each other. Its size
    hint is the content's, so that the panel takes all the room its dock area gives.
    """

    def __init__(self, content: QWidget) -> None:
        super().__init__()
        self.content = content
        self.setWidget(content)
        self.setWidgetResizable(True)
        self.setFrameShape(QScrollArea.Shape.NoFrame)
        self.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
        # The fields inside take the focus, and the area scrolls to each as it does,
        # whether Tab, Shift+Tab from the buttons below, or a click brought it there.
        self.setFocusPolicy(Qt.FocusPolicy.NoFocus)
        application = QApplication.instance()
        assert isinstance(application, QApplication)
        application.focusChanged.connect(self._show_focus)
        scroll_past_fields(self)

    def _show_focus(self, _old: QWidget | None, new: QWidget | None) -> None:
        if new is not None and self.content.isAncestorOf(new):
            self.ensureWidgetVisible(new)

    def sizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        content = self.content.sizeHint()
        return QSize(
            content.width() + self.verticalScrollBar().sizeHint().width(), content.height()
        )

    def minimumSizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        # As narrow as the content can be, which never scrolls sideways, so that a side
        # panel's width leaves the scene its room; a few lines high.
        lines = 6 * self.fontMetrics().height()
        width = self.content.minimumSizeHint().width() + self.verticalScrollBar().sizeHint().width()
        return QSize(width, min(lines, self.content.sizeHint().height()))


class TwoTurnsPanel(QDockWidget):
    """The lesson's turn, then a second turn, and the one motion they make: a side panel.

    A panel among the side panels, tabbed with ``beside``, so that the scene stays
    whole beside it: a dialog of its own stood over the scene on a 1024×768
    projector. While it shows, the scene draws the product's screw axis, the
    second axis and the model as the two turns leave it; closed, it takes them
    away again, unless "Keep the screw after closing" is ticked: then they stay,
    and follow the lesson, until the panel is closed with the box cleared.

    Parameters
    ----------
    state : RotationState
        The first turn is the lesson's axis and angle.
    display : ScrewDisplay
        Where the product's screw axis is drawn.
    window : QMainWindow
        Whose dock area the panel joins, closed until shown.
    beside : QDockWidget
        The dock whose tabs the panel joins.

    Signals
    -------
    second_turn_changed
        The second turn was typed anew, so that the Mistakes panel's M₂ follows it.
    """

    second_turn_changed = Signal()

    def __init__(
        self,
        state: RotationState,
        display: ScrewDisplay,
        window: QMainWindow,
        beside: QDockWidget,
    ) -> None:
        super().__init__(self.tr("Two turns make one"), window)
        self.setObjectName("dock_two_turns")
        self.state = state
        self.display = display
        self.turns: TwoTurns | None = None
        #: The turn-order mistake for these two turns while the lesson shows it, else None.
        self.reading: mistakes.MistakeReading | None = None
        body = QWidget()
        layout = QVBoxLayout(body)
        # Room inside the scrolled area for the focus ring, drawn around a field.
        ring = focus_ring.ROOM
        layout.setContentsMargins(ring, ring, ring, ring)
        intro = QLabel(
            self.tr(
                "First the lesson's turn, then a second one about another axis. Together they "
                "are one rigid motion, and every rigid motion is a turn about one line and a "
                "slide along it (Chasles): about parallel axes one turn, or a translation when "
                "the angles cancel; about skew axes a screw. The screw axis is drawn in the "
                "scene, and the model as the two turns leave it, in green."
            )
        )
        intro.setWordWrap(True)
        layout.addWidget(intro)
        layout.addLayout(self._second_turn_form())
        self.message = ErrorLabel()
        self.message.setWordWrap(True)
        layout.addWidget(self.message)
        layout.addLayout(self._matrix_views())
        # Beside M = M₂·M₁, so that the marked entries are compared at a glance.
        layout.addWidget(self._wrong_order_section())
        layout.addWidget(heading(self.tr("As one motion")))
        self.product = ReadingView(state)
        self.summary, self.use = self.product.summary, self.product.use
        layout.addWidget(self.product)
        self.keep = QCheckBox(self.tr("Keep the screw after closing"))
        self.keep.toggled.connect(self._on_keep_toggled)
        layout.addWidget(self.keep)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        buttons.rejected.connect(self.close)
        layout.addWidget(buttons)
        layout.addStretch(1)
        scrolling = ScrollingBody(body)
        self.setWidget(scrolling)
        self._viewport = scrolling.viewport()
        self._viewport.installEventFilter(self)
        for box in (*self.point, *self.direction):
            box.valueChanged.connect(self.refresh)
        self.angle.valueChanged.connect(self.refresh)
        #: Whether the lesson changed while nothing of the panel was shown.
        self._stale = False
        state.changed.connect(self._on_lesson_change)
        window.addDockWidget(window.dockWidgetArea(beside), self)
        window.tabifyDockWidget(beside, self)
        self.hide()
        self.refresh()

    def _second_turn_form(self) -> QVBoxLayout:
        # Each title above its fields, so that the panel is as narrow as a side panel.
        form = QVBoxLayout()
        form.addWidget(heading(self.tr("Second turn: point")))
        point_row, self.point = _vector_fields((1.0, 0.0, 0.0))
        form.addWidget(point_row)
        form.addWidget(heading(self.tr("direction")))
        direction_row, self.direction = _vector_fields((0.0, 0.0, 1.0))
        form.addWidget(direction_row)
        accessible.name_components(self.point, self.tr("Second turn, point"))
        accessible.name_components(self.direction, self.tr("Second turn, direction"))
        form.addWidget(heading(self.tr("angle")))
        self.angle = QDoubleSpinBox()
        self.angle.setRange(-ANGLE_LIMIT, ANGLE_LIMIT)
        self.angle.setDecimals(1)
        self.angle.setSuffix("°")
        self.angle.setValue(90.0)
        self.angle.setKeyboardTracking(False)
        accessible.name(self.angle, self.tr("Second turn, angle in degrees"))
        form.addWidget(self.angle)
        return form

    def _matrix_views(self) -> QGridLayout:
        matrices = QGridLayout()
        self.matrices = {}
        for row, (key, title) in enumerate(
            (
                ("first", self.tr("M₁: the lesson's turn")),
                ("second", self.tr("M₂: the second turn")),
                ("product", "M = M₂·M₁"),
            )
        ):
            # One above another, so that the panel is narrow enough to stand beside the scene.
            matrices.addWidget(heading(title), 2 * row, 0)
            view = MatrixView(4, 4, decimals=3, name=title)
            matrices.addWidget(view, 2 * row + 1, 0)
            self.matrices[key] = view
        #: The usual panels' room between the columns and at the brackets, kept where it fits.
        self._roomy = self.matrices["first"].room()
        # Close until the panel's width is known, so that they never widen the side panel.
        for view in self.matrices.values():
            self._space_matrix(view, self._roomy[0] // 2, 4)
        return matrices

    def _wrong_order_section(self) -> QWidget:
        """The turns composed the wrong way round: a box to show it, W = M₁·M₂, and a verdict."""
        section = QWidget()
        column = QVBoxLayout(section)
        column.setContentsMargins(0, 0, 0, 0)
        self.wrong_order = QCheckBox(self.tr("Show the wrong order, M₁·M₂"))
        self.wrong_order.setToolTip(
            self.tr(
                "M₁·M₂ for “first M₁, then M₂”: its pose is drawn as the mistake ghost, and "
                "chosen like any mistake, it is kept with the lesson."
            )
        )
        self.wrong_order.toggled.connect(
            lambda shown: self.state.set_mistake("turn-order" if shown else None)
        )
        column.addWidget(self.wrong_order)
        self.wrong_heading = heading(
            self.tr("W = M₁·M₂, the wrong order (marked where it differs)"), wrap=True
        )
        column.addWidget(self.wrong_heading)
        # Not among the matrices, which are always shown; spaced as they are.
        self.wrong_view = MatrixView(4, 4, decimals=3, name="W = M₁·M₂")
        self._space_matrix(self.wrong_view, self._roomy[0] // 2, 4)
        column.addWidget(self.wrong_view)
        self.wrong_verdict = QLabel()
        self.wrong_verdict.setWordWrap(True)
        column.addWidget(self.wrong_verdict)
        return section

    def _show_wrong_order(self, lesson: Lesson, second: fr.Axis) -> None:
        """W = M₁·M₂ marked where it differs from M = M₂·M₁, while the lesson shows the mistake."""
        shown = lesson.mistake == "turn-order"
        with QSignalBlocker(self.wrong_order):
            self.wrong_order.setChecked(shown)
        accent = self.display.scene.chosen_colours.wrong_accent
        self.reading = None
        first = mistakes.lesson_turn(lesson)
        turn = mistakes.Turn(second.point, second.direction, self.angle.value())
        reading = mistakes.read_mistake("turn-order", first, turn) if shown else None
        drawn = reading is not None and not reading.same_as_right
        for widget in (self.wrong_heading, self.wrong_view):
            widget.setVisible(drawn)
        self.wrong_verdict.setVisible(reading is not None)
        differing = set(reading.differing) if reading is not None else set()
        self.matrices["product"].highlight(differing, accent)
        if reading is None:
            return
        if not drawn:
            self.wrong_verdict.setText(
                tr_args(
                    self.tr("For these two turns this mistake gives the right matrix: %1"),
                    library_text(mistakes.same_when_text("turn-order", first, turn)),
                )
            )
            return
        self.reading = reading
        self.wrong_view.set_matrix(reading.wrong)
        self.wrong_view.highlight(set(reading.differing), accent)
        self.wrong_verdict.setText(
            tr_args(
                self.tr(
                    "%1 of the 16 entries differ: the ghost marked “mistake” in the scene is "
                    "where W puts the model, beside M₂·M₁'s in green."
                ),
                str(len(reading.differing)),
            )
        )

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        """Give the matrices the room the panel's new width allows."""
        if event.type() == QEvent.Type.Resize and watched is self._viewport:
            self._fit_matrices(self._viewport.width())
        return super().eventFilter(watched, event)

    def _fit_matrices(self, width: int) -> None:
        """The usual spacing where the matrices fit ``width`` with it, closer columns if not.

        Brackets are drawn in a matrix's side margins. The close fallback, half the
        spacing and 4 px margins, is for a side panel narrower than the usual spacing needs.
        """
        room = width - 2 * focus_ring.ROOM  # the body's margins, kept for the focus ring
        spacing, margin = self._roomy
        views = (*self.matrices.values(), self.wrong_view)
        for view in views:
            self._space_matrix(view, spacing, margin)
        widest = max(view.sizeHint().width() for view in views)
        if widest > room:
            for view in views:
                self._space_matrix(view, spacing // 2, 4)

    @staticmethod
    def _space_matrix(view: MatrixView, spacing: int, margin: int) -> None:
        view.set_room(spacing, margin)

    def setVisible(self, visible: bool) -> None:  # noqa: N802 - Qt's name
        """Opened, come in front of the panels it is tabbed with, not behind them."""
        opening = visible and self.isHidden()
        super().setVisible(visible)
        if opening:
            self.raise_()

    @property
    def screw_shown(self) -> bool:
        """Whether the scene should draw the screw now: while the panel shows, or if kept.

        A panel put away while a presentation lasts keeps its screw in the scene.
        """
        return self.isVisible() or self._kept()

    def _kept(self) -> bool:
        return self.keep.isChecked() or bool(self.property(PUT_AWAY))

    def second_axis(self) -> fr.Axis:
        """The second turn's axis, as typed.

        Raises
        ------
        ValueError
            From :class:`freerot.Axis`, for a zero direction.
        """
        return fr.Axis([b.value() for b in self.point], [b.value() for b in self.direction])

    def refresh(self) -> None:
        """Compute the product for the lesson and the second turn, and show it."""
        lesson = self.state.lesson
        try:
            second = self.second_axis()
        except ValueError as error:
            self.message.setText(
                tr_args(
                    self.tr("Second turn: %1. The last product is kept."),
                    library_text(str(error)),
                )
            )
            return
        self.message.clear()
        result = two_turns(lesson.axis, lesson.angle, second, self.angle.value())
        self.turns = result
        self.matrices["first"].set_matrix(result.first)
        self.matrices["second"].set_matrix(result.second)
        self.matrices["product"].set_matrix(result.product.matrix)
        self.product.show_reading(result.product)
        self._show_wrong_order(lesson, second)
        self.second_turn_changed.emit()
        if self.screw_shown:
            self._draw()

    def _draw(self) -> None:
        if self.turns is None:
            return
        reading = self.turns.product
        if reading.kind == "identity":
            self.display.hide()
            return
        label = _screw_label(reading.kind)
        ghost = self.reading.wrong if self.reading is not None else None
        self.display.show(
            reading.screw, reading.matrix, self.second_axis(), label=label, ghost=ghost
        )

    def showEvent(self, event: QShowEvent) -> None:  # noqa: N802 - Qt's name
        """Catch up with the lesson, and draw the screw in the scene while shown."""
        super().showEvent(event)
        if self._stale:
            self._stale = False
            self.refresh()  # which draws, the panel being visible
        else:
            self._draw()

    def hideEvent(self, event: QHideEvent) -> None:  # noqa: N802 - Qt's name
        """Give the scene back to the lesson, however the panel goes, unless the screw is kept."""
        if not self._kept():
            self.display.hide()
        super().hideEvent(event)

    def _on_keep_toggled(self, keep: bool) -> None:
        if not self.screw_shown:
            self.display.hide()

    def _on_lesson_change(self, _lesson: Lesson) -> None:
        # Nothing shown computes nothing (a play changes the lesson every frame): the
        # panel catches up when shown. A kept screw follows the lesson.
        if self.screw_shown:
            self.refresh()
        else:
            self._stale = True


class MatrixToAxisDialog(QDialog):
    """Paste or type a rigid motion; find its axis u, c, its angle θ and its slide.

    Parameters
    ----------
    state : RotationState
        Changed only by "Use as the lesson's axis and angle".
    display : ScrewDisplay
    """

    def __init__(
        self, state: RotationState, display: ScrewDisplay, parent: QWidget | None = None
    ) -> None:
        super().__init__(parent)
        self.setWindowTitle(self.tr("From matrix to axis"))
        self.state = state
        self.display = display
        self.reading: ScrewReading | None = None
        layout = QVBoxLayout(self)
        intro = QLabel(
            self.tr(
                "Paste a 4×4 rigid motion, a 3×4 [R | t], or a 3×3 rotation R with its "
                "translation t below, as numpy, MATLAB or a spreadsheet print them. The axis, "
                "the angle and the slide along the axis are found from it; a matrix that is "
                "no rigid motion is refused with the reason."
            )
        )
        intro.setWordWrap(True)
        layout.addWidget(intro)
        layout.addWidget(heading(self.tr("M, or R")))
        self.matrix = QPlainTextEdit()
        self.matrix.setPlaceholderText("1 0 0 0\n0 0 -1 0\n0 1 0 0\n0 0 0 1")
        self.matrix.setTabChangesFocus(True)
        accessible.name(
            self.matrix,
            self.tr("M, or R"),
            self.tr(
                "Rows on lines, numbers apart by spaces or commas, "
                "or what freerot matrix, numpy or MATLAB print"
            ),
        )
        # The field keeps its height and the room to spare goes to the reading below
        # the buttons, so that they stay where they are as the text there comes and goes.
        self.matrix.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Fixed)
        self.matrix.setFixedHeight(self.fontMetrics().lineSpacing() * MATRIX_LINES + 12)
        layout.addWidget(self.matrix)
        layout.addWidget(heading(self.tr("t (with a 3×3 R)")))
        self.translation = QLineEdit()
        self.translation.setPlaceholderText("0 0 0")
        accessible.name(self.translation, self.tr("t, with a 3×3 R"))
        layout.addWidget(self.translation)
        row = QHBoxLayout()
        self.find_button = QPushButton(self.tr("Find the axis"))
        self.find_button.setDefault(True)
        self.find_button.clicked.connect(self.read)
        row.addWidget(self.find_button)
        self.from_lesson = QPushButton(self.tr("Take the lesson's matrix"))
        self.from_lesson.clicked.connect(self.take_lesson)
        row.addWidget(self.from_lesson)
        row.addStretch(1)
        layout.addLayout(row)
        self.message = ErrorLabel()
        self.message.setWordWrap(True)
        self.found = ReadingView(state)
        self.summary, self.use = self.found.summary, self.found.use
        layout.addWidget(self._results(), 1)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        buttons.rejected.connect(self.close)
        layout.addWidget(buttons)

    def _results(self) -> QWidget:
        """The error or the reading, with room kept for them whether shown or not."""
        results = QWidget()
        column = QVBoxLayout(results)
        column.setContentsMargins(0, 0, 0, 0)
        column.addWidget(self.message)
        column.addWidget(self.found, 1)
        lines = self.fontMetrics().lineSpacing() * RESULT_LINES
        results.setMinimumHeight(lines + self.use.sizeHint().height() + column.spacing())
        return results

    def take_lesson(self) -> None:
        """Fill in the lesson's 4x4 matrix, as a start."""
        matrix = fr.transform_about_axis(self.state.axis, self.state.lesson.angle, degrees=True)
        self.matrix.setPlainText(
            "\n".join(" ".join(shortest(v, minus="-") for v in row) for row in matrix)
        )
        self.translation.clear()
        self.read()

    def read(self) -> bool:
        """Read the typed matrix; show its screw, or why it is not a rigid motion."""
        try:
            motion = parse_motion(self.matrix.toPlainText(), self.translation.text())
            reading = read_motion(motion)
        except fr.NotRigidMotionError as error:
            self._refuse(tr_args(self.tr("Not a rigid motion: %1."), library_text(str(error))))
            return False
        except ValueError as error:
            self._refuse(tr_args(self.tr("Not read: %1."), library_text(str(error))))
            return False
        self.reading = reading
        self.message.clear()
        self.found.show_reading(reading)
        if reading.kind == "identity":
            self.display.hide()
        else:
            self.display.show(reading.screw, reading.matrix, label=_screw_label(reading.kind))
        return True

    def _refuse(self, text: str) -> None:
        self.reading = None
        self.message.setText(text)
        self.found.show_reading(None)
        self.display.hide()

    def hideEvent(self, event: QHideEvent) -> None:  # noqa: N802 - Qt's name
        """Leave the scene as it was, however the dialog is closed (Esc too)."""
        self.display.hide()
        super().hideEvent(event)
