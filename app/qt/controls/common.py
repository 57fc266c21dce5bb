"""Small pieces the panels share: a matrix display, headings, and how numbers are shown."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray
from PySide6.QtCore import QEvent, QObject, QSize, Qt
from PySide6.QtGui import (
    QColor,
    QEnterEvent,
    QFont,
    QFontDatabase,
    QKeyEvent,
    QPainter,
    QPaintEvent,
    QPalette,
    QPen,
    QResizeEvent,
)
from PySide6.QtWidgets import (
    QApplication,
    QComboBox,
    QFrame,
    QGridLayout,
    QLabel,
    QMessageBox,
    QPushButton,
    QSizePolicy,
    QWidget,
)

from app.core import formatting, palette
from app.core.compare import EPS as EPS
from app.qt import theme
from app.qt.focus_ring import focus_colour
from app.qt.i18n import tr_args


def number(value: float, decimals: int = 4) -> str:
    """A number as the panels show it: :func:`app.core.formatting.number` with a true minus."""
    return formatting.number(value, decimals, minus=formatting.TRUE_MINUS)


def vector(values: NDArray[np.float64] | tuple[float, ...], decimals: int = 4) -> str:
    """A vector as the panels show it, ``(x, y, z)``."""
    return formatting.vector(values, decimals, minus=formatting.TRUE_MINUS)


def _is_decimal(text: str) -> bool:
    return text.replace("−", "-").lstrip("-").replace(".", "", 1).isdigit()


def folded_entry(text: str, fold: int) -> str:
    """An exact entry spelt for a narrower matrix: ``fold`` 0 as given, 1 tight, 2 on two lines.

    Tight drops the spaces around a sum's signs, ``(1+√3)/3``; two lines put a
    fraction's denominator under its numerator, ``(1+√3)`` over ``/3``. Numbers
    and short entries keep their one line whatever the fold.
    """
    if fold <= 0 or _is_decimal(text):
        return text
    tight = text.replace(" + ", "+").replace(" − ", "−")
    if fold == 1 or ")/" not in tight:
        return tight
    cut = tight.rindex(")/") + 1
    return f"{tight[:cut]}\n{tight[cut:]}"


def in_eps(value: float) -> str:
    """A small error in units of machine epsilon, such as ``2.2e-16 (1.0 ε)``."""
    return f"{value:.2g} ({value / EPS:.1f} ε)"


def monospace() -> QFont:
    """The fixed-width system font at the application's size, so that columns line up."""
    font = QFontDatabase.systemFont(QFontDatabase.SystemFont.FixedFont)
    font.setPointSizeF(QApplication.font().pointSizeF() + 1.0)
    return font


def snug(button: QPushButton) -> QPushButton:
    """Let a button be as narrow as its text, not the style's 80 pixels.

    A row of one-letter buttons at the style's width takes the room of the
    controls beside it on a 1024-pixel projector; the button still widens to
    its usual size where there is room.
    """
    metrics = button.fontMetrics()
    text_width = metrics.horizontalAdvance(button.text()) + 2 * metrics.height()
    button.setMinimumWidth(min(button.sizeHint().width(), text_width))
    button.setSizePolicy(QSizePolicy.Policy.Preferred, button.sizePolicy().verticalPolicy())
    return button


def cut_titles(combo: QComboBox) -> QComboBox:
    """Let a combo box be narrower than its longest title, which is then cut, not the panel."""
    combo.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
    combo.setMinimumContentsLength(12)
    return combo


def heading(text: str, wrap: bool = False) -> QLabel:
    """A bold caption above a group of values; a long one may ``wrap`` in a narrow dock."""
    label = QLabel(f"<b>{text}</b>")
    label.setTextFormat(Qt.TextFormat.RichText)
    label.setWordWrap(wrap)
    return label


