"""The angle control on a bare RotationState: slider, spin box, Play and the play mode."""

import pytest

from app.qt.animation import SPIN, Animator
from app.qt.widgets.angle_control import AngleControl


def test_angle_control_slider_and_spin_box(qtbot, state):
    animator = Animator(state)
    control = AngleControl(state, animator)
    qtbot.addWidget(control)
    control.slider.setValue(-1234)
    assert state.lesson.angle == pytest.approx(-123.4)
    assert control.spin.value() == pytest.approx(-123.4)
    control.spin.setValue(270.5)
    assert state.lesson.angle == 270.5
    assert control.slider.value() == 2705


def test_play_button_plays_and_pauses(qtbot, state):
    animator = Animator(state)
    control = AngleControl(state, animator)
    qtbot.addWidget(control)
    control.play.click()
    assert animator.playing and "Pause" in control.play.text()
    qtbot.waitUntil(lambda: state.lesson.angle != 30.0, timeout=2000)
    control.play.click()
    assert not animator.playing and "Play" in control.play.text()


def test_the_play_mode_is_chosen_in_the_angle_control(qtbot, state):
    animator = Animator(state)
    control = AngleControl(state, animator)
    qtbot.addWidget(control)
    assert animator.mode == "turn" and control.mode.currentText() == "Turn from 0 to θ"
    assert not control.loop.isEnabled()
    control.mode.setCurrentIndex(control.mode.findData(SPIN))
    assert animator.mode == SPIN and control.loop.isEnabled()
