"""The window for a student with a screen reader or without a mouse, set up in one place.

The window builds :class:`KeyboardAccess` with the :class:`Parts` it is set up on (not
the window itself, which imports this module), before its menus, which list the
actions it makes. It gives the scene and the status line their accessible names, draws a
visible focus ring, makes F6 and Shift+F6, lets the orbit point be typed, and announces
the step and the angle as they change. The keys of the menu actions that had none are in
:mod:`app.qt.keys`, where the menus take them from.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from PySide6.QtCore import QObject
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QDockWidget, QMainWindow, QWidget

from app.qt import keys
from app.qt.announcer import Announcer
from app.qt.focus_cycle import FocusCycle
from app.qt.focus_ring import FocusRing
from app.qt.state import RotationState


@dataclass(frozen=True)
class Parts:
    """The window's parts that the keyboard and the screen reader are set up on.

    Attributes
    ----------
    window : QMainWindow
        Holds the keys, so that they work while its menus are closed.
    scene, status : QWidget
        The 3D view, first of F6's panes, and the status line the announcements go to.
    docks : sequence of QDockWidget
        Every dock, in F6's order.
    state : RotationState
    players : sequence of SignalInstance
        The ``playing_changed`` signals of the angle's and the steps' players.
    ask_orbit_point : callable
        Asks for the orbit point to be typed.
    """

    window: QMainWindow
    scene: QWidget
    status: QWidget
    docks: Sequence[QDockWidget]
    state: RotationState
    players: Sequence[object]
    ask_orbit_point: Callable[[], object]


class KeyboardAccess(QObject):
    """The screen reader's names, the focus ring, F6, the typed orbit point and the announcements.

    Parameters
    ----------
    parts : Parts
        What it is set up on.

    Attributes
    ----------
    ring : FocusRing
    cycle : FocusCycle
        Whose ``next_action`` and ``previous_action`` are F6 and Shift+F6.
    type_orbit_action : QAction
        Asks for the orbit point to be typed (Shift+O).
    announcer : Announcer
    """

    def __init__(self, parts: Parts) -> None:
        window = parts.window
        super().__init__(window)
        parts.scene.setAccessibleName(self.tr("3D scene"))
        parts.scene.setAccessibleDescription(
            self.tr(
                "Space plays, Left and Right turn by 1°, Page Up and Page Down run the steps, "
                "U and O pick points, F6 goes to the panels"
            )
        )
        parts.status.setAccessibleName(self.tr("Status"))
        self.ring = FocusRing(self)
        self.cycle = FocusCycle(window, parts.scene, list(parts.docks))
        self.type_orbit_action = QAction(self.tr("Type the orbit point p…"), window)
        self.type_orbit_action.triggered.connect(parts.ask_orbit_point)
        self.type_orbit_action.setShortcut(QKeySequence(keys.TYPE_ORBIT_KEY))
        # A key works while the menu is closed only for an action the window holds.
        window.addAction(self.type_orbit_action)
        self.announcer = Announcer(parts.state, parts.status)
        for playing_changed in parts.players:
            self.announcer.watch_player(playing_changed)

    def detach(self) -> None:
        """Stop following the focus and the keys, as the window closes."""
        self.cycle.detach()
        self.ring.detach()
