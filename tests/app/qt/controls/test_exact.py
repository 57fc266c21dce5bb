"""The exact spin box: seventeen digits when there is room, rounded when there is not."""

import pytest


def test_an_exact_field_too_narrow_for_its_digits_shows_them_rounded(qtbot, activate):
    from PySide6.QtCore import Qt

    from app.qt.controls.exact import ExactSpinBox

    box = ExactSpinBox()
    qtbot.addWidget(box)
    box.setFixedWidth(90)
    box.show()
    qtbot.waitExposed(box)
    value = 0.7071067811865476
    box.setValue(value)
    shown = box.text()
    assert shown != "0.7071067811865476" and float(shown) == pytest.approx(value, abs=1e-4)
    assert not "0.7071067811865476".startswith(shown), "rounded, not cut"
    assert box.toolTip() == "0.7071067811865476"
    box.setValue(-5.551115123125783e-17)
    assert box.text() in ("−5.55e−17", "−5.6e−17", "−6e−17", "−5.551e−17", "−5.55e−17")
    box.setValue(value)
    activate(box)
    box.setFocus(Qt.FocusReason.TabFocusReason)
    qtbot.waitUntil(lambda: box.text() == "0.7071067811865476")
    box.clearFocus()
    qtbot.waitUntil(lambda: box.text() == shown)
    assert box.value() == value, "the rounded text shown does not change the value"
    box.setFixedWidth(300)
    qtbot.waitUntil(lambda: box.text() == "0.7071067811865476")
    assert box.toolTip() == ""
