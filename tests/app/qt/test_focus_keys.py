"""Key filters that follow the focus instead of seeing every event of the application."""

from PySide6.QtCore import QEvent, QObject, Qt
from PySide6.QtGui import QKeyEvent
from PySide6.QtWidgets import QApplication, QLabel, QLineEdit, QVBoxLayout, QWidget

from app.qt.focus_keys import FocusKeyFilter


class _Counting(FocusKeyFilter):
    def __init__(self, parent: QObject) -> None:
        super().__init__(parent)
        self.seen: list[QObject] = []
        self.keys: list[tuple[QWidget, int]] = []

    def eventFilter(self, watched, event):  # noqa: N802 - Qt's name
        self.seen.append(watched)
        return super().eventFilter(watched, event)

    def key_press(self, watched: QWidget, event: QKeyEvent) -> bool:
        self.keys.append((watched, event.key()))
        return event.key() == Qt.Key.Key_B


def _shown_with_keys(qtbot, activate, *widgets: QWidget) -> tuple[QWidget, _Counting]:
    """A shown, active window of ``widgets`` and a counting filter for it.

    The caller holds the window: pytest-qt keeps only a weak reference to it.
    """
    top = QWidget()
    qtbot.addWidget(top)
    layout = QVBoxLayout(top)
    for widget in widgets:
        layout.addWidget(widget)
    keys = _Counting(top)
    top.show()
    activate(top)
    return top, keys


def test_the_filter_follows_the_focus_and_sees_no_other_widget(qtbot, activate):
    first, second, label = QLineEdit(), QLineEdit(), QLabel("0")
    _top, keys = _shown_with_keys(qtbot, activate, first, second, label)
    first.setFocus()
    qtbot.waitUntil(lambda: keys.watched is first)
    qtbot.keyClick(first, Qt.Key.Key_A)
    assert keys.keys == [(first, Qt.Key.Key_A)]
    # The filter can take a key from the widget.
    qtbot.keyClick(first, Qt.Key.Key_B)
    assert first.text() == "a"
    second.setFocus()
    qtbot.waitUntil(lambda: keys.watched is second)
    keys.seen.clear()
    for value in range(50):
        label.setText(str(value))
        label.repaint()
    first.repaint()
    # The field with the focus has events of its own, such as its cursor's blinking.
    assert set(keys.seen) <= {second}, "it saw events of widgets without the focus"
    keys.detach()
    keys.detach()
    assert keys.watched is None
    qtbot.keyClick(second, Qt.Key.Key_A)
    assert keys.keys[-1] == (first, Qt.Key.Key_B)


def test_a_widget_deleted_with_the_focus_leaves_the_filter_working(qtbot, activate):
    doomed, other = QLineEdit(), QLineEdit()
    _top, keys = _shown_with_keys(qtbot, activate, doomed, other)
    doomed.setFocus()
    qtbot.waitUntil(lambda: keys.watched is doomed)
    doomed.deleteLater()
    QApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete.value)
    other.setFocus()
    qtbot.waitUntil(lambda: keys.watched is other)
    qtbot.keyClick(other, Qt.Key.Key_A)
    assert keys.keys[-1] == (other, Qt.Key.Key_A)
