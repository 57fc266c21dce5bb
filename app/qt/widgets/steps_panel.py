"""The steps panel: a derivation one step at a time, with each step's matrix and the product."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QSignalBlocker, Qt
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QHBoxLayout,
    QLabel,
    QListWidget,
    QMenu,
    QPushButton,
    QSizePolicy,
    QVBoxLayout,
    QWidget,
)

import freerot as fr
from app.core import palette
from app.core.angles import GIMBAL_NEARNESS, x_axis_nearness
from app.core.exact import ExactEntry, ExactMatrices, NotExactError, exact_steps
from app.core.lesson import Lesson
from app.qt.animation import StepPlayer
from app.qt.controls import accessible
from app.qt.controls.folding import WidthFolds
from app.qt.controls.formula import FormulaLabel
from app.qt.controls.labels import WrappedLabel, heading
from app.qt.controls.matrix_view import MatrixView
from app.qt.controls.narrow import cut_titles
from app.qt.controls.numbers import EPS, number
from app.qt.controls.step_swap import StepSwapView
from app.qt.controls.updates import ShownUpdates
from app.qt.i18n import library_text, tr_args
from app.qt.state import RotationState
from app.qt.texts import step_explanation, step_name

METHOD_TITLES = {
    "composite": QT_TRANSLATE_NOOP("StepsPanel", "Composite: 7 steps (§2)"),
    "frame": QT_TRANSLATE_NOOP("StepsPanel", "Change of frame: A·Rz(θ)·Aᵀ, 5 steps (§5)"),
}

#: The whole product in symbols, for the heading at step 0.
PRODUCT_LATEX = {
    "composite": (
        r"$M = T(u)\,R_x(-\alpha)\,R_y(-\beta)\,R_z(\theta)\,R_y(\beta)\,R_x(\alpha)\,T(-u)$"
    ),
    "frame": r"$M = T(u)\,A\,R_z(\theta)\,A^{\mathsf{T}}\,T(-u)$",
}

CHANGED_COLOUR = palette.CHANGED_ACCENT


def changed_entries(
    before: NDArray[np.float64], after: NDArray[np.float64], tolerance: float = 1e-12
) -> set[tuple[int, int]]:
    """The (row, column) entries where two matrices differ by more than ``tolerance``."""
    rows, columns = np.nonzero(np.abs(after - before) > tolerance)
    return {(int(i), int(j)) for i, j in zip(rows, columns, strict=True)}


def step_entries(step: fr.Step) -> set[tuple[int, int]]:
    """The entries a step is made of: where it, or it part-way, differs from the identity."""
    identity = np.eye(4)
    return changed_entries(identity, step.matrix) | changed_entries(identity, step.at(0.5))


def step_title(index: int, step: fr.Step) -> str:
    """A line for the list of steps, with the step's angle and whether it is the identity.

    A step turned by θ, the lesson's own angle, shows no number: the list would
    change with every frame of a play, and a list whose text changes is laid out
    and painted again (5 ms a time). θ stands in the title below and in the angle
    control.
    """
    title = f"{index}.  {step_name(step)}"
    if step.angle is not None and "θ" not in step.name:
        title += f"  ({number(math.degrees(step.angle), 2)}°)"
    if step.degenerate:
        title += QCoreApplication.translate("StepsPanel", "  — identity")
    return title


#: How many lessons' exact steps the panel keeps.
EXACT_CACHE = 64
#: The exact step matrices and their products, None where an entry has no short exact form.
ExactSteps = tuple[ExactMatrices, ExactMatrices]


def _exact_texts(
    entries: list[list[ExactEntry | None]], values: NDArray[np.float64]
) -> list[list[str]]:
    """The exact entries as shown, and the decimals of those without a short exact form."""
    return [
        [
            number(value) if entry is None else entry.display
            for entry, value in zip(row, numbers, strict=True)
        ]
        for row, numbers in zip(entries, values, strict=True)
    ]


class StepsPanel(QWidget):
    """Choose a derivation and walk through its steps in the scene.

    Parameters
    ----------
    state : RotationState
    player : StepPlayer
        Runs the steps; Next, Previous and Play through ask it.
    """

    def __init__(
        self, state: RotationState, player: StepPlayer, parent: QWidget | None = None
    ) -> None:
        super().__init__(parent)
        self.state = state
        self.player = player
        layout = QVBoxLayout(self)
        layout.addWidget(self._method_row())
        self.list = QListWidget()
        self.list.setSizePolicy(QSizePolicy.Policy.Preferred, QSizePolicy.Policy.Fixed)
        self.list.currentRowChanged.connect(self._on_row_chosen)
        self.list.setContextMenuPolicy(Qt.ContextMenuPolicy.CustomContextMenu)
        self.list.customContextMenuRequested.connect(
            lambda at: self.step_menu(self.list.indexAt(at).row()).exec(
                self.list.viewport().mapToGlobal(at)
            )
        )
        accessible.name(
            self.list, self.tr("Steps"), self.tr("Choose a step to show the scene at its end")
        )
        layout.addWidget(self.list)
        layout.addWidget(self._buttons(player))
        layout.addWidget(self._swap_button())
        self._add_texts(layout)
        self._add_matrices(layout)
        #: Presentation mode's: the current step and its matrices only.
        self.compact = False
        layout.addStretch(1)
        #: Exact steps found, by (method, point, direction, angle): sympy takes milliseconds each.
        self._exact_found: dict[tuple[object, ...], ExactSteps] = {}

        self._listed: tuple[object, ...] = ()
        #: The exact entries shown, or None for decimals: the folds refit when they change.
        self._exact_shown: tuple[object, ...] | None = None
        #: Folds of 1: exact entries tight, (1+√3)/3; 2: each on two lines, (1+√3) over /3.
        self.folds = WidthFolds(self, 2, self._fold)
        player.playing_changed.connect(self._on_playing_changed)
        self.updates = ShownUpdates(self, state, self._on_lesson_change)

    def _method_row(self) -> QWidget:
        """The choice of derivation: the composite or the change of frame."""
        self.method_row = QWidget()
        method_row = QHBoxLayout(self.method_row)
        method_row.setContentsMargins(0, 0, 0, 0)
        method_row.addWidget(QLabel(self.tr("Derivation:")))
        self.method = QComboBox()
        for method in fr.DECOMPOSITIONS:
            self.method.addItem(self.tr(str(METHOD_TITLES[method])), method)
        self.method.currentIndexChanged.connect(
            lambda index: self.state.set_method(self.method.itemData(index))
        )
        method_row.addWidget(cut_titles(self.method), 1)
        accessible.name(self.method, self.tr("Derivation"))
        return self.method_row

    def _buttons(self, player: StepPlayer) -> QWidget:
        """Previous, Next and Play through, which ask the player."""
        self.buttons = QWidget()
        buttons = QHBoxLayout(self.buttons)
        buttons.setContentsMargins(0, 0, 0, 0)
        self.previous_button = QPushButton(self.tr("◀ Previous"))
        self.previous_button.setToolTip(self.tr("Run the step backwards (Page Up)"))
        self.previous_button.clicked.connect(player.previous)
        self.next_button = QPushButton(self.tr("Next ▶"))
        self.next_button.setToolTip(self.tr("Run the next step (Page Down)"))
        self.next_button.clicked.connect(player.next)
        self.play_button = QPushButton(self.tr("▶ Play through"))
        self.play_button.setToolTip(self.tr("Run every step in turn from the start (P)"))
        self.play_button.clicked.connect(self.play_or_stop)
        for button, button_name in (
            (self.previous_button, self.tr("Previous step")),
            (self.next_button, self.tr("Next step")),
            (self.play_button, self.tr("Play through the steps")),
        ):
            accessible.name(button, button_name, button.toolTip())
            buttons.addWidget(button)
        return self.buttons

    def _swap_button(self) -> QPushButton:
        """Swap the chosen step with the next, or put the steps back in the paper's order."""
        self.swap_button = QPushButton()
        self.swap_button.clicked.connect(self._swap_or_restore)
        return self.swap_button

    def _swap_or_restore(self) -> None:
        lesson = self.state.lesson
        self.player.stop()
        self.state.set_swapped(0 if lesson.swapped else lesson.step)

    def step_menu(self, row: int) -> QMenu:
        """The context menu of the list's step ``row``: swap it with the next, or restore."""
        menu = QMenu(self)
        lesson = self.state.lesson
        if lesson.swapped:
            menu.addAction(self.tr("Back to the paper's order"), lambda: self.state.set_swapped(0))
            return menu
        swap = menu.addAction(self.tr("Swap with next"), lambda: self._swap(row))
        swap.setEnabled(1 <= row < fr.STEP_COUNTS[lesson.method])
        return menu

    def _swap(self, row: int) -> None:
        self.player.stop()
        self.state.set_swapped(row)

    def _show_swap_button(self, lesson: Lesson, count: int) -> None:
        """The button's words and whether it can act, for the step chosen."""
        if lesson.swapped:
            text = self.tr("⇅ Back to the paper's order")
            tip = tr_args(
                self.tr("Steps %1 and %2 are swapped: put them back"),
                lesson.swapped,
                lesson.swapped + 1,
            )
            enabled = True
        else:
            text = self.tr("⇅ Swap with next")
            enabled = 1 <= lesson.step < count
            tip = (
                tr_args(
                    self.tr("Let step %1 act after step %2, to see where the model ends up"),
                    lesson.step,
                    lesson.step + 1,
                )
                if enabled
                else self.tr("Choose a step with a next one to swap it with")
            )
        if self.swap_button.text() != text:
            self.swap_button.setText(text)
        self.swap_button.setToolTip(tip)
        self.swap_button.setEnabled(enabled)
        accessible.name(self.swap_button, text.removeprefix("⇅ "), tip)

    def _add_texts(self, layout: QVBoxLayout) -> None:
        """The step's title, its explanation and its formula."""
        # Its text changes at each redraw while the angle or a step plays.
        self.title = WrappedLabel()
        self.title.setTextFormat(Qt.TextFormat.RichText)
        font = self.title.font()
        font.setPointSizeF(font.pointSizeF() * 1.15)
        self.title.setFont(font)
        layout.addWidget(self.title)
        self.explanation = QLabel()
        self.explanation.setWordWrap(True)
        self.explanation.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        layout.addWidget(self.explanation)
        self.formula = FormulaLabel(scale=1.4)
        layout.addWidget(self.formula)
        #: Why α jumps near ±X; shown only there, for the composite.
        self.gimbal_note = QLabel()
        self.gimbal_note.setWordWrap(True)
        self.gimbal_note.setTextFormat(Qt.TextFormat.RichText)
        self.gimbal_note.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.gimbal_note.hide()
        layout.addWidget(self.gimbal_note)

    def _add_matrices(self, layout: QVBoxLayout) -> None:
        """The step's matrix and the product, the check, and Exact values with its note."""
        self.step_heading = heading("")
        layout.addWidget(self.step_heading)
        self.step_matrix = MatrixView(4, 4, name="S1")
        layout.addWidget(self.step_matrix)
        self.product_heading = heading("")
        self.product_heading.setWordWrap(True)
        layout.addWidget(self.product_heading)
        self.product_matrix = MatrixView(4, 4, name="M")
        layout.addWidget(self.product_matrix)
        self.check = QLabel()
        self.check.setWordWrap(True)
        layout.addWidget(self.check)
        self.swap_view = StepSwapView()
        layout.addWidget(self.swap_view)
        self.exact = QCheckBox(self.tr("Exact values (√3/2, 1/3)"))
        self.exact.setToolTip(
            self.tr(
                "Where c is whole numbers and θ a multiple of 15°, the steps and their "
                "products show their entries exactly, once a step has run"
            )
        )
        self.exact.toggled.connect(lambda _: self._on_lesson_change(self.state.lesson))
        layout.addWidget(self.exact)
        self.exact_note = QLabel()
        self.exact_note.setWordWrap(True)
        self.exact_note.hide()
        layout.addWidget(self.exact_note)

    def set_compact(self, compact: bool) -> None:
        """Only the current step and its matrices, as in presentation mode, or everything."""
        for widget in (self.method_row, self.list, self.buttons, self.swap_button, self.exact):
            widget.setVisible(not compact)
        self.compact = compact
        self.exact_note.setVisible(not compact and self.exact.isChecked())

    def _fold(self, level: int) -> None:
        """Exact entries tight from level 1, on two lines at 2; decimals are as ever.

        Four exact entries such as (1 + √3)/3 side by side are wider than a 1024×768
        projector's side dock.
        """
        for view in (self.step_matrix, self.product_matrix):
            view.set_fold(level)

    def _refit_for_exact(self, shown: tuple[object, ...] | None) -> None:
        """Fold anew when other exact entries, or decimals again, are shown: their width differs."""
        if shown != self._exact_shown:
            self._exact_shown = shown
            self.folds.refit()

    def play_or_stop(self) -> None:
        """Play every step from the start, or stop a play-through."""
        if self.player.playing:
            self.player.stop()
        else:
            self.player.play_through()

    def _on_playing_changed(self, playing: bool) -> None:
        self.play_button.setText(self.tr("■ Stop") if playing else self.tr("▶ Play through"))
        self.play_button.setAccessibleName(
            self.tr("Stop the steps") if playing else self.tr("Play through the steps")
        )

    def _on_row_chosen(self, row: int) -> None:
        if row >= 0 and row != self.state.lesson.step:
            self.player.stop()
            self.state.set_step(row)

    def _fill_list(self, lesson: Lesson, decomposition: fr.Decomposition) -> None:
        # θ changes no title, except where it makes a step the identity.
        key = (
            lesson.method,
            lesson.point,
            lesson.direction,
            tuple(step.degenerate for step in decomposition.steps),
            lesson.swapped,
        )
        if key == self._listed:
            return
        self._listed = key
        blocker = QSignalBlocker(self.list)
        titles = [self.tr("0.  The whole rotation: θ at once")]
        titles += [step_title(index, step) for index, step in enumerate(decomposition.steps, 1)]
        for row in (lesson.swapped, lesson.swapped + 1) if lesson.swapped else ():
            titles[row] += "  ⇅"
        tips = [""] + [
            step_explanation(step) if step.degenerate else "" for step in decomposition.steps
        ]
        if self.list.count() != len(titles):
            self.list.clear()
            self.list.addItems(titles)
        # Items keep their place as the angle changes: only the texts that differ change.
        for row, (title, tip) in enumerate(zip(titles, tips, strict=True)):
            item = self.list.item(row)
            if item.text() != title:
                item.setText(title)
            if item.toolTip() != tip:
                item.setToolTip(tip)
        rows = self.list.count()
        self.list.setFixedHeight(self.list.sizeHintForRow(0) * rows + 2 * self.list.frameWidth())
        del blocker

    def _on_lesson_change(self, lesson: Lesson) -> None:
        decomposition = fr.decompose(lesson.axis, lesson.angle, lesson.method, degrees=True)
        with QSignalBlocker(self.method):
            self.method.setCurrentIndex(self.method.findData(lesson.method))
        self._fill_list(lesson, decomposition)
        with QSignalBlocker(self.list):
            self.list.setCurrentRow(lesson.step)
        count = len(decomposition.steps)
        self.previous_button.setEnabled(lesson.step > 0)
        self.next_button.setEnabled(lesson.step < count or lesson.fraction < 1.0)
        whole = fr.transform_about_axis(lesson.axis, lesson.angle, degrees=True)
        self._show_gimbal(lesson, decomposition)
        self._show_swap_button(lesson, count)
        self.swap_view.show_lesson(lesson, decomposition)
        if lesson.step == 0:
            self._show_whole(lesson, count, whole)
            self._show_exact(lesson, decomposition)
            return
        step = decomposition.steps[lesson.step - 1]
        k = lesson.step
        running = (
            ""
            if lesson.fraction == 1.0
            else tr_args(self.tr(" — running, %1%"), round(100 * lesson.fraction))
        )
        if lesson.fraction == 0.0:
            running = self.tr(" — not yet run")
        title = tr_args(self.tr("Step %1 of %2: %3"), k, count, step_name(step))
        self.title.setText(f"<b>{title}</b>{running}")
        self.explanation.setText(step_explanation(step))
        self.formula.set_formula(step.formula_latex, step.formula)
        self.formula.setVisible(bool(step.formula_latex))
        self.step_heading.setText(tr_args(self.tr("<b>S<sub>%1</sub>, this step</b>"), k))
        self.step_heading.show()
        self.step_matrix.show()
        self._name_matrices(f"S{k}", f"P{k}")
        self.step_matrix.set_matrix(step.at(lesson.fraction))
        self.step_matrix.highlight(step_entries(step), CHANGED_COLOUR)
        before = decomposition.product(k - 1)
        product = decomposition.product(k, lesson.fraction)
        factors = "·".join(f"S<sub>{i}</sub>" for i in range(k, 0, -1))
        self.product_heading.setText(
            tr_args(
                self.tr(
                    "<b>P<sub>%1</sub> = %2</b>, where the scene stands; "
                    "the entries this step changed are shaded"
                ),
                k,
                factors,
            )
        )
        self.product_matrix.set_matrix(product)
        self.product_matrix.highlight(changed_entries(before, product), CHANGED_COLOUR)
        if k == count and lesson.fraction == 1.0:
            error = float(np.max(np.abs(product - whole)))
            self.check.setText(
                tr_args(
                    self.tr(
                        "All %1 steps taken: P<sub>%1</sub> is M, the whole rotation "
                        "(max difference from formula (3): %2 ε)."
                    ),
                    count,
                    number(error / EPS, 1),
                )
            )
        else:
            self.check.setText("")
        self.check.setTextFormat(Qt.TextFormat.RichText)
        self._show_exact(lesson, decomposition)

    def _show_gimbal(self, lesson: Lesson, decomposition: fr.Decomposition) -> None:
        """Say why α is undefined, and what is taken, while the axis is near ±X.

        Near X, α = atan(c2 / c3) is the direction of (c2, c3) about X however
        small that pair is, and swings by degrees for a change of c in the panels'
        last decimal; R, from c and θ alone, does not.
        """
        nearness = x_axis_nearness(lesson.direction)
        shown = lesson.method == "composite" and nearness < GIMBAL_NEARNESS
        self.gimbal_note.setVisible(shown)
        if not shown:
            return
        alpha = decomposition.steps[1].angle or 0.0
        self.gimbal_note.setText(
            tr_args(
                self.tr(
                    "<b>α is undefined at the X axis.</b> Here √(c₂² + c₃²) is only %1 of "
                    "|c|. α = atan(c₂ / c₃) is the direction of the tiny (c₂, c₃) about X, so "
                    "it jumps as c turns towards X: 90° for c = (1, 10⁻¹², 0), 0° for "
                    "(1, 0, 10⁻¹²); here α = %2°. On X itself freerot takes α = 0, and step 2 "
                    "is the identity. R stays smooth: formula (3) needs only c and θ, and the "
                    "7 steps give the same M whatever α is."
                ),
                number(nearness, significant=2),
                number(math.degrees(alpha), 2),
            )
        )

    def _show_exact(self, lesson: Lesson, decomposition: fr.Decomposition) -> None:
        """The step's and the product's entries exactly, where asked for and they have them."""
        self.exact_note.setVisible(self.exact.isChecked() and not self.compact)
        if not self.exact.isChecked():
            self._refit_for_exact(None)
            return
        if lesson.step > 0 and lesson.fraction != 1.0:
            self.exact_note.setText(self.tr("Exact values once the step has run."))
            self._refit_for_exact(None)
            return
        key = (lesson.method, lesson.point, lesson.direction, lesson.angle)
        try:
            if key not in self._exact_found:
                if len(self._exact_found) > EXACT_CACHE:
                    self._exact_found.clear()
                self._exact_found[key] = exact_steps(
                    lesson.point, lesson.direction, lesson.angle, lesson.method
                )
        except ImportError:
            self.exact.setChecked(False)
            self.exact.setEnabled(False)
            self.exact.setToolTip(self.tr("Exact values need sympy: pip install 'freerot[exact]'"))
            return
        except NotExactError as error:
            self.exact_note.setText(tr_args(self.tr("Decimals: %1."), library_text(str(error))))
            self._refit_for_exact(None)
            return
        steps, products = self._exact_found[key]
        k = lesson.step
        # At step 0 the product shown is M, the last one.
        product = products[k - 1] if k > 0 else products[-1]
        self.product_matrix.set_texts(
            _exact_texts(product, decomposition.product(k or len(products)))
        )
        shown = [product]
        if k > 0:
            shown.append(steps[k - 1])
            self.step_matrix.set_texts(
                _exact_texts(steps[k - 1], decomposition.steps[k - 1].matrix)
            )
        if all(entry is not None for matrix in shown for row in matrix for entry in row):
            self.exact_note.setText(self.tr("The entries are exact."))
        else:
            self.exact_note.setText(
                self.tr("The entries in decimals have no short exact form; the others are exact.")
            )
        self._refit_for_exact((key, k))

    def _name_matrices(self, step: str, product: str) -> None:
        """Call the matrices by the heading's names, S3 and P3, when the step changes."""
        for view, name in ((self.step_matrix, step), (self.product_matrix, product)):
            if view.name != name:
                view.set_name(name)

    def _show_whole(self, lesson: Lesson, count: int, whole: NDArray[np.float64]) -> None:
        self.title.setText(
            tr_args(
                self.tr("<b>The whole rotation</b>: θ = %1° about the axis at once"),
                number(lesson.angle, 1),
            )
        )
        self.explanation.setText(
            tr_args(
                self.tr(
                    "The %1 steps below build the same M one at a time. Press Next (Page Down) "
                    "to run the first step, or Play through to run them all."
                ),
                count,
            )
        )
        self.formula.set_formula(PRODUCT_LATEX[lesson.method])
        self.formula.show()
        self.step_heading.hide()
        self.step_matrix.hide()
        self.product_heading.setText(self.tr("<b>M, the whole rotation</b>"))
        self._name_matrices(self.step_matrix.name, "M")
        self.product_matrix.set_matrix(whole)
        self.product_matrix.highlight(set())
        self.check.setText("")
