"""Run every benchmark, print each one's report and the speed tables: ``make bench``.

The tables at the end (markdown, one per benchmark) are also written into
docs/benchmarks.md, each between its markers, with the run they come from;
``--no-page`` only prints them. ``--quick`` takes fewer rounds and frames of
the window's benchmarks, for a loaded machine; each table says which run made
it. The window's benchmarks need a display: run ``make bench`` on a screen
or under scripts/headless (Xvfb with Mesa's llvmpipe); without one they are
skipped, and their tables in the page stay as they were.
"""

import argparse
import os
import platform
import sys
import time

import freerot as fr
from benchmarks import (
    batch_matrices,
    render_start,
    rotate_points,
    single_matrix,
    startup,
    summary,
)

#: The window's benchmarks' rounds (and frames) in a ``--quick`` run.
QUICK = {
    "animation_fps": {"ROUNDS": 9, "FRAMES": 15},
    "angle_change_parts": {"ROUNDS": 5, "FRAMES": 10},
    "big_model": {"ROUNDS": 2, "FRAMES": 20},
    "app_start": {"ROUNDS": 3},
    "gif_export": {"ROUNDS": 3},
    "panel_pace": {"SECONDS": 1.0},
    "play_pace": {"ROUNDS": 1, "BIG_ROUNDS": 2, "BIG_SECONDS": 2.0},
}


def _load() -> str:
    try:
        return " ".join(f"{value:.1f}" for value in os.getloadavg())
    except (AttributeError, OSError):
        return "unknown"


def build_parser() -> argparse.ArgumentParser:
    """The options of ``python -m benchmarks.run_all``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer rounds of the window's ones")
    parser.add_argument(
        "--no-page", action="store_true", help="print the tables without writing docs/benchmarks.md"
    )
    return parser


def main() -> None:
    options = build_parser().parse_args()
    # The benchmarks read their own command line when run alone.
    del sys.argv[1:]
    started = time.monotonic()
    print(f"freerot {fr.__version__}, large batches on {fr.backend()}\n")
    for module in (single_matrix, batch_matrices, rotate_points, startup, render_start):
        module.main()
        print()
    windows = bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))
    if windows:
        from benchmarks import (
            angle_change_parts,
            animation_fps,
            app_start,
            big_model,
            gif_export,
            panel_pace,
            play_pace,
        )

        window_modules = (
            animation_fps,
            angle_change_parts,
            big_model,
            app_start,
            gif_export,
            panel_pace,
            play_pace,
        )
        for window_module in window_modules:
            if options.quick:
                for name, value in QUICK[window_module.__name__.rpartition(".")[2]].items():
                    setattr(window_module, name, value)
            window_module.main()
            print()
    else:
        print("No display: the window's benchmarks are skipped (run under scripts/headless).\n")
    minutes = (time.monotonic() - started) / 60
    run = (
        f"From `make bench{' QUICK=1' if options.quick else ''}` on {time.strftime('%Y-%m-%d')}: "
        f"{minutes:.0f} min, {os.cpu_count()} cores, {platform.system()}, "
        f"load average at the end {_load()}."
    )
    print(f"Speed tables. {run}\n")
    print(summary.markdown())
    if not options.no_page:
        summary.write_page(run)
        print(f"\nWritten into {summary.PAGE}")


if __name__ == "__main__":
    main()
