"""The child process that parses a mesh file: ``python -m app.io.mesh_reader IN OUT``.

OUT holds ``.npy`` records one after another, in the order of
:data:`RESULT_ARRAYS` (:func:`write_result`). With ``--display-limit N`` it also
writes, for a mesh of more than N triangles, a lighter copy of about N triangles
(``display_points``, ``display_triangles``) for the scene to draw while it
moves, and a copy of that of about N / FAINT_SHARE (``faint_points``,
``faint_triangles``) for the ghosts, so that the window does not spend its own
time reducing a big mesh.

VTK's readers crash the whole process on some malformed files (truncated
binary PLY, a PLY header claiming 2³¹ vertices, broken binary legacy VTK), so
the app never parses a file itself: this process does, under the memory and
time limits its parent set, and writes the triangles as plain arrays. Before
VTK sees the file, its header is checked against its size and the caps, and
a glTF's URIs and buffers against its folder (:mod:`app.io.mesh_headers`).
A refusal is one line on stderr and exit status 4, any other Python error
exit status 3; a crash is the parent's to report.

The child runs in a session of its own, so that Ctrl-C in a terminal does not
reach it; it must then end when its parent ends, however the parent ends. Its
stdin is a pipe from the parent, read to its end by a thread
(:class:`ParentWatch`): the end comes when the parent closes it or dies, even
by SIGKILL, on every system. Then the child removes the folder the parent made
for the read and ends at once.
"""

from __future__ import annotations

import contextlib
import os
import queue
import shutil
import stat
import sys
import tempfile
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING

EXIT_UNREADABLE = 3
EXIT_USAGE = 2
EXIT_REFUSED = 4
#: The parent ended (closed or lost the pipe on stdin) before the read was done.
EXIT_ORPHANED = 5
MAX_POINTS = 20_000_000
MAX_TRIANGLES = 40_000_000
#: ``freerot _read-mesh IN OUT`` runs :func:`main` in a frozen bundle.
READER_SUBCOMMAND = "_read-mesh"
#: ``mesh_reader --wait`` imports what a read needs, then reads its arguments
#: from one line of stdin (a JSON list of strings), so the start is paid ahead.
WAIT_FLAG = "--wait"
#: ``mesh_reader --watch-parent IN OUT`` ends when its stdin, a pipe from the parent, ends.
WATCH_FLAG = "--watch-parent"
#: The folder the parent makes for a read: ``freerot-mesh-<parent's pid>-…``.
FOLDER_PREFIX = "freerot-mesh-"
#: The last line on stderr when the memory ran out (RLIMIT_AS, on Linux).
MEMORY_MESSAGE = "too large to read within the memory limit"


if TYPE_CHECKING:
    import numpy as np
    from numpy.typing import NDArray


#: What the child writes, in this order: the mesh, then its lighter copy and the ghosts'
#: copy of that when it makes them. Plain records rather than an .npz: a zip's CRC and
#: copies made writing and reading the 1 M model's 36 MB 55 ms of every open.
RESULT_ARRAYS = (
    "points",
    "triangles",
    "display_points",
    "display_triangles",
    "faint_points",
    "faint_triangles",
)


def write_result(target: str | Path, **arrays: NDArray[np.generic]) -> None:
    """Write ``arrays`` to ``target`` as ``.npy`` records in the order of :data:`RESULT_ARRAYS`.

    The names given are the first of :data:`RESULT_ARRAYS`: a reader tells the
    records apart by their place.
    """
    import numpy as np

    names = RESULT_ARRAYS[: len(arrays)]
    if set(arrays) != set(names):
        raise ValueError(f"arrays: expected the first of {RESULT_ARRAYS}, got {sorted(arrays)}")
    with open(target, "wb") as stream:
        for name in names:
            np.save(stream, arrays[name], allow_pickle=False)


#: The ghosts' copy while the scene moves has this share of the lighter copy's triangles.
FAINT_SHARE = 4
#: The finest clustering grid, cells a side: 2 000 000³ is below 2⁶³.
MAX_DIVISIONS = 2_000_000


