"""Presentation mode: the window for a projector, driven from the keyboard or a clicker."""

from __future__ import annotations

import ctypes
import ctypes.util
import sys
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol

from PySide6.QtCore import QByteArray, QEvent, QObject, QSettings, Qt, QTimer
from PySide6.QtGui import QColor, QPalette
from PySide6.QtWidgets import QApplication, QDockWidget, QMainWindow, QScrollArea, QWidget

from app.core.lesson import Lesson
from app.qt.layout import panel_of
from app.qt.settle import LayoutHold
from app.qt.theme import is_dark
from app.scene.scene import Scene

#: Ink and paper in presentation, read from the back of a classroom: black on white, or
#: light on black on a dark theme.
INK_AND_PAPER = {False: ("#000000", "#ffffff"), True: ("#f2f2f2", "#111111")}
#: The panels' type until they are fitted to the screen, in points.
DOCK_TYPE = 18

#: The docks a presentation keeps: the current step and the matrix.
SHOWN_DOCKS = ("steps", "matrix")
#: The share of the screen's width for the column of the steps with R and M under them;
#: the scene keeps the rest, over half the screen, at its full height.
COLUMN_WIDTH = 0.39
#: The steps' share of the column's height until it is split by what each panel needs.
STEPS_HEIGHT = 0.6
#: How much of the column a presentation's panels fill together, at the least.
FILLED = 0.8
#: The range of type sizes, in points, the panels are fitted within.
LARGEST_TYPE = 20
SMALLEST_TYPE = 7
#: The panels that can be shown large, one at a time, in the order L goes through them.
LARGE_PANELS = ("steps", "frame", "plane", "errata", "practice", "matrix", "compare")
#: The large panel's share of the screen's width, and the largest type it is fitted to:
#: wide enough for a step's 4×4 matrix in 18-point digits at 1024×768.
LARGE_WIDTH = 0.55
LARGE_LARGEST_TYPE = 40
#: The most of the screen's width a large panel takes to be read at :data:`LEGIBLE_TYPE`,
#: leaving the scene a quarter, and the share added at each try.
LARGE_WIDEST = 0.75
WIDEN_STEP = 0.05
#: The panels shown whole when large, not reduced: the matrix panel with formula (3).
WHOLE_WHEN_LARGE = ("matrix",)
#: The least type a large panel is set in; one that would need less scrolls down instead.
LEGIBLE_TYPE = 18
#: Points added or taken by Ctrl + and Ctrl −, and the most either way.
TYPE_STEP = 2
TYPE_OFFSET_MOST = 20
#: Where the larger/smaller choice is remembered.
TYPE_OFFSET_KEY = "presentation/type_offset"


def fits_without_scrolling(scroll: QScrollArea, down: bool = False) -> bool:
    """Whether the panel in ``scroll`` shows whole in its viewport (or its width, if ``down``)."""
    QApplication.processEvents()
    sideways = scroll.horizontalScrollBar().maximum() == 0
    return sideways and (down or scroll.verticalScrollBar().maximum() == 0)


def panel_style(points: int) -> str:
    """A presented panel's style sheet: its type size, in the presentation's ink and paper.

    The colours are in the panel's sheet because a widget with a style sheet takes its
    palette from the sheet and the application, not from its dock.
    """
    ink, paper = INK_AND_PAPER[is_dark()]
    return (
        f"QWidget {{ font-size: {points}pt; color: {ink}; }}"
        f" QScrollArea > QWidget > QWidget {{ background: {paper}; }}"
    )


