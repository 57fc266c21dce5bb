"""A number field that keeps every digit typed: 1e-9 stays 1e-9, not 0.000."""

from __future__ import annotations

import math
from collections.abc import Callable

from PySide6.QtGui import QFocusEvent, QResizeEvent, QValidator
from PySide6.QtWidgets import QDoubleSpinBox, QWidget

from app.core import formatting

#: The largest coordinate a field accepts.
COORDINATE_LIMIT = 1e6
#: Qt's largest number of decimals: a double then survives QDoubleSpinBox's rounding whole.
_ALL_DECIMALS = 323
#: The arrows step in tenths, rounded so that 0.1 + 0.2 shows as 0.3.
_STEP_DECIMALS = 12


def shortest_text(value: float) -> str:
    """The shortest text that reads back as exactly ``value`` (at most 17 significant digits).

    Examples: 1e-9, 0.1, 2, −0.30000000000000004.
    """
    return formatting.shortest(value, minus=formatting.TRUE_MINUS)


def fitted_text(value: float, fits: Callable[[str], bool]) -> str:
    """``value`` as :func:`shortest_text` writes it, or rounded to the most digits that ``fits``.

    Examples: 0.7071067811865476 in a narrow field is 0.70710678; −5.5511151231257827e−17
    is −5.55e−17, never cut to "−5.5511151", which reads as −5.5.
    """
    text = shortest_text(value)
    for digits in range(16, 0, -1):
        if fits(text):
            return text
        text = shortest_text(float(formatting.number(value, significant=digits)))
    return text


def parse_number(text: str) -> float:
    """Read a typed number, with a true minus sign or a hyphen, and a comma or a point.

    Raises
    ------
    ValueError
        When the text is not a finite number.
    """
    cleaned = text.strip().replace("−", "-").replace(",", ".").replace(" ", "")
    value = float(cleaned)
    if not math.isfinite(value):
        raise ValueError(f"expected a finite number, got {text!r}")
    return value


class ExactSpinBox(QDoubleSpinBox):
    """A number field that keeps every digit typed, so that 1e-9 stays 1e-9.

    QDoubleSpinBox rounds to its decimals; here they are all of a double's,
    and the text shown is the shortest that reads back as the same value.
    Where that is wider than the field, the field shows the value rounded to
    the digits that fit, with every digit in its tooltip and while it has the
    focus; the value itself is kept whole.
    """

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setDecimals(_ALL_DECIMALS)
        self.setRange(-COORDINATE_LIMIT, COORDINATE_LIMIT)
        self.setSingleStep(0.1)
        self.setKeyboardTracking(False)
        self.setMinimumWidth(78)

    def textFromValue(self, value: float) -> str:  # noqa: N802 - Qt's name
        """The shortest exact text, or while the field is not being edited, what fits of it."""
        full = shortest_text(value)
        shown = full if self.hasFocus() else fitted_text(value, self._fits)
        self.setToolTip("" if shown == full else full)
        return shown

    def _fits(self, text: str) -> bool:
        editor = self.lineEdit()
        margins = editor.textMargins()
        room = editor.contentsRect().width() - margins.left() - margins.right() - 4
        return editor.fontMetrics().horizontalAdvance(text) <= room

    def _show_value(self) -> None:
        text = self.textFromValue(self.value())
        if text != self.lineEdit().text():
            self.lineEdit().setText(text)

    def focusInEvent(self, event: QFocusEvent) -> None:  # noqa: N802 - Qt's name
        """Show every digit while the value is edited."""
        super().focusInEvent(event)
        self._show_value()
        self.selectAll()

    def focusOutEvent(self, event: QFocusEvent) -> None:  # noqa: N802 - Qt's name
        """Take what was typed, then show what of it fits."""
        super().focusOutEvent(event)
        self._show_value()

    def resizeEvent(self, event: QResizeEvent) -> None:  # noqa: N802 - Qt's name
        """Fit the shown digits to the new width."""
        super().resizeEvent(event)
        if not self.hasFocus():
            self._show_value()

    def valueFromText(self, text: str) -> float:  # noqa: N802 - Qt's name
        """The number typed; the value kept when it is not one, or is the rounded text shown."""
        if text == fitted_text(self.value(), self._fits):
            return self.value()
        try:
            return parse_number(text)
        except ValueError:
            return self.value()

    def validate(self, text: str, position: int) -> tuple[QValidator.State, str, int]:
        """Accept any number in range; let a half-typed one (1e−, −) stand."""
        try:
            value = parse_number(text)
        except ValueError:
            return (QValidator.State.Intermediate, text, position)
        if not -COORDINATE_LIMIT <= value <= COORDINATE_LIMIT:
            return (QValidator.State.Intermediate, text, position)
        return (QValidator.State.Acceptable, text, position)

    def fixup(self, text: str) -> str:
        """A field left half-typed shows its value again."""
        return shortest_text(self.value())

    def stepBy(self, steps: int) -> None:  # noqa: N802 - Qt's name
        """Step by tenths from the value, without the float noise of 0.1 + 0.2."""
        self.setValue(round(self.value() + steps * self.singleStep(), _STEP_DECIMALS))
