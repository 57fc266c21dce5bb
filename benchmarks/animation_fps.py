"""Animation speed of the window with the airplane: a full angle update against a static redraw.

A full update is what one animation frame costs: the state makes a new lesson,
the shown panels redraw their numbers, the scene sets user_matrix and renders.
A static redraw renders the same scene with nothing changed. The two take turns
in each round; the ratio is taken per round. Run on a screen or under
scripts/headless (Xvfb, Mesa's llvmpipe here).
"""

from __future__ import annotations

import statistics

from benchmarks import summary
from benchmarks.window_harness import close_window, open_window, per_frame_with_cpu, spread

#: Short rounds, many of them: each ratio is taken between two runs a second apart,
#: under the same load from the machine's other work. The panels redraw ten times a
#: second, so a round of 20 frames holds several of their redraws.
FRAMES = 20
ROUNDS = 21
SIZES = ((1280, 800), (1600, 1000))


def main() -> None:
    """Print the update and redraw times and their ratio at each window size."""
    print("Animation with the airplane: full angle update ÷ static redraw (goal ≤ 1.10)")
    for size in SIZES:
        window = open_window(size)
        plotter = window.plotter
        update, static, update_cpu, static_cpu = [], [], [], []
        for index in range(ROUNDS):
            runs = [
                (update, update_cpu, lambda f, w=window: w.state.set_angle((f * 2.4) % 360.0)),
                (static, static_cpu, lambda f, p=plotter: p.render()),
            ]
            for times, cpu, action in runs if index % 2 == 0 else reversed(runs):
                wall, main_thread = per_frame_with_cpu(action, FRAMES)
                times.append(wall)
                cpu.append(main_thread)
        ratios = [u / s for u, s in zip(update, static, strict=True)]
        extra = [u - s for u, s in zip(update_cpu, static_cpu, strict=True)]
        print(
            f"  window {size[0]}x{size[1]} (scene {plotter.width()}x{plotter.height()}, "
            f"OpenGL: {window.renderer})"
        )
        print(
            f"    full angle update {statistics.median(update) * 1e3:6.2f} ms, "
            f"static redraw {statistics.median(static) * 1e3:6.2f} ms, "
            f"ratio {spread(ratios)} (median [min–max] of {ROUNDS} rounds)"
        )
        print(
            f"    the main thread's CPU: update {statistics.median(update_cpu) * 1e3:6.2f} ms, "
            f"static {statistics.median(static_cpu) * 1e3:6.2f} ms, "
            f"extra {spread([e * 1e3 for e in extra])} ms"
        )
        summary.record(
            f"full angle update ÷ static redraw, airplane, {size[0]}×{size[1]}",
            "≤ 1.10",
            summary.ratio(ratios),
        )
        summary.record(
            f"the main thread's extra CPU in an update, airplane, {size[0]}×{size[1]}",
            "",
            f"{summary.ratio([e * 1e3 for e in extra])} ms",
        )
        close_window(window)


if __name__ == "__main__":
    main()
