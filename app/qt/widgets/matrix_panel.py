"""The matrix panel: R and M live, formula (3) in symbols beside them, other readouts, copy."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from PySide6.QtCore import QT_TRANSLATE_NOOP, QEvent, Qt
from PySide6.QtGui import QGuiApplication
from PySide6.QtWidgets import (
    QBoxLayout,
    QCheckBox,
    QFormLayout,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

import freerot as fr
from app.core import formatting, report
from app.core.exact import ExactEntry, NotExactError, exact_motion, exact_rotation
from app.core.lesson import Lesson
from app.qt import theme
from app.qt.controls import accessible
from app.qt.controls.folding import WidthFolds
from app.qt.controls.labels import FixedLabel, heading
from app.qt.controls.matrix_view import MatrixView
from app.qt.controls.numbers import number, vector
from app.qt.controls.updates import ShownUpdates
from app.qt.i18n import library_text, tr_args
from app.qt.state import RotationState


def symbolic_entry(row: int, column: int, two_lines: bool = False) -> str:
    """Entry (row, column) of formula (3), corrected, as rich text in c1, c2, c3, cos θ, sin θ.

    ``two_lines`` breaks the entry before its last term, for a narrow panel.
    """
    entry = formatting.formula_3_entry(row, column, rich=True)
    if not two_lines:
        return entry
    cut = max(entry.rfind(" + "), entry.rfind(" − "))
    return f"{entry[:cut]}<br>{entry[cut + 1 :]}"


def substituted_entry(terms: np.ndarray, row: int, column: int) -> str:
    """The numbers of one entry's two parts and their sum, for a tooltip."""
    rank_one, rest = terms[row, column]
    return f"{number(rank_one)} + {number(rest)} = {number(rank_one + rest)}"


GIMBAL_LOCK = str(
    QT_TRANSLATE_NOOP(
        "MatrixPanel", "Gimbal lock: Y = ±90°, so only Z ∓ X is defined; X is set to 0."
    )
)


def _values_text(c1: float, c2: float, c3: float, cos: float, sin: float) -> str:
    return (
        f"c<sub>1</sub> = {number(c1)}, c<sub>2</sub> = {number(c2)}, "
        f"c<sub>3</sub> = {number(c3)};<br>cos θ = {number(cos)}, sin θ = {number(sin)}"
    )


#: How many lessons' exact entries the panel keeps.
EXACT_CACHE = 64


@dataclass(frozen=True)
class ExactMatrices:
    """A lesson's R and M with exact entries, each None where it has none, and a note."""

    rotation: list[list[ExactEntry]] | None
    motion: list[list[ExactEntry]] | None
    note: str


def exact_matrices(lesson: Lesson) -> ExactMatrices:
    """R's and M's exact entries for ``lesson``; sympy is imported at the first call.

    Raises
    ------
    ImportError
        When sympy, the ``exact`` extra, is not installed.
    """
    try:
        rotation = exact_rotation(lesson.direction, lesson.angle)
    except NotExactError as error:
        return ExactMatrices(None, None, f"R and M: {error}.")
    try:
        motion = exact_motion(lesson.point, lesson.direction, lesson.angle)
    except NotExactError as error:
        return ExactMatrices(rotation, None, f"R is exact. M: {error}.")
    return ExactMatrices(rotation, motion, "R and M are exact.")


def note_colour() -> str:
    """Brown on a light theme, amber on a dark one: a note set apart from the values."""
    return "#f0b060" if theme.is_dark() else "#7a4a00"


