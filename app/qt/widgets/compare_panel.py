"""The derivations side by side: each method's matrix, its error against formula (3), its cost."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QGridLayout, QLabel, QVBoxLayout, QWidget

from app.core.compare import TITLES, Comparison, compare_methods
from app.qt.controls.folding import WidthFolds
from app.qt.controls.labels import heading
from app.qt.controls.matrix_view import MatrixView
from app.qt.controls.numbers import number
from app.qt.controls.updates import ShownUpdates
from app.qt.i18n import library_text, tr_args
from app.qt.state import RotationState

#: The vertices of a model by its name, or None while its file is not read.
ModelPoints = Callable[[str], NDArray[np.float64] | None]
NO_POINTS = np.empty((0, 3))


def _epsilons(value: float | None) -> str:
    return "—" if value is None else f"{number(value, 1)} ε"


class ComparePanel(QWidget):
    """Composite, frame, closed form and cylindrical, for the current axis and angle.

    It recomputes only when it is shown, since it moves every vertex of the model.

    Parameters
    ----------
    state : RotationState
    model_points : callable
        ``model_points(name)``: the model's vertices, shape (N, 3), as the
        window holds them, or None while its file is being read.
    """

    def __init__(
        self, state: RotationState, model_points: ModelPoints, parent: QWidget | None = None
    ) -> None:
        super().__init__(parent)
        self.state = state
        self.model_points = model_points
        self.points: NDArray[np.float64] = NO_POINTS
        outer = QVBoxLayout(self)
        self.summary = QLabel()
        self.summary.setWordWrap(True)
        outer.addWidget(self.summary)
        grid = QGridLayout()
        grid.setHorizontalSpacing(24)
        outer.addLayout(grid)
        self.grid = grid
        #: Each method's heading, matrix, measure and cost, as a column of the grid.
        self._columns: list[list[QWidget]] = []
        self.matrices: dict[str, MatrixView] = {}
        self.measures: dict[str, QLabel] = {}
        self.costs: dict[str, QLabel] = {}
        for column, (method, title) in enumerate(TITLES.items()):
            title_label = heading(library_text(title))
            grid.addWidget(title_label, 0, column)
            if method == "cylindrical":
                holder = QLabel()
                holder.setWordWrap(True)
                holder.setAlignment(Qt.AlignmentFlag.AlignTop)
                grid.addWidget(holder, 1, column)
                self.points_note = holder
                shown: QWidget = holder
            else:
                view = MatrixView(4, 4, name=library_text(title))
                grid.addWidget(view, 1, column)
                self.matrices[method] = view
                shown = view
            measure = QLabel()
            measure.setTextFormat(Qt.TextFormat.RichText)
            grid.addWidget(measure, 2, column)
            self.measures[method] = measure
            cost = QLabel()
            cost.setWordWrap(True)
            cost.setTextFormat(Qt.TextFormat.RichText)
            cost.setAlignment(Qt.AlignmentFlag.AlignTop)
            grid.addWidget(cost, 3, column)
            self.costs[method] = cost
            grid.setColumnStretch(column, 1)
            self._columns.append([title_label, shown, measure, cost])
        outer.addStretch(1)
        self.comparisons: tuple[Comparison, ...] = ()
        self._shown: tuple[object, ...] = ()
        self.stacked = False
        #: Methods a row: four side by side, folded to two, then to one, to fit the dock.
        self.folds = WidthFolds(self, 2, lambda level: self._arrange())
        self.updates = ShownUpdates(self, state, lambda _: self.refresh())

    @property
    def methods_per_row(self) -> int:
        """How many methods stand side by side now."""
        return 1 if self.stacked else (4, 2, 1)[self.folds.level]

    def set_stacked(self, stacked: bool) -> None:
        """The methods one under another, for a narrow side dock, or side by side."""
        self.stacked = stacked
        self.folds.refit()

    def _arrange(self) -> None:
        across = self.methods_per_row
        for index, widgets in enumerate(self._columns):
            row, column = divmod(index, across)
            for offset, widget in enumerate(widgets):
                self.grid.removeWidget(widget)
                self.grid.addWidget(widget, row * len(widgets) + offset, column)
        for column in range(len(self._columns)):
            self.grid.setColumnStretch(column, 1 if column < across else 0)

    def refresh(self) -> None:
        """Compute every method for the current lesson."""
        lesson = self.state.lesson
        found = self.model_points(lesson.model)
        points = NO_POINTS if found is None else found
        # The points themselves, not only the model's name: a file read again may have changed.
        key = (lesson.point, lesson.direction, lesson.angle, id(points))
        if key == self._shown and points is self.points:
            return
        self._shown = key
        self.points = points
        self.comparisons = compare_methods(lesson, points)
        worst = max(row.difference for row in self.comparisons)
        self.summary.setText(
            tr_args(
                self.tr(
                    "All four derivations give the same rotation: they differ from formula (3) "
                    "by at most %1 ε (ε = 2.2·10⁻¹⁶, relative to the scene's size). The costs "
                    "are counted by hand from each method's formulas: × multiplications, "
                    "+ additions."
                ),
                number(worst, 1),
            )
        )
        for row in self.comparisons:
            if row.matrix is not None:
                self.matrices[row.method].set_matrix(row.matrix)
            else:
                self.points_note.setText(
                    tr_args(
                        self.tr(
                            "No matrix: §3 moves each point through its cylindrical "
                            "coordinates. Here it moves %1 points (the model's vertices), "
                            "compared with M·p."
                        ),
                        f"{len(points):,}",
                    )
                )
            self.measures[row.method].setText(
                tr_args(self.tr("vs formula (3): <b>%1</b>"), _epsilons(row.difference)) + "<br>"
                f"max |RᵀR − I|: {_epsilons(row.orthogonality)}<br>"
                f"|det R − 1|: {_epsilons(row.determinant)}"
            )
            self.costs[row.method].setText(
                tr_args(
                    self.tr("<b>Build:</b> %1<br><b>Per point:</b> %2<br><i>%3</i>"),
                    library_text(row.cost.build),
                    library_text(row.cost.per_point),
                    library_text(row.cost.remark),
                )
            )
