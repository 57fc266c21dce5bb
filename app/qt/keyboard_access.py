"""The window for a student with a screen reader or without a mouse, set up in one place.

The window calls :func:`install` once its menus are built. It gives the
scene and the status line their accessible names, draws a visible focus ring,
puts F6 and Shift+F6 in View ▸ Panels, gives the menu actions that had no key
one (:mod:`app.qt.keys`), lets the orbit point be typed, and announces the
step and the angle as they change.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from PySide6.QtCore import QObject
from PySide6.QtGui import QAction, QKeySequence

from app.qt import keys
from app.qt.announcer import Announcer
from app.qt.focus_cycle import FocusCycle
from app.qt.focus_ring import FocusRing

if TYPE_CHECKING:
    from app.qt.window import MainWindow


class KeyboardAccess(QObject):
    """What :func:`install` sets up, kept so that the window can close it.

    Attributes
    ----------
    ring : FocusRing
    cycle : FocusCycle
    announcer : Announcer
    """

    def __init__(self, window: MainWindow) -> None:
        super().__init__(window)
        window.plotter.setAccessibleName(self.tr("3D scene"))
        window.plotter.setAccessibleDescription(
            self.tr(
                "Space plays, Left and Right turn by 1°, Page Up and Page Down run the steps, "
                "U and O pick points, F6 goes to the panels"
            )
        )
        window.status.setAccessibleName(self.tr("Status"))
        self.ring = FocusRing(self)
        self.cycle = FocusCycle(window, window.plotter, list(window.docks.values()))
        panels = window.menus["Panels"]
        panels.addSeparator()
        panels.addAction(self.cycle.next_action)
        panels.addAction(self.cycle.previous_action)
        for name, key in keys.VIEW_KEYS.items():
            self._key(window, window.view_actions[name], key)
        self._key(window, window.handles_action, keys.HANDLES_KEY)
        self._key(window, window.classic_colours, keys.CLASSIC_COLOURS_KEY)
        for name, key in keys.DOCK_KEYS.items():
            self._key(window, window.docks[name].toggleViewAction(), key)
        self._type_orbit(window)
        self.announcer = Announcer(window.state, window.status)
        self.announcer.watch_player(window.animator.playing_changed)
        self.announcer.watch_player(window.step_player.playing_changed)
        window.axis_editor.orbit_of = window.probe_point.orbit

    def _type_orbit(self, window: MainWindow) -> None:
        """Model ▸ Type the orbit point, beside picking it, for the keyboard and small screens."""
        menu = window.menus["Model"]
        action = QAction(self.tr("Type the orbit point p…"), window)
        action.triggered.connect(window.axis_editor.ask_orbit_point)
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
    def _key(window: MainWindow, action: QAction, key: str) -> None:
        action.setShortcut(QKeySequence(key))
        # A key works while the menu is closed only for an action the window holds.
        window.addAction(action)

    def detach(self) -> None:
        """Stop following the focus and the keys, as the window closes."""
        self.cycle.detach()
        self.ring.detach()


def install(window: MainWindow) -> KeyboardAccess:
    """Set up the screen reader's names, the focus ring, F6, the keys and the announcements."""
    return KeyboardAccess(window)