def fit_type(dock: QDockWidget, largest: int = LARGEST_TYPE, down: bool = False) -> int:
    """The largest type size at which a dock's panel needs no scroll bar; it is left set.

    Parameters
    ----------
    dock : QDockWidget
    largest : int
        The largest size tried, in points.
    down : bool
        Whether the panel may scroll down, so that only its width must fit.

    Returns
    -------
    points : int
        The size chosen, or :data:`SMALLEST_TYPE` if even that needs scrolling.
    """
    scroll = dock.widget()
    panel = panel_of(dock)
    if not isinstance(scroll, QScrollArea) or panel is None:
        return largest
    low, high = SMALLEST_TYPE, largest
    while low < high:
        middle = (low + high + 1) // 2
        panel.setStyleSheet(panel_style(middle))
        if fits_without_scrolling(scroll, down):
            low = middle
        else:
            high = middle - 1
    panel.setStyleSheet(panel_style(low))
    fits_without_scrolling(scroll, down)
    return low


def fit_large(dock: QDockWidget) -> int:
    """The type for a panel shown large: whole if it can be read so, else scrolling down."""
    points = fit_type(dock, LARGE_LARGEST_TYPE)
    if points >= LEGIBLE_TYPE:
        return points
    # The errata and Compare are longer than a screen at any type to be read from the
    # back of the room: they keep a reading size and scroll, rather than shrink to 7 pt.
    return max(points, fit_type(dock, LEGIBLE_TYPE, down=True))


def needed_height(dock: QDockWidget) -> int:
    """The height a dock's panel needs at its width now, in pixels; 0 if it has none."""
    scroll = dock.widget()
    panel = panel_of(dock)
    if not isinstance(scroll, QScrollArea) or panel is None:
        return 0
    layout = panel.layout()
    if layout is not None and layout.hasHeightForWidth():
        return layout.totalHeightForWidth(scroll.viewport().width())
    return panel.sizeHint().height()


def filled_height(dock: QDockWidget) -> float:
    """How much of its view's height a dock's panel fills, from 0 to 1 or more."""
    scroll = dock.widget()
    if not isinstance(scroll, QScrollArea) or scroll.viewport().height() <= 0:
        return 1.0
    return needed_height(dock) / scroll.viewport().height()


#: How long after leaving the freed memory goes back to the system.
RELEASE_DELAY_MS = 300


class Compact(Protocol):
    """A view that can shrink to what a presentation shows."""

    def set_compact(self, compact: bool) -> None:
        """Show only the essentials, or everything again."""


@dataclass(frozen=True)
class Stage:
    """What presentation mode changes, handed over by the window that builds it.

    Attributes
    ----------
    window : QMainWindow
        Made full screen, restyled, and its menus, status bar and layout put back after.
    docks : mapping of str to QDockWidget
        Every dock by name; those in :data:`SHOWN_DOCKS` stay.
    compact : sequence of Compact
        The views reduced to the current step and R and M.
    scene : Scene
        Drawn with thick lines, large labels and a caption.
    view : QWidget
        The scene's widget, which takes the keys.
    lesson : callable
        The lesson shown now, for the caption.
    settings : QSettings, optional
        Where the larger or smaller type chosen with Ctrl + and Ctrl − is remembered.
    """

    window: QMainWindow
    docks: Mapping[str, QDockWidget]
    compact: Sequence[Compact]
    scene: Scene
    view: QWidget
    lesson: Callable[[], Lesson]
    settings: QSettings | None = None


def _saved_offset(settings: QSettings | None) -> int:
    """The remembered larger or smaller type, in points; 0 if none or unreadable."""
    if settings is None:
        return 0
    try:
        offset = int(str(settings.value(TYPE_OFFSET_KEY, 0)))
    except ValueError:
        return 0
    return max(-TYPE_OFFSET_MOST, min(TYPE_OFFSET_MOST, offset))


def _release_memory() -> None:
    """Give freed heap back to the system, as glibc does not by itself.

    Hiding and showing the docks reshapes the layout, and what it frees stays
    in glibc's heap, fragmented: measured with ``mallinfo2``, the memory in
    use stays flat over 40 toggles while the free heap, and so the resident
    size, grows by about 1 MiB a toggle.
    """
    if not sys.platform.startswith("linux"):
        return
    name = ctypes.util.find_library("c")
    if name is None:
        return
    trim = getattr(ctypes.CDLL(name), "malloc_trim", None)  # glibc only; musl has none
    if trim is not None:
        trim(0)


