"""Formula images kept on disk between runs, so that a start sets no formula set before. No Qt.

The first formula a process sets costs a tenth of a second or more (mathtext
builds its parser and loads its fonts), and the window shows one as soon as it
opens. The images are the same from one run to the next, so they are kept as
PNG files named by a hash of everything that shapes them: the LaTeX, the type
size, the ink, the resolution and matplotlib's version and font set.

The cache is only ever a shortcut. A file that is missing, unreadable, not a
whole PNG or not a regular file is set again and written anew; a folder that
cannot be written leaves the images in memory only.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
import time
from pathlib import Path

from app.core.safe_read import FileRefused, read_capped
from app.scene.formulas import render_formula

#: Part of every key: raise it when the way images are drawn changes.
FORMAT = 1
#: The folder is pruned to three quarters of this when a write finds it holds more.
MAX_FILES = 2000
#: A part older than this was left by a write that was killed.
STALE_SECONDS = 60.0
#: No formula image comes near this; a bigger file is not one this module wrote.
MAX_BYTES = 4 * 1024 * 1024
_PNG_START = b"\x89PNG\r\n\x1a\n"
_PNG_END = b"IEND\xaeB`\x82"


class FormulaCache:
    """Formula images kept in one folder, or in memory only.

    Parameters
    ----------
    folder : Path or None
        Where the images are kept; None keeps none on disk.

    Notes
    -----
    Each window has its own (on its application context): the folder is the
    same for every run, and a file is replaced in one step, so two caches on
    one folder, in two windows or two processes, only ever read whole images.
    """

    def __init__(self, folder: Path | None = None) -> None:
        self.folder = folder
        self._pruned = False

    def png(
        self, latex: str, points: float = 14.0, colour: str = "#000000", dpi: int = 96
    ) -> bytes:
        """The PNG of ``latex``, from the folder if it was set before, else set now and kept.

        The parameters and the errors are those of :func:`app.scene.formulas.render_formula`.
        """
        if self.folder is None:
            return render_formula(latex, points, colour, dpi)
        path = self.folder / f"{_key(latex, points, colour, dpi)}.png"
        kept = _read(path)
        if kept is not None:
            return kept
        png = render_formula(latex, points, colour, dpi)
        if _write(path, png) and not self._pruned:
            # Once a run: a folder of 2000 files is not scanned at every write.
            self._pruned = True
            prune(path.parent)
        return png


def _key(latex: str, points: float, colour: str, dpi: int) -> str:
    import matplotlib

    shape = [
        FORMAT,
        matplotlib.__version__,
        matplotlib.rcParams["mathtext.fontset"],
        latex,
        round(float(points), 4),
        colour,
        int(dpi),
    ]
    return hashlib.sha256(json.dumps(shape).encode("utf-8")).hexdigest()[:40]


def _read(path: Path) -> bytes | None:
    try:
        # Not a FIFO, a folder or a file too large for an image, even one swapped in.
        data = read_capped(path, MAX_BYTES)
    except FileRefused:
        return None
    # A whole PNG, as this module writes it: anything else is set again.
    if data.startswith(_PNG_START) and data.endswith(_PNG_END):
        return data
    return None


def _write(path: Path, png: bytes) -> bool:
    """Write ``png`` to ``path`` in one step; whether it was written."""
    # Not app.core.atomic.write_atomically, which a saved lesson needs: a cache can lose
    # an image to a crash, and need not sync each one to disk nor scan a folder of
    # 2000 files for stale parts at every write; prune() clears its parts once a run.
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        descriptor, name = tempfile.mkstemp(prefix=".", suffix=".part", dir=path.parent)
        try:
            with os.fdopen(descriptor, "wb") as handle:
                handle.write(png)
            # In one step: a reader in another window sees the old file or the whole new one.
            os.replace(name, path)
        finally:
            Path(name).unlink(missing_ok=True)
    except OSError:
        return False
    return True


def prune(folder: Path, limit: int = MAX_FILES, now: float | None = None) -> int:
    """Remove the least recently written images when ``folder`` holds more than ``limit``.

    Parts that a killed write left (``.*.part``, older than a minute) go too.

    Returns
    -------
    removed : int
        How many files were removed.
    """
    now = time.time() if now is None else now
    removed = 0
    try:
        entries = [entry for entry in os.scandir(folder) if entry.is_file(follow_symlinks=False)]
    except OSError:
        return 0
    for entry in entries:
        if entry.name.startswith(".") and entry.name.endswith(".part"):
            try:
                if now - entry.stat(follow_symlinks=False).st_mtime > STALE_SECONDS:
                    os.unlink(entry.path)
                    removed += 1
            except OSError:
                continue
    entries = [entry for entry in entries if entry.name.endswith(".png")]
    if len(entries) <= limit:
        return removed
    times: list[tuple[float, str]] = []
    for entry in entries:
        try:
            times.append((entry.stat(follow_symlinks=False).st_mtime, entry.path))
        except OSError:
            continue
    times.sort()
    for _, name in times[: len(times) - limit * 3 // 4]:
        try:
            os.unlink(name)
            removed += 1
        except OSError:
            continue
    return removed
