"""Labels the panels share: headings, refusals, and labels that lay out only when they must."""

from __future__ import annotations

from collections.abc import Sequence

from PySide6.QtCore import QEvent, QSize, Qt
from PySide6.QtGui import (
    QColor,
    QFont,
    QFontDatabase,
    QPainter,
    QPaintEvent,
    QPalette,
    QResizeEvent,
)
from PySide6.QtWidgets import QApplication, QLabel, QSizePolicy, QWidget

from app.core import palette
from app.qt import theme


def monospace() -> QFont:
    """The fixed-width system font at the application's size, so that columns line up."""
    font = QFontDatabase.systemFont(QFontDatabase.SystemFont.FixedFont)
    font.setPointSizeF(QApplication.font().pointSizeF() + 1.0)
    return font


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
