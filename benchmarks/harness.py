"""Time competing implementations side by side: they take turns in rounds,
so a busy moment on a shared machine slows them all alike, and report medians
and per-round ratios to a reference."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable


def time_call(function: Callable[[], object], target_seconds: float = 0.02) -> float:
    """Seconds per call of ``function``, from a loop of about ``target_seconds``."""
    function()
    count = 1
    while True:
        start = time.perf_counter()
        for _ in range(count):
            function()
        elapsed = time.perf_counter() - start
        if elapsed >= target_seconds:
            return elapsed / count
        count = max(2 * count, int(1.1 * count * target_seconds / max(elapsed, 1e-9)))


def rounds(
    candidates: dict[str, Callable[[], object]], count: int = 15, target_seconds: float = 0.02
) -> dict[str, list[float]]:
    """Per-call seconds of each candidate, ``count`` times, the candidates taking turns."""
    results: dict[str, list[float]] = {name: [] for name in candidates}
    for round_index in range(count):
        names = list(candidates)
        # Alternate the order so that no candidate always runs after the same one.
        if round_index % 2:
            names.reverse()
        for name in names:
            results[name].append(time_call(candidates[name], target_seconds))
    return results


def ratio_stats(
    results: dict[str, list[float]], slower: str, faster: str
) -> tuple[float, float, float]:
    """Median, min and max over the rounds of time(slower) / time(faster)."""
    ratios = [a / b for a, b in zip(results[slower], results[faster], strict=True)]
    return statistics.median(ratios), min(ratios), max(ratios)


def table(results: dict[str, list[float]], unit: str = "µs", scale: float = 1e6) -> str:
    """The median and spread of each candidate, one line each."""
    lines = [f"  {'candidate':<44} {'median':>10} {'min':>10} {'max':>10}  ({unit})"]
    for name, times in results.items():
        values = [t * scale for t in times]
        median, low, high = statistics.median(values), min(values), max(values)
        lines.append(f"  {name:<44} {median:>10.3f} {low:>10.3f} {high:>10.3f}")
    return "\n".join(lines)
