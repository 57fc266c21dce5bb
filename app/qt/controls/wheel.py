"""The mouse wheel scrolls a panel past its fields, and turns a field only once it is chosen.

A spin box, a list box or a slider takes the wheel whenever the pointer is over
it. In a panel that scrolls (a dock on a 1024×768 projector, the two-turns
dialog on a laptop at 150 %), the wheel that scrolls the panel brings a field
under the pointer, and the next turns of the wheel would change its value, or
the derivation, instead of scrolling on. Inside such a panel a field takes the
wheel only once the user has chosen it, by a click, Tab or its shortcut: the
focus a dialog gives its first field as it opens does not count. Where the panel
has nothing to scroll, the wheel turns the field under it as before.
"""

from __future__ import annotations

from PySide6.QtCore import QEvent, QObject, Qt
from PySide6.QtGui import QFocusEvent
from PySide6.QtWidgets import (
    QAbstractSlider,
    QAbstractSpinBox,
    QApplication,
    QComboBox,
    QScrollArea,
    QScrollBar,
    QWidget,
)

#: The kinds of field that a turn of the wheel changes.
WHEEL_FIELDS = (QAbstractSpinBox, QComboBox, QAbstractSlider)


#: How the focus comes to a field that the user chose.
CHOSEN = frozenset(
    {
        Qt.FocusReason.MouseFocusReason,
        Qt.FocusReason.TabFocusReason,
        Qt.FocusReason.BacktabFocusReason,
        Qt.FocusReason.ShortcutFocusReason,
    }
)
_CHOSEN_PROPERTY = "wheelChosen"


class _PastFields(QObject):
    """Hands a wheel over a field not chosen to the area, while it can scroll."""

    def __init__(self, area: QScrollArea) -> None:
        super().__init__(area)
        self.area = area

    def _can_scroll(self) -> bool:
        bars = (self.area.verticalScrollBar(), self.area.horizontalScrollBar())
        return any(bar.maximum() > bar.minimum() for bar in bars)

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        kind = event.type()
        if kind == QEvent.Type.FocusIn and isinstance(event, QFocusEvent):
            watched.setProperty(_CHOSEN_PROPERTY, event.reason() in CHOSEN)
        elif kind == QEvent.Type.FocusOut:
            watched.setProperty(_CHOSEN_PROPERTY, False)
        elif (
            kind == QEvent.Type.Wheel
            and isinstance(watched, QWidget)
            and not (watched.hasFocus() and watched.property(_CHOSEN_PROPERTY))
            and self._can_scroll()
        ):
            QApplication.sendEvent(self.area.viewport(), event)
            return True
        return False


def scroll_past_fields(area: QScrollArea) -> None:
    """Let the wheel scroll ``area`` past the fields in it (see the module's docstring).

    The fields are those in ``area``'s widget when this is called. A turn of the
    wheel gives none of them the focus.
    """
    content = area.widget()
    if content is None:
        return
    guard = _PastFields(area)
    for field in content.findChildren(QWidget):
        if isinstance(field, WHEEL_FIELDS) and not isinstance(field, QScrollBar):
            field.installEventFilter(guard)
            if field.focusPolicy() == Qt.FocusPolicy.WheelFocus:
                field.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