#: The property a dock put away for a presentation has while it is, so that what it draws
#: in the scene (the two turns' screw axis) can stay there.
PUT_AWAY = "putAwayForPresentation"


class OffStage(QObject):
    """Puts away, while a presentation lasts, the window's docks that are not on its stage.

    The docks made on first use (Mistakes, Two turns make one) join the side panels' tabs;
    beside or above the presented panels they stood as a strip too narrow or too low to
    read. Those shown on entering are hidden, and so is one shown while presenting (Ctrl+2
    opens Two turns make one with the menus hidden); each is given back on leaving.

    Parameters
    ----------
    window : QMainWindow
        Whose docks are watched.
    stage : iterable of QDockWidget
        The docks the presentation arranges itself, left alone here.
    """

    def __init__(self, window: QMainWindow, stage: Sequence[QDockWidget]) -> None:
        super().__init__(window)
        self.window = window
        self._stage = list(stage)
        #: The docks hidden for the presentation, in the order they were put away.
        self.put_away: list[QDockWidget] = []
        self._watching = False

    def _others(self) -> list[QDockWidget]:
        return [dock for dock in self.window.findChildren(QDockWidget) if dock not in self._stage]

    def start(self) -> None:
        """Hide the docks off the stage, and any that shows until :meth:`stop`."""
        self._watching = True
        self.window.installEventFilter(self)
        self.put_away_shown()

    def put_away_shown(self) -> None:
        """Hide each dock off the stage that is not hidden, and remember it."""
        if not self._watching:
            return
        for dock in self._others():
            dock.installEventFilter(self)  # once only, however often it is installed
            if not dock.isHidden():
                if dock not in self.put_away:
                    self.put_away.append(dock)
                dock.setProperty(PUT_AWAY, True)
                dock.hide()

    def stop(self) -> list[QDockWidget]:
        """Stop watching; the docks put away, to be given back."""
        self._watching = False
        self.window.removeEventFilter(self)
        for dock in self._others():
            dock.removeEventFilter(self)
            dock.setProperty(PUT_AWAY, False)
        given, self.put_away = self.put_away, []
        return given

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        """Put away, at the next turn, a dock made or shown while presenting."""
        made = watched is self.window and event.type() == QEvent.Type.ChildAdded
        shown = watched is not self.window and event.type() == QEvent.Type.Show
        if self._watching and (made or shown):
            # Not inside the show, which Qt is still carrying out; a dock being made is
            # not yet a dock at all.
            QTimer.singleShot(0, self.put_away_shown)
        return False


