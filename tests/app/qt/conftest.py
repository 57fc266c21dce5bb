"""Fixtures for the app's tests: a bare state, a window with private settings, and leak checks."""

import gc

import pytest
import pyvista as pv
from PySide6.QtCore import QSettings
from PySide6.QtWidgets import QApplication

from app.core.lesson import Lesson
from app.qt.state import RotationState


@pytest.fixture
def state():
    return RotationState(Lesson())


@pytest.fixture
def activate(qtbot):
    """Make a window the active one, for shortcuts, which reach only the active window.

    Both test processes share one X screen, and the other one's windows can take the
    focus back: the request is made again until it is granted.
    """

    def make_active(window):
        def granted():
            if not window.isActiveWindow():
                window.activateWindow()
            return window.isActiveWindow()

        qtbot.waitUntil(granted, timeout=5000)

    return make_active


@pytest.fixture
def drawn(qtbot):
    """Wait until views have drawn the latest lesson: they redraw at most ten times a second.

    Each argument is a :class:`~app.qt.controls.updates.ShownUpdates`.
    """

    def wait(*updates):
        qtbot.waitUntil(lambda: not any(view.pending for view in updates), timeout=2000)

    return wait


@pytest.fixture
def settings(tmp_path):
    return QSettings(str(tmp_path / "settings.ini"), QSettings.Format.IniFormat)


@pytest.fixture
def window(qtbot, settings):
    from app.qt.window import MainWindow

    main_window = MainWindow(
        RotationState(Lesson(point=(0.2, 0.0, 0.0), direction=(1, 1, 1), angle=60)), settings
    )
    main_window.resize(1600, 1000)
    main_window.show()
    qtbot.waitExposed(main_window)
    yield main_window
    from PySide6.QtWidgets import QMessageBox

    main_window.document.ask_to_save = lambda: QMessageBox.StandardButton.Discard
    main_window.close()


@pytest.fixture
def errors(window):
    """The (title, message) of each error the window's lesson file would have shown."""
    shown = []
    window.document.show_error = lambda title, message: shown.append((title, message))
    return shown


@pytest.fixture(autouse=True)
def no_leaks(qapp):
    """Fail a test that leaves a window open, a plotter unclosed or a timer running."""
    yield
    QApplication.processEvents()
    from pyvistaqt import QtInteractor

    open_windows = [w for w in QApplication.topLevelWidgets() if w.isVisible()]
    gc.collect()
    open_plotters = [
        o
        for o in gc.get_objects()
        if isinstance(o, QtInteractor) and not getattr(o, "_closed", True)
    ]
    from app.qt.animation import Animator, StepPlayer

    running = [o for o in gc.get_objects() if isinstance(o, (Animator, StepPlayer)) and o.playing]
    assert not open_windows, f"windows left open: {open_windows}"
    assert not open_plotters, f"plotters left unclosed: {open_plotters}"
    assert not running, "an animation timer is still running"


pv.OFF_SCREEN = False


#: The screens below the wide layout's width, where the axis and angle bar has no title.
SMALL_SCREENS = [(1024, 768), (1366, 768)]


@pytest.fixture(params=SMALL_SCREENS, ids=lambda size: f"{size[0]}x{size[1]}")
def desktop(request, tmp_path):
    """The app on a private Xvfb screen with openbox, driven by xdotool (``desktop_session``)."""
    from tests.app.qt.desktop_session import Desktop, missing_programs

    missing = missing_programs()
    if missing:
        pytest.fail(f"missing {', '.join(missing)}: run scripts/system-deps.sh")
    with Desktop(*request.param, tmp_path) as running:
        yield running
