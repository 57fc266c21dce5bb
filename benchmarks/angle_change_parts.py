"""One angle change from the slider, split into its parts, against a static redraw.

With the airplane, as at a first launch, the angle slider is moved frame after
frame, and each frame's main-thread time is split by where it goes:

- the GL render: the render window's ``Render()`` of a static scene (nothing changed),
  without the labels' layout, which runs inside it, at the renderer's start;
- the labels' layout, in a static redraw and in a change (a new angle carries the
  labels laid out before; only a new camera, size or set of labels lays them out);
- VTK uploads: the extra ``Render()`` time when geometry and matrices changed;
- text rasterisation: the extra ``Render()`` time of the text actors when their text
  changed, found by running the same frames with the text actors taken out of the
  renderers (a full change and a static redraw, each with and without them);
- the panels: their redraws (every ``ShownUpdates`` of the window, the status bar's too);
- Qt: the rest of ``QApplication.processEvents()``, which lays out and paints the widgets;
- Python: the rest of the slider's ``setValue``: state, lesson and the scene's calls.

``Render()`` is timed by VTK's start and end events on the render window, wherever it
runs. Between candidates the event loop is served until the panels' paced redraws and
the labels' layout at rest (:data:`app.qt.scene_view.LABELS_AT_REST_MS` after the last
change) are done, so that neither falls into the next candidate's frames. Besides the
wall-clock ratio of a change to a static redraw, the ratio of their main-thread CPU is
given: on a shared machine the wall clock also counts the other users' work. The four candidates take turns in each round, in alternating order; each part is
taken per round, and its median and [min–max] over the rounds are printed. Run on a
screen or under scripts/headless (Xvfb, Mesa's llvmpipe here); ``--quick`` takes fewer
rounds and frames.
"""

from __future__ import annotations

import itertools
import sys
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

from PySide6.QtCore import QEventLoop, QTimer
from PySide6.QtWidgets import QApplication

from app.qt.controls.updates import ShownUpdates
from app.qt.scene_view import LABELS_AT_REST_MS
from app.qt.widgets.angle_control import TICKS_PER_DEGREE
from app.qt.window import MainWindow
from app.scene.labels import ScreenLabels
from benchmarks import summary
from benchmarks.window_harness import close_window, open_window

#: Frames per candidate in a round, and rounds; the panels redraw about ten times a
#: second, so a round of 20 frames holds several of their redraws.
FRAMES = 20
ROUNDS = 15
SIZES = ((1280, 800), (1600, 1000))
#: The text actors: those whose texture is rasterised from a string.
TEXT_CLASSES = ("vtkTextActor", "vtkCornerAnnotation", "vtkTextActor3D", "vtkBillboardTextActor3D")
#: Each frame moves the slider this far, so that every frame changes the angle.
STEP_DEGREES = 2.4


#: What a frame's time is added up into: all of it, the action (``setValue`` or
#: ``render``), the events after it, and Render() and the panels' redraws in each.
BUCKETS = (
    *("frame", "set", "events", "render set", "render events", "panels set", "panels events"),
    *("layout set", "layout events"),
)


@dataclass
class Frames:
    """Seconds per frame of one candidate's run, by bucket: wall time and main-thread CPU."""

    wall: dict[str, float] = field(default_factory=lambda: dict.fromkeys(BUCKETS, 0.0))
    cpu: dict[str, float] = field(default_factory=lambda: dict.fromkeys(BUCKETS, 0.0))

    def add(self, bucket: str, wall: float, cpu: float) -> None:
        """Add a stretch of ``wall`` seconds, ``cpu`` of them on the main thread."""
        self.wall[bucket] += wall
        self.cpu[bucket] += cpu

    def per_frame(self, frames: int) -> Frames:
        """These totals divided by ``frames``."""
        return Frames(
            {key: value / frames for key, value in self.wall.items()},
            {key: value / frames for key, value in self.cpu.items()},
        )


def _now() -> tuple[float, float]:
    return time.perf_counter(), time.thread_time()


