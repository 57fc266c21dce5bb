"""The command line reads a model file once: one reader child per render or animation.

Across modules: ``app.cli``'s render and animate commands and the reader child of
``app.io.mesh_files``.
"""

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest
import pyvista as pv

from app.cli import main
from app.io import mesh_files
from tests.app.io.test_mesh_files import ROOT, ended, reading_child, until, write_big_stl


@pytest.fixture
def reader_starts(monkeypatch):
    calls = []
    start = mesh_files.start_reader

    def counting(source, target, log, display_limit=None):
        calls.append(Path(source))
        return start(source, target, log, display_limit)

    monkeypatch.setattr(mesh_files, "start_reader", counting)
    return calls


@pytest.fixture
def model(tmp_path):
    path = tmp_path / "part.stl"
    pv.Cube(center=(2.0, 0.0, 0.0)).triangulate().save(path)
    return path


def test_render_with_a_model_file_starts_the_reader_once(tmp_path, model, reader_starts):
    out = tmp_path / "scene.png"
    args = ["render", "--model", str(model), "--direction", "0,0,1", "--angle", "30"]
    assert main([*args, "--size", "80x60", "-o", str(out)]) == 0
    assert out.stat().st_size > 0
    assert reader_starts == [model]


def test_animate_with_a_model_file_starts_the_reader_once(tmp_path, model, reader_starts):
    out = tmp_path / "turn.gif"
    args = ["animate", "--model", str(model), "--direction", "0,0,1", "--angle", "30"]
    assert main([*args, "--size", "80x60", "--fps", "10", "--seconds", "0.1", "-o", str(out)]) == 0
    assert out.stat().st_size > 0
    assert reader_starts == [model]


@pytest.mark.skipif(sys.platform == "win32", reason="SIGINT")
def test_ctrl_c_during_a_read_is_one_line_and_leaves_no_reader_or_folder(tmp_path):
    model = write_big_stl(tmp_path / "big.stl")
    temporary = tmp_path / "tmp"
    temporary.mkdir()
    script = "import sys; from app.cli import main; sys.exit(main())"
    command = ["render", "--model", str(model), "-o", str(tmp_path / "out.png")]
    app = subprocess.Popen(
        [sys.executable, "-c", script, *command],
        cwd=ROOT,
        env={**os.environ, "TMPDIR": str(temporary)},
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        assert until(lambda: reading_child(app.pid, model) is not None, 60), "VTK reads"
        reader = reading_child(app.pid, model)
        app.send_signal(signal.SIGINT)  # what Ctrl-C sends: the reader is in its own session
        _, stderr = app.communicate(timeout=60)
    finally:
        app.kill()
        app.wait()
    assert stderr == "freerot render: interrupted\n"
    assert app.returncode == 130
    assert ended(reader) and list(temporary.iterdir()) == []