def lighter(
    points: NDArray[np.float64], triangles: NDArray[np.integer], limit: int
) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """A copy of a triangle mesh with about ``limit`` triangles or fewer, by vertex clustering.

    The vertices are gathered into the cells of a regular grid over the mesh's
    bounding box and each cell's vertices become their mean; triangles whose
    corners fall into fewer than three cells vanish. It needs no connectivity and
    runs in a few array passes, a tenth of a second for a million triangles,
    where VTK's quadric decimation takes seconds. The grid is chosen from a
    first, coarse pass, since a surface's triangle count grows with the square
    of the grid's resolution.

    Parameters
    ----------
    points : ndarray, shape (N, 3)
    triangles : ndarray, shape (M, 3)
        Indices into ``points``.
    limit : int
        At least 1.

    Returns
    -------
    points : ndarray, shape (K, 3), float64
    triangles : ndarray, shape (L, 3), int64
        About 0.6 ``limit`` to ``limit``; more only if a grid of 4 cells a side leaves
        more. The mesh itself where every grid leaves none (a flat strip, a line of
        triangles): a copy that draws nothing is no copy.
    """
    import numpy as np

    if limit < 1:
        raise ValueError(f"limit: expected at least 1 triangle, got {limit}")
    whole = np.asarray(points, dtype=np.float64), np.asarray(triangles, dtype=np.int64)
    if len(triangles) <= limit:
        return whole
    light = _clustered_within(whole[0], triangles, limit)
    return light if len(light[1]) else whole


def _clustered_within(
    points: NDArray[np.float64], triangles: NDArray[np.integer], limit: int
) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """:func:`lighter`'s search for the grid, whose result may have no triangle."""
    import numpy as np

    # numpy works through an (N, 3) array three values at a time: every pass below goes
    # over the coordinates a row at a time instead, several times faster.
    rows = np.ascontiguousarray(points.T)
    low = rows.min(axis=1)
    span = float(np.max(rows.max(axis=1) - low)) or 1.0
    normals = _vertex_normals(rows, triangles)
    divisions = 64
    best: tuple[NDArray[np.float64], NDArray[np.int64]] | None = None
    for _ in range(5):
        result = _clustered(rows, triangles, normals, low, span, divisions)
        count = len(result[1])
        if count <= limit:
            if best is None or count > len(best[1]):
                best = result
            if count >= 0.6 * limit:
                break
        elif divisions == 4:
            return result
        estimate = max(4, int(divisions * 0.95 * (limit / max(count, 1)) ** 0.5))
        if estimate == divisions:
            estimate = divisions - 1 if count > limit else divisions + 1
        # A cell's number is below divisions³, which int64 holds up to 2 million a side.
        divisions = min(estimate, MAX_DIVISIONS)
    if best is None:
        while divisions > 4 and len(result[1]) > limit:
            divisions = max(4, int(divisions * 0.8))
            result = _clustered(rows, triangles, normals, low, span, divisions)
        return result
    return best


def _vertex_normals(
    rows: NDArray[np.float64], triangles: NDArray[np.integer]
) -> NDArray[np.float64]:
    """Each vertex's normal, shape (3, N) for N vertices given as ``rows``, shape (3, N).

    The sum of its triangles' normals, weighted by area. Only its direction
    against its neighbours' matters, so single precision does: the passes over
    a million triangles take half the time.
    """
    import numpy as np

    x, y, z = (row.astype(np.float32) for row in rows)
    i, j, k = (np.ascontiguousarray(triangles[:, corner]) for corner in range(3))
    xi, yi, zi = x[i], y[i], z[i]
    ax, ay, az = x[j] - xi, y[j] - yi, z[j] - zi
    bx, by, bz = x[k] - xi, y[k] - yi, z[k] - zi
    faces = (ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx)
    count = rows.shape[1]
    normals = np.zeros((3, count))
    for axis, face in enumerate(faces):
        for corner in (i, j, k):
            normals[axis] += np.bincount(corner, weights=face, minlength=count)
    return normals


