"""Off-screen images and animations of a Lesson, drawn by the window's own scene. No Qt.

``render_image`` draws one lesson on ``pv.Plotter(off_screen=True)``; where
there is no display it uses VTK's OSMesa window, so it runs in a bare shell or
on CI. ``export_animation`` writes the frames of a series of lessons to a GIF
(:class:`GifWriter`, on Pillow) or an MP4 (imageio-ffmpeg, whose ffmpeg comes in
the wheel), into a temporary file that replaces the target only when complete.
Each frame goes to the file as soon as it is drawn, so memory does not grow
with the number of frames.
"""

from __future__ import annotations

import importlib.util
import math
import os
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any, BinaryIO

import numpy as np
import pyvista as pv

import freerot as fr
from app.core import timeline
from app.core.atomic import resolve_target, write_atomically
from app.core.lesson import Lesson
from app.core.mistakes import Turn
from app.core.palette import DEFAULT, Palette
from app.io import models
from app.scene.offscreen import DEFAULT_SIZE, Image, OffscreenScene, check_size
from app.scene.offscreen import ExportError as ExportError

#: ffmpeg comes in imageio-ffmpeg, 165 MB, so it is the optional ``video`` extra.
MP4_NEEDS_VIDEO = "an MP4 needs ffmpeg, from the video extra: pip install 'freerot[video]'"
if TYPE_CHECKING:
    from PIL import Image as PILImage

IMAGE_SUFFIXES = (".png",)
ANIMATION_SUFFIXES = (".gif", ".mp4")

#: Called after each frame with (frames done, frames in all); return False to cancel.
Progress = Callable[[int, int], bool]


class GifWriter:
    """A GIF written a frame at a time, every frame in one palette.

    The palette is made once, from the first frame (the scene's colours do not
    change as it turns); each frame is then mapped to it without dithering,
    which costs a fraction of a millisecond instead of a colour quantisation
    per frame, keeps the colours from flickering between frames, and needs
    nothing of the earlier frames: each is encoded and written at once.

    Parameters
    ----------
    path : path-like
    fps : float
    loop : int
        0 repeats for ever.
    """

    def __init__(self, path: str | os.PathLike[str], fps: float, loop: int = 0) -> None:
        self._file: BinaryIO = open(path, "wb")  # noqa: SIM115 - closed in close()
        self._delay_ms = round(1000.0 / fps)
        self._loop = loop
        self.palette: PILImage.Image | None = None
        self.size: tuple[int, int] = (0, 0)
        self.frames = 0

    def __enter__(self) -> GifWriter:
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()

    def append_data(self, image: Image) -> None:
        """Add one frame, of shape (height, width, 3), uint8, the size of the first."""
        from PIL import GifImagePlugin
        from PIL import Image as PILImage

        frame = PILImage.fromarray(np.ascontiguousarray(image[..., :3]), "RGB")
        if self.palette is None:
            self.palette = frame.quantize(colors=256, method=PILImage.Quantize.FASTOCTREE)
            self.size = frame.size
        elif frame.size != self.size:
            raise ExportError(
                f"frame: expected the size {self.size} of the first, got {frame.size}"
            )
        indexed = frame.quantize(palette=self.palette, dither=PILImage.Dither.NONE)
        if self.frames == 0:
            header, _ = GifImagePlugin.getheader(
                indexed, info={"loop": self._loop, "duration": self._delay_ms, "optimize": False}
            )
            self._file.write(b"".join(header))
        chunks = GifImagePlugin.getdata(indexed, duration=self._delay_ms, interlace=0)
        self._file.write(b"".join(chunks))
        self.frames += 1

    def close(self) -> None:
        """End the file; a GIF needs a trailer after the last frame."""
        if self._file.closed:
            return
        if self.frames:
            self._file.write(b";")
        self._file.close()


class ExportCancelled(Exception):
    """The export was cancelled; no file was written under the target name."""