#: The red of a refusal, as drawn on a light background.
ERROR_RED = "#b00020"
#: The least contrast of a refusal on a high-contrast palette: WCAG's level AAA.
HIGH_CONTRAST_ERROR = 7.0


class ErrorLabel(QLabel):
    """Why an entry was refused: bold, in a red that reads on the theme's background.

    On the dark theme's grey the light theme's red would have a contrast of 1.9; it is
    lifted to the 4.5 of body text (7 on a high-contrast palette, whose own text is at
    least 15), and again whenever the theme changes.
    """

    def __init__(self, text: str = "", parent: QWidget | None = None) -> None:
        super().__init__(text, parent)
        font = self.font()
        font.setBold(True)
        self.setFont(font)
        self._colour = ""
        self._use_theme_red()

    def _use_theme_red(self) -> None:
        high = theme.is_high_contrast(QApplication.palette(), ask_system=False)
        least = HIGH_CONTRAST_ERROR if high else palette.MINIMUM_CONTRAST
        red = palette.readable(ERROR_RED, theme.base_colour(), least)
        if red != self._colour:
            self._colour = red
            colours = self.palette()
            colours.setColor(QPalette.ColorRole.WindowText, QColor(red))
            self.setPalette(colours)

    def changeEvent(self, event: QEvent) -> None:  # noqa: N802 - Qt's name
        """Take the new theme's red."""
        super().changeEvent(event)
        if event.type() == QEvent.Type.PaletteChange:
            self._use_theme_red()


class FixedLabel(QLabel):
    """A label whose size changes only when its text outgrows it.

    A label's new text asks its layout to recompute the whole dock; a widget of
    fixed size does not ask. So the size is fixed to that of a sample text, as
    wide as the values usually get, and widened (never narrowed) when a longer
    value comes. Changing a number then repaints the label and nothing else.

    Parameters
    ----------
    sample : str
        A text at least as large as the usual ones, such as ``"−0.0000"``.
    font : QFont, optional
        The label's type, set before its size is taken (setting it after would
        size the label twice more).
    """

    def __init__(
        self, sample: str, parent: QWidget | None = None, font: QFont | None = None
    ) -> None:
        super().__init__(sample, parent)
        if font is not None:
            self.setFont(font)
        self.sample = sample
        self.setFixedSize(self.sizeHint())

    def setText(self, text: str) -> None:  # noqa: N802 - Qt's name
        """Show ``text``, growing only if it does not fit."""
        if text == self.text():
            return
        super().setText(text)
        if self._has_text_control():
            # Such a label lays its text out at its first paint, and a layout during a
            # paint asks for a second paint a turn later, in a frame of its own. Laid
            # out now (20 µs), it is painted once.
            self.heightForWidth(self.width())
        plain = self.textFormat() == Qt.TextFormat.PlainText or "<" not in text
        # The text's advance is a fraction of the cost of a size hint.
        if plain and "\n" not in text and self._width(text) <= self.width():
            return
        hint = self.sizeHint()
        if hint.width() > self.width() or hint.height() > self.height():
            self._fit()

    def _has_text_control(self) -> bool:
        """Whether Qt draws the text through a text control, for the focus or a selection."""
        selectable = (
            Qt.TextInteractionFlag.TextSelectableByMouse
            | Qt.TextInteractionFlag.TextSelectableByKeyboard
        )
        return self.focusPolicy() != Qt.FocusPolicy.NoFocus or bool(
            self.textInteractionFlags() & selectable
        )

    def _width(self, text: str) -> int:
        margins = self.contentsMargins()
        extra = margins.left() + margins.right() + 2 * max(self.margin(), 0) + self.indent()
        return self.fontMetrics().horizontalAdvance(text) + max(extra, 0)

    def changeEvent(self, event: QEvent) -> None:  # noqa: N802 - Qt's name
        """Fit again when the font changes, as in presentation mode."""
        super().changeEvent(event)
        if not hasattr(self, "sample"):
            return  # the type given to the constructor: the size is taken next
        if event.type() in (QEvent.Type.FontChange, QEvent.Type.StyleChange):
            # Free the size first: a fixed size holds the old type's hint, and smaller
            # type (presentation on a small projector) must be able to shrink it.
            self.setMinimumSize(0, 0)
            self.setMaximumSize(16777215, 16777215)
            text = self.text()
            QLabel.setText(self, self.sample)
            sample = self.sizeHint()
            QLabel.setText(self, text)
            hint = self.sizeHint()
            self.setFixedSize(
                max(sample.width(), hint.width()), max(sample.height(), hint.height())
            )

    def _fit(self) -> None:
        hint = self.sizeHint()
        self.setFixedSize(max(hint.width(), self.width()), max(hint.height(), self.height()))

    def fit_sample(self) -> None:
        """Narrow the label back to its sample's size, after a wider text than usual."""
        # A fixed size holds the size hint at the wider text's: free it first.
        self.setMinimumSize(0, 0)
        self.setMaximumSize(16777215, 16777215)
        QLabel.setText(self, self.sample)
        self.setFixedSize(self.sizeHint())