def _compact(key: NDArray[np.int64], size: int) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """Numbers 0… for the distinct values of ``key`` (all below ``size``), and their counts."""
    import numpy as np

    if size <= 4 * len(key):
        counts = np.bincount(key, minlength=size)
        occupied = counts > 0
        return (np.cumsum(occupied) - 1)[key], counts[occupied]
    # A fine grid is mostly empty: sort the occupied cells instead.
    _, inverse, counts = np.unique(key, return_inverse=True, return_counts=True)
    return inverse.reshape(-1), counts


def _clustered(
    rows: NDArray[np.float64],
    triangles: NDArray[np.integer],
    normals: NDArray[np.float64],
    low: NDArray[np.float64],
    span: float,
    divisions: int,
) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """The mesh of vertices ``rows``, shape (3, N), clustered on a grid of ``divisions`` a side."""
    import numpy as np

    scale = (divisions - 1e-6) / span
    key = np.zeros(rows.shape[1], dtype=np.int64)
    for axis in range(3):
        cell = ((rows[axis] - low[axis]) * scale).astype(np.int64)
        np.clip(cell, 0, divisions - 1, out=cell)
        key *= divisions
        key += cell
    inverse, counts = _compact(key, divisions**3)
    # A wall thinner than a cell has both its sides in the cell: merged into one
    # point, their vertices would make a jagged surface between the two sides,
    # drawn as dark specks. The vertices facing against the cell's mean normal
    # are a cluster of their own, so each side stays a surface.
    facing = np.zeros(rows.shape[1])
    for axis in range(3):
        mean = np.bincount(inverse, weights=normals[axis], minlength=len(counts))
        facing += normals[axis] * mean[inverse]
    inverse, counts = _compact(2 * inverse + (facing < 0), 2 * len(counts))
    size = len(counts)
    merged = np.empty((size, 3))
    for axis in range(3):
        merged[:, axis] = np.bincount(inverse, weights=rows[axis], minlength=size) / counts
    corners = inverse[triangles]
    keep = (
        (corners[:, 0] != corners[:, 1])
        & (corners[:, 1] != corners[:, 2])
        & (corners[:, 0] != corners[:, 2])
    )
    corners = corners[keep].astype(np.int64, copy=False)
    # Triangles that fall onto the same three cells draw the same thing twice.
    ordered = np.sort(corners, axis=1)
    if size < 2_000_000:
        key = (ordered[:, 0] * size + ordered[:, 1]) * size + ordered[:, 2]
        _, first = np.unique(key, return_index=True)
    else:  # pragma: no cover - the key would overflow 64 bits
        _, first = np.unique(ordered, axis=0, return_index=True)
    return merged, corners[np.sort(first)]


def _arguments(arguments: list[str]) -> tuple[str, str, int | None]:
    if len(arguments) == 2:
        return arguments[0], arguments[1], None
    if len(arguments) == 4 and arguments[2] == "--display-limit" and arguments[3].isdigit():
        return arguments[0], arguments[1], int(arguments[3])
    raise ValueError(f"expected IN OUT [--display-limit N], got {' '.join(arguments)!r}")


#: What a read imports, so that a waiting reader has imported it before the request.
_READ_MODULES = (
    "numpy",
    "pyvista",
    "app.io.mesh_headers",
    "vtkmodules.vtkCommonMisc",
    "vtkmodules.vtkFiltersCore",
    "vtkmodules.vtkIOCore",
    "vtkmodules.vtkIOGeometry",
    "vtkmodules.vtkIOLegacy",
    "vtkmodules.vtkIOPLY",
    "vtkmodules.vtkIOXML",
    "vtkmodules.vtkIOCellGrid",
    "vtkmodules.vtkFiltersCellGrid",
)


@contextlib.contextmanager
def _vtk_errors() -> Iterator[list[str]]:
    """The errors VTK reports while the block runs, each on one line.

    pyvista hands VTK's errors to the root logger; a reader that gives up
    returns an empty mesh, and its error is the only account of why.
    """
    import logging

    noted: list[str] = []

    class Noted(logging.Handler):
        def emit(self, record: logging.LogRecord) -> None:
            noted.append(" ".join(record.getMessage().split()))

    handler = Noted(logging.ERROR)
    root = logging.getLogger()
    root.addHandler(handler)
    try:
        yield noted
    finally:
        root.removeHandler(handler)