def render_image(
    lesson: Lesson,
    path: str | os.PathLike[str] | None = None,
    size: tuple[int, int] = DEFAULT_SIZE,
    *,
    presentation: bool = False,
    mesh: pv.PolyData | None = None,
    colours: Palette = DEFAULT,
    second_turn: Turn | None = None,
) -> Image:
    """Draw a lesson off-screen, and write it as a PNG if ``path`` is given.

    Parameters
    ----------
    lesson : Lesson
    path : path-like, optional
        A ``.png`` file; written atomically.
    size : (int, int)
    presentation : bool
    mesh : pyvista.PolyData, optional
        The model's mesh, as the window holds it; read from ``lesson.model`` if not given.
    colours : Palette
        The scene's colours.
    second_turn : Turn, optional
        A second turn after the lesson's, as the window's Two turns panel has:
        the model as both leave it is drawn too, and for the lesson's
        ``"turn-order"`` mistake the pose of the two composed the wrong way round.

    Returns
    -------
    image : ndarray, shape (height, width, 3), uint8
    """
    target = _check_target(path, IMAGE_SUFFIXES) if path is not None else None
    with OffscreenScene(size, presentation, colours) as offscreen:
        image = offscreen.draw(
            lesson,
            mesh if mesh is not None else models.model_mesh(lesson.model),
            alone=True,
            second_turn=second_turn,
        )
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
    mesh: pv.PolyData | None = None,
    colours: Palette = DEFAULT,
    second_turn: Turn | None = None,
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
    mesh : pyvista.PolyData, optional
        The model's mesh; read from the first lesson's model if not given.
    colours : Palette
        The scene's colours.
    second_turn : Turn, optional
        A second turn after each frame's, as :func:`render_image` draws it: the
        model after both turns in each frame, and the ``"turn-order"`` ghost.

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
    video = target.suffix.lower() == ".mp4"
    width, height = _animation_size(target.name, size, fps, video)

    def write(temporary: Path) -> None:
        writer = _frame_writer(temporary, fps, video)
        with writer, OffscreenScene((width, height), presentation, colours) as offscreen:
            for index, lesson in enumerate(lessons, start=1):
                frame_mesh = None
                if index == 1:
                    frame_mesh = mesh if mesh is not None else models.model_mesh(lesson.model)
                writer.append_data(offscreen.draw(lesson, frame_mesh, second_turn=second_turn))
                if progress is not None and progress(index, frames) is False:
                    raise ExportCancelled(f"{target.name}: cancelled after {index} frames")

    _write_atomically(target, write)
    return target


def _animation_size(name: str, size: tuple[int, int], fps: float, video: bool) -> tuple[int, int]:
    """The frames' width and height, once the size and ``fps`` suit the file ``name``.

    Raises
    ------
    ExportError
        For a size or an fps out of range, an odd size for an MP4, or an MP4
        without imageio-ffmpeg.
    """
    width, height = check_size(size)
    if not 1.0 <= fps <= 60.0:
        raise ExportError(f"fps: expected 1 to 60 frames a second, got {fps:g}")
    if video and (width % 2 or height % 2):
        raise ExportError(f"size: an MP4 needs an even width and height, got {width}x{height}")
    if video and importlib.util.find_spec("imageio_ffmpeg") is None:
        raise ExportError(f"{name}: {MP4_NEEDS_VIDEO}")
    return width, height


def _frame_writer(temporary: Path, fps: float, video: bool) -> Any:
    """A writer of frames into ``temporary``: ffmpeg's H.264 for an MP4, else a GIF."""
    import imageio.v2 as imageio

    if video:
        return imageio.get_writer(
            temporary,
            format="FFMPEG",
            fps=fps,
            codec="libx264",
            quality=8,
            macro_block_size=2,
            ffmpeg_log_level="error",
        )
    return GifWriter(temporary, fps)


def _check_target(path: str | os.PathLike[str], suffixes: tuple[str, ...]) -> Path:
    target = Path(path)
    if target.suffix.lower() not in suffixes:
        raise ExportError(
            f"{target.name}: expected a file ending in {' or '.join(suffixes)}, "
            f"got {target.suffix or 'no suffix'}"
        )
    if not target.parent.is_dir():
        raise ExportError(f"{target.name}: the folder {target.parent} does not exist")
    try:
        resolve_target(target)  # a FIFO or a device is refused before any frame is drawn
    except OSError as error:
        raise ExportError(f"{target.name}: cannot be written ({error.strerror})") from None
    return target


def _write_atomically(target: Path, write: Callable[[Path], None]) -> None:
    try:
        write_atomically(target, write)
    except OSError as error:
        raise ExportError(f"{target.name}: cannot be written ({error.strerror})") from None
