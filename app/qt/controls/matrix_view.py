"""A matrix of numbers between brackets, one stop of the Tab key, with entries to move between."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray
from PySide6.QtCore import QEvent, QObject, Qt
from PySide6.QtGui import QEnterEvent, QKeyEvent, QPainter, QPaintEvent, QPen
from PySide6.QtWidgets import QFrame, QGridLayout, QLabel, QSizePolicy, QWidget

from app.core import palette
from app.qt import theme
from app.qt.controls.labels import FixedLabel, monospace
from app.qt.controls.numbers import folded_entry, is_decimal, number
from app.qt.focus_ring import focus_colour
from app.qt.i18n import tr_args

#: The keys that move between a matrix's entries, as (rows, columns) to move by.
_MOVES = {
    Qt.Key.Key_Left: (0, -1),
    Qt.Key.Key_Right: (0, 1),
    Qt.Key.Key_Up: (-1, 0),
    Qt.Key.Key_Down: (1, 0),
}


class MatrixView(QFrame):
    """A matrix of numbers between brackets, one label per entry.

    The matrix is one stop of the Tab key; the arrow keys then move from entry
    to entry (Home and End to the first and the last), and a screen reader
    reads each as "R, row 2, column 3, 0.3660".

    Parameters
    ----------
    rows, columns : int
    decimals : int
        Digits after the point.
    column_titles : tuple of str, optional
        Rich-text headers above the columns.
    name : str, optional
        What a screen reader calls the matrix, such as "R".
    """

    def __init__(
        self,
        rows: int,
        columns: int,
        decimals: int = 4,
        column_titles: tuple[str, ...] = (),
        parent: QWidget | None = None,
        name: str = "",
    ):
        super().__init__(parent)
        self.decimals = decimals
        #: Whether entries other than numbers are shown, which may have widened the cells.
        self._showing_texts = False
        #: How the exact entries are spelt to fit a narrow dock (:func:`folded_entry`).
        self.fold = 0
        #: The entries as given, whatever their fold.
        self._texts: list[list[str]] = []
        self._current = (0, 0)
        self._shaded: tuple[set[tuple[int, int]], str] = (set(), palette.CHANGED_ACCENT)
        self.setFrameShape(QFrame.Shape.NoFrame)
        layout = QGridLayout(self)
        layout.setHorizontalSpacing(18)
        layout.setVerticalSpacing(3)
        layout.setContentsMargins(12, 4, 12, 4)
        self._first_row = 1 if column_titles else 0
        for j, title in enumerate(column_titles):
            header = QLabel(title)
            header.setTextFormat(Qt.TextFormat.RichText)
            header.setAlignment(Qt.AlignmentFlag.AlignRight)
            layout.addWidget(header, 0, j)
        self.cells: list[list[FixedLabel]] = []
        self._pointer_over = False
        font = monospace()
        self.setSizePolicy(QSizePolicy.Policy.Maximum, QSizePolicy.Policy.Maximum)
        for i in range(rows):
            row = []
            for j in range(columns):
                cell = FixedLabel(number(-1.0, decimals), font=font)
                cell.setAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
                cell.setFocusPolicy(self._policy(i, j))
                cell.setProperty("matrixEntry", True)
                cell.installEventFilter(self)
                layout.addWidget(cell, i + self._first_row, j)
                row.append(cell)
            self.cells.append(row)
        self.set_name(name)

    def enterEvent(self, event: QEnterEvent) -> None:  # noqa: N802 - Qt's name
        """Let the mouse select the entries' text, from the moment it comes over the matrix.

        A label that can be selected costs a text control of its own: 9 ms of every
        start for the window's 194 entries, most of which no one ever selects. The
        pointer crosses the matrix's margin before any entry, and Qt tells the matrix
        of each entry the pointer enters, so the flag is set before the first press.
        """
        super().enterEvent(event)
        self._pointer_over = True
        self.make_selectable()
        self._set_policies()

    def leaveEvent(self, event: QEvent) -> None:  # noqa: N802 - Qt's name
        """Let only the current entry take the focus again once the pointer has left."""
        super().leaveEvent(event)
        self._pointer_over = False
        self._set_policies()

    def _policy(self, row: int, column: int) -> Qt.FocusPolicy:
        """The current entry is the Tab stop; the others take a click while the pointer is over.

        The arrows reach every entry whatever its policy. A label that can take the
        focus draws through a text control of its own, which must lay out each new
        text before its paint: 25 entries change ten times a second while the angle
        plays.
        """
        if (row, column) == self._current:
            return Qt.FocusPolicy.StrongFocus
        return Qt.FocusPolicy.ClickFocus if self._pointer_over else Qt.FocusPolicy.NoFocus

    def _set_policies(self) -> None:
        for i, row in enumerate(self.cells):
            for j, cell in enumerate(row):
                policy = self._policy(i, j)
                if cell.focusPolicy() != policy:
                    cell.setFocusPolicy(policy)

    def make_selectable(self) -> None:
        """Let the mouse select the text of every entry."""
        selectable = Qt.TextInteractionFlag.TextSelectableByMouse
        if self.cells[0][0].textInteractionFlags() == selectable:
            return
        for row in self.cells:
            for cell in row:
                # Qt sets a selectable label's focus policy; the matrix keeps its own.
                policy = cell.focusPolicy()
                cell.setTextInteractionFlags(selectable)
                cell.setFocusPolicy(policy)

    def set_name(self, name: str) -> None:
        """Call the matrix ``name`` for a screen reader, and each entry by its row and column."""
        self.name = name
        self.setAccessibleName(
            tr_args(self.tr("%1, %2 by %3 matrix"), name, len(self.cells), len(self.cells[0]))
        )
        pattern = self.tr("%1, row %2, column %3, %4")
        # The value comes last in every language, so it is the only part filled in per frame.
        self._cell_names = [
            [tr_args(pattern, name, i + 1, j + 1, "%4") for j in range(len(row))]
            for i, row in enumerate(self.cells)
        ]
        for i, row in enumerate(self.cells):
            for j, cell in enumerate(row):
                cell.setAccessibleName(self._cell_names[i][j].replace("%4", cell.text()))

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        """Move between the entries with the arrow keys; show which one has the focus."""
        kind = event.type()
        if kind in (QEvent.Type.FocusIn, QEvent.Type.FocusOut):
            if kind == QEvent.Type.FocusIn:
                self._make_current(watched)
            self.update()
        elif kind in (QEvent.Type.KeyPress, QEvent.Type.ShortcutOverride) and isinstance(
            event, QKeyEvent
        ):
            target = self._target(Qt.Key(event.key()))
            if target is None or event.modifiers() & ~Qt.KeyboardModifier.KeypadModifier:
                return False
            if kind == QEvent.Type.ShortcutOverride:
                # The window's Left, Right and Home turn the model; here they move between entries.
                event.accept()
                return True
            self.cells[target[0]][target[1]].setFocus(Qt.FocusReason.OtherFocusReason)
            return True
        return False

    def _target(self, key: Qt.Key) -> tuple[int, int] | None:
        rows, columns = len(self.cells), len(self.cells[0])
        if key == Qt.Key.Key_Home:
            return (0, 0)
        if key == Qt.Key.Key_End:
            return (rows - 1, columns - 1)
        move = _MOVES.get(key)
        if move is None:
            return None
        i, j = self._current
        return (min(max(i + move[0], 0), rows - 1), min(max(j + move[1], 0), columns - 1))

    def _make_current(self, cell: QObject) -> None:
        for i, row in enumerate(self.cells):
            for j, candidate in enumerate(row):
                if candidate is cell and (i, j) != self._current:
                    self._current = (i, j)
                    self._set_policies()
                    return

    def current_cell(self) -> FixedLabel:
        """The entry the Tab key comes to, and the arrow keys move from."""
        return self.cells[self._current[0]][self._current[1]]

    def paintEvent(self, event: QPaintEvent) -> None:  # noqa: N802 - Qt's name
        """Draw square brackets around the entries."""
        super().paintEvent(event)
        painter = QPainter(self)
        # Thicker with larger type, so that the brackets carry on a projector.
        width = max(1.6, self.cells[0][0].font().pointSizeF() / 7.0)
        painter.setPen(QPen(self.palette().text().color(), width))
        top = self.cells[0][0].geometry().top() - 2
        bottom = self.cells[-1][0].geometry().bottom() + 2
        left, right, arm = 3, self.width() - 4, 5
        for x, sign in ((left, 1), (right, -1)):
            painter.drawLine(x, top, x, bottom)
            painter.drawLine(x, top, x + sign * arm, top)
            painter.drawLine(x, bottom, x + sign * arm, bottom)
        cell = self.current_cell()
        if cell.hasFocus():
            # The entries have no frame of their own, so the matrix rings the focused one.
            painter.setPen(QPen(focus_colour(self.palette()), 2))
            painter.drawRect(cell.geometry().adjusted(-4, -1, 3, 0))
        painter.end()

    def set_matrix(self, matrix: NDArray[np.float64]) -> None:
        """Show the values of ``matrix``, and tell a screen reader the entries that changed."""
        self.set_texts([[number(value, self.decimals) for value in row] for row in matrix])

    def set_texts(self, texts: Sequence[Sequence[str]]) -> None:
        """Show ``texts``, such as exact entries (√3/2), in place of numbers.

        Entries wider than the numbers widen their column; numbers shown again
        narrow it back.
        """
        names = self._cell_names
        exact = any(not is_decimal(text) for row in texts for text in row)
        self._texts = [list(row) for row in texts]
        for i, row in enumerate(self.cells):
            for j, cell in enumerate(row):
                text = texts[i][j]
                shown = folded_entry(text, self.fold) if exact else text
                if shown != cell.text():
                    if not exact and self._showing_texts:
                        cell.fit_sample()
                    cell.setText(shown)
                    cell.setAccessibleName(names[i][j].replace("%4", text))
        self._showing_texts = exact
        layout = self.layout()
        assert isinstance(layout, QGridLayout)
        spacing = 10 if exact and self.fold else 18
        if layout.horizontalSpacing() != spacing:
            layout.setHorizontalSpacing(spacing)

    def set_fold(self, fold: int) -> None:
        """Spell the exact entries tight (1) or on two lines (2) to fit a narrow dock, or not (0).

        Folded exact entries also stand closer, column to column; numbers are as ever.
        """
        if fold == self.fold:
            return
        self.fold = fold
        if not self._showing_texts:
            return
        # Each entry narrows to its sample first: a fixed size only ever grows.
        for row in self.cells:
            for cell in row:
                cell.fit_sample()
        self.set_texts(self._texts)
        # Laid out now, the matrix tells the panel its new width at once, for the next fold.
        layout = self.layout()
        if layout is not None:
            layout.activate()

    def text_at(self, row: int, column: int) -> str:
        """The text of one entry as given, whatever its fold."""
        if self._texts:
            return self._texts[row][column]
        return self.cells[row][column].text()

    def shown_at(self, row: int, column: int) -> str:
        """The text of one entry as shown, tight or on two lines in a narrow dock."""
        return self.cells[row][column].text()

    def highlight(
        self, entries: set[tuple[int, int]], accent: str = palette.CHANGED_ACCENT
    ) -> None:
        """Shade some entries with ``accent``, toned to the palette so that their text reads."""
        self._shaded = (set(entries), accent)
        background, text = theme.shade(accent, self.palette())
        # Underlined as well as shaded, so that a marked entry shows without its colour.
        style = f"background: {background}; color: {text}; text-decoration: underline;"
        for i, row in enumerate(self.cells):
            for j, cell in enumerate(row):
                sheet = style if (i, j) in entries else ""
                # A new style sheet re-polishes the widget, even when it is the same one.
                if cell.styleSheet() != sheet:
                    cell.setStyleSheet(sheet)

    def shaded(self) -> set[tuple[int, int]]:
        """The entries shaded now."""
        return set(self._shaded[0])

    def changeEvent(self, event: QEvent) -> None:  # noqa: N802 - Qt's name
        """Shade again in the new palette's colours."""
        super().changeEvent(event)
        if event.type() == QEvent.Type.PaletteChange and self._shaded[0]:
            self.highlight(*self._shaded)
