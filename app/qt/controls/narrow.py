"""Buttons and combo boxes that may be narrower than the style makes them, for small screens."""

from __future__ import annotations

from PySide6.QtWidgets import QComboBox, QPushButton, QSizePolicy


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