class ParentWatch:
    """Read the parent's pipe, file descriptor ``pipe``, to its end in a thread, then end.

    The first line is the request of a waiting reader (:meth:`request`).
    VTK's readers let go of the GIL, so the thread runs during a long read. It
    reads the descriptor itself, not ``sys.stdin``: a daemon thread blocked
    holding the lock of a Python file aborts the interpreter's exit.
    """

    def __init__(self, pipe: int) -> None:
        self._pipe = pipe
        self._lines: queue.Queue[bytes] = queue.Queue()
        threading.Thread(target=self._watch, name="freerot-parent-watch", daemon=True).start()

    def request(self) -> bytes:
        """The first line from the parent; empty if the pipe ended first."""
        return self._lines.get()

    def _watch(self) -> None:
        received = b""
        try:
            while b"\n" not in received and (part := os.read(self._pipe, 1 << 12)):
                received += part
            self._lines.put(received.partition(b"\n")[0] if b"\n" in received else b"")
            while os.read(self._pipe, 1 << 12):
                pass
        except OSError:
            self._lines.put(b"")
        orphaned()


def orphaned() -> None:  # pragma: no cover - ends the process
    """End at once, the parent gone: first remove the folder it made for this read.

    The working folder is ``freerot-mesh-…/work-…`` (:func:`app.io.mesh_files.start_reader`);
    any other folder is left alone. The log on stderr is closed first, since
    Windows removes no open file, and the working folder left.
    """
    folder = Path.cwd().parent
    if folder.name.startswith(FOLDER_PREFIX):
        with contextlib.suppress(OSError):
            os.chdir(folder.parent)
        with contextlib.suppress(OSError):
            os.close(2)
        # The main thread may still write its result there: a second pass takes what it wrote.
        for _ in range(3):
            shutil.rmtree(folder, ignore_errors=True)
            if not folder.exists():
                break
    os._exit(EXIT_ORPHANED)


def wait_for_request(watch: ParentWatch) -> int:
    """Import what a read needs, then read the file named on the first line from the parent.

    An empty pipe (the parent ended or let this reader go) ends it quietly.
    """
    import importlib
    import json

    # pyvista imports VTK's readers and filters on first use: here, before the request.
    # What is missing, main() reports.
    for module in _READ_MODULES:
        with contextlib.suppress(ImportError):
            importlib.import_module(module)
    line = watch.request().decode("ascii", "replace")
    if not line.strip():
        return 0
    try:
        arguments = json.loads(line)
    except ValueError:
        arguments = None
    if not isinstance(arguments, list) or not all(isinstance(a, str) for a in arguments):
        print(f"expected a JSON list of arguments, got {line.strip()[:100]!r}", file=sys.stderr)
        return EXIT_USAGE
    status = read(arguments)
    sys.stderr.flush()
    # The result is written and closed: the parent waits for the exit, and tearing
    # down pyvista's and VTK's modules would add a tenth of a second to every open.
    os._exit(status)


def main(arguments: list[str]) -> int:
    """Read ``arguments[0]`` and write its triangles to ``arguments[1]``.

    ``--display-limit N`` after them adds a lighter copy of at most N triangles;
    ``--wait`` alone reads the arguments from stdin (:func:`wait_for_request`);
    ``--watch-parent`` first ends the child when its stdin ends (:class:`ParentWatch`).
    Both take stdin to be the parent's pipe.
    """
    if arguments == [WAIT_FLAG]:
        return wait_for_request(ParentWatch(0))
    if arguments[:1] == [WATCH_FLAG]:
        if _stdin_is_a_pipe():
            ParentWatch(0)
        arguments = arguments[1:]
    return read(arguments)


def _stdin_is_a_pipe() -> bool:
    """Whether stdin is a pipe to watch: a bundle without a console may have no stdin at all.

    Watching a closed or missing stdin would end every read at once.
    """
    try:
        return stat.S_ISFIFO(os.fstat(0).st_mode)
    except OSError:
        return False


