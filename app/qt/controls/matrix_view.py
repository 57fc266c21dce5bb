"""A matrix of numbers between brackets: one painted widget, one stop of the Tab key.

The entries are painted, not one label each: a new value repaints the cells
whose text changed and nothing else, and the widget asks its layout again only
when a column must widen or narrow. A screen reader sees a table whose cells
are named as "R, row 2, column 3, 0.3660" (:mod:`app.qt.controls.matrix_access`).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray
from PySide6.QtCore import QEvent, QPoint, QRect, QSize, Qt
from PySide6.QtGui import (
    QColor,
    QFocusEvent,
    QFont,
    QGuiApplication,
    QKeyEvent,
    QKeySequence,
    QMouseEvent,
    QPainter,
    QPaintEvent,
    QPen,
    QTextDocument,
)
from PySide6.QtWidgets import QSizePolicy, QWidget

from app.core import palette
from app.qt import theme
from app.qt.controls import matrix_access
from app.qt.controls.labels import monospace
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
#: Room for the brackets, left and right, and above and below the entries.
SIDE_MARGIN = 12
END_MARGIN = 4
#: Between columns: as ever, and for folded exact entries, which stand closer.
COLUMN_SPACING = 18
FOLDED_SPACING = 10
ROW_SPACING = 3


class MatrixCell:
    """One entry of a :class:`MatrixView`, for reading it as a screen reader or a test does.

    Not a widget: the view paints every entry itself.
    """

    def __init__(self, view: MatrixView, row: int, column: int) -> None:
        self.view, self.row, self.column = view, row, column

    def text(self) -> str:
        """The entry as shown, folded to fit a narrow dock."""
        return self.view.shown_at(self.row, self.column)

    def accessibleName(self) -> str:  # noqa: N802 - as a widget's
        """What a screen reader says: "R, row 2, column 3, 0.3660"."""
        return self.view.cell_name(self.row, self.column)

    def geometry(self) -> QRect:
        """The entry's box in the view."""
        return self.view.cell_rect(self.row, self.column)

    def width(self) -> int:
        """The width of the entry's column."""
        return self.geometry().width()

    def font(self) -> QFont:
        """The entry's type: the matrix's, larger in presentation mode."""
        return self.view.font()

    def shading(self) -> str:
        """How the entry is marked, as CSS: background, text colour and underline; or ""."""
        return self.view.shading_at(self.row, self.column)

    def hasFocus(self) -> bool:  # noqa: N802 - as a widget's
        """Whether the view has the focus at this entry."""
        return self.view.hasFocus() and self.view.current == (self.row, self.column)

    def setFocus(self) -> None:  # noqa: N802 - as a widget's
        """Make this the current entry and give the view the focus."""
        self.view.set_current(self.row, self.column)
        self.view.setFocus(Qt.FocusReason.OtherFocusReason)


