"""One road for a model: every file the window shows is read once, by the loader, never waiting.

Across modules: ``app.qt.loader``, ``app.io.mesh_files`` and ``app.io.mesh_reader``,
seen from the window's views.
"""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pyvista as pv
from PySide6.QtCore import QTimer
from PySide6.QtWidgets import QMessageBox, QPushButton

from app.core.lesson import Lesson, save_lesson
from app.io import mesh_files
from tests.app.io.test_mesh_files import reader_children

ROOT = Path(__file__).resolve().parents[3]

#: The real reader child, started only after it has slept: a file that takes 5 s to read.
SLOW_READER = (
    "import sys, time\n"
    "time.sleep(5.0)\n"
    "from app.io.mesh_reader import main\n"
    "sys.exit(main(sys.argv[1:]))\n"
)


def slow_reader(source, target, log, display_limit=None):
    with open(log, "wb") as messages:
        return subprocess.Popen(
            [sys.executable, "-c", SLOW_READER, str(source), str(target)],
            stdout=subprocess.DEVNULL,
            stderr=messages,
            env={**os.environ, "PYTHONPATH": str(ROOT)},
            start_new_session=True,
        )


def counted(start):
    """The reader starter, counting its calls in ``.calls``."""

    def start_reader(source, target, log, display_limit=None):
        start_reader.calls.append(Path(source))
        return start(source, target, log, display_limit)

    start_reader.calls = []
    return start_reader


def lesson_with_model(tmp_path, model_path):
    path = tmp_path / "with-model.json"
    save_lesson(Lesson(model=str(model_path), angle=35.0, direction=(0.0, 1.0, 1.0)), path)
    return path


def ball(tmp_path):
    path = tmp_path / "ball.stl"
    pv.Sphere(theta_resolution=24, phi_resolution=18).save(path)
    return path


def test_a_slow_lesson_model_keeps_the_window_turning_and_cancel_keeps_the_old_lesson(
    window, qtbot, tmp_path
):
    errors = []
    window.document.show_error = lambda title, message: errors.append(message)
    before = window.state.lesson
    window.library.start_reader = counted(slow_reader)
    ticks = []
    timer = QTimer()
    timer.setInterval(50)
    timer.timeout.connect(lambda: ticks.append(1))
    timer.start()
    try:
        assert window.document.open(str(lesson_with_model(tmp_path, ball(tmp_path))))
        qtbot.waitUntil(lambda: len(ticks) >= 20, timeout=4000)
        assert window.library.busy, "the reader is still at it: it takes 5 s"
        assert window.state.lesson == before
        window.library.progress.findChild(QPushButton).click()  # the dialog's Cancel
    finally:
        timer.stop()
    assert len(ticks) >= 20
    assert not window.library.busy and not reader_children(ignore=window.library.waiting_pid)
    assert window.state.lesson == before and window.document.path is None
    assert window.library.start_reader.calls and len(window.library.start_reader.calls) == 1
    assert not errors


def test_a_lesson_with_a_model_file_reads_it_once_and_compares_all_its_vertices(
    window, qtbot, tmp_path
):
    model = ball(tmp_path)
    window.library.start_reader = counted(mesh_files.start_reader)
    window.document.ask_to_save = lambda: QMessageBox.StandardButton.Discard
    lesson_path = lesson_with_model(tmp_path, model)
    assert window.document.open(str(lesson_path))
    qtbot.waitUntil(lambda: window.state.lesson.model == str(model), timeout=20000)
    assert window.library.start_reader.calls == [model]
    assert window.document.path == lesson_path and not window.document.modified
    shown = window.scene.actors["model"].GetMapper().GetInput()
    expected = pv.read(model)
    assert shown.GetNumberOfPoints() == expected.n_points
    # The cylindrical row moves every vertex of the file, not a stand-in.
    window.docks["compare"].raise_()
    qtbot.waitUntil(lambda: len(window.compare_panel.points) == expected.n_points, timeout=5000)
    assert expected.n_points > 100
    np.testing.assert_array_equal(window.compare_panel.points, expected.points)
    assert f"moves {expected.n_points:,} points" in window.compare_panel.points_note.text()
    cylindrical = next(r for r in window.compare_panel.comparisons if r.method == "cylindrical")
    assert cylindrical.difference < 16.0
    # Exports take the mesh the window holds: no second read.
    assert window.document.export_image(str(tmp_path / "scene.png"), size=(160, 120))
    assert len(window.library.start_reader.calls) == 1


def test_a_lesson_whose_model_cannot_be_read_opens_with_the_airplane(window, qtbot, tmp_path):
    errors = []
    window.document.show_error = lambda title, message: errors.append((title, message))
    broken = tmp_path / "broken.stl"
    broken.write_bytes(b"solid nothing\nfacet normal 0 0 1\n  outer loop\n")
    assert window.document.open(str(lesson_with_model(tmp_path, broken)))
    qtbot.waitUntil(lambda: not window.library.busy, timeout=20000)
    assert window.state.lesson.model == "airplane" and window.state.lesson.angle == 35.0
    assert errors and errors[0][0] == "The lesson's model is missing"
    assert errors[0][1].startswith("broken.stl: ")
