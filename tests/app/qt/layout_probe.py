"""Open the window on a first launch, then in presentation, and print what fits as JSON.

Run by ``test_layout.py`` in a subprocess with its own Xvfb screen, because the
screen's size and ``QT_SCALE_FACTOR`` are fixed when a QApplication starts::

    python -m tests.app.qt.layout_probe SETTINGS.ini [SCREENSHOT_PREFIX]
"""

import json
import shutil
import subprocess
import sys

from PySide6.QtCore import QRect, QSettings, QTimer
from PySide6.QtWidgets import (
    QAbstractButton,
    QApplication,
    QLabel,
    QMessageBox,
    QScrollArea,
    QTabBar,
    QWidget,
)

from app.core.lesson import Lesson
from app.qt.layout import fits
from app.qt.state import RotationState
from app.qt.window import MainWindow
from tests.app.scene.label_boxes import drawn_boxes


def _inside_scroll_area(widget: QWidget) -> bool:
    parent = widget.parentWidget()
    while parent is not None:
        if isinstance(parent, QScrollArea):
            return True
        parent = parent.parentWidget()
    return False


def cut_widgets(window: QWidget) -> list[str]:
    """Visible labels, buttons and tab bars cut by an ancestor, the screen, or their own text."""
    screen = window.screen().geometry()
    cut = []
    for widget in window.findChildren(QWidget):
        if not isinstance(widget, (QLabel, QAbstractButton, QTabBar)):
            continue
        hidden = not widget.isVisible() or widget.visibleRegion().isEmpty()
        if hidden or widget.width() == 0 or _inside_scroll_area(widget):
            continue
        name = f"{type(widget).__name__}({getattr(widget, 'text', lambda: '')()!r})"
        rect = QRect(widget.mapToGlobal(widget.rect().topLeft()), widget.size())
        if not screen.contains(rect):
            cut.append(f"{name} off the screen: {rect} outside {screen}")
            continue
        parent = widget.parentWidget()
        while parent is not None and parent is not window.parentWidget():
            own = QRect(parent.mapToGlobal(parent.rect().topLeft()), parent.size())
            if not own.contains(rect):
                cut.append(f"{name} cut by {type(parent).__name__}: {rect} outside {own}")
                break
            parent = parent.parentWidget()
        else:
            wraps = isinstance(widget, QLabel) and widget.wordWrap()
            if not wraps and widget.minimumSizeHint().width() > widget.width() + 1:
                hint = widget.minimumSizeHint().width()
                cut.append(f"{name} narrower than its text: {widget.width()} < {hint}")
    return cut


def scrolling_docks(window: MainWindow) -> list[str]:
    """The shown docks whose panel needs a scroll bar."""
    names = []
    for name, dock in window.docks.items():
        scroll = dock.widget()
        if not dock.isVisible() or not isinstance(scroll, QScrollArea):
            continue
        if scroll.verticalScrollBar().maximum() > 0 or scroll.horizontalScrollBar().maximum() > 0:
            names.append(name)
    return names


def sideways_docks(window: MainWindow) -> list[str]:
    """The docks in front whose panel is wider than the dock, so that it scrolls sideways."""
    names = []
    for name, dock in window.docks.items():
        scroll = dock.widget()
        if not isinstance(scroll, QScrollArea) or scroll.visibleRegion().isEmpty():
            continue
        if scroll.horizontalScrollBar().maximum() > 0:
            names.append(name)
    return names


def elided_tabs(window: QWidget) -> list[str]:
    """The dock tabs drawn shorter than their titles, which Qt then cuts to "Fr…"."""
    elided = []
    for bar in window.findChildren(QTabBar):
        if not bar.isVisible() or bar.parentWidget() is not window:
            continue
        vertical = bar.shape() in (QTabBar.Shape.RoundedWest, QTabBar.Shape.RoundedEast)
        for index in range(bar.count()):
            drawn, wanted = bar.tabRect(index).size(), bar.tabSizeHint(index)
            short = drawn.height() < wanted.height() if vertical else drawn.width() < wanted.width()
            if short:
                elided.append(bar.tabText(index))
    return elided


def r_shown(window: MainWindow) -> bool:
    """Whether the matrix panel's R lies whole inside its dock's view, unscrolled."""
    view = window.matrix_panel.rotation
    scroll = window.docks["matrix"].widget()
    if not isinstance(scroll, QScrollArea) or not view.isVisible():
        return False
    port = scroll.viewport()
    rect = QRect(view.mapTo(port, view.rect().topLeft()), view.size())
    return port.rect().contains(rect)


def sideways_when_in_front(window: MainWindow) -> list[str]:
    """The docks that scroll sideways when their tab is brought to the front, one by one."""
    names = []
    for name, dock in window.docks.items():
        if name == "controls" or not dock.isVisible():
            continue
        dock.raise_()
        for _ in range(3):
            QApplication.processEvents()
        if name in sideways_docks(window):
            names.append(name)
    # As they were: in the compact layout both are tabs of one group, and Steps is in front.
    window.docks["matrix"].raise_()
    window.docks["steps"].raise_()
    QApplication.processEvents()
    return names


