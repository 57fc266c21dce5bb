"""GIF export against rendering its frames alone, and its memory against the number of frames.

Both draw the same turn of the airplane off-screen at 960x600, taking turns;
the export also maps each frame to the palette and writes it. Memory is the
resident set sampled after each frame: its growth from the 10th frame on.
"""

from __future__ import annotations

import statistics
import tempfile
import time
from pathlib import Path

from app.core.lesson import Lesson
from app.io import export, models
from app.scene.offscreen import OffscreenScene
from benchmarks import summary
from benchmarks.window_harness import spread

FRAMES = 40
ROUNDS = 5
SIZE = (960, 600)
LESSON = Lesson(point=(0.2, 0.0, 0.0), direction=(1.0, 1.0, 1.0), angle=0.0)


def rss_mib() -> float:
    """This process's resident set."""
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def render_only(frames: int) -> float:
    """Seconds to draw ``frames`` frames of the turn, keeping none."""
    mesh = models.builtin_model(LESSON.model)
    start = time.perf_counter()
    with OffscreenScene(SIZE) as offscreen:
        for index, lesson in enumerate(export.angle_frames(LESSON, 0.0, 360.0, frames)):
            offscreen.draw(lesson, mesh if index == 0 else None)
    return time.perf_counter() - start


def export_gif(folder: Path, frames: int) -> tuple[float, float]:
    """Seconds to export a GIF of ``frames`` frames, and the MiB the process grew after frame 10."""
    samples: list[float] = []

    def progress(done: int, total: int) -> bool:
        samples.append(rss_mib())
        return True

    start = time.perf_counter()
    export.export_animation(
        export.angle_frames(LESSON, 0.0, 360.0, frames),
        folder / "turn.gif",
        frames=frames,
        fps=20,
        size=SIZE,
        progress=progress,
    )
    return time.perf_counter() - start, max(samples[9:]) - samples[9]


def main() -> None:
    """Print the export ÷ render ratio and the memory growth."""
    print(f"GIF export of {FRAMES} frames at {SIZE[0]}x{SIZE[1]} (goal: ≤ 1.2× rendering them)")
    with tempfile.TemporaryDirectory() as folder:
        gif, plain = [], []
        for index in range(ROUNDS):
            order = ("gif", "render") if index % 2 == 0 else ("render", "gif")
            for what in order:
                if what == "gif":
                    gif.append(export_gif(Path(folder), FRAMES)[0])
                else:
                    plain.append(render_only(FRAMES))
        ratios = [a / b for a, b in zip(gif, plain, strict=True)]
        print(
            f"  export {statistics.median(gif):.2f} s, rendering alone "
            f"{statistics.median(plain):.2f} s, export ÷ render {spread(ratios)}"
        )
        summary.record(
            f"GIF export ÷ rendering its frames, {FRAMES} frames {SIZE[0]}×{SIZE[1]}",
            "≤ 1.2",
            summary.ratio(ratios),
        )
        growths = []
        for frames in (40, 160):
            _, growth = export_gif(Path(folder), frames)
            growths.append(f"{growth:+.1f} MiB")
            print(f"  memory growth from frame 10 to frame {frames}: {growth:+.1f} MiB")
        summary.record("GIF memory growth, frame 10 → 40 / → 160", "flat", " / ".join(growths))


if __name__ == "__main__":
    main()
