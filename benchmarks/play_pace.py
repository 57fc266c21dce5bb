"""Play's pace in the window: a 10 s turn lasts 10 s, and a big model plays as fast as bare VTK.

Pace: the airplane's turn from 0 to 90° at 9°/s in a 1280×800 window, timed on
the wall from its first frame drawn to its last (and from Play pressed, which adds
the first frame's drawing), as it runs normally and with every render forced slow
(a sleep in the render window's start), the two taking turns. Play computes each
frame's angle from the elapsed time, so the slow renders drop frames and the turn
still takes 10 s; it ends at the first tick past 10 s, up to a frame late.

Big model: a million-triangle sphere spun by Play (which draws its lighter copy
while it moves) against a bare QtInteractor of the scene's size turning the same
mesh by ``user_matrix``, on a timer at Play's interval; frames drawn per second,
the two taking turns, and the ratio per round. Run under scripts/headless (Xvfb,
Mesa's llvmpipe here) or on a screen.
"""

from __future__ import annotations

import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import pyvista as pv
from PySide6.QtCore import QEventLoop, QTimer
from pyvistaqt import QtInteractor

import freerot as fr
from app.core.lesson import Lesson
from app.qt.animation import FRAME_INTERVAL_MS, SPIN, TURN
from app.qt.window import MainWindow
from benchmarks import summary
from benchmarks.big_model import open_in_window, sphere_stl
from benchmarks.window_harness import close_window, open_window, settle, spread

SIZE = (1280, 800)
#: The turn that Play should take ten seconds over.
ANGLE = 90.0
SECONDS = 10.0
#: How long each forced-slow render sleeps.
SLOW_RENDER = 0.05
ROUNDS = 3
#: How long each candidate turns the big model in a round.
BIG_SECONDS = 3.0
BIG_ROUNDS = 5


def count_renders(plotter: object, sleep: float = 0.0) -> tuple[list[int], Callable[[], None]]:
    """A one-item list counting the renders of ``plotter``'s window, and what stops it.

    With ``sleep``, each render first sleeps that many seconds: a slower renderer.
    """
    render_window = plotter.render_window  # type: ignore[attr-defined]
    count = [0]

    def started(*_: object) -> None:
        count[0] += 1
        if sleep:
            time.sleep(sleep)

    observer = render_window.AddObserver("StartEvent", started)
    return count, lambda: render_window.RemoveObserver(observer)


def timed_turn(window: MainWindow, slow: float) -> tuple[float, float, int]:
    """Play's turn from 0 to :data:`ANGLE`: wall seconds, and the frames it drew.

    The seconds are from the first frame drawn to the last, as a viewer sees the
    turn, and from Play pressed to the last frame drawn, which adds a frame's
    drawing: each frame of a play is drawn in its tick, the first in Play's.
    """
    animator = window.animator
    animator.mode, animator.speed = TURN, ANGLE / SECONDS
    loop = QEventLoop()
    animator.playing_changed.connect(loop.quit)
    frames, stop_counting = count_renders(window.plotter, slow)
    pressed = time.perf_counter()
    animator.start()
    first = time.perf_counter()
    if animator.playing:
        loop.exec()
    last = time.perf_counter()
    stop_counting()
    animator.playing_changed.disconnect(loop.quit)
    assert window.state.lesson.angle == ANGLE, "the turn ended at θ"
    settle(5)
    return last - first, last - pressed, frames[0]


def pace() -> None:
    """Time the 10 s turn, normally and with slow renders, and record both."""
    window = open_window(SIZE, Lesson(angle=ANGLE))
    runs: dict[float, list[tuple[float, float, int]]] = {0.0: [], SLOW_RENDER: []}
    try:
        for index in range(ROUNDS):
            for slow in runs if index % 2 == 0 else reversed(list(runs)):
                runs[slow].append(timed_turn(window, slow))
    finally:
        close_window(window)
    for slow, turns in runs.items():
        how = f"each render slowed by {slow * 1e3:.0f} ms" if slow else "as it renders"
        shown, pressed, frames = ([turn[k] for turn in turns] for k in range(3))
        fps = [f / d for f, d in zip(frames, shown, strict=True)]
        print(
            f"  a {SECONDS:.0f} s turn, {how}: {spread(shown)} s from the first frame to the"
            f" last, {spread(pressed)} s from Play pressed, {statistics.median(frames):.0f}"
            f" frames ({spread(fps)} fps)"
        )
        summary.record(
            f"Play of a {SECONDS:.0f} s turn, airplane, {SIZE[0]}×{SIZE[1]}, {how}: first frame"
            " to last (from Play pressed)",
            f"{SECONDS:.0f} s ± 2 %",
            f"{summary.ratio(shown, 2)} s ({summary.ratio(pressed, 2)} s),"
            f" {statistics.median(frames):.0f} frames",
        )


