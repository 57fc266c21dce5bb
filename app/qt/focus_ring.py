"""A focus ring that can be seen: a thick outline around whichever control has the keys.

Fusion and the platform styles mark the focus with a thin line in the
highlight colour, which a projector or a dark theme washes out. A style sheet
rule for ``:focus`` would have to give every control a border, and a border in
a style sheet makes Qt draw buttons, fields and combo boxes by the style sheet
instead of the style, so each would look different. The ring is therefore a
widget of its own, laid over the focused control and passing the mouse
through, in a colour that keeps a contrast of at least 3:1 against the window
in either theme (WCAG 2.1, 1.4.11).
"""

from __future__ import annotations

import shiboken6
from PySide6.QtCore import QEvent, QObject, QRect, Qt
from PySide6.QtGui import QColor, QPainter, QPaintEvent, QPalette, QPen
from PySide6.QtWidgets import QAbstractScrollArea, QApplication, QWidget

#: The ring's colour on a light and on a dark window: 6.5:1 and 7.4:1 against them.
LIGHT_RING = "#1a56b0"
DARK_RING = "#8ab4f8"
#: The ring's width, and how far it stands outside the control, in pixels.
WIDTH = 3
GAP = 1
#: The room a ring takes outside its control, which a scrolled panel leaves at its edges.
ROOM = WIDTH + GAP


def focus_colour(colours: QPalette | None = None) -> QColor:
    """The ring's colour for a palette (by default the application's)."""
    colours = colours if colours is not None else QApplication.palette()
    window = colours.color(QPalette.ColorRole.Window)
    text = colours.color(QPalette.ColorRole.WindowText)
    return QColor(DARK_RING if window.lightness() < text.lightness() else LIGHT_RING)


class _Ring(QWidget):
    """The ring itself: an outline with rounded corners, transparent to the mouse."""

    def __init__(self, parent: QWidget) -> None:
        super().__init__(parent)
        self.setAttribute(Qt.WidgetAttribute.WA_TransparentForMouseEvents)
        self.setAttribute(Qt.WidgetAttribute.WA_NoSystemBackground)
        self.setFocusPolicy(Qt.FocusPolicy.NoFocus)

    def paintEvent(self, event: QPaintEvent) -> None:  # noqa: N802 - Qt's name
        """The ring, inside the widget's edges."""
        painter = QPainter(self)
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        painter.setPen(QPen(focus_colour(self.palette()), WIDTH))
        half = WIDTH / 2
        rect = QRect(0, 0, self.width(), self.height())
        painter.drawRoundedRect(rect.toRectF().adjusted(half, half, -half, -half), 4, 4)
        painter.end()


class FocusRing(QObject):
    """Draws the ring around the focused widget of any window of the application.

    The ring is a sibling laid over the focused widget, so that a scroll area
    clips it as it clips the widget. It follows the widget as it moves or is
    resized, and hides when the focus leaves or the widget is hidden. A sibling
    goes with its parent: when a message box that held it is closed, the next
    focus gets a new ring.

    Parameters
    ----------
    parent : QObject
        The window that owns the ring's watch.
    """

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.target: QWidget | None = None
        self.ring: _Ring | None = None
        application = QApplication.instance()
        assert isinstance(application, QApplication)
        application.focusChanged.connect(self._on_focus_change)

    def detach(self) -> None:
        """Stop following the focus, as the window closes."""
        application = QApplication.instance()
        if isinstance(application, QApplication):
            application.focusChanged.disconnect(self._on_focus_change)
        self._follow(None)
        if self._alive():
            assert self.ring is not None
            self.ring.deleteLater()
        self.ring = None

    def _alive(self) -> bool:
        return self.ring is not None and shiboken6.isValid(self.ring)

    def _on_focus_change(self, _old: QWidget | None, new: QWidget | None) -> None:
        self._follow(new if _ringed(new) else None)

    def _follow(self, widget: QWidget | None) -> None:
        if self.target is not None and shiboken6.isValid(self.target):
            self.target.removeEventFilter(self)
        self.target = None
        parent = widget.parentWidget() if widget is not None else None
        if widget is None or parent is None:
            if self._alive():
                assert self.ring is not None
                self.ring.hide()
            return
        self.target = widget
        widget.installEventFilter(self)
        if not self._alive():
            self.ring = _Ring(parent)
        assert self.ring is not None
        if self.ring.parentWidget() is not parent:
            self.ring.setParent(parent)
        self._place()

    def _place(self) -> None:
        widget = self.target
        if not self._alive():
            return
        assert self.ring is not None
        if widget is None or not widget.isVisible():
            self.ring.hide()
            return
        # A pane's scroll area fills its dock, where a ring outside it would be cut off.
        margin = 0 if isinstance(widget, QAbstractScrollArea) else WIDTH + GAP
        self.ring.setGeometry(widget.geometry().adjusted(-margin, -margin, margin, margin))
        self.ring.show()
        self.ring.raise_()

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        """Follow the ringed widget as it moves, resizes, hides or goes."""
        if watched is self.target:
            kind = event.type()
            if kind in (QEvent.Type.Move, QEvent.Type.Resize, QEvent.Type.Show):
                self._place()
            elif kind == QEvent.Type.Hide and self._alive():
                assert self.ring is not None
                self.ring.hide()
            elif kind == QEvent.Type.ParentChange:
                self._follow(self.target)
        return False


def _ringed(widget: QWidget | None) -> bool:
    """Whether ``widget`` gets the ring: a control, not a window or a view's viewport."""
    if widget is None or widget.isWindow():
        return False
    # A matrix rings its own entries, which sit too close together for a ring outside them.
    if widget.property("matrixEntry"):
        return False
    parent = widget.parentWidget()
    return not (isinstance(parent, QAbstractScrollArea) and parent.viewport() is widget)
