"""The window's layout policy: how big it opens, and which arrangement of the docks fits the screen.

A classroom projector is often 1024×768, a student laptop 1366×768 and a
teacher's laptop 1920×1080 at 150 %, which is 1280×720 logical pixels. Below
:data:`COMPACT_BELOW` logical pixels of width the panels share the right side
as tabs and the axis and angle controls become a bar above the scene, so that
the scene stays the largest thing on the screen.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

from PySide6.QtCore import QByteArray, QEvent, QObject, QRect, Qt, QTimer
from PySide6.QtGui import QFont
from PySide6.QtWidgets import (
    QBoxLayout,
    QDockWidget,
    QMainWindow,
    QScrollArea,
    QTabBar,
    QTabWidget,
    QWidget,
)

#: Logical pixels of available width below which the compact layout is used.
COMPACT_BELOW = 1400
#: The size the window asks for where the screen has room for it.
DEFAULT_SIZE = (1600, 1000)
#: The narrowest the window may be made, in logical pixels.
MINIMUM_WIDTH = 780
#: The narrowest a dock may be made; the panels scroll inside their docks.
DOCK_MINIMUM_WIDTH = 240
#: The docks that share the right side; in the compact layout the bottom ones join them.
SIDE_DOCKS = ("steps", "frame", "plane", "errata", "practice")
BOTTOM_DOCKS = ("matrix", "compare")
#: The largest share of the window's width the side docks take in the compact layout.
COMPACT_SIDE_MOST = 0.45
#: The side docks' share of the window's width in the wide layout.
WIDE_SIDE_SHARE = 0.28
#: The tallest the bar of axis and angle controls is made, in logical pixels.
CONTROLS_MOST = 180
#: How often, and how many times, the docks are sized again while the window settles.
SETTLE_INTERVAL_MS = 100
SETTLE_TRIES = 20
#: The largest share of the window's height the bottom dock is given to show R whole.
BOTTOM_MOST = 0.25
#: The smallest type, in points, that the docks' tab titles are set in so as to read whole.
TAB_LEAST_POINTS = 9.0


def panel_of(dock: QDockWidget) -> QWidget | None:
    """The panel inside a dock's scroll area."""
    scroll = dock.widget()
    return scroll.widget() if isinstance(scroll, QScrollArea) else None


def fit_tab_titles(window: QMainWindow, docks: list[QDockWidget]) -> None:
    """Set a dock group's tab titles in smaller type where the window's would be cut.

    Qt cuts every title of a group whose tabs are longer than the group ("Fram…",
    "Err…"): seven tabs on end at 11-point type need 558 pixels, and the side of a
    1920×1080 screen at 150 % has about 540. Their type is made smaller, half a
    point at a time down to :data:`TAB_LEAST_POINTS`, until they fit; a group with
    room has the window's type again.
    """
    # A dock the window adds when first asked for (Two turns make one) joins a group too.
    every = (*docks, *window.findChildren(QDockWidget))
    titles = {dock.windowTitle(): dock for dock in every}
    for bar in window.findChildren(QTabBar):
        if bar.parentWidget() is not window or not bar.isVisible() or bar.count() == 0:
            continue
        shown = titles.get(bar.tabText(bar.currentIndex()))
        if shown is None:
            continue
        vertical = bar.shape() in (
            QTabBar.Shape.RoundedWest,
            QTabBar.Shape.RoundedEast,
            QTabBar.Shape.TriangularWest,
            QTabBar.Shape.TriangularEast,
        )
        # The tabs run along the group's docks: the dock in front is as long as they may be.
        room = shown.height() if vertical else shown.width()
        bar.setFont(QFont())  # the window's type, inherited

        def length(tabs: QTabBar = bar, along_y: bool = vertical) -> int:
            hints = (tabs.tabSizeHint(index) for index in range(tabs.count()))
            return sum(hint.height() if along_y else hint.width() for hint in hints)

        font = QFont(bar.font())
        while length() > room and font.pointSizeF() - 0.5 >= TAB_LEAST_POINTS:
            font.setPointSizeF(font.pointSizeF() - 0.5)
            bar.setFont(font)


def fits(frame: QRect, available: QRect) -> bool:
    """Whether a window's frame lies wholly inside the available screen area."""
    return available.contains(frame)