def full_screen_by_manager(window: QWidget) -> bool:
    """Whether the window manager holds the window full screen, as the X server says.

    Qt can keep the frame of the maximised window it was after the manager has made it
    full screen and undecorated (seen with openbox when presentation is entered at
    once): the manager's own state is the judge.
    """
    if shutil.which("xprop") is None:
        return False
    state = subprocess.run(
        ["xprop", "-id", str(int(window.winId())), "_NET_WM_STATE"],
        capture_output=True,
        text=True,
        check=False,
    ).stdout
    return "_NET_WM_STATE_FULLSCREEN" in state


def frame_of(window: QWidget) -> QRect:
    """The window with its frame as the user sees it; a full-screen window has none."""
    if window.geometry() == window.screen().geometry() and full_screen_by_manager(window):
        return window.geometry()
    return window.frameGeometry()


def measure(window: MainWindow) -> dict[str, object]:
    """The window's frame, the screen, the scene's share of it, and what is cut."""
    screen = window.screen()
    available = screen.availableGeometry()
    frame = frame_of(window)
    scene = window.plotter
    whole = screen.geometry()
    share = scene.width() * scene.height() / (whole.width() * whole.height())
    return {
        "available": [available.x(), available.y(), available.width(), available.height()],
        "frame": [frame.x(), frame.y(), frame.width(), frame.height()],
        "fits": available.contains(frame),
        "fits_screen": screen.geometry().contains(frame),
        "scene": [scene.width(), scene.height()],
        "scene_share": share,
        "cut": cut_widgets(window),
        "scrolling": scrolling_docks(window),
        "sideways": sideways_docks(window),
        "elided_tabs": elided_tabs(window),
        "tab_points": [
            bar.font().pointSizeF()
            for bar in window.findChildren(QTabBar)
            if bar.isVisible() and bar.parentWidget() is window
        ]
        or [window.font().pointSizeF()],
        "r_shown": r_shown(window),
        "compact": window.layout_policy.compact,
        "minimum_width": window.minimumSizeHint().width(),
        "labels": drawn_boxes(window.scene),
        "renderer": list(window.scene.plotter.renderer.GetSize()),
    }


def main() -> None:
    settings_path = sys.argv[1]
    shots = sys.argv[2] if len(sys.argv) > 2 else ""
    application = QApplication(sys.argv[:1])
    font = application.font()
    font.setPointSizeF(max(font.pointSizeF(), 11.0))
    application.setFont(font)
    settings = QSettings(settings_path, QSettings.Format.IniFormat)
    lesson = Lesson(point=(0.2, 0.0, 0.0), direction=(1, 1, 1), angle=60, step=3)
    window = MainWindow(RotationState(lesson), settings)
    window.show()
    result: dict[str, object] = {}

    def normal(waited: int = 0) -> None:
        # Measured once the first frame is drawn and the docks are sized for the screen:
        # on a loaded machine that takes longer than the usual tenths of a second.
        started = window.renderer != "unknown"
        if (not started or window.layout_policy.settling) and waited < 30000:
            QTimer.singleShot(100, lambda: normal(waited + 100))
            return
        result["normal"] = measure(window)
        if shots:
            window.grab().save(f"{shots}-normal.png")
        result["normal"]["sideways_in_front"] = sideways_when_in_front(window)
        window.presentation.enter()
        QTimer.singleShot(300, presentation)

    def presentation(waited: int = 0) -> None:
        # The panels' type is fitted once the window is full screen.
        settled = frame_of(window) == window.screen().geometry()
        if (not window.presentation.type_sizes or not settled) and waited < 30000:
            QTimer.singleShot(100, lambda: presentation(waited + 100))
            return
        result["type_sizes"] = window.presentation.type_sizes
        result["presentation"] = measure(window)
        result["caption_points"] = window.scene.caption_points
        result["caption_fits"] = window.scene.caption_fits
        if shots:
            window.grab().save(f"{shots}-presentation.png")
        window.presentation.leave()
        QTimer.singleShot(600, after)

    def after(waited: int = 0) -> None:
        # Measured once the window manager has given the window its frame back and the
        # layout has settled: on a loaded machine that takes longer than 0.6 seconds.
        busy = window.presentation.hold.holding or window.layout_policy.resizing
        back = fits(frame_of(window), window.screen().availableGeometry())
        if (busy or not back) and waited < 30000:
            QTimer.singleShot(100, lambda: after(waited + 100))
            return
        result["after"] = measure(window)
        window.document.ask_to_save = lambda: QMessageBox.StandardButton.Discard
        window.close()
        print(json.dumps(result))
        application.quit()

    QTimer.singleShot(900, normal)
    application.exec()


if __name__ == "__main__":
    main()
