"""Big models in the window: opening without freezing it, playing, and the full-detail frame.

Opening: the app's whole open (the reading child, the checks, the scene, the
first frame) against ``pv.read`` of the same file in this process, taking turns,
with a QTimer probe every 5 ms whose longest gap is the longest stall of the
event loop. Playing: frames of a full angle update with the level of detail,
and the static full-detail frame against a bare QtInteractor holding the same
mesh at the same size. Run under scripts/headless (Xvfb, Mesa's llvmpipe here).
"""

from __future__ import annotations

import statistics
import tempfile
import time
from pathlib import Path

import numpy as np
import pyvista as pv
from PySide6.QtCore import QEventLoop, QTimer
from PySide6.QtWidgets import QApplication
from pyvistaqt import QtInteractor

from app.qt.animation import SPIN
from app.qt.window import MainWindow
from benchmarks import summary
from benchmarks.window_harness import (
    close_window,
    open_window,
    per_frame,
    settle,
    spread,
    wait_for_reader,
)

SIZE = (1280, 800)
ROUNDS = 3
FRAMES = 30


def sphere_stl(folder: Path, triangles: int) -> Path:
    """A binary STL of a UV sphere with about ``triangles`` triangles."""
    phi = triangles // 2000 + 2
    path = folder / f"sphere-{triangles // 1000}k.stl"
    pv.Sphere(radius=50.0, theta_resolution=1000, phi_resolution=phi).save(path)
    return path


def bracket_stl(folder: Path) -> Path:
    """A small L-bracket with two holes, as a part from a CAD program would be."""
    base = pv.Box(bounds=(0, 60, 0, 30, 0, 6), level=2).triangulate()
    wall = pv.Box(bounds=(0, 6, 0, 30, 6, 50), level=2).triangulate()
    holes = [
        pv.Cylinder(center=(x, 15, 3), direction=(0, 0, 1), radius=4, height=7) for x in (25, 45)
    ]
    mesh = base.merge([wall, *holes]).extract_surface(algorithm=None).triangulate()
    path = folder / "bracket.stl"
    mesh.save(path)
    return path


def open_in_window(window: MainWindow, path: Path) -> tuple[float, float, float, float]:
    """Open ``path``: seconds to its first frame, to its full one, the longest stall, the full frame.

    A big model's first frame draws its lighter copy, and the full one follows
    once the window has shown it; the full frame is the one stall that the
    window cannot split, so it is given apart from the longest other stall.
    """
    ticks: list[float] = []
    probe = QTimer()
    probe.setInterval(5)
    probe.timeout.connect(lambda: ticks.append(time.perf_counter()))
    full: list[float] = []
    settle_timer = window.detail._settle
    # Connected after the detail's own slot: the time at which the full frame is drawn.
    settle_timer.timeout.connect(lambda: full.append(time.perf_counter()))
    loop = QEventLoop()
    window.library.finished.connect(loop.quit)
    probe.start()
    start = time.perf_counter()
    ticks.append(start)
    window.library.open_model(str(path))
    if window.library.busy:
        loop.exec()
    shown = time.perf_counter()
    while window.scene.has_light_copy and (window.detail.settling or window.scene.moving):
        QApplication.processEvents(QEventLoop.ProcessEventsFlag.WaitForMoreEvents, 5)
    end = time.perf_counter()
    ticks.append(end)
    probe.stop()
    settle_timer.timeout.disconnect()
    settle_timer.timeout.connect(window.detail.settle)
    window.library.finished.disconnect(loop.quit)
    assert window.state.lesson.model == str(path), "the model was opened"
    gaps = np.diff(ticks)
    frame = 0.0
    if full:
        index = int(np.searchsorted(ticks, full[-1]))
        frame = float(gaps[index - 1])
        gaps = np.delete(gaps, index - 1)
    return shown - start, end - start, float(np.max(gaps)), frame


def bare_first_frame(mesh: pv.PolyData, size: tuple[int, int]) -> float:
    """Seconds a bare QtInteractor of ``size`` takes to put ``mesh`` on the screen the first time.

    Its buffers are uploaded and the frame drawn and composed, as in the window's
    first full frame; the interactor is shown and drawn empty before.
    """
    bare = QtInteractor(multi_samples=0, auto_update=False)
    bare.resize(*size)
    bare.show()
    settle()
    bare.render()
    settle()
    # add_mesh would otherwise draw at once, before the clock starts.
    bare.add_mesh(mesh, color="#3b78c2", render=False)
    start = time.perf_counter()
    bare.render()
    settle()
    seconds = time.perf_counter() - start
    bare.close()
    settle()
    return seconds


def _reset(window: MainWindow) -> None:
    window.state.set_model("airplane")
    window.state.set_angle(0.0)
    settle(5)