def clamp_into(frame: QRect, available: QRect) -> QRect:
    """``frame`` moved, and shrunk if it must be, so that it lies inside ``available``.

    Parameters
    ----------
    frame, available : QRect
        A window's frame and the screen area it must keep to, in the same
        (logical, global) coordinates.

    Returns
    -------
    QRect
        The nearest rectangle to ``frame`` inside ``available``.
    """
    width = min(frame.width(), available.width())
    height = min(frame.height(), available.height())
    left = min(max(frame.left(), available.left()), available.right() - width + 1)
    top = min(max(frame.top(), available.top()), available.bottom() - height + 1)
    return QRect(left, top, width, height)


def is_compact(available: QRect) -> bool:
    """Whether a screen of this available area needs the compact layout."""
    return available.width() < COMPACT_BELOW


class _Resized(QObject):
    """Calls ``then()`` once after each burst of the window's resizes, or after :meth:`start`."""

    def __init__(self, window: QMainWindow, then: Callable[[], None]) -> None:
        super().__init__(window)
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.setInterval(SETTLE_INTERVAL_MS)
        self._timer.timeout.connect(then)
        window.installEventFilter(self)

    def start(self) -> None:
        """Call ``then()`` once the window has not been resized for a while."""
        self._timer.start()

    @property
    def waiting(self) -> bool:
        """Whether ``then()`` is still to come after the last resize."""
        return self._timer.isActive()

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        """Start (or restart) the wait on a resize of the window."""
        if event.type() == QEvent.Type.Resize:
            self._timer.start()
        return False


