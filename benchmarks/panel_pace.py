"""The panels' pace on the real clock: how often they redraw while the angle keeps changing.

The tests check the pacing with a clock they move by hand; this measures it as the
machine gives it. A panel of nothing is redrawn at most every READABLE_INTERVAL (0.1 s);
one whose redraw takes 50 ms takes at most BUSY_SHARE (a fifth) of the time; three
panels, one of them taking 15 ms, are redrawn in the same turns. Run on a screen or
under scripts/headless.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from PySide6.QtWidgets import QApplication, QVBoxLayout, QWidget

from app.core.lesson import Lesson
from app.qt.controls.updates import BUSY_SHARE, READABLE_INTERVAL, ShownUpdates
from app.qt.state import RotationState
from benchmarks import summary
from benchmarks.window_harness import application, settle

#: How long each run changes the angle, and how often, in seconds.
SECONDS = 2.0
STEP = 0.01


def _panels(count: int) -> tuple[QWidget, list[QWidget]]:
    window = QWidget()
    layout = QVBoxLayout(window)
    panels = [QWidget() for _ in range(count)]
    for panel in panels:
        panel.setMinimumSize(40, 40)
        layout.addWidget(panel)
    window.show()
    settle()
    return window, panels


def _play(state: RotationState, views: list[ShownUpdates]) -> tuple[float, list[list[bool]]]:
    """Change the angle every STEP for SECONDS; the time taken and who drew in each turn."""
    turns = []
    angle, start = 0.0, time.monotonic()
    while time.monotonic() - start < SECONDS:
        angle += 1.0
        before = [view.count for view in views]
        state.set_angle(angle)
        QApplication.processEvents()
        drawn = [view.count > count for view, count in zip(views, before, strict=True)]
        if any(drawn):
            turns.append(drawn)
        time.sleep(STEP)
    return time.monotonic() - start, turns


def _run(costs: list[float]) -> tuple[float, list[ShownUpdates], list[list[bool]]]:
    state = RotationState(Lesson())
    window, panels = _panels(len(costs))

    def redraw(cost: float) -> Callable[[Lesson], None]:
        return lambda lesson: time.sleep(cost)

    views = [ShownUpdates(p, state, redraw(c)) for p, c in zip(panels, costs, strict=True)]
    settle()
    elapsed, turns = _play(state, views)
    window.close()
    window.deleteLater()
    settle()
    return elapsed, views, turns


def main() -> None:
    """Print each run's redraws per second, the slow panel's share and the turns shared."""
    application()
    print("Panels' pace while the angle changes every 10 ms")
    elapsed, (view,), _ = _run([0.0])
    rate = view.count / elapsed
    print(f"  a quick panel: {rate:.1f} redraws a second (at most {1 / READABLE_INTERVAL:.0f})")
    summary.record("quick panel's redraws a second, during a play", "≤ 10", f"{rate:.1f}")
    elapsed, (view,), _ = _run([0.05])
    share = view.count * 0.05 / elapsed
    print(f"  a panel of 50 ms: {share:.0%} of the time (at most {BUSY_SHARE:.0%})")
    summary.record("a 50 ms panel's share of the time, during a play", "≤ 20 %", f"{share:.0%}")
    _, _, turns = _run([0.015, 0.0, 0.0])
    together = sum(all(drawn) for drawn in turns)
    print(f"  three panels, one of 15 ms: {together} of {len(turns)} turns drew all three")
    summary.record(
        "turns in which three panels (one of 15 ms) all redrew", "all", f"{together}/{len(turns)}"
    )


if __name__ == "__main__":
    main()
