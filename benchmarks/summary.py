"""The speed table of one run: each benchmark adds its rows, and ``run_all`` prints them as markdown.

A row is a measure, its goal and what was measured (a median and the spread
of the rounds), so that the README's table is the output of one run, pasted.
"""

from __future__ import annotations

import statistics

#: The rows of this run, in the order they were measured.
ROWS: list[tuple[str, str, str]] = []


def ratio(values: list[float], digits: int = 2) -> str:
    """``median [min–max]`` of a list of ratios (or of any values)."""
    median, low, high = statistics.median(values), min(values), max(values)
    return f"{median:.{digits}f} [{low:.{digits}f}–{high:.{digits}f}]"


def record(measure: str, goal: str, measured: str) -> None:
    """Add a row to the run's table."""
    ROWS.append((measure, goal, measured))


def markdown() -> str:
    """The table of every row recorded so far."""
    lines = ["| measure | goal | measured, median [min–max] of the rounds |", "|---|---|---|"]
    lines += [f"| {measure} | {goal} | {measured} |" for measure, goal, measured in ROWS]
    return "\n".join(lines)
