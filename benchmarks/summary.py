"""The speed tables of one run: each benchmark adds its rows, and ``run_all`` writes them.

A row is a measure, its goal and what was measured (a median and the spread
of the rounds). Each benchmark's rows make one table, so that the tables in
docs/benchmarks.md are the output of the last run of each benchmark:
:func:`write_page` puts a run's tables between their markers in that page and
leaves the tables of benchmarks this run did not measure as they were.
"""

from __future__ import annotations

import pathlib
import re
import statistics
import sys
from typing import NamedTuple


class Row(NamedTuple):
    """One measure of a benchmark."""

    benchmark: str
    measure: str
    goal: str
    measured: str


#: The rows of this run, in the order they were measured.
ROWS: list[Row] = []

#: The page whose tables ``make bench`` writes.
PAGE = pathlib.Path(__file__).resolve().parents[1] / "docs" / "benchmarks.md"

_HEADER = ["| measure | goal | measured, median [min–max] of the rounds |", "|---|---|---|"]
_SECTION = re.compile(
    r"<!-- make bench: (?P<name>[\w.]+) -->\n.*?<!-- /make bench -->", flags=re.DOTALL
)


def ratio(values: list[float], digits: int = 2) -> str:
    """``median [min–max]`` of a list of ratios (or of any values)."""
    median, low, high = statistics.median(values), min(values), max(values)
    return f"{median:.{digits}f} [{low:.{digits}f}–{high:.{digits}f}]"


def record(measure: str, goal: str, measured: str, benchmark: str | None = None) -> None:
    """Add a row to the run's table of the benchmark that calls this.

    Parameters
    ----------
    measure, goal, measured : str
        The row's three cells.
    benchmark : str, optional
        The benchmark's file name, such as ``"big_model.py"``; by default that
        of the module that calls this, whether imported or run alone.
    """
    if benchmark is None:
        caller = sys._getframe(1).f_globals
        benchmark = pathlib.Path(caller.get("__file__", "unknown.py")).name
    ROWS.append(Row(benchmark, measure, goal, measured))


def tables(rows: list[Row] | None = None) -> dict[str, str]:
    """Each benchmark's table in markdown, in the order the benchmarks were measured."""
    grouped: dict[str, list[str]] = {}
    for row in ROWS if rows is None else rows:
        lines = grouped.setdefault(row.benchmark, list(_HEADER))
        lines.append(f"| {row.measure} | {row.goal} | {row.measured} |")
    return {name: "\n".join(lines) for name, lines in grouped.items()}


def markdown() -> str:
    """Every table recorded so far, each under its benchmark's name."""
    return "\n\n".join(f"`benchmarks/{name}`:\n\n{table}" for name, table in tables().items())


def section(name: str, run: str, table: str) -> str:
    """A benchmark's part of the page: its markers, the run it comes from and its table."""
    return f"<!-- make bench: {name} -->\n{run}\n\n{table}\n<!-- /make bench -->"


def updated_page(page: str, run: str, rows: list[Row] | None = None) -> str:
    """``page`` with the tables of the benchmarks in ``rows`` replaced by this run's.

    A benchmark whose markers the page lacks gets a new heading and table at
    the end; the tables of benchmarks not in ``rows`` stay as they were.
    """
    fresh = tables(rows)
    placed: set[str] = set()

    def replace(match: re.Match[str]) -> str:
        name = match["name"]
        if name not in fresh:
            return match[0]
        placed.add(name)
        return section(name, run, fresh[name])

    page = _SECTION.sub(replace, page)
    for name in [name for name in fresh if name not in placed]:
        heading = f"## `benchmarks/{name}`"
        page = page.rstrip("\n") + f"\n\n{heading}\n\n{section(name, run, fresh[name])}\n"
    return page


def write_page(run: str, path: pathlib.Path = PAGE) -> None:
    """Write this run's tables into the page at ``path`` (docs/benchmarks.md by default)."""
    text = path.read_text(encoding="utf-8") if path.exists() else "# Benchmarks\n"
    path.write_text(updated_page(text, run), encoding="utf-8")
