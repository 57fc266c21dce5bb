"""Windows, macOS and a user's hostile folder, stood in for here: the reader works on each.

A fresh interpreter hides ``resource`` (as on Windows) and reports the platform
as win32 or darwin before the project is imported, so every branch the project
takes on the platform runs for real: the child is started, watched, killed and
read back. The third-party packages are imported first, as they would be on
that system, since only the project's own branches are under test.

Across modules: ``app.io.mesh_files`` and ``app.io.mesh_reader`` on each platform,
and ``app.cli`` running the reader as a frozen bundle does.
"""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import psutil
import pytest

from app.cli import main
from app.io import mesh_files, mesh_reader
from app.io.mesh_files import ModelLoadError, read_mesh
from tests.app.io.fuzz_cases import write_valid

STAND_IN = """
import importlib, json, pkgutil, subprocess, sys
import numpy, psutil, pyvista, pyvistaqt, matplotlib, imageio, PySide6.QtWidgets
platform, hide_resource, model = sys.argv[1:]
if hide_resource == "hide":
    sys.modules["resource"] = None
sys.platform = platform

import app
for info in pkgutil.walk_packages(app.__path__, "app."):
    if not info.name.endswith("__main__"):
        importlib.import_module(info.name)
from app.io import mesh_files, mesh_reader

report = {
    "limits_before_exec": mesh_files._child_limits() is not None,
    "rlimit_as": mesh_files._rlimit_as_applies(),
}
mesh = mesh_files.read_mesh(model)
report["loaded"] = [mesh.n_points, mesh.n_cells]
mesh_files.MEMORY_LIMIT_BYTES = 1 << 20
try:
    mesh_files.read_mesh(model)
except mesh_files.ModelLoadError as error:
    report["memory"] = str(error)
mesh_files.MEMORY_LIMIT_BYTES = 2 << 30
mesh_files.TIME_LIMIT_SECONDS = 0.2
try:
    mesh_files.read_mesh(model)
except mesh_files.ModelLoadError as error:
    report["time"] = str(error)
report["children_left"] = len(psutil.Process().children(recursive=True))
print(json.dumps(report))
"""


def stand_in(platform: str, hide_resource: bool, model: Path) -> dict:
    result = subprocess.run(
        [sys.executable, "-c", STAND_IN, platform, "hide" if hide_resource else "keep", model],
        capture_output=True,
        text=True,
        timeout=240,
        check=False,
    )
    assert result.returncode == 0, result.stderr[-3000:]
    return json.loads(result.stdout.splitlines()[-1])


@pytest.mark.parametrize(
    ("platform", "hide_resource", "limits_before_exec"),
    [("win32", True, False), ("darwin", False, True), ("linux", True, False)],
)
def test_the_app_imports_and_loads_a_model_on_each_system(
    tmp_path, platform, hide_resource, limits_before_exec
):
    model = write_valid("stl-binary", tmp_path)
    report = stand_in(platform, hide_resource, model)
    assert report["loaded"] == [74, 144]
    assert report["limits_before_exec"] is limits_before_exec
    # Only Linux caps the address space (macOS refuses RLIMIT_AS): the watchdog does elsewhere.
    assert report["rlimit_as"] is False
    simplify = "simplify the model (in MeshLab or Blender, for example) and export it again"
    assert report["memory"] == f"{model.name}: too large to read within 0 GiB; {simplify}"
    assert report["time"] == f"{model.name}: too slow to read, stopped after 0.2 s; {simplify}"
    assert report["children_left"] == 0


def test_the_messages_of_the_system_limits_and_the_watchdog_agree():
    name = "part.ply"
    child_out_of_memory = f"{mesh_reader.MEMORY_MESSAGE}\n".encode()
    limit = mesh_files.EXIT_UNREADABLE
    assert mesh_files.failure_reason(name, limit, child_out_of_memory) == mesh_files.too_large(name)
    if hasattr(signal, "SIGXCPU"):
        assert mesh_files.failure_reason(name, -signal.SIGXCPU, b"") == mesh_files.too_slow(name)