def bare_turning_fps(bare: QtInteractor, actor: pv.Actor, seconds: float) -> float:
    """Frames a second of ``bare`` turning ``actor`` by ``user_matrix`` on a timer at Play's rate."""
    axis = fr.Axis((0.0, 0.0, 0.0), (1.0, 1.0, 1.0))
    frames = [0]
    start = time.perf_counter()

    def frame() -> None:
        angle = 45.0 * (time.perf_counter() - start)
        actor.user_matrix = fr.transform_about_axis(axis, angle, degrees=True)
        bare.render()
        frames[0] += 1

    timer = QTimer()
    timer.setInterval(FRAME_INTERVAL_MS)
    timer.timeout.connect(frame)
    loop = QEventLoop()
    QTimer.singleShot(round(seconds * 1000), loop.quit)
    timer.start()
    loop.exec()
    timer.stop()
    return frames[0] / (time.perf_counter() - start)


def played_fps(window: MainWindow, seconds: float, full: bool = False) -> float:
    """Frames a second the window draws while Play spins its model for ``seconds``.

    With ``full``, the model is drawn whole while it moves, as bare VTK draws it,
    instead of its lighter copy: what the window costs beside the same triangles.
    """
    window.animator.mode, window.animator.loop, window.animator.speed = SPIN, True, 45.0
    if full:
        window.detail.moved = lambda: None  # type: ignore[method-assign]
    frames, stop_counting = count_renders(window.plotter)
    loop = QEventLoop()
    QTimer.singleShot(round(seconds * 1000), loop.quit)
    start = time.perf_counter()
    window.animator.start()
    loop.exec()
    window.animator.stop()
    elapsed = time.perf_counter() - start
    stop_counting()
    if full:
        del window.detail.moved
    window.detail.settle()
    settle(5)
    return frames[0] / elapsed


def big_model() -> None:
    """Play's frame rate with the 1 M model against a bare QtInteractor turning it."""
    with tempfile.TemporaryDirectory() as folder:
        path = sphere_stl(Path(folder), 1_000_000)
        window = open_window(SIZE)
        try:
            open_in_window(window, path)
            mesh = window.library.original(str(path))
            assert mesh is not None
            bare = QtInteractor(multi_samples=0, auto_update=False)
            actor = bare.add_mesh(mesh, color="#3b78c2")
            bare.resize(window.plotter.width(), window.plotter.height())
            bare.show()
            settle()
            bare.render()
            played, whole, plain = [], [], []
            for index in range(BIG_ROUNDS):
                runs: list[tuple[list[float], Callable[[], float]]] = [
                    (played, lambda: played_fps(window, BIG_SECONDS)),
                    (whole, lambda: played_fps(window, BIG_SECONDS, full=True)),
                    (plain, lambda: bare_turning_fps(bare, actor, BIG_SECONDS)),
                ]
                for rates, run in runs if index % 2 == 0 else reversed(runs):
                    rates.append(run())
            bare.close()
        finally:
            close_window(window)
    ratios = [a / b for a, b in zip(played, plain, strict=True)]
    whole_ratios = [a / b for a, b in zip(whole, plain, strict=True)]
    print(
        f"  {mesh.n_cells:,} triangles at {window.plotter.width()}x{window.plotter.height()}:"
        f" Play {spread(played)} fps (drawn whole {spread(whole)} fps), bare QtInteractor by"
        f" user_matrix {spread(plain)} fps; ratio {spread(ratios)} (whole {spread(whole_ratios)})"
    )
    summary.record(
        "Play's frame rate with the 1 M model ÷ a bare `QtInteractor` turning it by"
        f" `user_matrix`, {SIZE[0]}×{SIZE[1]}",
        "≥ 0.9",
        f"{summary.ratio(ratios)} ({spread(played)} fps ÷ {spread(plain)} fps)",
    )
    summary.record(
        "the same, Play drawing the whole model instead of its lighter copy",
        "",
        f"{summary.ratio(whole_ratios)} ({spread(whole)} fps)",
    )


def main() -> None:
    """Print Play's pace and its frame rate with a big model."""
    print(f"Play's pace: a {SECONDS:.0f} s turn (goal {SECONDS:.0f} s ± 2 %), median [min–max]")
    pace()
    print("Play with a big model against a bare QtInteractor (goal ≥ 0.9)")
    big_model()


if __name__ == "__main__":
    main()
