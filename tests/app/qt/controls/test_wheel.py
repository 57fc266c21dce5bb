"""The wheel scrolls a panel past its fields, and turns a field once it is chosen."""

import pytest
from PySide6.QtCore import QPoint, QPointF, Qt
from PySide6.QtGui import QWheelEvent
from PySide6.QtWidgets import (
    QApplication,
    QComboBox,
    QDoubleSpinBox,
    QScrollArea,
    QVBoxLayout,
    QWidget,
)

from app.qt.controls.wheel import scroll_past_fields


def _turn_wheel(target, notches=-1):
    """One notch down over ``target``'s middle, as the field receives the mouse's.

    Over a spin box the pointer is on its text field, which hands the wheel on to the
    spin box (Qt passes on only the wheel of a real mouse): it is sent to the spin box.
    """
    middle = QPointF(target.rect().center())
    event = QWheelEvent(
        middle,
        QPointF(target.mapToGlobal(middle.toPoint())),
        QPoint(),
        QPoint(0, 120 * notches),
        Qt.MouseButton.NoButton,
        Qt.KeyboardModifier.NoModifier,
        Qt.ScrollPhase.NoScrollPhase,
        False,
    )
    QApplication.sendEvent(target, event)


def _panel(qtbot, height):
    area = QScrollArea()
    content = QWidget()
    layout = QVBoxLayout(content)
    spin = QDoubleSpinBox()
    spin.setValue(5.0)
    combo = QComboBox()
    combo.addItems(["composite", "frame", "closed form"])
    layout.addWidget(spin)
    layout.addWidget(combo)
    layout.addSpacing(800)
    area.setWidget(content)
    area.setWidgetResizable(True)
    scroll_past_fields(area)
    qtbot.addWidget(area)
    area.resize(300, height)
    area.show()
    qtbot.waitExposed(area)
    return area, spin, combo


def test_a_panel_that_scrolls_scrolls_past_its_fields(qtbot):
    area, spin, combo = _panel(qtbot, 300)
    bar = area.verticalScrollBar()
    for field in (spin, combo):
        before = bar.value()
        _turn_wheel(field)
        assert bar.value() > before
    assert spin.value() == 5.0 and combo.currentIndex() == 0
    assert not spin.hasFocus() and not combo.hasFocus()


def test_a_chosen_field_takes_the_wheel(qtbot, activate):
    area, spin, _combo = _panel(qtbot, 300)
    activate(area)
    # The focus a window gives a field as it opens is not a choice: the wheel scrolls on.
    spin.setFocus(Qt.FocusReason.ActiveWindowFocusReason)
    qtbot.waitUntil(spin.hasFocus)
    _turn_wheel(spin)
    assert spin.value() == 5.0 and area.verticalScrollBar().value() > 0
    area.verticalScrollBar().setValue(0)
    # A click chooses it.
    combo_box = area.widget().findChild(QComboBox)
    combo_box.setFocus(Qt.FocusReason.MouseFocusReason)
    spin.setFocus(Qt.FocusReason.MouseFocusReason)
    qtbot.waitUntil(spin.hasFocus)
    _turn_wheel(spin)
    assert spin.value() == 4.0 and area.verticalScrollBar().value() == 0


def test_with_nothing_to_scroll_the_field_under_the_pointer_turns(qtbot):
    area, _spin, combo = _panel(qtbot, 1200)
    assert area.verticalScrollBar().maximum() == 0
    _turn_wheel(combo)
    assert combo.currentIndex() == 1


def test_the_steps_dock_scrolled_on_a_short_screen_keeps_its_derivation(window, qtbot):
    dock = window.docks["steps"]
    dock.raise_()
    area = dock.widget()
    window.resizeDocks([dock], [300], Qt.Orientation.Vertical)
    window.resize(1024, 600)
    qtbot.waitUntil(lambda: area.verticalScrollBar().maximum() > 0)
    method = window.state.lesson.method
    combo = window.steps_panel.findChild(QComboBox)
    _turn_wheel(combo)
    assert window.state.lesson.method == method
    assert area.verticalScrollBar().value() > 0


def test_a_click_chooses_a_field_that_had_the_focus_unchosen(qtbot, activate):
    area, spin, _combo = _panel(qtbot, 300)
    activate(area)
    # As a dialog's first field has the focus when it opens, without the user's choice.
    spin.setFocus(Qt.FocusReason.ActiveWindowFocusReason)
    qtbot.waitUntil(spin.hasFocus)
    qtbot.mouseClick(spin.lineEdit(), Qt.MouseButton.LeftButton)
    _turn_wheel(spin)
    assert spin.value() == 4.0 and area.verticalScrollBar().value() == 0


def test_a_menu_opened_over_a_chosen_field_leaves_it_chosen(qtbot, activate):
    from PySide6.QtWidgets import QMenu

    area, spin, _combo = _panel(qtbot, 300)
    activate(area)
    qtbot.mouseClick(spin.lineEdit(), Qt.MouseButton.LeftButton)
    qtbot.waitUntil(spin.hasFocus)
    menu = QMenu()
    menu.addAction("Copy")
    menu.popup(spin.mapToGlobal(spin.rect().center()))
    qtbot.waitUntil(menu.isVisible)
    menu.close()
    menu.deleteLater()
    qtbot.waitUntil(lambda: not menu.isVisible() and spin.hasFocus())
    _turn_wheel(spin)
    assert spin.value() == 4.0


def test_a_panel_that_scrolls_only_sideways_leaves_the_upright_wheel_to_its_fields(qtbot):
    area, _spin, combo = _panel(qtbot, 1200)
    area.widget().setMinimumWidth(900)
    qtbot.waitUntil(lambda: area.horizontalScrollBar().maximum() > 0)
    assert area.verticalScrollBar().maximum() == 0
    _turn_wheel(combo)
    assert combo.currentIndex() == 1


def test_the_axis_and_angle_bar_keeps_the_wheel_for_its_fields_while_a_refusal_shows(window, qtbot):
    editor = window.axis_editor
    window.state.set_axis((0, 0, 0), (0, 0, 0.1))
    z = editor.direction.boxes[2]
    _turn_wheel(z)  # 0.1 - 0.1: a zero direction, refused in a line that grows the bar
    assert editor.message.isVisible()
    bar = window.docks["controls"].widget().verticalScrollBar()
    qtbot.waitUntil(lambda: bar.maximum() > 0)
    # The same wheel, turned back, undoes it, and the bar does not scroll instead.
    _turn_wheel(z, notches=1)
    assert z.value() == pytest.approx(0.1) and bar.value() == 0
    assert window.state.lesson.direction[2] == pytest.approx(0.1)
    assert not editor.message.isVisible()
