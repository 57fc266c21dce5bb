"""A lesson's scene drawn off-screen, on whatever OpenGL the machine has. No Qt."""

from __future__ import annotations

import ctypes
import ctypes.util
import functools
import os
import sys
from collections.abc import Callable, Mapping

import numpy as np
import pyvista as pv
from numpy.typing import NDArray

from app.core.lesson import Lesson
from app.core.palette import DEFAULT, Palette
from app.scene.scene import Scene

DEFAULT_SIZE = (1280, 800)
MAX_SIDE = 8192

Image = NDArray[np.uint8]


class ExportError(ValueError):
    """An export that cannot be made, with the reason."""


#: VTK's OpenGL windows that draw with no display, by the library they need.
OSMESA_WINDOW = "vtkOSOpenGLRenderWindow"
EGL_WINDOW = "vtkEGLRenderWindow"
DEFAULT_WINDOW = "default"


def _loadable(name: str, find_library: Callable[[str], str | None]) -> bool:
    """Whether the shared library ``name`` (such as "OSMesa") is found and loads."""
    found = find_library(name)
    if not found:
        return False
    try:
        ctypes.CDLL(found)
    except OSError:
        return False
    return True


@functools.lru_cache(maxsize=8)
def _probe(name: str) -> bool:
    return _loadable(name, ctypes.util.find_library)


def choose_offscreen_window(
    environ: Mapping[str, str] | None = None,
    platform: str | None = None,
    has_library: Callable[[str], bool] | None = None,
) -> str:
    """The OpenGL window VTK should draw off-screen with, on this machine.

    ``VTK_DEFAULT_OPENGL_WINDOW`` wins when set. Windows and macOS always have
    a native OpenGL that draws off-screen, and so has Linux with an X or
    Wayland display: there VTK's own default is kept. Linux without a display
    gets OSMesa (Mesa's software renderer, the same pixels everywhere) when
    libOSMesa is installed, else EGL when libEGL is, else VTK's default,
    which tries what it can: forcing OSMesa without the library crashes VTK.

    Parameters
    ----------
    environ : mapping, optional
        The environment; ``os.environ`` if not given.
    platform : str, optional
        ``sys.platform`` if not given.
    has_library : callable, optional
        Whether a shared library, by its short name ("OSMesa", "EGL"), loads;
        by default it is looked for and loaded.

    Returns
    -------
    window : str
        A VTK class name, or "default" for VTK's own choice.
    """
    environ = os.environ if environ is None else environ
    platform = sys.platform if platform is None else platform
    has_library = _probe if has_library is None else has_library
    chosen = environ.get("VTK_DEFAULT_OPENGL_WINDOW")
    if chosen:
        return chosen
    if not platform.startswith("linux"):
        return DEFAULT_WINDOW
    if environ.get("DISPLAY") or environ.get("WAYLAND_DISPLAY"):
        return DEFAULT_WINDOW
    if has_library("OSMesa"):
        return OSMESA_WINDOW
    if has_library("EGL"):
        return EGL_WINDOW
    return DEFAULT_WINDOW


def use_offscreen_window() -> str:
    """Set VTK's OpenGL window for off-screen work, as chosen for this machine, and name it.

    The choice goes into ``VTK_DEFAULT_OPENGL_WINDOW``, which VTK reads when
    it makes a render window; VTK's default leaves the variable unset.
    """
    chosen = choose_offscreen_window()
    if chosen != DEFAULT_WINDOW:
        os.environ["VTK_DEFAULT_OPENGL_WINDOW"] = chosen
    return chosen


def check_size(size: tuple[int, int]) -> tuple[int, int]:
    """Check an image size in pixels, (width, height)."""
    width, height = size
    if not (16 <= width <= MAX_SIDE and 16 <= height <= MAX_SIDE):
        raise ExportError(f"size: expected 16 to {MAX_SIDE} pixels a side, got {width}x{height}")
    return width, height


class OffscreenScene:
    """A lesson's scene on an off-screen plotter of a fixed size, for many frames.

    Anti-aliasing is off and the theme fixed, so the same lesson gives the same
    pixels every time on the same machine.

    Parameters
    ----------
    size : (int, int)
        Width and height in pixels.
    presentation : bool
        Thick lines and large labels, as in the window's presentation mode.
    colours : Palette
        The scene's colours: the default palette, or the classic one.
    """

    def __init__(
        self,
        size: tuple[int, int] = DEFAULT_SIZE,
        presentation: bool = False,
        colours: Palette = DEFAULT,
    ) -> None:
        use_offscreen_window()
        theme = pv.themes.Theme()
        theme.multi_samples = 0
        theme.anti_aliasing = None
        theme.font.family = "arial"
        self.plotter = pv.Plotter(off_screen=True, window_size=list(check_size(size)), theme=theme)
        self.scene = Scene(self.plotter)
        self.scene.set_palette(colours, render=False)
        self.scene.captions = True
        self.scene.set_presentation(presentation)

    def draw(self, lesson: Lesson, mesh: pv.PolyData | None = None) -> Image:
        """Draw ``lesson`` and return the image, shape (height, width, 3).

        ``mesh`` is the model's, needed for the first frame and whenever the
        lesson's model changes.
        """
        self.scene.show(lesson, mesh, render=False)
        self.plotter.render()
        image = self.plotter.screenshot(return_img=True)
        assert image is not None
        return np.asarray(image, dtype=np.uint8)

    def close(self) -> None:
        """Free the render window."""
        self.plotter.close()

    def __enter__(self) -> OffscreenScene:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