class LayoutPolicy:
    """Sizes a window to its screen and arranges its docks to fit.

    Parameters
    ----------
    window : QMainWindow
        The window.
    docks : mapping of str to QDockWidget
        Its docks by name, as in :data:`SIDE_DOCKS`, :data:`BOTTOM_DOCKS` and ``"controls"``.
    controls_layout : QBoxLayout, optional
        The box layout of the axis and angle controls, which runs left to right when compact.
    axis_editor : QWidget, optional
        The axis's fields, told by ``set_compact`` whether the layout is compact.
    """

    def __init__(
        self,
        window: QMainWindow,
        docks: Mapping[str, QDockWidget],
        controls_layout: QBoxLayout | None = None,
        axis_editor: QWidget | None = None,
    ) -> None:
        self.window = window
        self._dock_map = dict(docks)
        self._controls_layout = controls_layout
        self._axis_editor = axis_editor
        self.compact = False
        self._default_state = QByteArray()
        self._bare_title: QWidget | None = None
        self._arranged_unshown = False
        self._asked: dict[str, int] = {}
        self._sized_for = (0, 0)
        self._tries = 0
        self._last_wanted: dict[str, int] = {}
        self._filling = False
        window.setMinimumWidth(MINIMUM_WIDTH)
        for dock in self._docks().values():
            scroll = dock.widget()
            if isinstance(scroll, QScrollArea):
                scroll.setMinimumWidth(DOCK_MINIMUM_WIDTH)
        self._resized = _Resized(window, self._fit_tabs)
        # The side docks own the bottom corners, so that the bottom dock spans the scene only.
        window.setCorner(Qt.Corner.BottomRightCorner, Qt.DockWidgetArea.RightDockWidgetArea)
        window.setCorner(Qt.Corner.BottomLeftCorner, Qt.DockWidgetArea.LeftDockWidgetArea)

    def _docks(self) -> dict[str, QDockWidget]:
        return self._dock_map

    def available(self) -> QRect:
        """The screen area the window may use, in logical pixels."""
        screen = self.window.screen()
        return screen.availableGeometry()

    def first_launch(self) -> None:
        """Size the window for its screen: the default size where it fits, else maximised."""
        available = self.available()
        self.arrange(is_compact(available))
        width, height = DEFAULT_SIZE
        # Room for the window manager's frame and title bar around the default size.
        if width + 16 <= available.width() and height + 48 <= available.height():
            self.window.resize(width, height)
            frame = QRect(0, 0, width, height)
            frame.moveCenter(available.center())
            self.window.move(frame.topLeft())
        else:
            self.window.setGeometry(available)
            self.window.setWindowState(Qt.WindowState.WindowMaximized)
        self.size_docks(available.width(), available.height())
        self._arranged_unshown = True

    def restore(self, geometry: QByteArray, layout: QByteArray) -> None:
        """Restore saved geometry and docks, then keep the window on its screen."""
        self.window.restoreGeometry(geometry)
        available = self.available()
        if not fits(self.window.frameGeometry(), available):
            outer = clamp_into(self.window.frameGeometry(), available)
            margin_w = self.window.frameGeometry().width() - self.window.width()
            margin_h = self.window.frameGeometry().height() - self.window.height()
            self.window.move(outer.topLeft())
            self.window.resize(outer.width() - margin_w, outer.height() - margin_h)
        compact = is_compact(available)
        saved_compact = bool(self.window.property("savedCompact"))
        if layout.size() and compact == saved_compact:
            self.window.restoreState(layout)
            self.compact = compact
            self._set_panels_compact(compact)
        else:
            self.arrange(compact)
            self.size_docks(self.window.width(), self.window.height())
            self._arranged_unshown = True

    def settle(self) -> None:
        """Size the docks again once the window is shown, if they were arranged before.

        Before the window is shown its docks have no final size: the bar above the scene
        kept a title bar's height of empty rows, and the side docks the share of a window
        smaller than the screen.
        """
        if self._arranged_unshown:
            self._arranged_unshown = False
            self.size_docks(self.window.width(), self.window.height())
            self._fill_shortfalls_later()

    def fit_tabs_later(self) -> None:
        """Fit the docks' tab titles again once the window is quiet: a group has a new tab."""
        self._resized.start()

    def fit(self) -> None:
        """The arrangement that fits the screen the window is on now, as on a first launch."""
        available = self.available()
        self.arrange(is_compact(available))
        self.size_docks(self.window.width(), self.window.height())
        self._fill_shortfalls_later()

    def arrange(self, compact: bool) -> None:
        """Put the docks in the wide or the compact arrangement."""
        window = self.window
        docks = self._docks()
        self.compact = compact
        right = Qt.DockWidgetArea.RightDockWidgetArea
        top = Qt.DockWidgetArea.TopDockWidgetArea
        bottom = Qt.DockWidgetArea.BottomDockWidgetArea
        for dock in docks.values():
            dock.setVisible(True)
        # The axis and angle controls are a bar above the scene in both arrangements: beside
        # it they would take a third of the width from the scene.
        window.addDockWidget(top, docks["controls"])
        for name in SIDE_DOCKS:
            window.addDockWidget(right, docks[name])
        for name in BOTTOM_DOCKS:
            window.addDockWidget(right if compact else bottom, docks[name])
        tabbed = SIDE_DOCKS[1:] + (BOTTOM_DOCKS if compact else ())
        for name in tabbed:
            window.tabifyDockWidget(docks["steps"], docks[name])
        if not compact:
            window.tabifyDockWidget(docks["matrix"], docks["compare"])
            docks["matrix"].raise_()
        docks["steps"].raise_()
        self._set_panels_compact(compact)
        # Six tabs side by side would shorten every title to a letter: stand them on end.
        window.setTabPosition(
            right, QTabWidget.TabPosition.West if compact else QTabWidget.TabPosition.North
        )

    def _set_panels_compact(self, compact: bool) -> None:
        docks = self._docks()
        # In the compact layout the bottom panels stand in the narrow side dock.
        for name in BOTTOM_DOCKS:
            panel = panel_of(docks[name]) if name in docks else None
            if panel is not None and hasattr(panel, "set_stacked"):
                panel.set_stacked(compact)
        if "controls" in docks:
            # Above the scene on a small screen, the labelled fields need no title bar, and
            # its row lets the side docks' tabs show their whole titles at 1280×720.
            if compact and self._bare_title is None:
                self._bare_title = QWidget(docks["controls"])
            docks["controls"].setTitleBarWidget(self._bare_title if compact else None)  # type: ignore[arg-type]
        editor = self._axis_editor
        if editor is not None and hasattr(editor, "set_compact"):
            editor.set_compact(compact)
        if self._controls_layout is not None:
            self._controls_layout.setDirection(QBoxLayout.Direction.LeftToRight)

    def size_docks(self, width: int, height: int) -> None:
        """Give the docks their share of a window of this size; the scene keeps the rest."""
        window = self.window
        docks = self._docks()
        horizontal = Qt.Orientation.Horizontal
        vertical = Qt.Orientation.Vertical
        bar = panel_of(docks["controls"])
        # As low as the controls allow: every row of the bar is a row less of the scene.
        bar_height = bar.minimumSizeHint().height() + 4 if bar is not None else 150
        self._asked = {"controls": min(bar_height, CONTROLS_MOST)}
        if self.compact:
            side = max(DOCK_MINIMUM_WIDTH, min(560, round(0.4 * width)))
            # Wide enough for a step's 4×4 matrix and the panels' rows of fields without a
            # sideways scroll bar, while the scene keeps the larger part of the window.
            widest = max(self._panel_width(name) for name in SIDE_DOCKS)
            side = min(max(side, widest), round(COMPACT_SIDE_MOST * width))
            window.resizeDocks([docks["steps"]], [side], horizontal)
        else:
            window.resizeDocks([docks["steps"]], [round(WIDE_SIDE_SHARE * width)], horizontal)
            self._asked["matrix"] = round(0.16 * height)
        self._sized_for = (width, height)
        for name, asked in self._asked.items():
            window.resizeDocks([docks[name]], [asked], vertical)

    @property
    def resizing(self) -> bool:
        """Whether the window was resized a moment ago and its tab titles are still to fit."""
        return self._resized.waiting

    @property
    def settling(self) -> bool:
        """Whether the docks are still to be measured and given what they lack."""
        return self._filling

    def _fill_shortfalls_later(self) -> None:
        self._tries = 0
        self._last_wanted = {}
        self._filling = True
        QTimer.singleShot(SETTLE_INTERVAL_MS, self._fill_shortfalls)

    def _fill_shortfalls(self) -> None:
        """Give the bar and the bottom dock what their title and tab bars took from them.

        What a dock's height includes (its title bar, the tab bar of its group) is known
        only once it is laid out, so the first sizes are measured and made up for here.
        """
        size = (self.window.width(), self.window.height())
        if size != self._sized_for and self._tries < SETTLE_TRIES:
            # A window manager may maximise the window a while after it is shown.
            self._tries += 1
            self.size_docks(*size)
            QTimer.singleShot(SETTLE_INTERVAL_MS, self._fill_shortfalls)
            return
        wanted = self._wanted_heights()
        given = self._give_shortfalls(wanted)
        if (given or wanted != self._last_wanted) and self._tries < SETTLE_TRIES:
            # A wrapped label takes the height its width needs only once laid out at that
            # width: the step's note above R wrapped to a second line after R was measured
            # (on a loaded machine, or with no window manager to maximise the window and
            # so measure again), and R stood a line below the bottom dock. Measured again
            # until the heights hold.
            self._tries += 1
            self._last_wanted = wanted
            QTimer.singleShot(SETTLE_INTERVAL_MS, self._fill_shortfalls)
            return
        self._filling = False
        # After the layout that the docks' new sizes ask for, which comes at a later turn.
        self._resized.start()

    def _wanted_heights(self) -> dict[str, int]:
        """The height each shown dock's panel needs to show what it must, by name."""
        wanted = {}
        for name in self._asked:
            dock = self._docks()[name]
            panel = panel_of(dock)
            if panel is not None and dock.isVisible():
                wanted[name] = getattr(panel, "essential_height", panel.minimumSizeHint().height)()
        return wanted

    def _give_shortfalls(self, wanted: Mapping[str, int]) -> bool:
        """Make each dock as much taller as its panel lacks, within its most; whether any was."""
        given = False
        for name, height in wanted.items():
            dock = self._docks()[name]
            scroll = dock.widget()
            if not isinstance(scroll, QScrollArea):
                continue
            short = height - scroll.viewport().height()
            most = CONTROLS_MOST if name == "controls" else BOTTOM_MOST * self._sized_for[1]
            # What a dock is asked for includes its group's tab bar, which its height does not.
            better = min(self._asked[name] + short, round(most))
            if short > 0 and better > self._asked[name]:
                self.window.resizeDocks([dock], [better], Qt.Orientation.Vertical)
                self._asked[name] = better
                given = True
        layout = self.window.layout()
        if given and layout is not None:
            # Laid out now, not at a later turn: once settled, what is measured is what shows.
            layout.activate()
        return given

    def _fit_tabs(self) -> None:
        fit_tab_titles(self.window, list(self._docks().values()))

    def _panel_width(self, name: str) -> int:
        """The side area's width at which this dock's panel needs no sideways scroll bar."""
        scroll = self._docks()[name].widget()
        if not isinstance(scroll, QScrollArea):
            return 0
        panel = scroll.widget()
        if panel is None:
            return 0
        bar = scroll.verticalScrollBar().sizeHint().width()
        # The side docks' tabs stand on end beside them, one line of type wide with padding.
        tabs = 2 * scroll.fontMetrics().height()
        return panel.minimumSizeHint().width() + bar + 2 * scroll.frameWidth() + tabs

    def default_state(self) -> QByteArray:
        """The dock layout that fits the screen, for View > Panels > Restore the default layout."""
        return self.window.saveState()
