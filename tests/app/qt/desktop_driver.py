"""The window as ``freerot`` opens it, answering questions about itself on stdin.

Run by :mod:`tests.app.qt.desktop_session` on its own X screen under openbox,
while the keys and clicks come from ``xdotool`` as a user's would::

    python -m tests.app.qt.desktop_driver SETTINGS.ini

Each line read is a question; each answer is one line of JSON on stdout:

``report``
    Where the focus is, the lesson's u, c, θ and step, whether presentation is on,
    and how many colours the scene shows on the screen now, once the keys sent before
    the question are handled.
``where NAME``
    The centre of a named control on the screen (``u.x``, ``c.z``, ``theta``), to click.
``shot PATH``
    The whole screen saved as a PNG at ``PATH``.
"""

import json
import sys

from PySide6.QtCore import QSettings, QSocketNotifier, QTimer
from PySide6.QtGui import QGuiApplication
from PySide6.QtWidgets import (
    QAbstractButton,
    QAbstractSpinBox,
    QApplication,
    QLabel,
    QMenu,
    QScrollArea,
    QWidget,
)

from app.core.start_collector import collect_after_start
from app.qt.about import formula_folder
from app.qt.context import AppContext
from app.qt.controls.matrix_view import MatrixView
from app.qt.focus_cycle import enclosing_dock
from app.qt.presentation import filled_height
from app.qt.state import RotationState
from app.qt.window import MainWindow, prepare_application


def controls(window: MainWindow) -> dict[str, QWidget]:
    """The lesson's fields by the names a lesson speaks of."""
    named: dict[str, QWidget] = {}
    for letter, vector in (("u", window.axis_editor.point), ("c", window.axis_editor.direction)):
        for axis, box in zip("xyz", vector.boxes, strict=True):
            named[f"{letter}.{axis}"] = box
    named["theta"] = window.angle_control.spin
    named["play"] = window.angle_control.play
    return named


def describe(window: MainWindow, widget: QWidget | None) -> str:
    """A name for the focus widget: a lesson's field, or its class and its dock's title."""
    if widget is None:
        return "none"
    for name, control in controls(window).items():
        if widget is control or control.isAncestorOf(widget):
            return name
    if widget is window.plotter or window.plotter.isAncestorOf(widget):
        return "scene"
    dock = enclosing_dock(widget)
    where = dock.objectName().removeprefix("dock_") if dock is not None else "window"
    label = widget.accessibleName() or getattr(widget, "text", lambda: "")()
    return f"{where}:{type(widget).__name__}:{label}"


