"""The off-screen window chooser: OSMesa only where it loads, EGL next, VTK's default last."""

import subprocess
import sys

import pytest

from app.scene import offscreen
from app.scene.offscreen import (
    DEFAULT_WINDOW,
    EGL_WINDOW,
    OSMESA_WINDOW,
    _loadable,
    choose_offscreen_window,
)


def libraries(*present):
    return lambda name: name in present


@pytest.mark.parametrize(
    ("present", "expected"),
    [
        (("OSMesa", "EGL"), OSMESA_WINDOW),
        (("EGL",), EGL_WINDOW),
        ((), DEFAULT_WINDOW),
    ],
)
def test_linux_without_a_display(present, expected):
    chosen = choose_offscreen_window({}, "linux", libraries(*present))
    assert chosen == expected


@pytest.mark.parametrize("platform", ["win32", "darwin"])
def test_windows_and_macos_keep_vtks_own_window(platform):
    # No DISPLAY there, and OSMesa must never be forced: their native OpenGL draws off-screen.
    assert choose_offscreen_window({}, platform, libraries("OSMesa", "EGL")) == DEFAULT_WINDOW


@pytest.mark.parametrize("display", ["DISPLAY", "WAYLAND_DISPLAY"])
def test_a_display_keeps_vtks_own_window(display):
    environ = {display: ":0"}
    assert choose_offscreen_window(environ, "linux", libraries("OSMesa")) == DEFAULT_WINDOW


@pytest.mark.parametrize("platform", ["linux", "win32", "darwin"])
def test_the_variable_still_wins(platform):
    environ = {"VTK_DEFAULT_OPENGL_WINDOW": "vtkEGLRenderWindow", "DISPLAY": ":0"}
    assert choose_offscreen_window(environ, platform, libraries("OSMesa")) == EGL_WINDOW


def test_a_library_is_present_only_if_it_loads(tmp_path):
    assert not _loadable("OSMesa", lambda name: None)
    fake = tmp_path / "libOSMesa.so.8"
    fake.write_bytes(b"not a shared library")
    assert not _loadable("OSMesa", lambda name: str(fake))
    assert _loadable("c", lambda name: "libc.so.6") is sys.platform.startswith("linux")


def test_use_offscreen_window_sets_the_variable_only_for_a_choice(monkeypatch):
    # Set first, so that monkeypatch records the variable and takes it away again after the
    # test: delenv of a variable that is not there records nothing, and the EGL window chosen
    # below then stayed for every later render of the process, which drew differently.
    monkeypatch.setenv("VTK_DEFAULT_OPENGL_WINDOW", DEFAULT_WINDOW)
    monkeypatch.delenv("VTK_DEFAULT_OPENGL_WINDOW")
    monkeypatch.setattr(offscreen, "choose_offscreen_window", lambda: DEFAULT_WINDOW)
    assert offscreen.use_offscreen_window() == DEFAULT_WINDOW
    assert "VTK_DEFAULT_OPENGL_WINDOW" not in offscreen.os.environ
    monkeypatch.setattr(offscreen, "choose_offscreen_window", lambda: EGL_WINDOW)
    assert offscreen.use_offscreen_window() == EGL_WINDOW
    assert offscreen.os.environ["VTK_DEFAULT_OPENGL_WINDOW"] == EGL_WINDOW


RENDER = """
import sys
import numpy as np
from app.scene import offscreen
from app.core.lesson import Lesson
from app.io import models
offscreen._probe = lambda name: name != "OSMesa"
print(offscreen.use_offscreen_window())
with offscreen.OffscreenScene((64, 48)) as scene:
    image = scene.draw(Lesson(), models.model_mesh("airplane"))
print(image.shape, int(image.std() > 0))
"""


def test_without_osmesa_the_egl_window_draws(tmp_path):
    environ = {
        key: value
        for key, value in __import__("os").environ.items()
        if key not in ("DISPLAY", "WAYLAND_DISPLAY", "VTK_DEFAULT_OPENGL_WINDOW")
    }
    if not offscreen._probe("EGL"):
        pytest.skip("no libEGL on this machine")
    result = subprocess.run(
        [sys.executable, "-c", RENDER], capture_output=True, text=True, env=environ, timeout=120
    )
    assert result.returncode == 0, result.stderr[-2000:]
    assert result.stdout.split("\n")[:2] == [EGL_WINDOW, "(48, 64, 3) 1"]
