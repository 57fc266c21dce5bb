"""The keyboard alone: F6 and Shift+F6 between the scene and the panels, and a Tab without traps.

F6 moves the focus to the next pane, as in most desktop apps: the scene,
then each open dock in turn (a dock behind another's tab is brought to the
front), then the scene again; Shift+F6 goes back. A pane is entered at its
scroll area, which a screen reader announces by the panel's name and whose
arrow keys scroll the panel; Tab then goes through its controls.

Tab itself is Qt's, but for one thing: Qt counts a dock behind another's tab
as visible, so its Tab would walk into controls no one can see. Here Tab skips
those, and the tab bars of docked tabs (F6 reaches every dock, and stale tab
bars that Qt keeps would be stops that do nothing).
"""

from __future__ import annotations

from collections.abc import Sequence

from PySide6.QtCore import Qt
from PySide6.QtGui import QAction, QKeyEvent, QKeySequence
from PySide6.QtWidgets import (
    QApplication,
    QDockWidget,
    QMainWindow,
    QPlainTextEdit,
    QScrollArea,
    QTabBar,
    QTextEdit,
    QWidget,
)

from app.qt.controls.updates import on_screen
from app.qt.focus_keys import FocusKeyFilter

NEXT_PANE = "F6"
PREVIOUS_PANE = "Shift+F6"
_TABS = (Qt.Key.Key_Tab, Qt.Key.Key_Backtab)


def enclosing_dock(widget: QWidget) -> QDockWidget | None:
    """The dock ``widget`` is in, or None for the scene and the window's own parts."""
    parent: QWidget | None = widget
    while parent is not None and not isinstance(parent, QDockWidget):
        parent = parent.parentWidget()
    return parent


def is_tab_stop(widget: QWidget, window: QWidget) -> bool:
    """Whether Tab should stop at ``widget``: a shown, enabled control of ``window``."""
    if not (widget.focusPolicy() & Qt.FocusPolicy.TabFocus) or not widget.isEnabled():
        return False
    # A field inside a spin box hands its focus to the spin box, which is the stop.
    if widget.focusProxy() is not None or not widget.isVisible() or widget.window() is not window:
        return False
    if isinstance(widget, QTabBar) and widget.parentWidget() is window:
        return False
    dock = enclosing_dock(widget)
    return dock is None or in_front(dock, window)


def in_front(dock: QDockWidget, window: QWidget) -> bool:
    """Whether ``dock`` is shown, and not behind another dock's tab.

    A dock behind a tab is covered whole by the one in front, in the same place. Its
    visible region cannot tell: a dock whose title bar is an empty widget (the axis and
    angle bar in the compact layout) is covered whole by its own content, and its region
    is empty as well. What the window has at the dock's centre can: the dock in front.
    """
    if not dock.isVisible() or dock.isFloating() or dock.width() == 0 or dock.height() == 0:
        return on_screen(dock)
    found = window.childAt(dock.mapTo(window, dock.rect().center()))
    return found is not None and (found is dock or dock.isAncestorOf(found))


class FocusCycle(FocusKeyFilter):
    """F6 and Shift+F6 between the panes, and a Tab that skips what cannot be seen.

    Parameters
    ----------
    window : QMainWindow
    scene : QWidget
        The first pane.
    docks : sequence of QDockWidget
        The other panes, in the order F6 visits them.

    Attributes
    ----------
    next_action, previous_action : QAction
        F6 and Shift+F6, for the window's View menu.
    """

    def __init__(self, window: QMainWindow, scene: QWidget, docks: Sequence[QDockWidget]) -> None:
        super().__init__(window)
        self._window = window
        self._scene = scene
        self._docks = tuple(docks)
        for dock in self._docks:
            content = dock.widget()
            if content is not None:
                content.setAccessibleName(tr_panel(dock.windowTitle()))
        self.next_action = QAction(self.tr("Next pane"), window)
        self.next_action.setShortcut(QKeySequence(NEXT_PANE))
        self.next_action.triggered.connect(lambda: self.move(1))
        self.previous_action = QAction(self.tr("Previous pane"), window)
        self.previous_action.setShortcut(QKeySequence(PREVIOUS_PANE))
        self.previous_action.triggered.connect(lambda: self.move(-1))
        for action in (self.next_action, self.previous_action):
            window.addAction(action)

    def panes(self) -> list[QWidget]:
        """The scene, then the content of each open dock, in F6's order."""
        shown = [dock for dock in self._docks if not dock.isHidden()]
        contents = [dock.widget() for dock in shown]
        return [self._scene, *(content for content in contents if content is not None)]

    def current_pane(self) -> QWidget:
        """The pane that holds the focus; the scene when the focus is elsewhere."""
        focus = QApplication.focusWidget()
        dock = enclosing_dock(focus) if focus is not None else None
        if dock is not None and dock in self._docks and dock.widget() is not None:
            content = dock.widget()
            assert content is not None
            return content
        return self._scene

    def move(self, step: int) -> QWidget:
        """Focus the pane ``step`` panes on from the current one, and return it."""
        panes = self.panes()
        current = self.current_pane()
        index = panes.index(current) if current in panes else 0
        pane = panes[(index + step) % len(panes)]
        dock = enclosing_dock(pane)
        if dock is not None:
            dock.raise_()
        pane.setFocus(Qt.FocusReason.OtherFocusReason)
        return pane

    def key_press(self, watched: QWidget, event: QKeyEvent) -> bool:
        """Take Tab and Shift+Tab in the window, to skip the controls of hidden tabs."""
        if event.key() not in _TABS:
            return False
        if event.modifiers() & (
            Qt.KeyboardModifier.ControlModifier | Qt.KeyboardModifier.AltModifier
        ):
            return False
        if watched.window() is not self._window or _takes_tab(watched):
            return False
        forward = event.key() == Qt.Key.Key_Tab and not (
            event.modifiers() & Qt.KeyboardModifier.ShiftModifier
        )
        target = self.next_stop(watched, forward)
        if target is None:
            return False
        reason = Qt.FocusReason.TabFocusReason if forward else Qt.FocusReason.BacktabFocusReason
        target.setFocus(reason)
        _scroll_to(target)
        return True

    def next_stop(self, widget: QWidget, forward: bool = True) -> QWidget | None:
        """The control Tab (or Shift+Tab) goes to from ``widget``."""
        candidate: QWidget | None = widget
        # The chain is a ring; the bound only guards against a ring Qt has broken.
        for _ in range(10000):
            assert candidate is not None
            candidate = (
                candidate.nextInFocusChain() if forward else candidate.previousInFocusChain()
            )
            if candidate is None or candidate is widget:
                return None
            if is_tab_stop(candidate, self._window):
                return candidate
        return None


def tr_panel(title: str) -> str:
    """What a screen reader calls a dock's scroll area: its title, as a panel."""
    return QApplication.translate("FocusCycle", "%1 panel").replace("%1", title.replace("&", ""))


def _takes_tab(widget: QWidget) -> bool:
    """Whether Tab types into ``widget`` instead of leaving it."""
    if isinstance(widget, (QPlainTextEdit, QTextEdit)):
        return not widget.tabChangesFocus()
    return False


def _scroll_to(widget: QWidget) -> None:
    """Scroll the panel so that ``widget`` is seen, as Qt's own Tab does."""
    parent = widget.parentWidget()
    while parent is not None:
        if isinstance(parent, QScrollArea) and parent.widget() is not None:
            parent.ensureWidgetVisible(widget)
            return
        parent = parent.parentWidget()