class ElidedLabel(QWidget):
    """One line of text that ends in "…" where it does not fit, with the whole text as a tooltip.

    Long status lines must not widen the window past a small screen. The text is
    painted, not a QLabel's: a label's new text asks every layout up to the
    window's to lay out again, and the window's layout then moves each dock again
    and repaints its tab bar, several milliseconds for a status line that changes
    ten times a second while the angle plays.
    """

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._full = ""
        self.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Fixed)

    def set_full_text(self, text: str) -> None:
        """Show ``text``, shortened to the label's width."""
        if text == self._full:
            return
        self._full = text
        self.setToolTip(text)
        self.setAccessibleName(text)
        self.update()

    def full_text(self) -> str:
        """The text before shortening."""
        return self._full

    def text(self) -> str:
        """The text as shown: shortened to the width, with "…" at its end if it was."""
        width = self.contentsRect().width()
        return self.fontMetrics().elidedText(self._full, Qt.TextElideMode.ElideRight, width)

    def sizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        """The whole text's width, one line high."""
        margins = self.contentsMargins()
        metrics = self.fontMetrics()
        return QSize(
            metrics.horizontalAdvance(self._full) + margins.left() + margins.right(),
            metrics.height() + margins.top() + margins.bottom(),
        )

    def minimumSizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        """As narrow as one character and the ellipsis."""
        return QSize(self.fontMetrics().horizontalAdvance("M…"), self.sizeHint().height())

    def paintEvent(self, event: QPaintEvent) -> None:  # noqa: N802 - Qt's name
        """The shortened text, in the palette's colour for text on the window."""
        painter = QPainter(self)
        painter.setPen(self.palette().color(self.foregroundRole()))
        flags = Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignVCenter
        painter.drawText(self.contentsRect(), int(flags), self.text())

    def changeEvent(self, event: QEvent) -> None:  # noqa: N802 - Qt's name
        """A new font (presentation mode) changes the line's height."""
        super().changeEvent(event)
        if event.type() == QEvent.Type.FontChange:
            self.updateGeometry()