class Presentation:
    """Turns a window into presentation mode and back.

    Full screen, type as large as fits (up to 20 pt), black on white (or
    light on black in a dark theme), thick lines and large labels in the
    scene with a caption naming the step, and only the steps and matrix
    panels, reduced to the current step with R over M beneath it, in a column
    beside the scene at its full height. Space plays, ← and →
    turn by 1°, Page Up and Page Down move between steps, Esc leaves.

    Any one panel can be shown large instead (:meth:`show_large`; L and Shift+L go
    through them): it takes over half the screen, in type up to 40 pt, or scrolls
    down at 18 pt if it is longer than the screen; one whose width allows less is
    widened, up to three quarters of the screen. Ctrl + and Ctrl − make the type
    larger or smaller, and the choice is remembered.

    Parameters
    ----------
    stage : Stage
        The parts of the window a presentation changes.
    """

    def __init__(self, stage: Stage) -> None:
        self.stage = stage
        self.active = False
        self._layout = QByteArray()
        self._was_maximized = False
        #: The type size each shown dock was fitted to, in points.
        self.type_sizes: dict[str, int] = {}
        #: The scene is drawn once the window has settled, not at each size on the way.
        self.hold = LayoutHold(stage.view, stage.scene.plotter.render)
        self._titles: dict[str, QWidget] = {}
        #: The panel shown large, one of :data:`LARGE_PANELS`; None shows the steps and R.
        self.large: str | None = None
        #: Points added to the fitted type by Ctrl + and taken by Ctrl −.
        self.type_offset = _saved_offset(stage.settings)
        self._styled: set[str] = set()
        self._fitting = False
        self._fit_again = False
        #: The large panels stood one part under another, and how each stood before.
        self._unstack: dict[str, bool] = {}
        #: The share of the screen's width the large panel was widened to, to be legible.
        self._large_share = LARGE_WIDTH
        #: The steps' share of the column's height.
        self._steps_height = STEPS_HEIGHT
        self.off_stage = OffStage(stage.window, list(stage.docks.values()))

    @property
    def fitting(self) -> bool:
        """Whether the panels' type is being fitted now, or is to be fitted again."""
        return self._fitting or self._fit_again

    def shown(self) -> tuple[str, ...]:
        """The docks a presentation shows now: the large panel, or the steps and R."""
        return (self.large,) if self.large is not None else SHOWN_DOCKS

    def show_large(self, name: str | None) -> None:
        """Show one panel large (None: the steps and R again), now if presenting, else next."""
        if name is not None and name not in LARGE_PANELS:
            raise ValueError(f"large panel: expected one of {LARGE_PANELS} or None, got {name!r}")
        self.large = name
        self._large_share = LARGE_WIDTH
        if self.active:
            self.hold.hold()
            self._arrange()
            QTimer.singleShot(0, self._refresh)

    def cycle_large(self, step: int) -> str | None:
        """Show the next (step 1) or previous (step −1) panel large; returns its name."""
        order: list[str | None] = [None, *LARGE_PANELS]
        self.show_large(order[(order.index(self.large) + step) % len(order)])
        return self.large

    def change_type(self, step: int) -> None:
        """Make the panels' type larger (step 1) or smaller (step −1), and remember it."""
        offset = self.type_offset + step * TYPE_STEP
        self.type_offset = max(-TYPE_OFFSET_MOST, min(TYPE_OFFSET_MOST, offset))
        if self.stage.settings is not None:
            self.stage.settings.setValue(TYPE_OFFSET_KEY, self.type_offset)
        if self.active:
            self._refresh()

    def toggle(self) -> None:
        """Enter or leave presentation mode."""
        if self.active:
            self.leave()
        else:
            self.enter()

    def enter(self) -> None:
        """Go full screen with the panels reduced."""
        if self.active:
            return
        stage, window = self.stage, self.stage.window
        self.active = True
        self.hold.hold()
        self.type_sizes = {}
        self._layout = window.saveState()
        self._was_maximized = window.isMaximized()
        window.menuBar().hide()
        window.statusBar().hide()
        stage.scene.set_presentation(True)
        stage.scene.captions = True
        self._arrange()
        window.showFullScreen()
        self._size_docks()
        stage.view.setFocus()
        # The caption and the type follow the screen, whose size is known once full screen.
        QTimer.singleShot(150, self._refresh)

    def _arrange(self) -> None:
        """Show only the docks presented now, in their places, styled."""
        stage, window = self.stage, self.stage.window
        shown = self.shown()
        whole = panel_of(stage.docks[self.large]) if self.large in WHOLE_WHEN_LARGE else None
        for view in stage.compact:
            view.set_compact(view is not whole)  # type: ignore[comparison-overlap]
        for name, dock in stage.docks.items():
            dock.setVisible(name in shown)
        self.off_stage.start()
        self._unstyle(self._styled - set(shown))
        # Only the docks that stay take the style: restyling every hidden panel as well
        # cost most of a toggle's time, and memory that Qt's style caches kept.
        self._style_docks()
        right = Qt.DockWidgetArea.RightDockWidgetArea
        if self.large is None:
            # The steps beside the scene and R over M under them, in the compact layout as
            # well: the steps alone left the lower half of their column empty.
            window.addDockWidget(right, stage.docks["steps"])
            window.splitDockWidget(
                stage.docks["steps"], stage.docks["matrix"], Qt.Orientation.Vertical
            )
            matrix = panel_of(stage.docks["matrix"])
            if matrix is not None and hasattr(matrix, "set_compact"):
                matrix.set_compact(True, beside=False)
        else:
            window.addDockWidget(right, stage.docks[self.large])
            self._stack(self.large)
        for name in shown:
            stage.docks[name].show()
            stage.docks[name].raise_()
            # The panels say what they are; their title bars would only take the scene's room.
            stage.docks[name].setTitleBarWidget(self._bare_title(name))
        self._size_docks()

    def _stack(self, name: str) -> None:
        # R beside M, and Compare's methods side by side, are too wide for large type.
        panel = panel_of(self.stage.docks[name])
        if panel is not None and hasattr(panel, "set_stacked") and name not in self._unstack:
            self._unstack[name] = bool(getattr(panel, "stacked", False))
            panel.set_stacked(True)

    def _unstyle(self, names: set[str]) -> None:
        for name in names:
            if name in self._unstack:
                panel_of(self.stage.docks[name]).set_stacked(self._unstack.pop(name))  # type: ignore[union-attr]
            dock = self.stage.docks[name]
            # A palette with nothing set inherits the window's again.
            dock.setPalette(QPalette())
            dock.setAutoFillBackground(False)
            dock.setTitleBarWidget(None)  # type: ignore[arg-type]
            panel = panel_of(dock)
            if panel is not None:
                panel.setStyleSheet("")
        self._styled -= names

    def _bare_title(self, name: str) -> QWidget:
        # One empty title bar per dock, kept: a dock does not delete the title bar it is
        # given when it takes another, so a new one per entry stayed as a hidden child.
        title = self._titles.get(name)
        if title is None:
            title = self._titles[name] = QWidget(self.stage.docks[name])
        return title

    def _style_docks(self) -> None:
        # The docks take a palette and the panels a style sheet: a dock given a style sheet
        # and then none again kept 3-8 MiB of Qt's memory per 40 toggles, where a panel's
        # did not.
        ink, paper = (QColor(colour) for colour in INK_AND_PAPER[is_dark()])
        for name in self.shown():
            self._styled.add(name)
            dock = self.stage.docks[name]
            palette = QPalette(dock.palette())
            for role in (QPalette.ColorRole.WindowText, QPalette.ColorRole.Text):
                palette.setColor(role, ink)
            for role in (QPalette.ColorRole.Window, QPalette.ColorRole.Base):
                palette.setColor(role, paper)
            dock.setPalette(palette)
            dock.setAutoFillBackground(True)
            panel = panel_of(dock)
            if panel is not None:
                panel.setStyleSheet(panel_style(self.type_sizes.get(name, DOCK_TYPE)))

    def _size_docks(self) -> None:
        stage, window = self.stage, self.stage.window
        screen = window.screen().geometry()
        if self.large is not None:
            large = stage.docks[self.large]
            window.resizeDocks(
                [large], [round(self._large_share * screen.width())], Qt.Orientation.Horizontal
            )
            return
        window.resizeDocks(
            [stage.docks["steps"]],
            [round(COLUMN_WIDTH * screen.width())],
            Qt.Orientation.Horizontal,
        )
        steps = round(self._steps_height * screen.height())
        window.resizeDocks(
            [stage.docks["steps"], stage.docks["matrix"]],
            [steps, screen.height() - steps],
            Qt.Orientation.Vertical,
        )

    def _refresh(self, tries: int = 0) -> None:
        stage, window = self.stage, self.stage.window
        if not self.active or getattr(stage.scene.plotter, "_closed", True):
            return
        # The window manager makes the window full screen in its own time; fit to the screen
        # only once the window covers it.
        if window.size() != window.screen().geometry().size() and tries < 300:
            if tries in (10, 30):
                # A window manager still busy with the window's maximising can drop the
                # request; Qt thinks it granted, so it is asked again from the start.
                window.setWindowState(window.windowState() & ~Qt.WindowState.WindowFullScreen)
                window.showFullScreen()
            QTimer.singleShot(100, lambda: self._refresh(tries + 1))
            return
        if self._fitting:
            # Fitting hands the event loop the keys (L, Ctrl +) that ask for a new fit.
            self._fit_again = True
            return
        self._fitting = True
        try:
            self._fit()
        finally:
            self._fitting = False
        if self._fit_again:
            self._fit_again = False
            QTimer.singleShot(0, self._refresh)

    def _fit(self) -> None:
        stage = self.stage
        self._size_docks()
        # Each panel takes the largest type that fits its share of the screen, to be read
        # from the back of the room. R and M's strip keeps its share: shrunk to what the
        # type needs, it would resize the scene once more at every toggle, and each size of
        # the OpenGL view's buffers is memory held for a while (an extra resize doubled the
        # resident size's growth over 40 toggles).
        if self.large is None:
            sizes = self._fit_column()
        else:
            sizes = {self.large: self._fit_widening(self.large)}
        if self.type_offset:
            for name, points in sizes.items():
                sizes[name] = max(SMALLEST_TYPE, points + self.type_offset)
                panel = panel_of(stage.docks[name])
                if panel is not None:
                    panel.setStyleSheet(panel_style(sizes[name]))
        stage.scene.refresh_caption(stage.lesson())
        if not self.hold.holding:  # else the hold's end draws it
            stage.scene.plotter.render()
        if self.active:
            self.type_sizes = sizes

    def _fit_widening(self, name: str) -> int:
        """Fit a large panel's type, widening it until its digits are legible.

        Frame A, §1, the errata and formula (3) are limited by their width, not their
        height: at 55 % of 1024 pixels they fitted 16 or 17 points. The scene gives up
        some of its share rather than the class its reading size.
        """
        dock = self.stage.docks[name]
        self._large_share = LARGE_WIDTH
        self._size_docks()
        points = fit_large(dock)
        while points < LEGIBLE_TYPE and self._large_share < LARGE_WIDEST - 1e-9:
            self._large_share = min(LARGE_WIDEST, self._large_share + WIDEN_STEP)
            self._size_docks()
            points = fit_large(dock)
        return points

    def _fit_column(self) -> dict[str, int]:
        """Fit the steps' and R and M's type, the column split by the height each needs.

        Each is first set in the largest type its width allows; the column is then split
        in proportion to the heights they take so, and each fitted to its part.
        """
        docks = [self.stage.docks[name] for name in SHOWN_DOCKS]
        for dock in docks:
            fit_type(dock, down=True)
        needed = [needed_height(dock) for dock in docks]
        if all(needed):
            self._steps_height = needed[0] / sum(needed)
        self._size_docks()
        return {name: fit_type(dock) for name, dock in zip(SHOWN_DOCKS, docks, strict=True)}

    def _give_back(self, docks: list[QDockWidget]) -> None:
        # The saved layout shows again, in their places and tabs, the docks put away on
        # entering; one made while presenting it does not know, and is shown here.
        for dock in docks:
            if dock.isHidden():
                dock.show()

    def restyle(self) -> None:
        """Follow a change of theme while presenting."""
        if self.active:
            self._style_docks()

    def leave(self) -> None:
        """Back to the window as it was."""
        if not self.active:
            return
        stage, window = self.stage, self.stage.window
        self.active = False
        self.hold.hold()
        self._unstyle(set(self._styled))
        window.menuBar().show()
        window.statusBar().show()
        for view in stage.compact:
            view.set_compact(False)
        stage.scene.set_presentation(False)
        stage.scene.captions = False
        stage.scene.refresh_caption(stage.lesson())
        if self._was_maximized:
            window.showMaximized()
        else:
            window.showNormal()
        window.restoreState(self._layout)
        self._give_back(self.off_stage.stop())
        # After the layout has settled, whose churn is most of what would stay.
        QTimer.singleShot(RELEASE_DELAY_MS, _release_memory)
