"""The window for a student with a screen reader or without a mouse, set up in one place.

The window builds :class:`KeyboardAccess` once its menus are built, handing it the
:class:`Parts` it is set up on (not the window itself, which imports this module). It gives the
scene and the status line their accessible names, draws a visible focus ring,
puts F6 and Shift+F6 in View ▸ Panels, gives the menu actions that had no key
one (:mod:`app.qt.keys`), lets the orbit point be typed, and announces the
step and the angle as they change.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

from PySide6.QtCore import QObject
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QDockWidget, QMainWindow, QMenu, QWidget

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
    docks : mapping of str to QDockWidget
        Every dock by name, in F6's order, with a key each (:data:`keys.DOCK_KEYS`).
    panels_menu, model_menu : QMenu
        View ▸ Panels, which lists F6 and Shift+F6, and Model, which gets the typed orbit point.
    view_actions : mapping of str to QAction
        The View menu's toggles by the name of the lesson's view option.
    handles_action, classic_colours : QAction
        View ▸ Axis handles and View ▸ Classic colours.
    state : RotationState
    players : sequence of SignalInstance
        The ``playing_changed`` signals of the angle's and the steps' players.
    ask_orbit_point : callable
        Asks for the orbit point to be typed.
    """

    window: QMainWindow
    scene: QWidget
    status: QWidget
    docks: Mapping[str, QDockWidget]
    panels_menu: QMenu
    model_menu: QMenu
    view_actions: Mapping[str, QAction]
    handles_action: QAction
    classic_colours: QAction
    state: RotationState
    players: Sequence[object]
    ask_orbit_point: Callable[[], object]


class KeyboardAccess(QObject):
    """The screen reader's names, the focus ring, F6, the keys and the announcements.

    Parameters
    ----------
    parts : Parts
        What it is set up on.

    Attributes
    ----------
    ring : FocusRing
    cycle : FocusCycle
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
        self.cycle = FocusCycle(window, parts.scene, list(parts.docks.values()))
        parts.panels_menu.addSeparator()
        parts.panels_menu.addAction(self.cycle.next_action)
        parts.panels_menu.addAction(self.cycle.previous_action)
        for name, key in keys.VIEW_KEYS.items():
            self._key(window, parts.view_actions[name], key)
        self._key(window, parts.handles_action, keys.HANDLES_KEY)
        self._key(window, parts.classic_colours, keys.CLASSIC_COLOURS_KEY)
        for name, key in keys.DOCK_KEYS.items():
            self._key(window, parts.docks[name].toggleViewAction(), key)
        self._type_orbit(parts)
        self.announcer = Announcer(parts.state, parts.status)
        for playing_changed in parts.players:
            self.announcer.watch_player(playing_changed)

    def _type_orbit(self, parts: Parts) -> None:
        """Model ▸ Type the orbit point, beside picking it, for the keyboard and small screens."""
        menu, window = parts.model_menu, parts.window
        action = QAction(self.tr("Type the orbit point p…"), window)
        action.triggered.connect(parts.ask_orbit_point)
        picks = menu.actions()
        # After the picking actions, which end at the second separator.
        separators = [a for a in picks if a.isSeparator()]
        if len(separators) > 1:
            menu.insertAction(separators[1], action)
        else:
            menu.addAction(action)
        self._key(window, action, keys.TYPE_ORBIT_KEY)
        self.type_orbit_action = action

    @staticmethod
    def _key(window: QWidget, action: QAction, key: str) -> None:
        action.setShortcut(QKeySequence(key))
        # A key works while the menu is closed only for an action the window holds.
        window.addAction(action)

    def detach(self) -> None:
        """Stop following the focus and the keys, as the window closes."""
        self.cycle.detach()
        self.ring.detach()
