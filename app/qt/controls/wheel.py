"""The mouse wheel scrolls a panel past its fields, and turns a field only once it is chosen.

A spin box, a list box or a slider takes the wheel whenever the pointer is over
it. In a panel that scrolls (a dock on a 1024×768 projector, the two-turns
dialog on a laptop at 150 %), the wheel that scrolls the panel brings a field
under the pointer, and the next turns of the wheel would change its value, or
the derivation, instead of scrolling on. Inside such a panel a field takes the
wheel only once the user has chosen it, by a click, Tab or its shortcut: the
focus a dialog gives its first field as it opens does not count, and a menu
opened over the field or a visit to another window leaves it chosen. Where the
panel has nothing to scroll that way, the wheel turns the field under it as
before.
"""

from __future__ import annotations

from PySide6.QtCore import QEvent, QObject, Qt
from PySide6.QtGui import QFocusEvent, QWheelEvent
from PySide6.QtWidgets import (
    QAbstractSlider,
    QAbstractSpinBox,
    QApplication,
    QComboBox,
    QLineEdit,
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
#: Focus that leaves and comes back without a choice: a menu or list opened over the
#: field, or the window deactivated and raised again. The field stays as it was.
PASSING = frozenset({Qt.FocusReason.PopupFocusReason, Qt.FocusReason.ActiveWindowFocusReason})
_CHOSEN_PROPERTY = "wheelChosen"


def _field_of(watched: QObject) -> QWidget | None:
    """The field that ``watched`` is, or whose text field it is (a spin box's)."""
    if isinstance(watched, QLineEdit) and isinstance(watched.parentWidget(), QAbstractSpinBox):
        return watched.parentWidget()
    return watched if isinstance(watched, QWidget) else None


class _PastFields(QObject):
    """Hands a wheel over a field not chosen to the area, while it can scroll that way."""

    def __init__(self, area: QScrollArea) -> None:
        super().__init__(area)
        self.area = area

    def _can_scroll(self, event: QWheelEvent) -> bool:
        delta = event.angleDelta()
        vertical = abs(delta.y()) >= abs(delta.x())
        bar = self.area.verticalScrollBar() if vertical else self.area.horizontalScrollBar()
        return bar.maximum() > bar.minimum()

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        field = _field_of(watched)
        if field is None:
            return False
        kind = event.type()
        if kind == QEvent.Type.MouseButtonPress:
            # A click on the field that already has the focus sends no focus event.
            field.setProperty(_CHOSEN_PROPERTY, True)
        elif kind in (QEvent.Type.FocusIn, QEvent.Type.FocusOut) and isinstance(event, QFocusEvent):
            if event.reason() not in PASSING:
                chosen = kind == QEvent.Type.FocusIn and event.reason() in CHOSEN
                field.setProperty(_CHOSEN_PROPERTY, chosen)
        elif (
            kind == QEvent.Type.Wheel
            and isinstance(event, QWheelEvent)
            and not (field.hasFocus() and field.property(_CHOSEN_PROPERTY))
            and self._can_scroll(event)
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
            if isinstance(field, QAbstractSpinBox) and field.lineEdit() is not None:
                field.lineEdit().installEventFilter(guard)  # where a click lands
            if field.focusPolicy() == Qt.FocusPolicy.WheelFocus:
                field.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