class WrappedLabel(QWidget):
    """Text wrapped to the width it is given, which asks for a layout only when its height changes.

    A word-wrapped QLabel's new text asks every layout up to the window's to lay
    out again, though its height mostly stays: the window's layout then moves
    each dock and repaints their tab bars, a turn later, in a frame of its own.
    Here the label lies in a widget without a layout, which sizes it by hand and
    passes a request on only when the label's height for its width has changed.

    Attributes
    ----------
    label : QLabel
        The label itself, word-wrapped; its text is set through this widget.
    """

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.label = QLabel(self)
        self.label.setWordWrap(True)
        # A label's policy, for styles that space a layout's items by their kind.
        policy = QSizePolicy(
            QSizePolicy.Policy.Preferred,
            QSizePolicy.Policy.Preferred,
            QSizePolicy.ControlType.Label,
        )
        policy.setHeightForWidth(True)
        self.setSizePolicy(policy)
        self._height = -1
        # Whether a new text kept its height at the current width without telling the
        # layout, which keeps the heights it was given for a few other widths.
        self._unannounced = False

    def text(self) -> str:
        """The label's text."""
        return self.label.text()

    def setText(self, text: str) -> None:  # noqa: N802 - Qt's name
        """Show ``text``; the layouts around are asked again only if it needs another height."""
        if text != self.label.text():
            self.label.setText(text)
            self._fit()

    def setFont(self, font: QFont | str | Sequence[str]) -> None:  # noqa: N802 - Qt's name
        """The type of the widget and of its label.

        The label is given it too, not left to inherit it: a style sheet's type set on a
        panel (presentation mode) and taken off again leaves a label with the
        application's type, unless the label has a type of its own.
        """
        super().setFont(font)
        self.label.setFont(font)

    def setTextFormat(self, text_format: Qt.TextFormat) -> None:  # noqa: N802 - Qt's name
        """The label's text format."""
        self.label.setTextFormat(text_format)
        self._fit()

    def _fit(self) -> None:
        # Also lays the text out before its paint, so that it is painted once.
        height = self.label.heightForWidth(max(self.width(), 1))
        if height != self._height:
            self._height = height
            self._announce()
        else:
            self._unannounced = True

    def _announce(self) -> None:
        self._unannounced = False
        self.updateGeometry()

    def hasHeightForWidth(self) -> bool:  # noqa: N802 - Qt's name
        """The height follows the width, as the label's does."""
        return True

    def heightForWidth(self, width: int) -> int:  # noqa: N802 - Qt's name
        """The label's height at ``width``."""
        return self.label.heightForWidth(width)

    def sizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        """The label's size hint."""
        return self.label.sizeHint()

    def minimumSizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        """The label's smallest size."""
        return self.label.minimumSizeHint()

    def resizeEvent(self, event: QResizeEvent) -> None:  # noqa: N802 - Qt's name
        """The label fills the widget; its height for the new width is the one to keep."""
        super().resizeEvent(event)
        self.label.setGeometry(self.rect())
        self._height = self.label.heightForWidth(max(self.width(), 1))
        if self._unannounced and self._height != self.height():
            # Back at a width the layout had asked about before the text changed: its
            # answer is the old text's, so it is asked again.
            self._announce()

    def changeEvent(self, event: QEvent) -> None:  # noqa: N802 - Qt's name
        """A new font (presentation mode) changes the width wanted too."""
        super().changeEvent(event)
        if event.type() in (QEvent.Type.FontChange, QEvent.Type.StyleChange):
            self._height = -1
            self._announce()

    def event(self, event: QEvent) -> bool:
        """The label's own request is passed on only for a new height."""
        if event.type() == QEvent.Type.LayoutRequest:
            self._fit()
            return True
        return super().event(event)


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
        exact = any(not _is_decimal(text) for row in texts for text in row)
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


def plain_message(
    parent: QWidget | None,
    icon: QMessageBox.Icon,
    title: str,
    text: str,
    buttons: QMessageBox.StandardButton = QMessageBox.StandardButton.Ok,
    default: QMessageBox.StandardButton = QMessageBox.StandardButton.NoButton,
) -> QMessageBox.StandardButton:
    """Ask or tell in a modal message box whose text is shown as written; the button chosen.

    QMessageBox's static functions take text that looks like markup as rich text: a
    file named ``<img src=…>.stl`` in a message would be rendered, and its image read.
    """
    box = QMessageBox(icon, title, text, buttons, parent)
    box.setTextFormat(Qt.TextFormat.PlainText)
    box.setDefaultButton(default)
    return QMessageBox.StandardButton(box.exec())
