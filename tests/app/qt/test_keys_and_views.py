"""The window's keys with focus in a field or not, the camera views, undo keys and blanking."""

import json

import numpy as np
import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QApplication, QMessageBox

from app.core.camera_views import VIEWS, view_direction


@pytest.fixture(autouse=True)
def active(request, activate):
    # Shortcuts reach only the active window.
    window = request.getfixturevalue("window")
    activate(window)
    window.plotter.setFocus()


def _towards_camera(window):
    camera = window.plotter.camera
    offset = np.array(camera.position) - np.array(camera.focal_point)
    return offset / np.linalg.norm(offset)


@pytest.mark.parametrize("name", sorted(VIEWS))
def test_each_view_key_turns_the_camera_that_way(window, qtbot, name):
    window.plotter.setFocus()
    qtbot.keyClick(window.plotter, VIEWS[name][1])
    expected, up = view_direction(name, window.state.lesson)
    np.testing.assert_allclose(_towards_camera(window), expected, atol=1e-9)
    assert abs(np.array(window.plotter.camera.up) @ up - 1) < 1e-9
    assert window.plotter.camera.parallel_projection == (name == "axis")


def test_parallel_projection_is_a_lesson_toggle_with_a_key(window, qtbot):
    window.plotter.setFocus()
    qtbot.keyClick(window.plotter, "5")
    assert window.state.lesson.view.parallel and window.plotter.camera.parallel_projection
    assert window.view_actions["parallel"].isChecked()
    qtbot.keyClick(window.plotter, Qt.Key.Key_Z, Qt.KeyboardModifier.ControlModifier)
    assert not window.state.lesson.view.parallel
    assert not window.plotter.camera.parallel_projection


def test_space_in_the_angle_field_types_and_enter_gives_the_keys_back(window, qtbot):
    spin = window.angle_control.spin
    spin.setFocus()
    spin.selectAll()
    qtbot.keyClicks(spin, "45")
    qtbot.keyClick(spin, Qt.Key.Key_Space)
    assert not window.animator.playing, "Space in a field belongs to the field"
    qtbot.keyClick(spin, Qt.Key.Key_Return)
    assert window.state.lesson.angle == 45.0
    qtbot.waitUntil(lambda: window.plotter.hasFocus(), timeout=2000)
    qtbot.keyClick(window.plotter, Qt.Key.Key_Right)
    assert window.state.lesson.angle == 46.0
    qtbot.keyClick(window.plotter, Qt.Key.Key_Space)
    assert window.animator.playing
    qtbot.keyClick(window.plotter, Qt.Key.Key_Space)
    assert not window.animator.playing and window.state.lesson.angle == 46.0


def test_arrows_act_on_the_lesson_with_focus_on_a_button(window, qtbot):
    button = window.axis_editor.preset_buttons["Z"]
    button.setFocus()
    QApplication.processEvents()
    qtbot.keyClick(button, Qt.Key.Key_Right, Qt.KeyboardModifier.ShiftModifier)
    assert window.state.lesson.angle == 70.0


def test_undo_and_redo_keys(window, qtbot):
    window.state.set_angle(10.0)
    window.plotter.setFocus()
    qtbot.keyClick(window.plotter, Qt.Key.Key_Z, Qt.KeyboardModifier.ControlModifier)
    assert window.state.lesson.angle == 60.0
    qtbot.keyClick(window.plotter, Qt.Key.Key_Y, Qt.KeyboardModifier.ControlModifier)
    assert window.state.lesson.angle == 10.0
    qtbot.keyClick(window.plotter, Qt.Key.Key_Z, Qt.KeyboardModifier.ControlModifier)
    qtbot.keyClick(
        window.plotter,
        Qt.Key.Key_Z,
        Qt.KeyboardModifier.ControlModifier | Qt.KeyboardModifier.ShiftModifier,
    )
    assert window.state.lesson.angle == 10.0
    assert next(a.text() for a in window.menus["Edit"].actions()).startswith("&Undo")


def test_blank_keys_blank_the_scene_and_a_second_press_brings_it_back(window, qtbot):
    window.plotter.setFocus()
    qtbot.keyClick(window.plotter, Qt.Key.Key_B)
    assert window.scene.blanked
    assert not window.scene.actors["model"].GetVisibility()
    assert window.plotter.background_color.float_rgb == (0.0, 0.0, 0.0)
    qtbot.keyClick(window.plotter, Qt.Key.Key_Period)
    assert not window.scene.blanked and window.scene.actors["model"].GetVisibility()
    qtbot.keyClick(window.plotter, Qt.Key.Key_W)
    assert window.plotter.background_color.float_rgb == (1.0, 1.0, 1.0)
    qtbot.keyClick(window.plotter, Qt.Key.Key_W)
    assert not window.scene.blanked


def test_b_in_a_field_is_typed_not_blanking(window, qtbot):
    from PySide6.QtCore import QEvent, QObject

    class Keys(QObject):
        def __init__(self):
            super().__init__()
            self.pressed = []

        def eventFilter(self, watched, event):  # noqa: N802 - Qt's name
            if event.type() == QEvent.Type.KeyPress:
                self.pressed.append(event.key())
            return False

    # The same key in the scene blanks it: what the field is tested against.
    qtbot.keyClick(window.plotter, Qt.Key.Key_B)
    assert window.scene.blanked
    qtbot.keyClick(window.plotter, Qt.Key.Key_B)
    assert not window.scene.blanked
    field = window.axis_editor.point.boxes[0]
    keys = Keys()
    field.installEventFilter(keys)
    field.setFocus()
    qtbot.waitUntil(field.hasFocus, timeout=2000)
    qtbot.keyClick(field, Qt.Key.Key_B)
    field.removeEventFilter(keys)
    assert keys.pressed == [Qt.Key.Key_B], "the field was given the key"
    assert not window.scene.blanked


def test_f5_starts_the_presentation(window, qtbot):
    window.plotter.setFocus()
    qtbot.keyClick(window.plotter, Qt.Key.Key_F5)
    assert window.presentation.active
    window.presentation.leave()


def test_along_the_axis_follows_the_axis_until_turned_by_hand_and_is_saved(window, qtbot, tmp_path):
    window.plotter.setFocus()
    qtbot.keyClick(window.plotter, "A")
    window.state.set_axis((1.0, 0.0, 0.0), (0.0, 1.0, 2.0))
    np.testing.assert_allclose(_towards_camera(window), window.state.axis.direction, atol=1e-9)
    window.state.set_axis((0.0, 2.0, 0.0), (0.0, 1.0, 2.0))
    np.testing.assert_allclose(_towards_camera(window), window.state.axis.direction, atol=1e-9)
    path = tmp_path / "along.json"
    assert window.document.save_as(str(path))
    assert json.loads(path.read_text(encoding="utf-8"))["camera_view"] == "axis"
    window.plotter.camera.azimuth = 20.0  # a turn by hand, as a mouse drag makes
    window.state.set_axis((0.0, 2.0, 0.0), (1.0, 0.0, 0.0))
    assert abs(_towards_camera(window) @ (1.0, 0.0, 0.0)) < 0.9, "no longer followed"
    assert window.document.current_lesson().camera_view is None
    window.document.ask_to_save = lambda: QMessageBox.StandardButton.Discard
    assert window.document.open(str(path))
    np.testing.assert_allclose(_towards_camera(window), (0.0, 0.2**0.5, 0.8**0.5), atol=1e-9)
    window.state.set_axis((0.0, 0.0, 0.0), (1.0, 1.0, 0.0))
    np.testing.assert_allclose(_towards_camera(window), window.state.axis.direction, atol=1e-9)
