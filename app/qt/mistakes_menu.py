"""Beyond the paper ▸ Common mistakes: one checked entry per mistake, and None, and its panel.

Choosing one goes through the state (one undo step, kept with the lesson) and opens the
panel that shows its matrix beside the right one; the scene draws its ghost.
"""

from __future__ import annotations

import functools

from PySide6.QtCore import QT_TRANSLATE_NOOP, QObject
from PySide6.QtGui import QAction, QActionGroup
from PySide6.QtWidgets import QDockWidget, QMainWindow, QMenu

from app.core import mistakes
from app.qt.actions import translated
from app.qt.colours import Colours
from app.qt.i18n import library_text
from app.qt.layout import LayoutPolicy
from app.qt.state import RotationState
from app.qt.two_turns import TwoTurnsPanel
from app.qt.widgets.mistake_panel import MistakePanel, mistake_dock

#: The submenu's title, its first entry and the panel's title, in the window's context.
MENU_TITLE = QT_TRANSLATE_NOOP("MainWindow", "Common &mistakes")
NONE_TEXT = QT_TRANSLATE_NOOP("MainWindow", "&None")
PANEL_TITLE = QT_TRANSLATE_NOOP("MainWindow", "Mistakes")


class MistakesMenu(QObject):
    """The Common mistakes submenu at the end of ``menu``, and the panel it opens.

    Parameters
    ----------
    window : QMainWindow
        Holds the actions and, once opened, the panel's dock.
    menu : QMenu
        Beyond the paper.
    state : RotationState
        Told of the mistake chosen.
    colours : Colours
        The window's palette, in which the panel marks the differing entries.
    beside : QDockWidget
        The dock the panel is tabbed with.
    layout_policy : LayoutPolicy
        Which fits the tabs' titles again once the panel is there.

    Attributes
    ----------
    actions : dict of str or None to QAction
        By mistake name; None for the "None" entry.
    """

    def __init__(
        self,
        window: QMainWindow,
        menu: QMenu,
        state: RotationState,
        colours: Colours,
        beside: QDockWidget,
        layout_policy: LayoutPolicy,
    ) -> None:
        super().__init__(window)
        self.window, self.state, self.colours = window, state, colours
        self.beside, self.layout_policy = beside, layout_policy
        menu.addSeparator()
        submenu = menu.addMenu(translated(MENU_TITLE))
        group = QActionGroup(window)
        group.setExclusive(True)
        entries: list[tuple[str | None, str]] = [(None, translated(NONE_TEXT))]
        entries += [
            (each.name, mistakes.standalone_title(library_text(each.title)))
            for each in mistakes.MISTAKES
        ]
        self.actions: dict[str | None, QAction] = {}
        for name, text in entries:
            action = QAction(text, window)
            action.setCheckable(True)
            action.triggered.connect(functools.partial(self._choose, name))
            group.addAction(action)
            submenu.addAction(action)
            self.actions[name] = action
        self.actions[None].setChecked(True)
        self._following_second_turn = False

    @functools.cached_property
    def dock(self) -> QDockWidget:
        """The panel in its dock, tabbed beside the scene, made when first asked for."""
        panel = MistakePanel(
            self.state, self.window, colours=self.colours, second_turn=self.second_turn
        )
        return mistake_dock(panel, self.window, self.beside, translated(PANEL_TITLE))

    def second_turn(self) -> mistakes.Turn | None:
        """The Two turns panel's M₂ as typed, or None while it is not open or not valid."""
        panel = self.window.findChild(TwoTurnsPanel)
        if panel is None:
            return None
        self.follow_second_turn(panel)
        try:
            axis = panel.second_axis()
        except ValueError:
            return None
        point, direction = axis.point.tolist(), axis.direction.tolist()
        return mistakes.Turn(tuple(point), tuple(direction), panel.angle.value())

    def shown_second_turn(self) -> mistakes.Turn | None:
        """M₂ while the scene draws the two turns (the panel shown, or its screw kept), else None.

        What an export carries: a panel closed long ago leaves no second turn in a page.
        """
        panel = self.window.findChild(TwoTurnsPanel)
        if panel is None or not panel.screw_shown:
            return None
        return self.second_turn()

    def follow_second_turn(self, panel: TwoTurnsPanel) -> None:
        """Redraw the turn-order mistake whenever ``panel``'s M₂ is typed anew."""
        if not self._following_second_turn:
            self._following_second_turn = True
            panel.second_turn_changed.connect(self._on_second_turn_changed)

    def _on_second_turn_changed(self) -> None:
        if "dock" in self.__dict__:  # the panel is made: it redraws when shown
            panel = self.dock.findChild(MistakePanel)
            assert panel is not None
            panel.updates.request(self.state.lesson)

    def show_panel(self) -> None:
        """Show the panel, in front of the panels it is tabbed with."""
        self.dock.show()
        self.dock.raise_()
        self.layout_policy.fit_tabs_later()

    def _choose(self, name: str | None, _checked: bool = False) -> None:
        self.state.set_mistake(name)
        if name is not None:
            self.show_panel()

    def follow(self, name: str | None) -> None:
        """Check the entry of the lesson's mistake, telling no one."""
        action = self.actions.get(name, self.actions[None])
        action.blockSignals(True)
        action.setChecked(True)
        action.blockSignals(False)