class Probe:
    """Adds up the time inside ``Render()`` and inside the panels' redraws, by phase.

    The phase is ``"set"`` while the candidate's action runs and ``"events"`` while
    the events it posted are processed.
    """

    def __init__(self, window: MainWindow) -> None:
        self.frames = Frames()
        self.phase = "set"
        self._render_started = _now()
        render_window = window.plotter.render_window
        assert render_window is not None, "the window's plotter has no render window"
        render_window.AddObserver("StartEvent", self._on_render_start)
        render_window.AddObserver("EndEvent", self._on_render_end)
        for updates in window.findChildren(ShownUpdates):
            # Benchmark instrumentation: each panel's redraw, timed where it is called.
            updates._update = self._timed(updates._update, "panels")
        # The labels' layout, which the renderer's start event calls inside Render().
        labels = window.scene.labels
        labels.layout = self._timed(lambda _: ScreenLabels.layout(labels), "layout", labels)  # type: ignore[method-assign]

    def _on_render_start(self, *_: Any) -> None:
        self._render_started = _now()

    def _on_render_end(self, *_: Any) -> None:
        self._add(f"render {self.phase}", self._render_started)

    def _add(self, bucket: str, started: tuple[float, float]) -> None:
        wall, cpu = _now()
        self.frames.add(bucket, wall - started[0], cpu - started[1])

    def _timed(
        self, call: Callable[[Any], None], bucket: str, argument: object = None
    ) -> Callable[..., None]:
        def timed(*given: Any) -> None:
            started = _now()
            call(given[0] if given else argument)
            self._add(f"{bucket} {self.phase}", started)

        return timed

    def run(self, action: Callable[[], object], frames: int) -> Frames:
        """Time ``frames`` calls of ``action``, each followed by the events it posted."""
        self.frames = Frames()
        for _ in range(frames):
            self.phase = "set"
            started = _now()
            action()
            between = _now()
            self._add("set", started)
            self.phase = "events"
            QApplication.processEvents()
            self._add("events", between)
            self._add("frame", started)
        return self.frames.per_frame(frames)


def text_actors(window: MainWindow) -> list[tuple[Any, Any]]:
    """Each text actor of the window's renderers, with its renderer."""
    found = []
    for renderer in window.plotter.renderers:
        props = renderer.GetViewProps()
        props.InitTraversal()
        for _ in range(props.GetNumberOfItems()):
            prop = props.GetNextProp()
            if any(prop.IsA(name) for name in TEXT_CLASSES):
                found.append((renderer, prop))
    return found


def without_text(window: MainWindow, run: Callable[[], Frames]) -> Frames:
    """``run()`` with the text actors out of the renderers (the scene still updates them)."""
    actors = text_actors(window)
    for renderer, prop in actors:
        renderer.RemoveViewProp(prop)
    try:
        return run()
    finally:
        for renderer, prop in actors:
            renderer.AddViewProp(prop)


def wait_for_panels(milliseconds: int = LABELS_AT_REST_MS + 250) -> None:
    """Serve the event loop until the panels' paced redraws and the labels at rest are done."""
    loop = QEventLoop()
    QTimer.singleShot(milliseconds, loop.quit)
    loop.exec()


def slider_angles() -> Iterator[int]:
    """Slider positions, each a step from the last, round the whole turn."""
    for frame in itertools.count(1):
        degrees = (frame * STEP_DEGREES) % 360.0 - 180.0
        yield round(degrees * TICKS_PER_DEGREE)


def measure(window: MainWindow, frames: int, count: int) -> list[dict[str, Frames]]:
    """The four candidates' ``frames`` frames each, in ``count`` rounds."""
    probe = Probe(window)
    slider = window.angle_control.slider
    angles = slider_angles()

    def full() -> Frames:
        return probe.run(lambda: slider.setValue(next(angles)), frames)

    def static() -> Frames:
        return probe.run(window.plotter.render, frames)

    candidates: dict[str, Callable[[], Frames]] = {
        "full": full,
        "static": static,
        "full, no text": lambda: without_text(window, full),
        "static, no text": lambda: without_text(window, static),
    }
    rounds = []
    for index in range(count):
        names = list(candidates) if index % 2 == 0 else list(reversed(candidates))
        results = {}
        for name in names:
            results[name] = candidates[name]()
            wait_for_panels()
        rounds.append(results)
    return rounds


