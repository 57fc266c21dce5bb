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

from app.core import mistakes
from app.core.formatting import number
from app.core.lesson import Lesson
from app.core.palette import DEFAULT, Palette
from app.core.placement import GUIDES, POSE_REACH, caption, fit_below, pose_points
from app.core.screws import two_turns
from app.scene.scene import Scene
from app.scene.screw_display import ScrewDisplay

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


def two_turns_caption(second: mistakes.Turn, lesson: Lesson) -> str:
    """The caption of a picture of two turns: the lesson's, then the second, and the ghost's."""
    text = (
        f"{caption(lesson)}, then θ₂ = {number(second.degrees, significant=6)}° about "
        "a second axis: M₂·M₁ in green"
    )
    if lesson.mistake == "turn-order":
        text += ", M₁·M₂ the mistake"
    return text.replace("-", "−")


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
        self.screw = ScrewDisplay(self.scene)

    def draw(
        self,
        lesson: Lesson,
        mesh: pv.PolyData | None = None,
        *,
        alone: bool = False,
        second_turn: mistakes.Turn | None = None,
    ) -> Image:
        """Draw ``lesson`` and return the image, shape (height, width, 3).

        Parameters
        ----------
        lesson : Lesson
        mesh : pyvista.PolyData, optional
            The model's, needed for the first frame and whenever the lesson's model changes.
        alone : bool
            Whether the image stands alone (``freerot render``) rather than as a
            frame of a film. A film's camera, as the window's, frames every step so
            that it stays put as they play; a picture alone frames the pose it
            shows and the axis beside it (:func:`app.core.placement.pose_points`),
            so that a far u does not draw the model small, unless the lesson keeps
            a camera or a named view of its own.
        second_turn : Turn, optional
            A turn M₂ after the lesson's M₁, as in the window's Two turns panel:
            M₂·M₁'s screw axis and pose are drawn, and for the lesson's
            ``"turn-order"`` mistake M₁·M₂'s pose as its ghost.
        """
        self.scene.caption_text = (
            caption if second_turn is None else functools.partial(two_turns_caption, second_turn)
        )
        self.scene.show(lesson, mesh, render=False)
        poses = self._show_two_turns(lesson, second_turn)
        if alone and lesson.camera is None and lesson.camera_view is None:
            self._frame_pose(lesson, poses)
        self.plotter.render()
        image = self.plotter.screenshot(return_img=True)
        assert image is not None
        return np.asarray(image, dtype=np.uint8)

    def _show_two_turns(
        self, lesson: Lesson, second: mistakes.Turn | None
    ) -> list[NDArray[np.float64]]:
        """Draw M₂·M₁'s screw and pose (and M₁·M₂'s ghost); their matrices, to be framed."""
        if second is None:
            self.screw.hide(render=False)
            return []
        product = two_turns(lesson.axis, lesson.angle, second.axis, second.degrees).product
        ghost = None
        if lesson.mistake is not None and mistakes.mistake(lesson.mistake).second_turn:
            ghost = mistakes.ghost_matrix(lesson.mistake, mistakes.lesson_turn(lesson), second)
        if product.kind == "identity":
            self.screw.hide(render=False)
            return []
        label = "slide direction" if product.kind == "translation" else "screw axis"
        self.screw.show(
            product.screw, product.matrix, second.axis, label=label, ghost=ghost, render=False
        )
        return [product.matrix] if ghost is None else [product.matrix, ghost]

    def _frame_pose(self, lesson: Lesson, poses: list[NDArray[np.float64]]) -> None:
        """Look from the scene's usual side at the pose shown and the axis beside it.

        Below the caption, if there is one, with the step's guides in view, and
        the model where each of ``poses`` (4x4 matrices) puts it.
        """
        scene, camera = self.scene, self.plotter.camera
        if scene.placement is None or scene.mesh is None:
            return
        x0, x1, y0, y1, z0, z1 = scene.mesh.bounds
        corners = np.array([(x, y, z) for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)])
        points = pose_points(lesson, corners, scene.placement)
        for pose in poses:
            points = np.vstack((points, corners @ pose[:3, :3].T + pose[:3, 3]))
        if "guide_z" in GUIDES.get(lesson.method, {}).get(lesson.step, ()):
            # The Z guide where it passes the model: drawn whole, a far u's would shrink it.
            near = POSE_REACH * scene.placement.radius
            low, high = scene.actors["guide_z"].GetBounds()[4:]
            middle = float(np.mean(points[:8, 2]))
            ends = np.clip((middle - near, middle + near), low, high)
            points = np.vstack((points, [(0.0, 0.0, ends[0]), (0.0, 0.0, ends[1])]))
        towards = np.subtract(camera.position, camera.focal_point)
        towards /= np.linalg.norm(towards)
        up = np.asarray(camera.up, dtype=np.float64)
        up = up - (up @ towards) * towards
        width, height = self.plotter.window_size
        caption = scene.labels.keep_clear() if scene.labels.keep_clear is not None else []
        top = max((height - box.y0 for box in caption), default=0.0)
        position, scale = fit_below(
            points,
            towards,
            up / np.linalg.norm(up),
            camera.view_angle,
            (width, height),
            top,
            camera.parallel_projection,
            # A picture's edges hold nothing else: a narrow margin leaves the model larger.
            margin=1.04,
        )
        self.plotter.camera_position = [tuple(v) for v in position]
        camera.parallel_scale = scale
        self.plotter.reset_camera_clipping_range()

    def close(self) -> None:
        """Free the render window."""
        self.plotter.close()

    def __enter__(self) -> OffscreenScene:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