class MatrixView(QWidget):
    """A matrix of numbers between brackets, painted in one widget.

    The matrix is one stop of the Tab key; the arrow keys then move from entry
    to entry (Home and End to the first and the last), Ctrl+C copies the rows,
    and a screen reader reads each entry as "R, row 2, column 3, 0.3660".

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
        self.rows, self.columns, self.decimals = rows, columns, decimals
        #: How the exact entries are spelt to fit a narrow dock (:func:`folded_entry`).
        self.fold = 0
        #: The entries as given, and as shown (folded).
        self._texts = [[number(0.0, decimals)] * columns for _ in range(rows)]
        self._shown = [list(row) for row in self._texts]
        self._titles = list(column_titles)
        self.current = (0, 0)
        self._shaded: tuple[set[tuple[int, int]], str] = (set(), palette.CHANGED_ACCENT)
        self._shade_colours = ("", "")
        #: Column widths that only widen while numbers are shown, so that a value one
        #: digit longer does not lay the dock out again each frame.
        self._widths: list[int] = []
        self._heights: list[int] = []
        #: The room between columns and at the brackets (:meth:`set_room`).
        self._spacing_usual, self._side = COLUMN_SPACING, SIDE_MARGIN
        # Whether the texts shown are exact, and the titles' height, by what they were found
        # for: every entry's box asks for both, sixteen times in a paint of a 4x4 matrix.
        self._exact_of: tuple[object, bool] = ((), False)
        self._title_of: tuple[object, int] = ((), 0)
        self.cells = [[MatrixCell(self, i, j) for j in range(columns)] for i in range(rows)]
        self.setFont(monospace())
        self.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        self.setSizePolicy(QSizePolicy.Policy.Maximum, QSizePolicy.Policy.Maximum)
        self.setProperty("matrixEntry", True)
        self.setProperty(matrix_access.MARK, True)
        matrix_access.install()
        self.set_name(name)
        self._measure(reset=True)

    # Sizes ---------------------------------------------------------------------------------

    def room(self) -> tuple[int, int]:
        """The room between the columns and at each side, where the brackets are drawn."""
        return (self._spacing_usual, self._side)

    def set_room(self, spacing: int, margin: int) -> None:
        """Set the room between the columns and at each side, for a panel short of width."""
        if (spacing, margin) != self.room():
            self._spacing_usual, self._side = spacing, margin
            self.updateGeometry()
            self.update()

    def _spacing(self) -> int:
        texts = tuple(map(tuple, self._texts))
        if texts != self._exact_of[0]:
            self._exact_of = (texts, any(not is_decimal(text) for row in texts for text in row))
        exact = self._exact_of[1]
        return (
            min(FOLDED_SPACING, self._spacing_usual) if exact and self.fold else self._spacing_usual
        )

    def _title_height(self) -> int:
        if not self._titles:
            return 0
        key = (tuple(self._titles), self.font().key())
        if key != self._title_of[0]:
            height = max(
                self._title_document(title).size().toSize().height() for title in self._titles
            )
            self._title_of = (key, height)
        return self._title_of[1]

    def _title_document(self, title: str) -> QTextDocument:
        document = QTextDocument()
        document.setDefaultFont(self.font())
        document.setDocumentMargin(0)
        document.setHtml(title)
        return document

    def _measure(self, reset: bool = False) -> bool:
        """Size the columns and rows for the texts shown; whether the size changed."""
        metrics = self.fontMetrics()
        sample = metrics.horizontalAdvance(number(-1.0, self.decimals))
        widths = [
            max([sample] + [self._text_size(self._shown[i][j]).width() for i in range(self.rows)])
            for j in range(self.columns)
        ]
        heights = [
            max(self._text_size(text).height() for text in self._shown[i]) for i in range(self.rows)
        ]
        if not reset and len(self._widths) == len(widths):
            widths = [max(old, new) for old, new in zip(self._widths, widths, strict=True)]
        changed = widths != self._widths or heights != self._heights
        self._widths, self._heights = widths, heights
        if changed:
            self.updateGeometry()
            self.update()
        return changed

    def _outgrown(self, cells: list[tuple[int, int]]) -> bool:
        """Whether a new text of these cells is wider or taller than its column or row."""
        for i, j in cells:
            size = self._text_size(self._shown[i][j])
            if size.width() > self._widths[j] or size.height() > self._heights[i]:
                return True
        return False

    def _text_size(self, text: str) -> QSize:
        lines = text.split("\n")
        metrics = self.fontMetrics()
        width = max(metrics.horizontalAdvance(line) for line in lines)
        return QSize(width, metrics.height() * len(lines))

    def sizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        """The entries, the spaces between them and the brackets' margins."""
        spacing = self._spacing()
        width = sum(self._widths) + spacing * (self.columns - 1) + 2 * self._side
        title = self._title_height()
        height = sum(self._heights) + ROW_SPACING * (self.rows - 1) + 2 * END_MARGIN
        return QSize(width, height + (title + ROW_SPACING if title else 0))

    def minimumSizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        """As large as the size hint: entries are never cut."""
        return self.sizeHint()

    def cell_rect(self, row: int, column: int) -> QRect:
        """The box of one entry, in the view's coordinates."""
        spacing = self._spacing()
        title = self._title_height()
        left = self._side + sum(self._widths[:column]) + spacing * column
        top = END_MARGIN + (title + ROW_SPACING if title else 0)
        top += sum(self._heights[:row]) + ROW_SPACING * row
        return QRect(left, top, self._widths[column], self._heights[row])

    def _cell_at(self, point: QPoint) -> tuple[int, int] | None:
        for i in range(self.rows):
            for j in range(self.columns):
                # Half the spacing around each entry counts as the entry.
                if self.cell_rect(i, j).adjusted(-9, -2, 9, 2).contains(point):
                    return (i, j)
        return None

    # Texts ---------------------------------------------------------------------------------

    def set_name(self, name: str) -> None:
        """Call the matrix ``name`` for a screen reader, and each entry by its row and column."""
        self.name = name
        self.setAccessibleName(
            tr_args(self.tr("%1, %2 by %3 matrix"), name, self.rows, self.columns)
        )
        pattern = self.tr("%1, row %2, column %3, %4")
        # The value comes last in every language, so it is the only part filled in per frame.
        self._cell_names = [
            [tr_args(pattern, name, i + 1, j + 1, "%4") for j in range(self.columns)]
            for i in range(self.rows)
        ]

    def cell_name(self, row: int, column: int) -> str:
        """What a screen reader calls one entry: "R, row 2, column 3, 0.3660"."""
        return self._cell_names[row][column].replace("%4", self._texts[row][column])

    def set_matrix(self, matrix: NDArray[np.float64]) -> None:
        """Show the values of ``matrix``, and tell a screen reader the entries that changed."""
        self.set_texts([[number(value, self.decimals) for value in row] for row in matrix])

    def set_texts(self, texts: Sequence[Sequence[str]]) -> None:
        """Show ``texts``, such as exact entries (√3/2), in place of numbers.

        Only the entries whose text changed are painted again. Entries wider than
        the numbers widen their column; numbers shown again narrow it back.
        """
        was_exact = any(not is_decimal(text) for row in self._texts for text in row)
        exact = any(not is_decimal(text) for row in texts for text in row)
        changed = []
        for i in range(self.rows):
            for j in range(self.columns):
                text = texts[i][j]
                shown = folded_entry(text, self.fold) if exact else text
                if text != self._texts[i][j] or shown != self._shown[i][j]:
                    self._texts[i][j], self._shown[i][j] = text, shown
                    changed.append((i, j))
        if not changed:
            return
        if exact != was_exact or self._outgrown(changed):
            self._measure(reset=exact != was_exact)
        else:
            for i, j in changed:
                self.update(self.cell_rect(i, j).adjusted(-4, -1, 4, 1))
        matrix_access.names_changed(self, changed)

    def set_fold(self, fold: int) -> None:
        """Spell the exact entries tight (1) or on two lines (2) to fit a narrow dock, or not (0).

        Folded exact entries also stand closer, column to column; numbers are as ever.
        """
        if fold == self.fold:
            return
        self.fold = fold
        exact = any(not is_decimal(text) for row in self._texts for text in row)
        if not exact:
            return
        self._shown = [[folded_entry(text, fold) for text in row] for row in self._texts]
        self._measure(reset=True)
        self.updateGeometry()

    def text_at(self, row: int, column: int) -> str:
        """The text of one entry as given, whatever its fold."""
        return self._texts[row][column]

    def shown_at(self, row: int, column: int) -> str:
        """The text of one entry as shown, tight or on two lines in a narrow dock."""
        return self._shown[row][column]

    def column_titles(self) -> tuple[str, ...]:
        """The rich-text headers above the columns."""
        return tuple(self._titles)

    def set_column_titles(self, titles: tuple[str, ...]) -> None:
        """New rich-text headers above the columns, such as in new colours."""
        self._titles = list(titles)
        self.updateGeometry()
        self.update()

    # Shading -------------------------------------------------------------------------------

    def highlight(
        self, entries: set[tuple[int, int]], accent: str = palette.CHANGED_ACCENT
    ) -> None:
        """Shade some entries with ``accent``, toned to the palette so that their text reads."""
        before, after = self._shaded[0], set(entries)
        colours = theme.shade(accent, self.palette())
        recoloured = colours != self._shade_colours
        self._shaded = (after, accent)
        self._shade_colours = colours
        for i, j in before | after if recoloured else before ^ after:
            self.update(self.cell_rect(i, j).adjusted(-4, -1, 4, 1))

    def shaded(self) -> set[tuple[int, int]]:
        """The entries shaded now."""
        return set(self._shaded[0])

    def shading_at(self, row: int, column: int) -> str:
        """How one entry is marked, as CSS, or "" for not at all."""
        if (row, column) not in self._shaded[0]:
            return ""
        background, text = self._shade_colours
        # Underlined as well as shaded, so that a marked entry shows without its colour.
        return f"background: {background}; color: {text}; text-decoration: underline;"

    def changeEvent(self, event: QEvent) -> None:  # noqa: N802 - Qt's name
        """Shade again in the new palette's colours; measure again in a new font."""
        super().changeEvent(event)
        kind = event.type()
        if kind == QEvent.Type.PaletteChange and self._shaded[0]:
            self._shade_colours = theme.shade(self._shaded[1], self.palette())
            self.update()
        elif kind in (QEvent.Type.FontChange, QEvent.Type.StyleChange):
            self._measure(reset=True)

    # Painting ------------------------------------------------------------------------------

    def paintEvent(self, event: QPaintEvent) -> None:  # noqa: N802 - Qt's name
        """The entries that need it, the brackets, and a ring round the focused entry."""
        painter = QPainter(self)
        painter.setFont(self.font())
        area = event.rect()
        # The entries in a label's colour, as they were drawn when each was a label.
        ink = self.palette().windowText().color()
        for i in range(self.rows):
            for j in range(self.columns):
                box = self.cell_rect(i, j)
                if box.adjusted(-4, -1, 4, 1).intersects(area):
                    self._paint_cell(painter, i, j, box, ink)
        self._paint_titles(painter)
        # Thicker with larger type, so that the brackets carry on a projector.
        painter.setPen(
            QPen(self.palette().text().color(), max(1.6, self.font().pointSizeF() / 7.0))
        )
        top = self.cell_rect(0, 0).top() - 2
        bottom = self.cell_rect(self.rows - 1, 0).bottom() + 2
        left, right, arm = 3, self.width() - 4, 5
        for x, sign in ((left, 1), (right, -1)):
            painter.drawLine(x, top, x, bottom)
            painter.drawLine(x, top, x + sign * arm, top)
            painter.drawLine(x, bottom, x + sign * arm, bottom)
        if self.hasFocus():
            # The entries have no frame of their own, so the matrix rings the focused one.
            painter.setPen(QPen(focus_colour(self.palette()), 2))
            painter.setBrush(Qt.BrushStyle.NoBrush)
            painter.drawRect(self.cell_rect(*self.current).adjusted(-4, -1, 3, 0))
        painter.end()

    def _paint_cell(
        self, painter: QPainter, row: int, column: int, box: QRect, ink: QColor
    ) -> None:
        font = QFont(self.font())
        pen = ink
        if (row, column) in self._shaded[0]:
            background, text = self._shade_colours
            painter.fillRect(box, QColor(background))
            pen = QColor(text)
            font.setUnderline(True)
        painter.setFont(font)
        painter.setPen(pen)
        flags = Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter
        painter.drawText(box, int(flags), self._shown[row][column])

    def _paint_titles(self, painter: QPainter) -> None:
        for j, title in enumerate(self._titles):
            document = self._title_document(title)
            box = self.cell_rect(0, j)
            width = document.idealWidth()
            painter.save()
            painter.translate(box.right() - width, END_MARGIN)
            document.drawContents(painter)
            painter.restore()

    # Keys and the mouse --------------------------------------------------------------------

    def set_current(self, row: int, column: int) -> None:
        """Make (row, column) the entry the Tab key comes to and the arrows move from."""
        if (row, column) == self.current:
            return
        before = self.current
        self.current = (row, column)
        for i, j in (before, self.current):
            self.update(self.cell_rect(i, j).adjusted(-6, -3, 6, 3))
        matrix_access.focus_moved(self)

    def current_cell(self) -> MatrixCell:
        """The entry the Tab key comes to, and the arrow keys move from."""
        return self.cells[self.current[0]][self.current[1]]

    def _target(self, key: Qt.Key) -> tuple[int, int] | None:
        if key == Qt.Key.Key_Home:
            return (0, 0)
        if key == Qt.Key.Key_End:
            return (self.rows - 1, self.columns - 1)
        move = _MOVES.get(key)
        if move is None:
            return None
        i, j = self.current
        return (min(max(i + move[0], 0), self.rows - 1), min(max(j + move[1], 0), self.columns - 1))

    def event(self, event: QEvent) -> bool:
        """The window's Left, Right and Home turn the model; here they move between entries."""
        if event.type() == QEvent.Type.ShortcutOverride and isinstance(event, QKeyEvent):
            plain = not event.modifiers() & ~Qt.KeyboardModifier.KeypadModifier
            if (plain and self._target(Qt.Key(event.key())) is not None) or event.matches(
                QKeySequence.StandardKey.Copy
            ):
                event.accept()
                return True
        return super().event(event)

    def keyPressEvent(self, event: QKeyEvent) -> None:  # noqa: N802 - Qt's name
        """Move between the entries with the arrow keys; copy the rows with Ctrl+C."""
        if event.matches(QKeySequence.StandardKey.Copy):
            QGuiApplication.clipboard().setText(self.copy_text())
            return
        target = self._target(Qt.Key(event.key()))
        if target is None or event.modifiers() & ~Qt.KeyboardModifier.KeypadModifier:
            super().keyPressEvent(event)
            return
        self.set_current(*target)

    def copy_text(self) -> str:
        """The entries as given, a row a line and tabs between them, for a spreadsheet."""
        return "\n".join("\t".join(row) for row in self._texts)

    def mousePressEvent(self, event: QMouseEvent) -> None:  # noqa: N802 - Qt's name
        """A click on an entry makes it the current one."""
        cell = self._cell_at(event.position().toPoint())
        if cell is not None:
            self.set_current(*cell)
            self.setFocus(Qt.FocusReason.MouseFocusReason)
        super().mousePressEvent(event)

    def focusInEvent(self, event: QFocusEvent) -> None:  # noqa: N802 - Qt's name
        """Ring the current entry."""
        super().focusInEvent(event)
        self.update(self.cell_rect(*self.current).adjusted(-6, -3, 6, 3))
        matrix_access.focus_moved(self)

    def focusOutEvent(self, event: QFocusEvent) -> None:  # noqa: N802 - Qt's name
        """Take the ring off."""
        super().focusOutEvent(event)
        self.update(self.cell_rect(*self.current).adjusted(-6, -3, 6, 3))