class MatrixPanel(QWidget):
    """The live rotation R, the homogeneous M, formula (3) in symbols and other readouts."""

    def __init__(self, state: RotationState, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.state = state
        outer = QBoxLayout(QBoxLayout.Direction.LeftToRight, self)
        self.outer = outer
        #: Whether the parts stand one under another (:meth:`set_stacked`).
        self.stacked = False

        outer.addLayout(self._numbers())
        outer.addWidget(self._symbols(), 1)
        outer.addWidget(self._readouts())

        #: The exact entries shown, or None for decimals: the folds refit when they change.
        self._exact_shown: tuple[object, ...] | None = None
        #: Folds of 1: formula (3) on two lines an entry; 2: each readout under its name too;
        #: 3: exact entries tight, (1+√3)/3; 4: each exact entry on two lines.
        self.folds = WidthFolds(self, 4, self._fold)
        self.updates = ShownUpdates(self, state, self._on_lesson_change)

    def _numbers(self) -> QBoxLayout:
        """R with its note and Exact values, and M: the live numbers."""
        # R above M, or side by side in presentation mode, where height is short.
        self.numbers = QBoxLayout(QBoxLayout.Direction.TopToBottom)
        rotation_block = QVBoxLayout()
        # Its own spacing: a box inherits its parent's, and in presentation the parent's
        # 40 pixels between R and M would stand between each heading and its matrix.
        rotation_block.setSpacing(6)
        self.rotation_heading = heading(self.tr("R = rotation (3×3)"))
        rotation_block.addWidget(self.rotation_heading)
        self.step_note = QLabel()
        self.step_note.setStyleSheet(f"color: {note_colour()};")
        self.step_note.setWordWrap(True)
        self.compact = False
        rotation_block.addWidget(self.step_note)
        self.rotation = MatrixView(3, 3, name=self.tr("R"))
        rotation_block.addWidget(self.rotation)
        self.exact = QCheckBox(self.tr("Exact values (√3/2, 1/3)"))
        self.exact.setToolTip(
            self.tr(
                "Where c is whole numbers and θ a multiple of 15°, R and M show their "
                "entries exactly"
            )
        )
        self.exact.toggled.connect(self._on_exact_toggled)
        rotation_block.addWidget(self.exact)
        self.exact_note = QLabel()
        self.exact_note.setWordWrap(True)
        self.exact_note.setStyleSheet(f"color: {note_colour()};")
        self.exact_note.hide()
        rotation_block.addWidget(self.exact_note)
        #: Exact entries found, by (direction, angle, point): sympy takes milliseconds each.
        self._exact_found: dict[tuple[object, ...], ExactMatrices] = {}
        # A stretch, not AlignTop, keeps the block at the top: an aligned layout is given
        # its size hint's height, which is too short once the note wraps at another width.
        rotation_block.addStretch(1)
        self.numbers.addLayout(rotation_block)
        self.numbers.addLayout(self._matrix_block())
        return self.numbers

    def _matrix_block(self) -> QVBoxLayout:
        """M and its heading."""
        matrix_block = QVBoxLayout()
        matrix_block.setSpacing(6)
        self.matrix_heading = heading(self.tr("M = (R  t; 0  1), t = u − R·u"))
        matrix_block.addWidget(self.matrix_heading)
        self.matrix = MatrixView(4, 4, name=self.tr("M"))
        matrix_block.addWidget(self.matrix)
        matrix_block.addStretch(1)
        return matrix_block

    def _symbols(self) -> QWidget:
        """Formula (3) in symbols, and the values of c and θ it takes."""
        self.symbols_column = QWidget()
        symbols = QVBoxLayout(self.symbols_column)
        symbols.setContentsMargins(0, 0, 0, 0)
        symbols.addWidget(heading(self.tr("Formula (3), corrected: R in c and θ")))
        self.symbolic = QWidget()
        grid = QGridLayout(self.symbolic)
        grid.setHorizontalSpacing(16)
        self.symbolic_cells: list[list[QLabel]] = []
        for i in range(3):
            row = []
            for j in range(3):
                cell = QLabel(symbolic_entry(i, j))
                cell.setTextFormat(Qt.TextFormat.RichText)
                cell.setAlignment(Qt.AlignmentFlag.AlignCenter)
                grid.addWidget(cell, i, j)
                row.append(cell)
            self.symbolic_cells.append(row)
        symbols.addWidget(self.symbolic)
        self.values = FixedLabel(_values_text(-1.0, -1.0, -1.0, -1.0, -1.0))
        self.values.setTextFormat(Qt.TextFormat.RichText)
        symbols.addWidget(self.values)
        symbols.addStretch(1)

        return self.symbols_column

    def _readouts(self) -> QWidget:
        """The quaternion, rotation vector, axis and angle, Euler angles, and Copy as."""
        self.readouts_column = QWidget()
        readouts = QVBoxLayout(self.readouts_column)
        readouts.setContentsMargins(0, 0, 0, 0)
        readouts.addWidget(heading(self.tr("The same rotation, read other ways")))
        form = QFormLayout()
        self.readouts_form = form
        self.quaternion = FixedLabel(vector((-1.0,) * 4))
        self.rotation_vector = FixedLabel(vector((-1.0,) * 3))
        self.axis_angle = FixedLabel(
            tr_args(self.tr("%1° about %2"), number(-180.0, 2), vector((-1.0,) * 3, 3))
        )
        self.euler = FixedLabel(", ".join([f"{number(-180.0, 2)}°"] * 3))
        self.gimbal_lock = QLabel(self.tr(GIMBAL_LOCK))
        self.gimbal_lock.setWordWrap(True)
        self.gimbal_lock.hide()
        for label in (self.quaternion, self.rotation_vector, self.axis_angle, self.euler):
            label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        form.addRow(self.tr("Quaternion (w, x, y, z):"), self.quaternion)
        form.addRow(self.tr("Rotation vector θ·c (rad):"), self.rotation_vector)
        form.addRow(self.tr("Axis and angle of R:"), self.axis_angle)
        form.addRow(self.tr("Euler XYZ (extrinsic):"), self.euler)
        form.addRow("", self.gimbal_lock)
        readouts.addLayout(form)
        copy_row = QHBoxLayout()
        copy_row.addWidget(QLabel(self.tr("Copy as:")))
        self.copy_buttons: dict[str, QPushButton] = {}
        for fmt, title in (("numpy", "NumPy"), ("latex", "LaTeX"), ("text", self.tr("Plain text"))):
            button = QPushButton(title)
            button.setToolTip(
                tr_args(self.tr("Copy R, M and t to the clipboard as %1, with every digit"), title)
            )
            accessible.name(button, tr_args(self.tr("Copy as %1"), title))
            button.clicked.connect(lambda _=False, f=fmt: self.copy(f))
            copy_row.addWidget(button)
            self.copy_buttons[fmt] = button
        copy_row.addStretch(1)
        readouts.addLayout(copy_row)
        readouts.addStretch(1)

        return self.readouts_column

    @property
    def two_line_symbols(self) -> bool:
        """Whether formula (3)'s entries are broken onto two lines, to fit a narrow dock."""
        return self.folds.level >= 1

    def changeEvent(self, event: QEvent) -> None:  # noqa: N802 - Qt's name
        """Keep the note readable when the theme changes."""
        super().changeEvent(event)
        if event.type() == QEvent.Type.PaletteChange:
            self.step_note.setStyleSheet(f"color: {note_colour()};")
            self.exact_note.setStyleSheet(f"color: {note_colour()};")

    def set_stacked(self, stacked: bool) -> None:
        """The numbers, formula (3) and the readouts one under another, for a narrow side dock."""
        self.stacked = stacked
        self.outer.setDirection(
            QBoxLayout.Direction.TopToBottom if stacked else QBoxLayout.Direction.LeftToRight
        )
        self.folds.refit()
        self.updateGeometry()

    def _fold(self, level: int) -> None:
        """Formula (3)'s entries on two lines from level 1, the readouts under their names at 2.

        Three entries of about 25 characters side by side are wider than a 1024×768
        projector's side dock, and R, the formula and the readouts side by side wider
        than the bottom dock of a 1600-pixel window. Exact entries, such as four of
        (1 + √3)/3 in a row of M, are spelt tight from level 3 and on two lines at 4.
        """
        two_lines = level >= 1
        for view in (self.rotation, self.matrix):
            view.set_fold(max(level - 2, 0))
        self.readouts_form.setRowWrapPolicy(
            QFormLayout.RowWrapPolicy.WrapAllRows
            if level >= 2
            else QFormLayout.RowWrapPolicy.DontWrapRows
        )
        grid = self.symbolic.layout()
        assert isinstance(grid, QGridLayout)
        # Rows of two lines each are told apart by a wider gap between them.
        grid.setVerticalSpacing(self.fontMetrics().height() // 2 if two_lines else -1)
        # A label given its own text again does nothing: only a change of fold lays out.
        for i, row in enumerate(self.symbolic_cells):
            for j, cell in enumerate(row):
                cell.setText(symbolic_entry(i, j, two_lines))

    def set_compact(self, compact: bool, beside: bool = True) -> None:
        """Show R and M alone, as in presentation mode, or everything.

        Parameters
        ----------
        compact : bool
        beside : bool
            Whether R and M, alone, stand side by side (in a strip) or M under R (in a
            column).
        """
        self.compact = compact
        self.step_note.setVisible(not compact and self.state.lesson.step > 0)
        self.exact.setVisible(not compact)
        self.exact_note.setVisible(not compact and self.exact.isChecked())
        self._set_headings(self.state.lesson.step)
        self.symbols_column.setVisible(not compact)
        self.readouts_column.setVisible(not compact)
        self.numbers.setDirection(
            QBoxLayout.Direction.LeftToRight
            if compact and beside
            else QBoxLayout.Direction.TopToBottom
        )
        self.numbers.setSpacing(40 if compact and beside else 6)
        self.folds.refit()

    def essential_height(self) -> int:
        """The height that shows R whole, with its heading and note; M may be scrolled to."""
        bottom = self.rotation.mapTo(self, self.rotation.rect().bottomLeft()).y()
        return bottom + self.outer.contentsMargins().bottom()

    def _set_headings(self, step: int) -> None:
        """In presentation, where the note has no room, the headings say R and M are whole."""
        whole = self.compact and step > 0
        rotation = self.tr("R, the whole turn") if whole else self.tr("R = rotation (3×3)")
        matrix = self.tr("M, the whole turn") if whole else self.tr("M = (R  t; 0  1), t = u − R·u")
        self.rotation_heading.setText(f"<b>{rotation}</b>")
        self.matrix_heading.setText(f"<b>{matrix}</b>")

    def copy_text(self, fmt: str) -> str:
        """The text the Copy button for ``fmt`` puts on the clipboard."""
        lesson = self.state.lesson
        return report.matrix_report(lesson.axis, lesson.angle, "closed_form", fmt)

    def copy(self, fmt: str) -> None:
        """Put the matrix on the clipboard as NumPy, LaTeX or plain text."""
        QGuiApplication.clipboard().setText(self.copy_text(fmt))

    def _on_exact_toggled(self, _checked: bool) -> None:
        self._on_lesson_change(self.state.lesson)

    def _exact_entries(self, lesson: Lesson) -> ExactMatrices:
        """R's and M's exact entries (M's None where u has none), or why there are none."""
        key = (lesson.direction, lesson.angle, lesson.point)
        if key not in self._exact_found:
            if len(self._exact_found) > EXACT_CACHE:
                self._exact_found.clear()
            self._exact_found[key] = exact_matrices(lesson)
        return self._exact_found[key]

    def _show_numbers(self, lesson: Lesson, rotation: np.ndarray, matrix: np.ndarray) -> None:
        """R and M in decimals, or exactly when that is asked for and they have a form."""
        self.exact_note.setVisible(self.exact.isChecked() and not self.compact)
        if not self.exact.isChecked():
            self.rotation.set_matrix(rotation)
            self.matrix.set_matrix(matrix)
            self._refit_for_exact(None)
            return
        try:
            found = self._exact_entries(lesson)
        except ImportError:
            self.exact.setChecked(False)
            self.exact.setEnabled(False)
            self.exact.setToolTip(self.tr("Exact values need sympy: pip install 'freerot[exact]'"))
            return
        if found.rotation is None:
            self.rotation.set_matrix(rotation)
        else:
            self.rotation.set_texts([[entry.display for entry in row] for row in found.rotation])
        if found.motion is None:
            self.matrix.set_matrix(matrix)
        else:
            self.matrix.set_texts([[entry.display for entry in row] for row in found.motion])
        self.exact_note.setText(library_text(found.note))
        exact = found.rotation is not None
        self._refit_for_exact((lesson.direction, lesson.angle, lesson.point) if exact else None)

    def _refit_for_exact(self, shown: tuple[object, ...] | None) -> None:
        """Fold anew when other exact entries, or decimals again, are shown: their width differs."""
        if shown != self._exact_shown:
            self._exact_shown = shown
            self.folds.refit()

    def _on_lesson_change(self, lesson: Lesson) -> None:
        count = fr.STEP_COUNTS[lesson.method]
        self.step_note.setVisible(not self.compact and lesson.step > 0)
        self._set_headings(lesson.step)
        self.step_note.setText(
            tr_args(
                self.tr("The whole rotation; the scene is at step %1 of %2 (see Steps)."),
                lesson.step,
                count,
            )
        )
        axis = lesson.axis
        matrix = fr.transform_about_axis(axis, lesson.angle, degrees=True)
        rotation = matrix[:3, :3]
        self._show_numbers(lesson, rotation, matrix)
        terms = fr.closed_form_terms(axis.direction, lesson.angle, degrees=True)
        for i in range(3):
            for j in range(3):
                cell = self.symbolic_cells[i][j]
                cell.setToolTip(f"r{i + 1}{j + 1} = {substituted_entry(terms, i, j)}")
        c1, c2, c3 = axis.direction
        theta = math.radians(lesson.angle)
        self.values.setText(_values_text(c1, c2, c3, math.cos(theta), math.sin(theta)))
        self.quaternion.setText(vector(fr.quaternion_from_matrix(rotation)))
        self.rotation_vector.setText(vector(fr.rotation_vector_from_matrix(rotation)))
        direction, angle = fr.axis_angle_from_matrix(rotation)
        self.axis_angle.setText(
            tr_args(self.tr("%1° about %2"), number(math.degrees(angle), 2), vector(direction, 3))
        )
        euler = fr.euler_xyz_from_matrix(rotation)
        text = ", ".join(f"{number(math.degrees(v), 2)}°" for v in (euler.x, euler.y, euler.z))
        self.euler.setText(text)
        # Shown or hidden only when the lock comes or goes, so the form is laid out then only.
        if self.gimbal_lock.isVisibleTo(self) != euler.gimbal_lock:
            self.gimbal_lock.setVisible(euler.gimbal_lock)
