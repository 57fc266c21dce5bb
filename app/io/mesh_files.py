"""Reading a user's mesh file safely: parsed in a child process, checked before VTK sees it. No Qt.

The child (:mod:`app.io.mesh_reader`) runs with a memory limit, a time limit and
a cap on the file's size; what it writes back is plain arrays, which are
checked here (point count, finite coordinates, triangle indices in range)
before a PolyData is built from them. Whatever the file holds, the caller
gets a mesh or a ModelLoadError with a one-line reason, and stays alive.

The same code runs on Windows, macOS and Linux. The child is isolated from the
user's folder and environment (``python -I``, a private empty working folder,
a few environment variables), because a student's folder may hold its own
``app/`` package or a ``numpy.py``. Its limits are the system's where the
system has them (``RLIMIT_AS`` on Linux, ``RLIMIT_CPU`` on every POSIX
system) and a watchdog in the parent elsewhere, and every system reports an
overrun with the same message.

Each read has a folder of its own, ``freerot-mesh-<pid>-…`` in the temporary
folder (:func:`reading_folder`), with the child's working folder, its log and
its result. The child ends when the parent does and removes that folder
(:class:`app.io.mesh_reader.ParentWatch`); a folder whose owner is gone all
the same (the child killed with it) is removed at the next start
(:func:`remove_stale_folders`).
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import BinaryIO

import numpy as np
import pyvista as pv

from app.core.formatting import number
from app.core.lesson import MODEL_COORDINATE_LIMIT
from app.core.safe_read import FileRefused, check_regular_file, display_name
from app.io import mesh_reader
from app.io.mesh_headers import format_name
from app.io.mesh_reader import EXIT_REFUSED, EXIT_UNREADABLE, MAX_POINTS, MAX_TRIANGLES

SUPPORTED_SUFFIXES = (".stl", ".obj", ".ply", ".vtk", ".vtp", ".gltf", ".glb")
MAX_FILE_BYTES = 1 << 30
MEMORY_LIMIT_BYTES = 2 << 30
TIME_LIMIT_SECONDS = 20.0
_SIMPLIFY = "simplify the model (in MeshLab or Blender, for example) and export it again"
WATCH_SECONDS = 0.05
MEMORY_MESSAGE = mesh_reader.MEMORY_MESSAGE
#: The child's result in its folder: plain records, not a zip (see mesh_reader.write_result).
RESULT_FILE = "mesh.arrays"
#: The signals that end a child at its time limit (Windows has neither).
_SLOW_SIGNALS = tuple(
    -getattr(signal, name) for name in ("SIGXCPU", "SIGKILL") if hasattr(signal, name)
)


class ModelLoadError(ValueError):
    """A model file that cannot be read, with the reason in one line."""


def check_file(path: str | os.PathLike[str]) -> Path:
    """Refuse what need not reach the reader: another format, not a regular file, empty, too big.

    A FIFO, a device or a folder is refused at once with its kind, a file or
    folder the user may not open says so, and a name too long for the system
    is one line: nothing here raises but ModelLoadError.
    """
    file = Path(path)
    name = display_name(file)
    if file.suffix.lower() not in SUPPORTED_SUFFIXES:
        raise ModelLoadError(
            f"{name}: unsupported format, expected one of {', '.join(SUPPORTED_SUFFIXES)}, "
            f"got {display_name(file.suffix) if file.suffix else 'no suffix'}; export it as STL, "
            "OBJ or PLY"
        )
    try:
        size = check_regular_file(file, MAX_FILE_BYTES)
    except FileRefused as error:
        raise ModelLoadError(f"{name}: {error}") from None
    if size == 0:
        raise ModelLoadError(f"{name}: the file is empty; export the model again")
    return file


#: The hidden ``freerot`` subcommand runs the reader in a frozen bundle, where
#: ``sys.executable`` is the app itself and knows no ``-I`` or ``-c``.
READER_SUBCOMMAND = mesh_reader.READER_SUBCOMMAND

#: What the child may inherit: where to find programs and libraries, the
#: temporary folder, the locale, and what Windows needs to start a process.
#: Nothing else, so no PYTHON* variable, no proxy and no token reaches it.
INHERITED_VARIABLES = (
    "PATH",
    "LD_LIBRARY_PATH",
    "DYLD_LIBRARY_PATH",
    "DYLD_FALLBACK_LIBRARY_PATH",
    "TMPDIR",
    "TEMP",
    "TMP",
    "LANG",
    "LC_ALL",
    "LC_CTYPE",
    "SYSTEMROOT",
    "SYSTEMDRIVE",
    "WINDIR",
    "COMSPEC",
    "PATHEXT",
    "VTK_DEFAULT_OPENGL_WINDOW",
)

#: Runs the reader with only the app's own folder added to an isolated path:
#: ``-I`` drops the current folder, the script's folder, the user's site and
#: every PYTHON* variable, and the app's folder is where this module came from.
_BOOTSTRAP = (
    "import sys; sys.path.insert(0, sys.argv.pop(1)); "
    "from app.io.mesh_reader import main; sys.exit(main(sys.argv[1:]))"
)


def _posix() -> bool:
    return sys.platform != "win32"


def _rlimit_as_applies() -> bool:
    """Whether the child's memory is capped by the system: Linux only.

    macOS refuses ``RLIMIT_AS`` (setrlimit raises) and Windows has no
    ``resource`` module, so there the parent's watchdog caps the memory.
    """
    if not sys.platform.startswith("linux"):
        return False
    try:
        import resource
    except ImportError:
        return False
    return hasattr(resource, "RLIMIT_AS")


def _child_limits() -> Callable[[], None] | None:
    """The function that sets the child's limits before exec, where the system has limits.

    Everything is looked up here, in the parent: between fork and exec the
    child may not import (another thread may hold the import lock).
    """
    if not _posix():
        return None
    try:
        import resource
    except ImportError:
        return None
    seconds = int(TIME_LIMIT_SECONDS) + 1
    limits = [(getattr(resource, "RLIMIT_CPU", None), seconds)]
    limits.append((getattr(resource, "RLIMIT_CORE", None), 0))
    if _rlimit_as_applies():
        limits.append((resource.RLIMIT_AS, MEMORY_LIMIT_BYTES))
    chosen = [(limit, value) for limit, value in limits if limit is not None]

    def limit_child() -> None:  # pragma: no cover - runs in the child before exec
        for limit, value in chosen:
            with contextlib.suppress(ValueError, OSError):
                resource.setrlimit(limit, (value, value))

    return limit_child


def reader_command(source: Path, target: Path, display_limit: int | None = None) -> list[str]:
    """The child's command line: isolated Python, or the bundle's hidden subcommand.

    With ``display_limit`` the child also writes a lighter copy of a larger mesh.
    """
    paths = [mesh_reader.WATCH_FLAG, str(source), str(target)]
    if getattr(sys, "frozen", False):
        command = [sys.executable, READER_SUBCOMMAND, *paths]
    else:
        root = str(Path(__file__).resolve().parents[2])
        command = [sys.executable, "-I", "-c", _BOOTSTRAP, root, *paths]
    if display_limit is not None:
        command += ["--display-limit", str(int(display_limit))]
    return command


def reader_environment() -> dict[str, str]:
    """The child's environment: the few inherited variables, one BLAS thread."""
    env = {name: os.environ[name] for name in INHERITED_VARIABLES if name in os.environ}
    env.update(OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    return env


def start_reader(
    source: Path, target: Path, log: Path, display_limit: int | None = None
) -> subprocess.Popen[bytes]:
    """Start the child that reads ``source`` into ``target``, with its limits.

    Its messages go to the file ``log``: a pipe could fill with VTK's warnings
    about a broken file and stall the child. Its working folder is a new empty
    one beside ``log``, so nothing the user keeps in the current folder can be
    imported or read by a relative name. Its stdin is a pipe kept open until it
    ends (:func:`wait_reader`, :func:`stop_reader`): it ends when that pipe does.
    """
    command = reader_command(Path(source).absolute(), Path(target).absolute(), display_limit)
    return _spawn(command, log, subprocess.PIPE)


def _spawn(command: list[str], log: Path, stdin: int) -> subprocess.Popen[bytes]:
    """Start a reader child: isolated, in a new empty folder beside ``log``, with its limits."""
    work = Path(tempfile.mkdtemp(prefix="work-", dir=log.parent))
    limits = _child_limits()
    with open(log, "wb") as messages:
        return subprocess.Popen(
            command,
            stdin=stdin,
            stdout=subprocess.DEVNULL,
            stderr=messages,
            cwd=work,
            env=reader_environment(),
            preexec_fn=limits,  # the limits must be set before exec
            start_new_session=_posix(),
        )


def waiting_reader_command() -> list[str]:
    """The command line of a reader that waits on its stdin for the file to read."""
    if getattr(sys, "frozen", False):
        return [sys.executable, READER_SUBCOMMAND, mesh_reader.WAIT_FLAG]
    root = str(Path(__file__).resolve().parents[2])
    return [sys.executable, "-I", "-c", _BOOTSTRAP, root, mesh_reader.WAIT_FLAG]


def start_waiting_reader(log: Path) -> subprocess.Popen[bytes]:
    """Start a reader ahead of time, isolated and limited as :func:`start_reader`'s child.

    It imports what a read needs and then waits on its stdin for one request
    (:func:`send_request`); it reads one file and ends. It ends too when its
    stdin closes, used or not, as when the app ends, however the app ends.
    """
    return _spawn(waiting_reader_command(), log, subprocess.PIPE)


def send_request(
    child: subprocess.Popen[bytes], source: Path, target: Path, display_limit: int | None = None
) -> None:
    """Ask a waiting reader to read ``source`` into ``target``.

    Its stdin stays open until it ends (:func:`release_reader`): the child ends when it closes.

    Raises
    ------
    OSError
        If the child has ended (BrokenPipeError): start another.
    """
    arguments = [str(Path(source).absolute()), str(Path(target).absolute())]
    if display_limit is not None:
        arguments += ["--display-limit", str(int(display_limit))]
    # ASCII JSON: a file name's bytes that are not UTF-8 travel as escapes and come back whole.
    request = json.dumps(arguments).encode("ascii") + b"\n"
    assert child.stdin is not None
    child.stdin.write(request)
    child.stdin.flush()


def _other_format(name: str) -> str:
    return "PLY or OBJ" if name.lower().endswith(".stl") else "STL"


def stop_reader(child: subprocess.Popen[bytes]) -> None:
    """Kill the child (its whole process group on POSIX), wait for it and close its pipe.

    The pipe is closed after: a child that saw it close would remove its folder,
    which is the parent's to remove once the child is stopped.
    """
    killpg = getattr(os, "killpg", None)
    if _posix() and killpg is not None:
        with contextlib.suppress(ProcessLookupError, PermissionError):
            killpg(child.pid, signal.SIGKILL)
    with contextlib.suppress(ProcessLookupError):
        child.kill()
    child.wait()
    release_reader(child)


def release_reader(child: subprocess.Popen[bytes]) -> None:
    """Close the pipe to a child that has ended, which it watched (see :func:`start_reader`)."""
    if child.stdin is not None:
        with contextlib.suppress(OSError):
            child.stdin.close()


#: The owner's process id in a reading folder's name, ``freerot-mesh-<pid>-…``.
_OWNER = re.compile(rf"{mesh_reader.FOLDER_PREFIX}(\d+)-")


def reading_folder() -> tempfile.TemporaryDirectory[str]:
    """A new folder for one read, in the temporary folder, named with this process's id."""
    return tempfile.TemporaryDirectory(prefix=f"{mesh_reader.FOLDER_PREFIX}{os.getpid()}-")


def remove_stale_folders(root: Path | None = None) -> list[Path]:
    """Remove the reading folders left by processes that have ended, as after a crash.

    Only folders named for a process that no longer runs, and on POSIX owned
    by this user, are removed: never another running freerot's, never a link.

    Parameters
    ----------
    root : Path, optional
        Where to look; the temporary folder by default.

    Returns
    -------
    removed : list of Path
    """
    import psutil

    removed = []
    folder_root = Path(tempfile.gettempdir()) if root is None else root
    for folder in folder_root.glob(f"{mesh_reader.FOLDER_PREFIX}*"):
        owner = _OWNER.match(folder.name)
        if owner is None or int(owner.group(1)) == os.getpid():
            continue
        try:
            status = folder.lstat()
        except OSError:
            continue
        if not stat.S_ISDIR(status.st_mode) or (
            hasattr(os, "getuid") and status.st_uid != os.getuid()
        ):
            continue
        if psutil.pid_exists(int(owner.group(1))):
            continue
        shutil.rmtree(folder, ignore_errors=True)
        removed.append(folder)
    return removed


def too_slow(name: str) -> str:
    """The reason given for a child stopped at the time limit, on every system."""
    return f"{name}: too slow to read, stopped after {TIME_LIMIT_SECONDS:g} s; {_SIMPLIFY}"


def too_large(name: str) -> str:
    """The reason given for a child stopped at the memory limit, on every system."""
    return f"{name}: too large to read within {MEMORY_LIMIT_BYTES >> 30} GiB; {_SIMPLIFY}"


def _memory_bytes(pid: int) -> int:
    """The child's resident memory, or 0 when it cannot be measured (it has just ended)."""
    import psutil

    try:
        return int(psutil.Process(pid).memory_info().rss)
    except (psutil.NoSuchProcess, psutil.AccessDenied, psutil.ZombieProcess):
        return 0


def watch_reader(child: subprocess.Popen[bytes], started: float, name: str) -> str | None:
    """Stop a running child past its time or memory limit, and say why.

    Parameters
    ----------
    child : subprocess.Popen
        The reader, still running.
    started : float
        When it started, by ``time.monotonic()``.
    name : str
        The file's name, for the message.

    Returns
    -------
    reason : str or None
        The one-line reason if the child was stopped, else None.
    """
    if time.monotonic() - started > TIME_LIMIT_SECONDS:
        stop_reader(child)
        return too_slow(name)
    if not _rlimit_as_applies() and _memory_bytes(child.pid) > MEMORY_LIMIT_BYTES:
        stop_reader(child)
        return too_large(name)
    return None


def wait_reader(child: subprocess.Popen[bytes], name: str, started: float) -> int:
    """Wait for the child, watching its limits; return its exit status.

    Raises
    ------
    ModelLoadError
        If the child was stopped at its time or memory limit.
    """
    delay = 0.005
    while child.poll() is None:
        reason = watch_reader(child, started, name)
        if reason is not None:
            raise ModelLoadError(reason)
        time.sleep(delay)
        delay = min(delay * 2, WATCH_SECONDS)
    release_reader(child)
    return child.returncode


def failure_reason(name: str, returncode: int, stderr: bytes) -> str:
    """The one-line reason for a child that did not succeed, saying what to do.

    Parameters
    ----------
    name : str
        The file's name as shown, with its suffix, which names the format.
    """
    kind = format_name(name)
    message = stderr.decode("utf-8", "replace").strip().splitlines()
    last = " ".join(message[-1].split())[:300] if message else ""
    if returncode == EXIT_REFUSED and last:
        return f"{name}: {last}"
    # VTK's C++ ends on a failed allocation with "what():  std::bad_alloc" after
    # "terminate called…", and the process aborts: the memory limit, not a crash.
    out_of_memory = "std::bad_alloc" in last or "std::bad_array_new_length" in last
    if last and (
        "MemoryError" in last or last == MEMORY_MESSAGE or "memory limit" in last or out_of_memory
    ):
        return too_large(name)
    if returncode == EXIT_UNREADABLE and last:
        return (
            f"{name}: unreadable as {kind} ({last}); check that it is {with_article(kind)} file, "
            f"or export it again as {_other_format(name)}"
        )
    if returncode in _SLOW_SIGNALS:
        return too_slow(name)
    if returncode < 0:
        try:
            signame = signal.Signals(-returncode).name
        except ValueError:
            signame = f"signal {-returncode}"
        return (
            f"{name}: the reader crashed on this {kind} file ({signame}); "
            f"try exporting it again as {_other_format(name)}"
        )
    return (
        f"{name}: unreadable as {kind} (the reader stopped with status {returncode}); "
        f"try exporting it again as {_other_format(name)}"
    )


def _record_headers(stream: BinaryIO, size: int) -> dict[str, tuple[int, tuple[int, ...], int]]:
    """Where each of the child's records starts, its shape, and where its data would end.

    Read from the headers alone, in a file of ``size`` bytes; the last record may
    end past the file's end. Raises ValueError for a record that is not a plain array.
    """
    headers: dict[str, tuple[int, tuple[int, ...], int]] = {}
    for key in mesh_reader.RESULT_ARRAYS:
        start = stream.tell()
        if start >= size:
            break
        version = np.lib.format.read_magic(stream)
        header = (
            np.lib.format.read_array_header_1_0
            if version == (1, 0)
            else np.lib.format.read_array_header_2_0
        )
        shape, _, dtype = header(stream)
        if dtype.hasobject:
            raise ValueError(f"record {key} holds Python objects")
        end = stream.tell() + int(np.prod(shape, dtype=np.int64)) * dtype.itemsize
        headers[key] = (start, tuple(int(n) for n in shape), end)
        if end > size:
            break
        stream.seek(end)
    return headers


def _result_arrays(result: Path, name: str, copy: str) -> tuple[np.ndarray, np.ndarray] | None:
    """The points and triangles of ``copy`` ("" for the mesh) the child wrote, or None.

    Every record's declared shape is checked against :data:`MAX_POINTS` and
    :data:`MAX_TRIANGLES` before anything is loaded, so the window's memory
    during a load is bounded by the mesh it may receive.
    """
    prefix = f"{copy}_" if copy else ""
    try:
        with open(result, "rb") as stream:
            size = os.fstat(stream.fileno()).st_size
            headers = _record_headers(stream, size)
            counts = {
                kind: max(
                    (h[1][0] for k, h in headers.items() if k.endswith(kind) and h[1]), default=0
                )
                for kind in ("points", "triangles")
            }
            if counts["points"] > MAX_POINTS or counts["triangles"] > MAX_TRIANGLES:
                raise ModelLoadError(
                    f"{name}: too large, expected at most {MAX_POINTS} points and "
                    f"{MAX_TRIANGLES} triangles, got {counts['points']} and "
                    f"{counts['triangles']}; {_SIMPLIFY}"
                )
            if any(end > size for _, _, end in headers.values()):
                raise ValueError("its arrays are cut short")
            arrays = []
            for kind in ("points", "triangles"):
                if f"{prefix}{kind}" not in headers:
                    if copy:
                        return None
                    raise ValueError(f"no {kind} record")
                stream.seek(headers[f"{prefix}{kind}"][0])
                arrays.append(np.load(stream, allow_pickle=False))
    except (OSError, ValueError, EOFError) as error:
        if isinstance(error, ModelLoadError):
            raise
        raise ModelLoadError(f"{name}: unreadable ({display_name(str(error))})") from None
    return arrays[0], arrays[1]


def mesh_from_result(result: Path, name: str) -> pv.PolyData:
    """Check the child's arrays and build the mesh from them.

    Raises
    ------
    ModelLoadError
        For too many points or triangles (declared, before any is loaded),
        coordinates that are not finite, triangle indices out of range or
        negative, or no triangles at all.
    """
    arrays = _result_arrays(result, name, "")
    assert arrays is not None
    return _checked_mesh(*arrays, name)


def display_from_result(result: Path, name: str, copy: str = "display") -> pv.PolyData | None:
    """A lighter copy the child wrote with ``--display-limit``, checked; None if it wrote none.

    ``copy`` is ``"display"`` for the model's copy while the scene moves, or
    ``"faint"`` for the ghosts' copy of that.

    Raises
    ------
    ModelLoadError
        As :func:`mesh_from_result`, for arrays that do not make a mesh.
    """
    arrays = _result_arrays(result, name, copy)
    if arrays is None:
        return None
    points, triangles = arrays
    if triangles.size == 0:
        return None  # a copy that draws nothing: the model is drawn whole while it moves
    return _checked_mesh(points, triangles, name)


#: The letters whose names begin with a vowel sound: an OBJ, an STL, but a PLY, a glTF.
_VOWEL_SOUNDS = frozenset("AEFHILMNORSX")


def with_article(kind: str) -> str:
    """``kind``, a format's name, after "a" or "an" as it is read aloud."""
    return f"{'an' if kind[:1] in _VOWEL_SOUNDS else 'a'} {kind}"


def _checked_mesh(points: np.ndarray, triangles: np.ndarray, name: str) -> pv.PolyData:
    kind = format_name(name)
    if points.ndim != 2 or points.shape[1] != 3 or points.dtype != np.float64:
        raise ModelLoadError(f"{name}: malformed, expected points of shape (N, 3)")
    if triangles.ndim != 2 or triangles.shape[1] != 3 or triangles.dtype.kind != "i":
        raise ModelLoadError(f"{name}: malformed, expected triangles of shape (M, 3)")
    if len(points) == 0:
        raise ModelLoadError(
            f"{name}: the file holds no points; check that it is {with_article(kind)} file "
            "with a surface"
        )
    if len(triangles) == 0:
        raise ModelLoadError(
            f"{name}: the file holds {len(points)} point{'' if len(points) == 1 else 's'} "
            "but no faces (a point cloud or "
            "lines); export the model as a surface of triangles"
        )
    if not np.isfinite(points).all():
        row = int(np.flatnonzero(~np.isfinite(points).all(axis=1))[0])
        raise ModelLoadError(
            f"{name}: malformed at point {row}: coordinates that are not finite; "
            "export the model again"
        )
    far = np.abs(points) > MODEL_COORDINATE_LIMIT
    if far.any():
        row = int(np.flatnonzero(far.any(axis=1))[0])
        raise ModelLoadError(
            f"{name}: point {row} has a coordinate of "
            f"{number(points[row][far[row]][0], significant=3)}; expected coordinates within "
            f"±{number(MODEL_COORDINATE_LIMIT, significant=1)}, which the scene can "
            "draw: move or scale the model in the program that made it"
        )
    bad = (triangles < 0) | (triangles >= len(points))
    if bad.any():
        row = int(np.flatnonzero(bad.any(axis=1))[0])
        raise ModelLoadError(
            f"{name}: malformed at triangle {row}: vertex {int(triangles[row][bad[row]][0])} "
            f"is not among the {len(points)} points; export the model again"
        )
    if _without_area(points, triangles):
        raise ModelLoadError(
            f"{name}: none of its {len(triangles)} faces has an area (their corners are at "
            "one point or on one line), so there is nothing to draw; export the model as "
            "a surface"
        )
    mesh: pv.PolyData = pv.PolyData.from_regular_faces(points, triangles)
    return mesh


#: A face whose doubled area is below this share of the model's size squared draws nothing.
FLAT_SHARE = 1e-12
#: So many faces are looked at first: in any real model one of them has an area.
_FIRST_FACES = 64
#: The rest are looked at so many at a time, so that 40 million faces take no 3 GiB of corners.
_FACES_AT_A_TIME = 1 << 16


def _without_area(points: np.ndarray, triangles: np.ndarray) -> bool:
    """Whether every triangle is flat: its corners at one point or on one line."""
    # The first faces decide for any real model; only a flat start costs a look at all.
    if _has_area(points[triangles[:_FIRST_FACES]]):
        return False
    least = FLAT_SHARE * float(np.max(points.max(axis=0) - points.min(axis=0))) ** 2
    for start in range(_FIRST_FACES, len(triangles), _FACES_AT_A_TIME):
        if _has_area(points[triangles[start : start + _FACES_AT_A_TIME]], least):
            return False
    return True


def _has_area(corners: np.ndarray, least: float | None = None) -> bool:
    """Whether a face of ``corners``, shape (M, 3, 3), has a doubled area above ``least``.

    By default ``least`` is :data:`FLAT_SHARE` of the corners' own size squared.
    """
    if least is None:
        every = corners.reshape(-1, 3)
        least = FLAT_SHARE * float(np.max(every.max(axis=0) - every.min(axis=0))) ** 2
    doubled = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    return bool(len(corners)) and float(np.abs(doubled).max()) > least


def read_mesh(path: str | os.PathLike[str]) -> pv.PolyData:
    """Read a mesh file through the child process, waiting for it.

    Raises
    ------
    ModelLoadError
        With a one-line reason: missing, unsupported format, empty, too large,
        unreadable, too slow, or malformed (with where, when known).
    """
    file = check_file(path)
    remove_stale_folders()
    with reading_folder() as folder:
        target = Path(folder) / RESULT_FILE
        log = Path(folder) / "reader.log"
        started = time.monotonic()
        child = start_reader(file, target, log)
        try:
            wait_reader(child, display_name(file), started)
        finally:
            if child.poll() is None:
                stop_reader(child)
        name = display_name(file)
        if child.returncode != 0:
            raise ModelLoadError(failure_reason(name, child.returncode, log.read_bytes()))
        return mesh_from_result(target, name)
