"""Installed as a user installs it: the wheel alone in a fresh venv, and a venv without the app.

The wheels of the dependencies are kept in ``.venv/wheelhouse`` (filled from
pip's cache the first time), so each run installs with ``--no-index`` and takes
about a minute, most of it unpacking PySide6 and VTK.

Across modules: the whole package, as built into a wheel, with ``app.cli``.
"""

import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
WHEELHOUSE = ROOT / ".venv" / "wheelhouse"

BLOCK = """
import sys
for name in sys.argv[1].split(","):
    sys.modules[name] = None
from app.cli import main
sys.exit(main(sys.argv[2:]))
"""


def without(modules, *args, cwd=None):
    return subprocess.run(
        [sys.executable, "-c", BLOCK, ",".join(modules), *args],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=cwd,
    )


APP_PACKAGES = ("PySide6", "pyvista", "pyvistaqt", "vtk", "vtkmodules", "matplotlib", "imageio")


@pytest.mark.parametrize(
    ("args", "start"),
    [
        ((), "freerot: error: the app needs its extra packages"),
        (("render", "--direction", "0,0,1", "-o", "x.png"), "freerot render: error: this needs"),
        (("animate", "--direction", "0,0,1", "-o", "x.gif"), "freerot animate: error: this needs"),
    ],
)
def test_without_the_app_extra_a_one_line_message(tmp_path, args, start):
    result = without(APP_PACKAGES, *args, cwd=tmp_path)
    assert result.returncode == 2
    assert result.stderr.startswith(start), result.stderr
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr
    assert "pip install 'freerot[app]'" in result.stderr


def test_without_the_app_extra_the_numbers_still_answer(tmp_path):
    result = without(APP_PACKAGES, "matrix", "--direction", "0,0,1", "--angle", "90", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("Rotation by 90.0°")


def test_python_dash_m_freerot_is_the_command(tmp_path):
    result = subprocess.run(
        [sys.executable, "-m", "freerot", "steps", "--direction", "0,0,1", "--angle", "30"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert result.returncode == 0, result.stderr
    assert "Step 7." in result.stdout


def test_an_mp4_without_the_video_extra_says_what_to_install(tmp_path):
    code = (
        "import sys; sys.modules['imageio_ffmpeg'] = None\n"
        "import importlib.util; importlib.util.find_spec = lambda name, *a: None\n"
        "from app.cli import main\n"
        "sys.exit(main(sys.argv[1:]))"
    )
    result = subprocess.run(
        [sys.executable, "-c", code, "animate", "--direction", "0,0,1", "-o", "a.mp4"],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
    )
    assert result.returncode == 2
    assert result.stderr == (
        "freerot animate: error: -o: a.mp4: an MP4 needs ffmpeg, from the video extra: "
        "pip install 'freerot[video]'\n"
    )
    assert not list(tmp_path.iterdir())


def _pip(*args):
    return subprocess.run(
        [sys.executable, "-m", "pip", "--disable-pip-version-check", *args],
        capture_output=True,
        text=True,
        timeout=600,
    )


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    dist = tmp_path_factory.mktemp("dist")
    built = _pip("wheel", "--no-deps", "--quiet", "-w", dist, ROOT)
    assert built.returncode == 0, built.stderr[-3000:]
    (path,) = dist.glob("freerot-*.whl")
    return path


def _fresh_venv(folder, wheel, requirement):
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", folder], check=True)
    python = folder / "bin" / "python"
    links = ["--find-links", wheel.parent, "--find-links", WHEELHOUSE]
    install = ["--python", python, "install", "--quiet", "--no-compile", "--no-index", *links]
    install.append(requirement)
    result = _pip(*install)
    if result.returncode != 0:
        # The first run, or a new dependency: fetch the missing wheels once.
        WHEELHOUSE.mkdir(parents=True, exist_ok=True)
        fetched = _pip(
            "wheel", "--quiet", "-w", WHEELHOUSE, "--find-links", wheel.parent, requirement
        )
        assert fetched.returncode == 0, fetched.stderr[-3000:]
        result = _pip(*install)
    assert result.returncode == 0, result.stderr[-3000:]
    return folder / "bin"


def _hostile_folder(folder):
    """A student's project folder: its own app package and a numpy.py, each leaving a mark."""
    marker = folder.parent / f"{folder.name}-ran.txt"
    (folder / "app").mkdir(parents=True)
    payload = f"open({str(marker)!r}, 'a').write(__name__ + '\\n')\n"
    (folder / "app" / "__init__.py").write_text(payload)
    (folder / "numpy.py").write_text(payload)
    shutil.copy(ROOT / "docs" / "bracket.stl", folder / "bracket.stl")
    return marker


def _no_display():
    environment = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
    for name in ("DISPLAY", "WAYLAND_DISPLAY", "VTK_DEFAULT_OPENGL_WINDOW", "QT_QPA_PLATFORM"):
        environment.pop(name, None)
    return environment


def test_the_wheel_carries_the_package_data(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    assert {"freerot/py.typed", "app/py.typed", "freerot/__main__.py"} <= names
    assert "app/qt/icons/freerot.svg" in names
    assert any(name.endswith("licenses/LICENSE") for name in names)
    assert not any(name.startswith("tests/") for name in names)


@pytest.mark.install
def test_the_wheel_alone_renders_with_no_display_from_a_hostile_folder(tmp_path, wheel):
    folder = tmp_path / "venv"
    try:
        bin_folder = _fresh_venv(folder, wheel, "freerot[app]")
        project = tmp_path / "project"
        marker = _hostile_folder(project)
        command = [
            bin_folder / "freerot",
            "render",
            "--model",
            "bracket.stl",
            "--direction",
            "1,1,1",
            "--angle",
            "60",
            "--size",
            "320x200",
            "-o",
            "out.png",
        ]
        result = subprocess.run(
            command, cwd=project, env=_no_display(), capture_output=True, text=True, timeout=180
        )
        assert result.returncode == 0, result.stderr[-3000:]
        assert (project / "out.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert not marker.exists(), marker.read_text()
        missing = subprocess.run(
            [command[0], "render", "--model", "no-such.stl", "-o", "x.png"],
            cwd=project,
            env=_no_display(),
            capture_output=True,
            text=True,
            timeout=180,
        )
        assert missing.returncode == 2
        assert missing.stderr == "freerot render: error: --model: no-such.stl: no such file\n"
    finally:
        shutil.rmtree(folder, ignore_errors=True)


@pytest.mark.install
def test_the_library_alone_says_what_the_app_needs(tmp_path, wheel):
    folder = tmp_path / "venv"
    try:
        bin_folder = _fresh_venv(folder, wheel, "freerot")
        environment = _no_display()
        for args, start in [
            ((), "freerot: error: the app needs its extra packages"),
            (("render", "--direction", "0,0,1", "-o", "x.png"), "freerot render: error:"),
        ]:
            result = subprocess.run(
                [bin_folder / "freerot", *args],
                cwd=tmp_path,
                env=environment,
                capture_output=True,
                text=True,
                timeout=60,
            )
            assert result.returncode == 2
            assert result.stderr.startswith(start) and result.stderr.count("\n") == 1
        numbers = subprocess.run(
            [bin_folder / "python", "-m", "freerot", "matrix", "--direction", "0,0,1"],
            cwd=tmp_path,
            env=environment,
            capture_output=True,
            text=True,
            timeout=60,
        )
        assert numbers.returncode == 2 and "--angle" in numbers.stderr
    finally:
        shutil.rmtree(folder, ignore_errors=True)