def read(arguments: list[str]) -> int:
    """:func:`main` for ``IN OUT [--display-limit N]``, its exit status."""
    try:
        source, target, display_limit = _arguments(arguments)
    except ValueError as error:
        print(error, file=sys.stderr)
        return EXIT_USAGE
    try:
        from app.io.mesh_headers import MeshRefused, check_before_parsing, check_counts
        from app.io.staging import stage
    except ImportError as error:
        print(f"the reader is incomplete ({error})", file=sys.stderr)
        return EXIT_UNREADABLE
    try:
        import numpy as np
        import pyvista as pv

        # The name the user chose picks the reader, as it picked the checks: pyvista
        # would pick it by the suffix of the file a link leads to, which may have none.
        typed = Path(source)
        suffix = typed.suffix.lower()
        companions = check_before_parsing(typed, MAX_POINTS, MAX_TRIANGLES)
        real = typed.resolve(strict=True)
        # Beside the result, in the folder the parent made: removed with it, however it ends.
        staging = tempfile.TemporaryDirectory(prefix="freerot-name-", dir=Path(target).parent)
        with staging as folder, _vtk_errors() as errors:
            staged = stage(real, Path(folder), companions, suffix=suffix)
            data = pv.read(staged, force_ext=suffix)
        if isinstance(data, pv.MultiBlock):
            data = data.combine()
        check_counts(data.n_points, 0, MAX_POINTS, MAX_TRIANGLES)
        surface = data if isinstance(data, pv.PolyData) else data.extract_surface(algorithm=None)
        triangles = surface.triangulate()
        if errors and (triangles.n_points == 0 or triangles.n_cells == 0):
            # What the reader stumbled on, rather than "no points" for a file that has them.
            raise ValueError(f"VTK's reader: {errors[0]}")
        check_counts(triangles.n_points, triangles.n_cells, MAX_POINTS, MAX_TRIANGLES)
        faces = np.asarray(triangles.faces, dtype=np.int64)
        if faces.size and not triangles.is_all_triangles:
            raise ValueError("the surface could not be made into triangles")
        points = np.asarray(triangles.points, dtype=np.float64)
        # Contiguous: np.save writes a strided view in small pieces, and lighter() reads
        # its columns faster.
        indices = np.ascontiguousarray(faces.reshape(-1, 4)[:, 1:])
        display_points, display_triangles = points, indices
        if display_limit is not None:
            display_points, display_triangles = lighter(points, indices, max(1, display_limit))
        # lighter() gives the mesh itself when it is light enough or no grid keeps any of it.
        if display_limit is not None and len(display_triangles) < len(indices):
            faint_points, faint_triangles = lighter(
                display_points, display_triangles, max(1, display_limit // FAINT_SHARE)
            )
            faint: dict[str, object] = {}
            if len(faint_triangles) < len(display_triangles):
                faint = {"faint_points": faint_points, "faint_triangles": faint_triangles}
            write_result(
                target,
                points=points,
                triangles=indices,
                display_points=display_points,
                display_triangles=display_triangles,
                **faint,  # type: ignore[arg-type]
            )
        else:
            write_result(target, points=points, triangles=indices)
    except MeshRefused as error:
        print(" ".join(str(error).split())[:400], file=sys.stderr)
        return EXIT_REFUSED
    except MemoryError:
        print(MEMORY_MESSAGE, file=sys.stderr)
        return EXIT_UNREADABLE
    except Exception as error:  # VTK's readers raise many kinds
        reason = " ".join(str(error).split()) or type(error).__name__
        print(_as_typed(reason, Path(source))[:300], file=sys.stderr)
        return EXIT_UNREADABLE
    return 0


def _as_typed(reason: str, source: Path) -> str:
    """``reason`` naming ``source`` as the user typed it, not the file a link leads to."""
    with contextlib.suppress(OSError, RuntimeError):
        real = str(source.resolve())
        if real != str(source):
            reason = reason.replace(real, str(source))
    return reason


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