def test_on_linux_the_system_caps_the_childs_memory():
    if not sys.platform.startswith("linux"):
        pytest.skip("RLIMIT_AS is Linux's")
    assert mesh_files._rlimit_as_applies()
    assert mesh_files._child_limits() is not None


def _plant(folder: Path, marker: Path) -> None:
    """A student's project: its own app package and a numpy.py, each leaving a mark if run."""
    payload = f"open({str(marker)!r}, 'a').write(__name__ + '\\n')\n"
    for package in ("app", "app/io"):
        (folder / package).mkdir(parents=True, exist_ok=True)
        (folder / package / "__init__.py").write_text(payload)
    (folder / "app" / "io" / "mesh_reader.py").write_text(payload)
    for module in ("numpy.py", "pyvista.py", "sitecustomize.py", "usercustomize.py"):
        (folder / module).write_text(payload)


def test_a_model_loads_from_a_folder_with_its_own_app_package_and_numpy(tmp_path, monkeypatch):
    project = tmp_path / "project"
    project.mkdir()
    marker = tmp_path / "ran.txt"
    _plant(project, marker)
    model = write_valid("obj", project)
    startup = project / "startup.py"
    startup.write_text(f"open({str(marker)!r}, 'a').write('startup\\n')\n")
    monkeypatch.chdir(project)
    monkeypatch.setenv("PYTHONPATH", str(project))
    monkeypatch.setenv("PYTHONSTARTUP", str(startup))
    mesh = read_mesh(model.name)
    assert mesh.n_points == 74 and mesh.n_cells == 144
    assert not marker.exists(), marker.read_text()


def test_the_child_works_in_an_empty_folder_with_a_reduced_environment(tmp_path, monkeypatch):
    model = write_valid("ply-binary", tmp_path)
    monkeypatch.setenv("FREEROT_SECRET_TOKEN", "s3cret")
    monkeypatch.setenv("PYTHONPATH", str(tmp_path))
    environment = mesh_files.reader_environment()
    assert "FREEROT_SECRET_TOKEN" not in environment
    assert not any(name.startswith("PYTHON") for name in environment)
    assert environment["PATH"] == os.environ["PATH"]
    folder = tmp_path / "reading"
    folder.mkdir()
    child = mesh_files.start_reader(model, folder / mesh_files.RESULT_FILE, folder / "reader.log")
    try:
        process = psutil.Process(child.pid)
        cwd = Path(process.cwd())
        assert cwd.parent == folder and cwd != Path.cwd()
        assert list(cwd.iterdir()) == []
        assert "FREEROT_SECRET_TOKEN" not in process.environ()
        assert "-I" in process.cmdline()
    finally:
        assert mesh_files.wait_reader(child, model.name, time.monotonic()) == 0
    assert (folder / mesh_files.RESULT_FILE).is_file()


def test_a_frozen_bundle_runs_the_reader_as_a_hidden_subcommand(tmp_path, monkeypatch):
    model = write_valid("vtp", tmp_path)
    monkeypatch.setattr(sys, "frozen", True, raising=False)
    command = mesh_files.reader_command(model, tmp_path / mesh_files.RESULT_FILE)
    assert command == [
        sys.executable,
        "_read-mesh",
        "--watch-parent",
        str(model),
        str(tmp_path / mesh_files.RESULT_FILE),
    ]
    # Without the watch of its stdin, which is the parent's pipe only in a child.
    assert main([command[1], *command[3:]]) == 0
    mesh = mesh_files.mesh_from_result(tmp_path / mesh_files.RESULT_FILE, model.name)
    assert mesh.n_points == 74


def test_a_stopped_child_is_gone_and_the_message_is_the_same(tmp_path, monkeypatch):
    model = write_valid("stl-ascii", tmp_path)
    monkeypatch.setattr(mesh_files, "TIME_LIMIT_SECONDS", 0.05)
    with pytest.raises(ModelLoadError, match=r"too slow to read, stopped after 0.05 s"):
        read_mesh(model)
    assert psutil.Process().children(recursive=True) == []
