"""A window for the app benchmarks: private settings, settled, and closed without a dialog."""

from __future__ import annotations

import gc
import statistics
import tempfile
import time
from collections.abc import Callable

from PySide6.QtCore import QSettings
from PySide6.QtWidgets import QApplication, QMessageBox

from app.core.lesson import Lesson
from app.qt.state import RotationState
from app.qt.window import MainWindow


def application() -> QApplication:
    """The one QApplication of the process."""
    existing = QApplication.instance()
    return existing if isinstance(existing, QApplication) else QApplication([])


def settle(count: int = 20) -> None:
    """Let Qt lay out, expose and paint what is pending."""
    for _ in range(count):
        QApplication.processEvents()


def open_window(size: tuple[int, int], lesson: Lesson | None = None) -> MainWindow:
    """A shown main window of ``size`` whose settings go to a temporary file."""
    application()
    settings = QSettings(tempfile.mktemp(suffix=".ini"), QSettings.Format.IniFormat)
    window = MainWindow(RotationState(lesson or Lesson()), settings)
    window.resize(*size)
    window.show()
    settle()
    window.plotter.render()
    settle()
    # As run_app does after the first frame: what the start made is left out of the
    # collector's walks.
    gc.freeze()
    # The reader that waits for the next file starts at idle after the first frame and
    # imports pyvista: a second of CPU that would otherwise fall into the first rounds.
    wait_for_reader(window)
    return window


def wait_for_reader(window: MainWindow, timeout: float = 30.0) -> None:
    """Wait until the window's waiting reader has started and imported all it needs.

    It is idle then: its CPU time stops growing. A user's next open comes
    seconds after the last; a benchmark's comes at once, so it waits here.
    """
    import psutil

    deadline = time.monotonic() + timeout
    last = -1.0
    while time.monotonic() < deadline:
        settle(2)
        pid = window.library.waiting_pid
        if pid is not None:
            try:
                times = psutil.Process(pid).cpu_times()
            except psutil.NoSuchProcess:
                continue
            used = times.user + times.system
            if used == last:
                return
            last = used
        time.sleep(0.1)


def close_window(window: MainWindow) -> None:
    """Close without the "save changes?" question: a benchmark's changes are not kept."""
    window.document.ask_to_save = lambda: QMessageBox.StandardButton.Discard  # type: ignore[method-assign]
    window.close()
    settle(5)


def per_frame(action: Callable[[int], object], frames: int) -> float:
    """Seconds per call of ``action(frame)`` followed by the events it posted."""
    start = time.perf_counter()
    for frame in range(frames):
        action(frame)
        QApplication.processEvents()
    return (time.perf_counter() - start) / frames


def per_frame_with_cpu(action: Callable[[int], object], frames: int) -> tuple[float, float]:
    """Seconds per call of ``action(frame)`` and its events, and the main thread's CPU seconds.

    The main thread's time is steadier than the wall's on a shared machine, whose other
    work stretches the wall time, and it is where the window's own work runs: llvmpipe
    draws in threads of its own.
    """
    cpu = time.thread_time()
    wall = per_frame(action, frames)
    return wall, (time.thread_time() - cpu) / frames


def spread(values: list[float]) -> str:
    """``median [min–max]`` of a list."""
    return f"{statistics.median(values):.2f} [{min(values):.2f}–{max(values):.2f}]"