def opening(window: MainWindow, paths: dict[str, Path]) -> None:
    """Open each file in turns with ``pv.read``, and print the ratios and stalls."""
    for name, path in paths.items():
        opens, wholes, reads, stalls, frames, bare_frames = [], [], [], [], [], []
        for index in range(ROUNDS):
            order = ("app", "read") if index % 2 == 0 else ("read", "app")
            for what in order:
                if what == "read":
                    start = time.perf_counter()
                    pv.read(path)
                    reads.append(time.perf_counter() - start)
                else:
                    _reset(window)
                    # As when a user opens a file: the reader started after the last open
                    # waits, its Python and pyvista imported (the cold open is timed apart).
                    wait_for_reader(window)
                    seconds, whole, stall, frame = open_in_window(window, path)
                    opens.append(seconds)
                    wholes.append(whole)
                    stalls.append(stall)
                    frames.append(frame)
                    mesh = window.library.original(str(path))
                    assert mesh is not None
                    size = (window.plotter.width(), window.plotter.height())
                    bare_frames.append(bare_first_frame(mesh, size))
        ratios = [a / b for a, b in zip(opens, reads, strict=True)]
        full_ratios = [a / b for a, b in zip(wholes, reads, strict=True)]
        print(
            f"  open {name}: {statistics.median(opens):.3f} s to the first frame,"
            f" {statistics.median(wholes):.3f} s to the full one, pv.read"
            f" {statistics.median(reads):.3f} s, open ÷ read {spread(ratios)} (full:"
            f" {spread(full_ratios)}); longest stall {statistics.median(stalls) * 1e3:.0f} ms"
            f" [{min(stalls) * 1e3:.0f}–{max(stalls) * 1e3:.0f}] besides the full frame,"
            f" full frame {statistics.median(frames) * 1e3:.0f} ms"
            f" [{min(frames) * 1e3:.0f}–{max(frames) * 1e3:.0f}], a bare QtInteractor's"
            f" first frame of it {statistics.median(bare_frames) * 1e3:.0f} ms"
            f" [{min(bare_frames) * 1e3:.0f}–{max(bare_frames) * 1e3:.0f}]"
        )
        summary.record(
            f"open the {name} model to its first frame ÷ `pv.read` of it (to the full frame),"
            " a reader waiting",
            "≤ 2" if name == "1 M" else "",
            f"{spread(ratios)} ({spread(full_ratios)})",
        )
        summary.record(
            f"longest event-loop stall opening the {name} model, besides its full frame",
            "≤ 50 ms",
            f"{summary.ratio([s * 1e3 for s in stalls], 0)} ms",
        )
        summary.record(
            f"the {name} model's first full frame (one stall, drawn after the light one)",
            "≤ 50 ms",
            f"{summary.ratio([f * 1e3 for f in frames], 0)} ms",
        )
        summary.record(
            f"a bare `QtInteractor`'s first frame of the {name} model, at the scene's size",
            "",
            f"{summary.ratio([f * 1e3 for f in bare_frames], 0)} ms",
        )


def play_seconds(window: MainWindow, seconds: float = 3.0) -> float:
    """Seconds per frame while the window's animator spins the model for ``seconds``.

    A spin, since the turn from 0 to θ of a lesson at θ = 0 ends at its first frame.
    """
    window.animator.mode = SPIN
    window.animator.loop = True
    frames = []
    window.state.changed.connect(frames.append)
    loop = QEventLoop()
    QTimer.singleShot(round(seconds * 1000), loop.quit)
    start = time.perf_counter()
    window.animator.start()
    loop.exec()
    window.animator.stop()
    elapsed = time.perf_counter() - start
    window.state.changed.disconnect(frames.append)
    return elapsed / max(len(frames), 1)


def playing(window: MainWindow, path: Path) -> None:
    """The 1 M model: fps while playing with the level of detail; full frame ÷ a bare one."""
    _reset(window)
    open_in_window(window, path)
    mesh = window.library.original(str(path))
    assert mesh is not None
    bare = QtInteractor(multi_samples=0, auto_update=False)
    bare.add_mesh(mesh, color="#3b78c2")
    bare.resize(window.plotter.width(), window.plotter.height())
    bare.show()
    settle()
    bare.render()
    play, full, plain = [], [], []
    scene = window.scene

    def still(_: int) -> None:
        scene.set_moving(False)
        window.plotter.render()

    runs = [
        (play, None),
        (full, still),
        (plain, lambda f: bare.render()),
    ]
    for index in range(ROUNDS + 2):
        for times, action in runs if index % 2 == 0 else list(reversed(runs)):
            times.append(play_seconds(window) if action is None else per_frame(action, FRAMES))
            window.detail.settle()
    fps = [1.0 / t for t in play]
    ratios = [a / b for a, b in zip(full, plain, strict=True)]
    light = scene.actors["model_light"].GetMapper().GetInput().GetNumberOfCells()
    print(
        f"  play {mesh.n_cells:,} triangles (lighter copy {light:,}) in a "
        f"{window.plotter.width()}x{window.plotter.height()} scene: {spread(fps)} fps"
    )
    summary.record(
        f"playing the 1 M model (lighter copy {light:,} triangles)",
        "≥ 30 fps",
        f"{spread(fps)} fps",
    )
    summary.record(
        "full-detail frame of the 1 M model ÷ bare `QtInteractor`", "≤ 1.10", spread(ratios)
    )
    print(
        f"  full-detail frame {statistics.median(full) * 1e3:.1f} ms ÷ bare QtInteractor "
        f"{statistics.median(plain) * 1e3:.1f} ms: {spread(ratios)}"
    )
    bare.close()


def main() -> None:
    """Print the opening, playing and bracket measures."""
    print("Big models in the window (goals: stall ≤ 50 ms, open ≤ 2× pv.read, ≥ 30 fps,")
    print("full frame ≤ 1.10× bare, bracket ≤ 0.10 s), medians [min–max] of alternating rounds")
    with tempfile.TemporaryDirectory() as folder:
        paths = {
            "1 M": sphere_stl(Path(folder), 1_000_000),
            "2 M": sphere_stl(Path(folder), 2_000_000),
        }
        bracket = bracket_stl(Path(folder))
        window = open_window(SIZE)
        try:
            opening(window, paths)
            playing(window, paths["1 M"])
            times = []
            for _ in range(5):
                _reset(window)
                wait_for_reader(window)
                times.append(open_in_window(window, bracket)[0])
            print(f"  open the bracket STL: {spread(times)} s")
            summary.record(
                "open the bracket STL (a few hundred triangles), a reader waiting",
                "≤ 0.10 s",
                f"{spread(times)} s",
            )
        finally:
            close_window(window)


if __name__ == "__main__":
    main()
