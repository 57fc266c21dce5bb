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

from PySide6.QtCore import QEvent, QObject, QRect, Qt
from PySide6.QtGui import QColor, QPainter, QPaintEvent, QPalette, QPen
from PySide6.QtWidgets import QAbstractScrollArea, QApplication, QWidget

#: The ring's colour on a light and on a dark window: 6.5:1 and 7.4:1 against them.
LIGHT_RING = "#1a56b0"
DARK_RING = "#8ab4f8"
#: The ring's width, and how far it stands outside the control, in pixels.
WIDTH = 3
GAP = 1


def focus_colour(colours: QPalette | None = None) -> QColor:
    """The ring's colour for a palette (by default the application's)."""
    colours = colours if colours is not None else QApplication.palette()
    window = colours.color(QPalette.ColorRole.Window)
    text = colours.color(QPalette.ColorRole.WindowText)
    return QColor(DARK_RING if window.lightness() < text.lightness() else LIGHT_RING)


class FocusRing(QWidget):
    """Draws the ring around the focused widget of any window of the application.

    The ring is a sibling laid over the focused widget, so that a scroll area
    clips it as it clips the widget. It follows the widget as it moves or is
    resized, and hides when the focus leaves or the widget is hidden.
    """

    def __init__(self) -> None:
        super().__init__(None)
        self.setAttribute(Qt.WidgetAttribute.WA_TransparentForMouseEvents)
        self.setAttribute(Qt.WidgetAttribute.WA_NoSystemBackground)
        self.setFocusPolicy(Qt.FocusPolicy.NoFocus)
        self.target: QWidget | None = None
        application = QApplication.instance()
        assert isinstance(application, QApplication)
        application.focusChanged.connect(self._on_focus_change)

    def detach(self) -> None:
        """Stop following the focus, as the application's last window closes."""
        application = QApplication.instance()
        if isinstance(application, QApplication):
            application.focusChanged.disconnect(self._on_focus_change)
        self._follow(None)
        self.deleteLater()

    def _on_focus_change(self, _old: QWidget | None, new: QWidget | None) -> None:
        self._follow(new if _ringed(new) else None)

    def _follow(self, widget: QWidget | None) -> None:
        if self.target is not None:
            self.target.removeEventFilter(self)
        self.target = widget
        if widget is None or widget.parentWidget() is None:
            self.target = None
            self.hide()
            return
        widget.installEventFilter(self)
        parent = widget.parentWidget()
        if self.parentWidget() is not parent:
            self.setParent(parent)
        self._place()

    def _place(self) -> None:
        widget = self.target
        if widget is None or not widget.isVisible():
            self.hide()
            return
        # A pane's scroll area fills its dock, where a ring outside it would be cut off.
        margin = 0 if isinstance(widget, QAbstractScrollArea) else WIDTH + GAP
        self.setGeometry(widget.geometry().adjusted(-margin, -margin, margin, margin))
        self.show()
        self.raise_()

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        """Follow the ringed widget as it moves, resizes, hides or goes."""
        if watched is self.target:
            kind = event.type()
            if kind in (QEvent.Type.Move, QEvent.Type.Resize, QEvent.Type.Show):
                self._place()
            elif kind == QEvent.Type.Hide:
                self.hide()
            elif kind == QEvent.Type.ParentChange:
                self._follow(self.target)
        return False

    def paintEvent(self, event: QPaintEvent) -> None:  # noqa: N802 - Qt's name
        """The ring, with rounded corners."""
        painter = QPainter(self)
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        pen = QPen(focus_colour(self.palette()), WIDTH)
        painter.setPen(pen)
        half = WIDTH / 2
        rect = QRect(0, 0, self.width(), self.height())
        painter.drawRoundedRect(rect.toRectF().adjusted(half, half, -half, -half), 4, 4)
        painter.end()


def _ringed(widget: QWidget | None) -> bool:
    """Whether ``widget`` gets the ring: a control, not a window or a view's viewport."""
    if widget is None or widget.isWindow():
        return False
    # A matrix rings its own entries, which sit too close together for a ring outside them.
    if widget.property("matrixEntry"):
        return False
    parent = widget.parentWidget()
    return not (isinstance(parent, QAbstractScrollArea) and parent.viewport() is widget)