def scene_colours(window: MainWindow) -> int:
    """How many colours the scene's part of the screen shows: one or two when it is blank."""
    view = window.plotter
    if not view.isVisible():
        return 0
    corner = view.mapToGlobal(view.rect().topLeft())
    screen = QGuiApplication.primaryScreen()
    image = screen.grabWindow(0, corner.x(), corner.y(), view.width(), view.height()).toImage()
    step = max(1, min(image.width(), image.height()) // 60)
    seen = {
        image.pixel(x, y)
        for x in range(0, image.width(), step)
        for y in range(0, image.height(), step)
    }
    return len(seen)


def _digit_widgets(panel: QWidget) -> list[QWidget]:
    """The panel's shown matrices, labels, fields and buttons that hold a digit."""
    found: list[QWidget] = []
    for child in panel.findChildren(QWidget):
        if not child.isVisibleTo(panel):
            continue
        if isinstance(child, MatrixView):
            # One painted widget per matrix: its entries are its own, not child labels.
            text = child.copy_text()
        elif isinstance(child, QLabel | QAbstractButton | QAbstractSpinBox):
            text = child.text()
        else:
            continue
        if any(character.isdigit() for character in text):
            found.append(child)
    return found


def presented_type(window: MainWindow) -> dict[str, object]:
    """Each presented panel's least digit size, in points, its share of its view's height
    filled, and its parts cut at the right.

    A part is cut when it reaches past the right edge of the dock's view, or is
    narrower than the least width its contents need.
    """
    digits: dict[str, float] = {}
    filled: dict[str, float] = {}
    cut: dict[str, list[str]] = {}
    for name in window.presentation.shown() if window.presentation.active else ():
        scroll = window.docks[name].widget()
        if not isinstance(scroll, QScrollArea) or scroll.widget() is None:
            continue
        panel, viewport = scroll.widget(), scroll.viewport()
        sizes = [child.font().pointSizeF() for child in _digit_widgets(panel)]
        digits[name] = min(sizes) if sizes else 0.0
        filled[name] = filled_height(window.docks[name])
        cut[name] = [
            f"{type(child).__name__}:{getattr(child, 'text', lambda: '')()[:30]}"
            for child in panel.findChildren(QWidget)
            if child.isVisibleTo(panel)
            and (
                child.mapTo(viewport, child.rect().topRight()).x() >= viewport.width()
                or child.width() < child.minimumSizeHint().width()
            )
        ]
    return {"digit_points": digits, "filled": filled, "cut": cut}


def report(window: MainWindow) -> dict[str, object]:
    """What a test asks of the window after the keys it sent."""
    lesson = window.state.lesson
    popup = QApplication.activePopupWidget()
    return {
        "focus": describe(window, QApplication.focusWidget()),
        "u": list(lesson.axis.point),
        "c": list(lesson.axis.direction),
        "theta": lesson.angle,
        "step": lesson.step,
        "presenting": window.presentation.active,
        "holding": window.presentation.hold.holding,
        # The docks sized again and the tab titles fitted after the window's last resize.
        "layout_busy": window.layout_policy.settling or window.layout_policy.resizing,
        "large": window.presentation.large,
        "type_sizes": window.presentation.type_sizes,
        "type_offset": window.presentation.type_offset,
        # Fitting tries type sizes, and hands the event loop this question in between.
        "fitting": window.presentation.fitting,
        "step_digit_points": window.steps_panel.step_matrix.font().pointSizeF(),
        "full_screen": window.isFullScreen(),
        "active": window.isActiveWindow(),
        "menu_open": isinstance(popup, QMenu),
        "scene_colours": scene_colours(window),
        "playing": window.animator.playing or window.step_player.playing,
        "size": [window.width(), window.height()],
        **presented_type(window),
    }


def catch_up() -> None:
    """Handle the keys and window events the X server sent before the question came.

    The question and the keys come on two connections, and the event loop can read the
    question first: a report made then showed the window as before the keys (after
    F11 … Escape, out of presentation and settled, the very state awaited). A round
    trip to the server brings in everything it sent before; then it is handled.
    """
    QGuiApplication.primaryScreen().grabWindow(0, 0, 0, 1, 1)
    QApplication.processEvents()


def answer(window: MainWindow, line: str) -> object:
    """The answer to one question."""
    command, _, argument = line.strip().partition(" ")
    if command == "report":
        catch_up()
        return report(window)
    if command == "where":
        widget = controls(window)[argument]
        centre = widget.mapToGlobal(widget.rect().center())
        return [centre.x(), centre.y()]
    if command == "shot":
        QGuiApplication.primaryScreen().grabWindow(0).save(argument)
        return argument
    return {"error": f"expected report, where or shot, got {line!r}"}


def main() -> int:
    """Open the window with the settings file given, and answer until stdin closes."""
    application = prepare_application()
    settings = QSettings(sys.argv[1], QSettings.Format.IniFormat)
    # The formula folder the app keeps, as run_app gives it.
    window = MainWindow(RotationState(), settings, AppContext(formula_folder()))
    window.show()
    QTimer.singleShot(0, collect_after_start)
    notifier = QSocketNotifier(sys.stdin.fileno(), QSocketNotifier.Type.Read)

    def on_question() -> None:
        line = sys.stdin.readline()
        if not line:
            notifier.setEnabled(False)
            # Not quit(): that closes the window, which would ask to save the changed lesson.
            application.exit(0)
            return
        print(json.dumps(answer(window, line)), flush=True)

    notifier.activated.connect(on_question)
    return application.exec()


if __name__ == "__main__":
    sys.exit(main())
