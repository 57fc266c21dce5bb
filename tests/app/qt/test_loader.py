"""The loader's waiting reader: started ahead, isolated as every reader, used once, never left."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import psutil
import pytest

from app.io import mesh_files
from app.qt.loader import ModelLoader
from tests.app.io.fuzz_cases import cases, write_valid
from tests.app.io.test_mesh_files import reader_children, until


def _gone(pid, seconds=10.0):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        try:
            if psutil.Process(pid).status() == psutil.STATUS_ZOMBIE:
                return True
        except psutil.NoSuchProcess:
            return True
        # Polled: the reader is the loader's child, so this process may not wait for it
        # (that would reap it from under the loader), and its end sends no signal here.
        time.sleep(0.05)
    return False


@pytest.fixture
def loader(qtbot):
    loader = ModelLoader()
    results = []
    loader.loaded.connect(lambda path, mesh: results.append(mesh))
    loader.failed.connect(lambda path, message: results.append(message))
    loader.results = results
    loader.warm_delay_ms = 0
    loader.warm_up()
    qtbot.waitUntil(lambda: loader.waiting_pid is not None, timeout=5000)
    yield loader
    loader.stop_waiting()
    loader.cancel()


def _read(loader, qtbot, path):
    loader.load(str(path))
    qtbot.waitUntil(lambda: not loader.busy, timeout=20000)
    return loader.results.pop()


def test_an_open_uses_the_waiting_reader_and_the_next_one_is_started_after(loader, qtbot, tmp_path):
    waiting = loader.waiting_pid
    assert reader_children() == [waiting], "one reader, waiting"
    command = psutil.Process(waiting).cmdline()
    assert command[1] == "-I" and command[-1] == "--wait", "isolated as every reader"
    assert psutil.Process(waiting).cwd() != str(tmp_path)
    path = write_valid("obj", tmp_path)
    loader.load(str(path))
    assert loader.child_pid == waiting and loader.waiting_pid is None, "no new child for it"
    qtbot.waitUntil(lambda: not loader.busy, timeout=20000)
    mesh = loader.results.pop()
    assert mesh.n_points == 74 and mesh.n_cells == 144
    assert _gone(waiting), "used once"
    qtbot.waitUntil(lambda: loader.waiting_pid is not None, timeout=10000)
    assert loader.waiting_pid != waiting and reader_children() == [loader.waiting_pid]


def test_a_crash_of_the_waiting_reader_is_reported_as_a_crash_of_any_reader(
    loader, qtbot, tmp_path
):
    # A binary legacy VTK with flipped bytes still crashes VTK's reader (a short PLY is
    # refused before it now).
    broken = next(
        path for kind, name, path in cases(tmp_path) if (kind, name) == ("vtk-binary", "flipped-1")
    )
    waiting = loader.waiting_pid
    warm = _read(loader, qtbot, broken)
    assert _gone(waiting)
    with pytest.raises(mesh_files.ModelLoadError) as cold:
        mesh_files.read_mesh(broken)
    crashed = "the reader crashed on this legacy VTK file (SIGSEGV); try exporting it again as STL"
    assert warm == str(cold.value) == f"{broken.name}: {crashed}"


def test_cancel_and_stop_leave_no_reader(loader, qtbot, tmp_path):
    waiting = loader.waiting_pid
    loader.load(str(write_valid("vtp", tmp_path)))
    loader.cancel()
    assert _gone(waiting, 0.5), "cancel kills the reader at work"
    qtbot.waitUntil(lambda: loader.waiting_pid is not None, timeout=10000)
    waiting = loader.waiting_pid
    loader.stop_waiting()
    assert _gone(waiting, 0.5) and loader.waiting_pid is None and not reader_children()


#: An app that starts a waiting reader, prints what it made, and kills itself on a line.
KILLED_APP = """
import os, signal, sys
from pathlib import Path
from app.io import mesh_files
{start}
sys.stdin.readline()
os.kill(os.getpid(), signal.SIGKILL)
"""


def _app_killed_after(start, tmp_path, **environment):
    """The app running ``start``, with the first line it printed; killed once given a line."""
    app = subprocess.Popen(
        [sys.executable, "-c", KILLED_APP.format(start=textwrap.dedent(start)), str(tmp_path)],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        cwd=mesh_files.Path(mesh_files.__file__).parents[2],
        env={**os.environ, **environment},
        text=True,
    )
    return app, app.stdout.readline()


@pytest.mark.skipif(sys.platform == "win32", reason="SIGKILL")
def test_a_waiting_reader_ends_with_the_app_however_it_ends(tmp_path):
    start = """
        child = mesh_files.start_waiting_reader(Path(sys.argv[1]) / "reader.log")
        print(child.pid, flush=True)
    """
    app, printed = _app_killed_after(start, tmp_path)
    waiting = int(printed)
    assert not _gone(waiting, 0.2)
    app.communicate("\n", timeout=20)
    assert app.returncode == -signal.SIGKILL
    assert _gone(waiting), "killed, the app leaves no reader behind"


@pytest.mark.skipif(sys.platform == "win32", reason="SIGKILL")
def test_a_waiting_reader_removes_its_folder_when_the_app_is_killed(tmp_path):
    start = """
        folder = mesh_files.reading_folder()
        child = mesh_files.start_waiting_reader(Path(folder.name) / "reader.log")
        print(child.pid, folder.name, flush=True)
    """
    app, printed = _app_killed_after(start, tmp_path, TMPDIR=str(tmp_path))
    pid, name = printed.split()
    folder = mesh_files.Path(name)
    assert folder.parent == tmp_path and (folder / "reader.log").exists()
    app.communicate("\n", timeout=20)
    assert app.returncode == -signal.SIGKILL
    assert _gone(int(pid), 2.0) and until(lambda: not folder.exists(), 2.0), list(folder.rglob("*"))
