"""A panel folded, step by step, until it fits the width of its dock, instead of scrolling sideways.

A dock's panel sits in a scroll area that may be narrower than the panel's
minimum: on a 1024×768 projector the side docks are about 400 pixels wide.
A panel that scrolls sideways hides half of what it shows, so a panel names
ways to fold (an entry on two lines, a grid of two columns instead of four),
and is folded one step at a time while it is wider than its dock. The width
each step saved is remembered, so that the panel unfolds once the dock is
that wide again; a change of type or of arrangement starts again unfolded.
"""

from __future__ import annotations

from collections.abc import Callable

import shiboken6
from PySide6.QtCore import QEvent, QObject
from PySide6.QtWidgets import QAbstractScrollArea, QWidget


class WidthFolds(QObject):
    """Folds ``panel`` by calling ``fold(level)`` until it fits its scroll area's width.

    Parameters
    ----------
    panel : QWidget
        The panel; it may be put into a scroll area later (the folds follow it).
    steps : int
        How many folds the panel has; level 0 is unfolded.
    fold : callable
        ``fold(level)`` arranges the panel at ``level``, 0 … ``steps``.

    Attributes
    ----------
    level : int
        The fold the panel is at now.
    """

    def __init__(self, panel: QWidget, steps: int, fold: Callable[[int], None]) -> None:
        super().__init__(panel)
        self.panel = panel
        self.steps = steps
        self.level = 0
        self._fold = fold
        self._unfolded_widths = [0] * steps
        self._viewport: QWidget | None = None
        panel.installEventFilter(self)
        self._watch_viewport()

    def fit(self) -> None:
        """Fold while the panel is wider than its view; unfold while the view has the room."""
        available = self._available()
        while self.level < self.steps and available < self.panel.minimumSizeHint().width():
            self._unfolded_widths[self.level] = self.panel.minimumSizeHint().width()
            self._set(self.level + 1)
        while self.level > 0 and available >= self._unfolded_widths[self.level - 1]:
            self._set(self.level - 1)

    def refit(self) -> None:
        """Fit anew from unfolded, after the panel's type or arrangement changed."""
        self._set(0)
        self.fit()

    def _set(self, level: int) -> None:
        self.level = level
        self._fold(level)
        # A layout's minimum is cached until it is activated, and a widget tells its parent
        # of a new minimum only once its own layout is: the innermost first, for the next
        # step reads the panel's. Pre-order listed, each widget's descendants follow it.
        for widget in reversed(self.panel.findChildren(QWidget)):
            inner = widget.layout()
            if inner is not None:
                inner.activate()
        layout = self.panel.layout()
        if layout is not None:
            layout.activate()

    def _available(self) -> int:
        """The width of the scroll area's view, or the panel's own outside one."""
        if self._viewport is not None and shiboken6.isValid(self._viewport):
            return self._viewport.width()
        return self.panel.width()

    def _watch_viewport(self) -> None:
        if self._viewport is not None and shiboken6.isValid(self._viewport):
            self._viewport.removeEventFilter(self)
        parent = self.panel.parentWidget()
        scroll = parent.parentWidget() if parent is not None else None
        self._viewport = parent if isinstance(scroll, QAbstractScrollArea) else None
        if self._viewport is not None:
            self._viewport.installEventFilter(self)

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        """Fit when the view's width changes, the panel moves, or its type changes."""
        kind = event.type()
        if watched is self._viewport and kind == QEvent.Type.Resize:
            self.fit()
        elif watched is self.panel:
            if kind == QEvent.Type.ParentChange:
                self._watch_viewport()
                self.refit()
            elif kind in (QEvent.Type.FontChange, QEvent.Type.StyleChange):
                self.refit()
        return False