def parts(results: dict[str, Frames], clock: str) -> dict[str, float]:
    """One round's split of a full change, in seconds per frame, by ``clock`` ("wall" or "cpu")."""
    times = {name: getattr(frames, clock) for name, frames in results.items()}
    full, static = times["full"], times["static"]

    def render(of: dict[str, float]) -> float:
        return of["render set"] + of["render events"]

    def layout(of: dict[str, float]) -> float:
        return of["layout set"] + of["layout events"]

    text = (render(full) - render(times["full, no text"])) - (
        render(static) - render(times["static, no text"])
    )
    return {
        "GL render (static Render(), no layout)": render(static) - layout(static),
        "labels' layout in a static redraw": layout(static),
        "labels' layout in a change": layout(full),
        "VTK uploads (extra Render())": (
            render(full) - render(static) - text - (layout(full) - layout(static))
        ),
        "text rasterisation": text,
        "panels' redraws": full["panels set"] + full["panels events"],
        "Qt layout and paint": full["events"] - full["render events"] - full["panels events"],
        "Python (state → lesson → scene)": full["set"] - full["render set"] - full["panels set"],
        "full change": full["frame"],
        "static redraw": static["frame"],
        "main thread outside Render()": full["frame"] - render(full),
        "static redraw outside Render()": static["frame"] - render(static),
    }


def spread_ms(values: list[float]) -> str:
    """``median [min–max]`` in milliseconds."""
    return summary.ratio([value * 1e3 for value in values])


def report(
    size: tuple[int, int], window: MainWindow, rounds: list[dict[str, Frames]], frames: int
) -> None:
    """Print one window size's split and record its rows for the speed tables."""
    label = f"airplane, {size[0]}×{size[1]}"
    print(
        f"  window {size[0]}x{size[1]} (scene {window.plotter.width()}x"
        f"{window.plotter.height()}, OpenGL: {window.renderer}), ms per angle change, "
        f"median [min–max] of {len(rounds)} rounds of {frames} frames, "
        f"{len(text_actors(window))} text actors:"
    )
    print(f"    {'':<40} {'wall':<24} main thread's CPU")
    wall = [parts(results, "wall") for results in rounds]
    cpu = [parts(results, "cpu") for results in rounds]
    for name in wall[0]:
        walls = spread_ms([row[name] for row in wall])
        cpus = spread_ms([row[name] for row in cpu])
        print(f"    {name:<40} {walls:<24} {cpus}")
        summary.record(f"{name}, {label}", "", f"{walls} ms (CPU {cpus} ms)")
    ratios = [r["full"].wall["frame"] / r["static"].wall["frame"] for r in rounds]
    cpu_ratios = [r["full"].cpu["frame"] / r["static"].cpu["frame"] for r in rounds]
    print(
        f"    {'full change ÷ static redraw':<40} {summary.ratio(ratios):<24} "
        f"{summary.ratio(cpu_ratios)}"
    )
    summary.record(f"full change ÷ static redraw, {label}", "≤ 1.10", summary.ratio(ratios))
    summary.record(
        f"full change ÷ static redraw, main thread's CPU, {label}", "", summary.ratio(cpu_ratios)
    )
    outside = spread_ms([row["main thread outside Render()"] for row in cpu])
    summary.record(f"main thread's CPU outside Render() per change, {label}", "≤ 1.0 ms", outside)


def main() -> None:
    """Print the split of an angle change at each window size."""
    # run_all sets FRAMES and ROUNDS for its --quick; run alone, this reads its own.
    frames, count = (10, 5) if "--quick" in sys.argv[1:] else (FRAMES, ROUNDS)
    print("An angle change from the slider, split into its parts (airplane, first launch)")
    for size in SIZES:
        window = open_window(size)
        rounds = measure(window, frames, count)
        report(size, window, rounds, frames)
        close_window(window)


if __name__ == "__main__":
    main()
