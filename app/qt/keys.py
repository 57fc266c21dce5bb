"""The keyboard in class: Enter gives the keys back to the scene, and a clicker's blank keys.

A teacher types a number, presses Enter, and the next Space or arrow must
act on the lesson, not on the field. Presentation clickers send B or "."
to blank the screen (and W or "," for white); a second press brings the
scene back.
"""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import Qt, QTimer
from PySide6.QtGui import QKeyEvent
from PySide6.QtWidgets import QAbstractSpinBox, QLineEdit, QWidget

from app.qt.focus_keys import FocusKeyFilter

#: The blank keys and the colour each blanks the scene to.
BLANK_KEYS = {
    Qt.Key.Key_B: "black",
    Qt.Key.Key_Period: "black",
    Qt.Key.Key_W: "white",
    Qt.Key.Key_Comma: "white",
}
_ENTER = (Qt.Key.Key_Return, Qt.Key.Key_Enter)


def in_text_field(widget: QWidget | None) -> bool:
    """Whether ``widget`` takes typed text, so that letters and Space belong to it."""
    # A spin box's text is a QLineEdit inside it, so this covers spin boxes too.
    return isinstance(widget, (QLineEdit, QAbstractSpinBox))


class KeyboardFocus(FocusKeyFilter):
    """Watches the keys pressed in one window.

    Parameters
    ----------
    window : QWidget
        Only fields inside it are watched; dialogs keep their own Enter.
    scene : QWidget
        Where the keys go after Enter in a field.
    blank : callable
        Called with "black" or "white" on a blank key; it blanks the scene, or
        brings it back if it is blanked already.
    """

    def __init__(self, window: QWidget, scene: QWidget, blank: Callable[[str], None]) -> None:
        super().__init__(window)
        self._window = window
        self._scene = scene
        self._blank = blank

    def key_press(self, watched: QWidget, event: QKeyEvent) -> bool:
        """Hand the keys back after Enter in a field; blank on B, ".", W and ","."""
        if watched.window() is not self._window:
            return False
        if event.key() in _ENTER and in_text_field(watched):
            # After the field has taken the Enter and applied its value.
            QTimer.singleShot(0, self._give_keys_to_scene)
            return False
        if in_text_field(watched):
            return False
        if event.modifiers() & ~Qt.KeyboardModifier.KeypadModifier:
            return False
        colour = BLANK_KEYS.get(Qt.Key(event.key()))
        if colour is None:
            return False
        self._blank(colour)
        return True

    def _give_keys_to_scene(self) -> None:
        if self._scene.isVisible():
            self._scene.setFocus(Qt.FocusReason.OtherFocusReason)


#: Keys for the View menu's toggles, by the name of the lesson's view option.
VIEW_KEYS = {
    "ghost": "G",
    "orbit": "C",
    "frame": "Shift+A",
    "world_axes": "Shift+X",
    "wrong_ghost": "Shift+P",
}
#: The key to type the orbit point, beside O that picks it.
TYPE_ORBIT_KEY = "Shift+O"
#: The key for View > Classic colours.
CLASSIC_COLOURS_KEY = "Ctrl+Shift+K"
#: The key for the axis handles in the scene.
HANDLES_KEY = "H"
#: Alt+1 … Alt+8 show or hide the docks, in the order of the View menu.
DOCK_KEYS = {
    name: f"Alt+{index}"
    for index, name in enumerate(
        ("controls", "steps", "frame", "plane", "errata", "practice", "matrix", "compare"), 1
    )
}
