"""Off-screen images and animations of a Lesson, drawn by the window's own scene. No Qt.

``render_image`` draws one lesson on ``pv.Plotter(off_screen=True)``; where
there is no display it uses VTK's OSMesa window, so it runs in a bare shell or
on CI. ``export_animation`` writes the frames of a series of lessons to a GIF
(imageio's pillow plugin) or an MP4 (imageio-ffmpeg, whose ffmpeg comes in the
wheel), into a temporary file that replaces the target only when complete.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

import freerot as fr
from app import timeline
from app.atomic import write_atomically
from app.lesson import Lesson

DEFAULT_SIZE = (1280, 800)
MAX_SIDE = 8192
IMAGE_SUFFIXES = (".png",)
ANIMATION_SUFFIXES = (".gif", ".mp4")

Image = NDArray[np.uint8]
#: Called after each frame with (frames done, frames in all); return False to cancel.
Progress = Callable[[int, int], bool]


class ExportError(ValueError):
    """An export that cannot be made, with the reason."""


class ExportCancelled(Exception):
    """The export was cancelled; no file was written under the target name."""


def use_offscreen_window() -> str:
    """Choose VTK's OpenGL window for off-screen work, and name it.

    With an X or Wayland display VTK's default window is used. Without one,
    OSMesa (Mesa's software renderer, Debian's libosmesa6) draws into memory,
    unless ``VTK_DEFAULT_OPENGL_WINDOW`` already says otherwise (such as
    ``vtkEGLRenderWindow`` on a GPU server).
    """
    chosen = os.environ.get("VTK_DEFAULT_OPENGL_WINDOW")
    if chosen:
        return chosen
    if os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"):
        return "default"
    os.environ["VTK_DEFAULT_OPENGL_WINDOW"] = "vtkOSOpenGLRenderWindow"
    return "vtkOSOpenGLRenderWindow"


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
    """

    def __init__(self, size: tuple[int, int] = DEFAULT_SIZE, presentation: bool = False) -> None:
        use_offscreen_window()
        import pyvista as pv

        from app.scene import Scene

        theme = pv.themes.Theme()
        theme.multi_samples = 0
        theme.anti_aliasing = None
        theme.font.family = "arial"
        self.plotter = pv.Plotter(off_screen=True, window_size=list(check_size(size)), theme=theme)
        self.scene = Scene(self.plotter)
        self.scene.captions = True
        self.scene.set_presentation(presentation)

    def draw(self, lesson: Lesson, mesh: object = None) -> Image:
        """Draw ``lesson`` and return the image, shape (height, width, 3)."""
        self.scene.show(lesson, mesh, render=False)  # type: ignore[arg-type]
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


def render_image(
    lesson: Lesson,
    path: str | os.PathLike[str] | None = None,
    size: tuple[int, int] = DEFAULT_SIZE,
    *,
    presentation: bool = False,
) -> Image:
    """Draw a lesson off-screen, and write it as a PNG if ``path`` is given.

    Parameters
    ----------
    lesson : Lesson
    path : path-like, optional
        A ``.png`` file; written atomically.
    size : (int, int)
    presentation : bool

    Returns
    -------
    image : ndarray, shape (height, width, 3), uint8
    """
    target = _check_target(path, IMAGE_SUFFIXES) if path is not None else None
    with OffscreenScene(size, presentation) as offscreen:
        image = offscreen.draw(lesson)
    if target is not None:
        import imageio.v3 as iio

        _write_atomically(target, lambda temporary: iio.imwrite(temporary, image))
    return image


def angle_frames(lesson: Lesson, start: float, end: float, frames: int) -> Iterator[Lesson]:
    """The lesson with its angle going from ``start`` to ``end`` degrees, both included."""
    if frames < 2:
        raise ExportError(f"frames: expected at least 2, got {frames}")
    for index in range(frames):
        yield lesson.replace(angle=start + (end - start) * index / (frames - 1), step=0)


def step_frames(
    lesson: Lesson,
    fps: float,
    step_seconds: float = timeline.STEP_SECONDS,
    pause_seconds: float = timeline.STEP_PAUSE_SECONDS,
    hold_seconds: float = 1.0,
) -> Iterator[Lesson]:
    """The play-through of the lesson's derivation, as the window's player runs it.

    It starts from the start pose, runs every step with its pauses, and holds
    the last frame (the whole rotation) for ``hold_seconds``.
    """
    segments = timeline.play_through(fr.STEP_COUNTS[lesson.method])
    total = timeline.duration(segments, step_seconds, pause_seconds) + hold_seconds
    for index in range(math.ceil(total * fps) + 1):
        step, fraction, _ = timeline.position_at(segments, index / fps, step_seconds, pause_seconds)
        yield lesson.replace(step=step, fraction=fraction)


def export_animation(
    lessons: Iterable[Lesson],
    path: str | os.PathLike[str],
    *,
    frames: int,
    fps: float = 20.0,
    size: tuple[int, int] = (960, 600),
    presentation: bool = False,
    progress: Progress | None = None,
) -> Path:
    """Write the lessons as the frames of a GIF or an MP4.

    Parameters
    ----------
    lessons : iterable of Lesson
        One per frame, such as :func:`angle_frames` or :func:`step_frames`.
    path : path-like
        ``.gif`` or ``.mp4``. The frames go to a temporary file beside it,
        which replaces it only once complete.
    frames : int
        How many lessons there are, for the progress.
    fps : float
    size : (int, int)
        An MP4 needs an even width and height.
    presentation : bool
    progress : callable, optional
        ``progress(done, total)`` after each frame; returning False cancels.

    Returns
    -------
    path : Path

    Raises
    ------
    ExportCancelled
        When ``progress`` returned False; nothing is left under ``path``.
    ExportError
        For a bad target or size.
    """
    target = _check_target(path, ANIMATION_SUFFIXES)
    width, height = check_size(size)
    if not 1.0 <= fps <= 60.0:
        raise ExportError(f"fps: expected 1 to 60 frames a second, got {fps:g}")
    video = target.suffix.lower() == ".mp4"
    if video and (width % 2 or height % 2):
        raise ExportError(f"size: an MP4 needs an even width and height, got {width}x{height}")
    import imageio.v2 as imageio

    def write(temporary: Path) -> None:
        if video:
            writer = imageio.get_writer(
                temporary,
                format="FFMPEG",
                fps=fps,
                codec="libx264",
                quality=8,
                macro_block_size=2,
                ffmpeg_log_level="error",
            )
        else:
            writer = imageio.get_writer(
                temporary,
                format="GIF",
                mode="I",
                duration=1000.0 / fps,
                loop=0,
            )
        with writer, OffscreenScene((width, height), presentation) as offscreen:
            for index, lesson in enumerate(lessons, start=1):
                writer.append_data(offscreen.draw(lesson))
                if progress is not None and progress(index, frames) is False:
                    raise ExportCancelled(f"{target.name}: cancelled after {index} frames")

    _write_atomically(target, write)
    return target


def _check_target(path: str | os.PathLike[str], suffixes: tuple[str, ...]) -> Path:
    target = Path(path)
    if target.suffix.lower() not in suffixes:
        raise ExportError(
            f"{target.name}: expected a file ending in {' or '.join(suffixes)}, "
            f"got {target.suffix or 'no suffix'}"
        )
    if not target.parent.is_dir():
        raise ExportError(f"{target.name}: the folder {target.parent} does not exist")
    return target


def _write_atomically(target: Path, write: Callable[[Path], None]) -> None:
    try:
        write_atomically(target, write)
    except OSError as error:
        raise ExportError(f"{target.name}: cannot be written ({error.strerror})") from None
