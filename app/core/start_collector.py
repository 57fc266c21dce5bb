"""Python's garbage collector during the app's start: the one place that switches it.

A start makes over 300,000 objects that live as long as the app, most of them VTK's
and Qt's wrappers. The collector's full walks of them while the modules load and the
window is built cost the start 0.1–0.3 s and freed under a megabyte: the app's start
to its first frame took a tenth less with the collector off (median of 8 rounds, 1.30 s
of CPU against 1.44 s; ``benchmarks/app_start.py`` measures the app both ways, taking
turns). So ``freerot`` starts with the collector off, and the window turns it on at
its first turn of events, having frozen what the start made out of later walks:
otherwise each full walk would be a 60 ms freeze of the window at a moment of its
choosing (while a model opens, or in a play).
"""

from __future__ import annotations

import contextlib
import gc
from collections.abc import Iterator


@contextlib.contextmanager
def paused_until_start() -> Iterator[None]:
    """Run the block with the collector off; it is on again when the block ends, however.

    The window turns it on sooner, with :func:`collect_after_start`, once it runs.
    """
    gc.disable()
    try:
        yield
    finally:
        gc.enable()


def collect_after_start() -> None:
    """Leave what the start made out of the collector's walks, and turn the collector on.

    Called at the window's first turn of events, as it starts to draw its first frame;
    the few thousand objects of garbage the start leaves are frozen with the rest.
    """
    gc.freeze()
    gc.enable()
