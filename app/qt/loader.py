"""Loading a model file without blocking the window: the safe child process, watched by a timer."""

from __future__ import annotations

import atexit
import contextlib
import functools
import subprocess
import tempfile
import time
import weakref
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path
from typing import NamedTuple

import pyvista as pv
from PySide6.QtCore import QObject, QTimer, Signal

import freerot as fr
from app.core.placement import Vertices, vertices_of
from app.core.safe_read import display_name
from app.io import mesh_files, models
from app.io.mesh_files import ModelLoadError

#: A poll is a waitpid and a look at the clock: fifty a second cost nothing, and a result
#: is picked up within 20 ms of the child's end.
POLL_MS = 20
CHECK_POLL_MS = 10
#: A result this small (a part of a few thousand triangles) is checked at once, on the
#: window's thread: in under a millisecond, where the worker thread costs a poll.
INLINE_CHECK_BYTES = 1 << 20
#: How long after an open (or the window's first frame) the next reader is started, at idle:
#: its start competes for the cores with the first frames of the model just opened.
WARM_DELAY_MS = 3000


def _stop_waiting_reader(child: subprocess.Popen[bytes]) -> None:
    # Killed before its stdin closes: seeing it close, the child would remove its folder.
    with contextlib.suppress(OSError):
        mesh_files.stop_reader(child)


class ReaderProcesses:
    """The readers a window keeps waiting, and the thread that checks what they read.

    The waiting readers are stopped by :meth:`close`, or at the interpreter's
    exit if the window never closed (they also end when their stdin closes,
    which is how they end if the app is killed). The checking thread is
    started at the first check.
    """

    def __init__(self) -> None:
        self._waiting: weakref.WeakSet[subprocess.Popen[bytes]] = weakref.WeakSet()
        self._checker: ThreadPoolExecutor | None = None
        self._stopped_at_exit = False

    def add(self, child: subprocess.Popen[bytes]) -> None:
        """Count ``child`` as waiting, to be stopped with the rest."""
        if not self._stopped_at_exit:
            atexit.register(self.stop_waiting)
            self._stopped_at_exit = True
        self._waiting.add(child)

    def discard(self, child: subprocess.Popen[bytes]) -> None:
        """``child`` waits no longer: it was handed a file, or stopped."""
        self._waiting.discard(child)

    def stop_waiting(self) -> None:
        """Stop every waiting reader."""
        for child in list(self._waiting):
            _stop_waiting_reader(child)

    @property
    def checker(self) -> ThreadPoolExecutor:
        """The one worker thread that checks the readers' results and removes their folders."""
        if self._checker is None:
            self._checker = ThreadPoolExecutor(
                max_workers=1, thread_name_prefix="freerot-mesh-check"
            )
        return self._checker

    def close(self) -> None:
        """Stop the waiting readers and let the checking thread end after its last task.

        A check asked for later (a read that was under way) starts a thread again.
        """
        self.stop_waiting()
        if self._stopped_at_exit:
            atexit.unregister(self.stop_waiting)
            self._stopped_at_exit = False
        checker, self._checker = self._checker, None
        if checker is not None:
            checker.shutdown(wait=False)


class CheckedMesh(NamedTuple):
    """A reading child's result once checked, and what the scene measures of it once."""

    mesh: pv.PolyData
    display: pv.PolyData | None
    faint: pv.PolyData | None
    vertices: Vertices | None


def _checked_result(target: Path, name: str, axis: fr.Axis | None = None) -> CheckedMesh:
    """The child's mesh, its lighter copy and the ghosts' copy, checked, in the worker thread.

    The mesh's :class:`~app.core.placement.Vertices` are made here too, with
    their vertex farthest from ``axis`` when one is given: for a million
    triangles they take 10 ms and the search 10 ms more that the window's
    thread need not spend.
    """
    mesh = mesh_files.mesh_from_result(target, name)
    vertices = vertices_of(mesh.points)
    if vertices is not None and axis is not None:
        vertices.farthest(axis.point, axis.direction)
    return CheckedMesh(
        mesh,
        mesh_files.display_from_result(target, name),
        mesh_files.display_from_result(target, name, "faint"),
        vertices,
    )


#: Starts the reading child: (source, target, log) to the running process.
StartReader = Callable[[Path, Path, Path, "int | None"], "subprocess.Popen[bytes]"]


class ModelLoader(QObject):
    """Reads one file at a time in :mod:`app.io.mesh_reader`, while the window stays responsive.

    Signals
    -------
    loaded(str, object)
        The path and the checked ``pyvista.PolyData``.
    failed(str, str)
        The path and the one-line reason.
    finished()
        After either, or after a cancel.

    Attributes
    ----------
    start_reader : callable
        ``start_reader(source, target, log, display_limit)`` starts the child; by
        default :func:`app.io.mesh_files.start_reader`.
    display_limit : int or None
        Passed to the child: above this many triangles it also makes the lighter
        copy the scene draws while moving, so the window need not.
    display : pyvista.PolyData or None
        That copy for the mesh of the last ``loaded``, set before it is emitted;
        None when the mesh is light enough or no limit was given.
    faint : pyvista.PolyData or None
        The ghosts' copy of ``display`` while the scene moves, or None.
    vertices : Vertices or None
        The vertices of that mesh, for placing the axis items; None for no vertex.
    axis_source : callable or None
        ``axis_source()`` is the axis about which the scene will place its items
        once the mesh is read: the worker finds the vertices' farthest from it.

    Notes
    -----
    After :meth:`warm_up` the loader keeps one reader started ahead of time,
    isolated and limited as every reader (:func:`app.io.mesh_files.start_waiting_reader`),
    so that an open does not wait for a new Python to import pyvista. Each
    waiting reader belongs to this loader alone, reads one file and ends; the
    next one is started :data:`WARM_DELAY_MS` after an open. With another
    ``start_reader`` every open starts its own child.
    """

    # The path goes as an object: a Qt string cannot hold a name that is not UTF-8 (its
    # undecodable bytes are lone surrogates in Python), and would drop those characters.
    loaded = Signal(object, object)
    failed = Signal(object, str)
    finished = Signal()

    def __init__(
        self, parent: QObject | None = None, processes: ReaderProcesses | None = None
    ) -> None:
        super().__init__(parent)
        # A loader on its own (in a test) keeps its own, and closes them when deleted.
        self._processes = processes if processes is not None else ReaderProcesses()
        self._child: subprocess.Popen[bytes] | None = None
        self._folder: tempfile.TemporaryDirectory[str] | None = None
        self._path = ""
        self._started = 0.0
        self.start_reader: StartReader = mesh_files.start_reader
        self.display_limit: int | None = models.LIGHT_TRIANGLES
        self.display: pv.PolyData | None = None
        self.faint: pv.PolyData | None = None
        self.vertices: Vertices | None = None
        self.axis_source: Callable[[], fr.Axis] | None = None
        self._checking: Future[CheckedMesh] | None = None
        self._timer = QTimer(self)
        self._timer.setInterval(POLL_MS)
        self._timer.timeout.connect(self._poll)
        self._warm: tuple[subprocess.Popen[bytes], tempfile.TemporaryDirectory[str]] | None = None
        self._keep_warm = False
        self._warm_timer = QTimer(self)
        self._warm_timer.setSingleShot(True)
        #: How long after an open (or :meth:`warm_up`) the next waiting reader starts.
        self.warm_delay_ms = WARM_DELAY_MS
        self._warm_timer.timeout.connect(self._start_waiting)
        # The waiting reader, also where the loader's deletion can find it.
        self._waiting_box: list[subprocess.Popen[bytes]] = []
        self.destroyed.connect(functools.partial(_stop_all, self._waiting_box))
        if processes is None:
            self.destroyed.connect(self._processes.close)
        # What a reader killed with an earlier run of the app left behind.
        mesh_files.remove_stale_folders()

    @property
    def busy(self) -> bool:
        """Whether a file is being read."""
        return self._child is not None

    @property
    def child_pid(self) -> int | None:
        """The reading child's process id, while there is one."""
        return None if self._child is None else self._child.pid

    @property
    def waiting_pid(self) -> int | None:
        """The process id of the reader waiting for the next file, if there is one."""
        return None if self._warm is None else self._warm[0].pid

    def warm_up(self, delay_ms: int | None = None) -> None:
        """Keep a reader waiting for the next file from now on, starting one after ``delay_ms``.

        By default after :attr:`warm_delay_ms`, as after each open.
        """
        self._keep_warm = True
        if self._warm is None and not self._warm_timer.isActive():
            self._warm_timer.start(self.warm_delay_ms if delay_ms is None else delay_ms)

    def stop_waiting(self) -> None:
        """Stop the waiting reader, and keep none from now on."""
        self._keep_warm = False
        self._warm_timer.stop()
        warm, self._warm = self._warm, None
        self._waiting_box.clear()
        if warm is not None:
            _discard(warm, self._processes)

    def _start_waiting(self) -> None:
        if not self._keep_warm or self._warm is not None:
            return
        if self.start_reader is not mesh_files.start_reader:
            return
        folder = mesh_files.reading_folder()
        try:
            child = mesh_files.start_waiting_reader(Path(folder.name) / "reader.log")
        except OSError:
            folder.cleanup()
            return  # the next open starts its own child, and says why if it cannot
        self._processes.add(child)
        self._warm = (child, folder)
        self._waiting_box[:] = [child]

    def _take_waiting(
        self, file: Path
    ) -> tuple[subprocess.Popen[bytes], tempfile.TemporaryDirectory[str]] | None:
        """Hand ``file`` to the waiting reader; None if there is none or it has ended."""
        warm, self._warm = self._warm, None
        self._waiting_box.clear()
        if warm is None or self.start_reader is not mesh_files.start_reader:
            if warm is not None:
                _discard(warm, self._processes)
            return None
        child, folder = warm
        target = Path(folder.name) / mesh_files.RESULT_FILE
        try:
            if child.poll() is not None:
                raise BrokenPipeError
            mesh_files.send_request(child, file, target, self.display_limit)
        except OSError:
            _discard(warm, self._processes)
            return None
        return warm

    def load(self, path: str) -> None:
        """Start reading ``path``; the result comes as ``loaded`` or ``failed``."""
        self.cancel()
        self._path = path
        self.display = self.faint = self.vertices = None
        try:
            file = mesh_files.check_file(path)
        except ModelLoadError as error:
            self.failed.emit(path, str(error))
            self.finished.emit()
            return
        self._started = time.monotonic()
        warm = self._take_waiting(file)
        if warm is not None:
            self._child, self._folder = warm
            self._target = Path(self._folder.name) / mesh_files.RESULT_FILE
            self._log = Path(self._folder.name) / "reader.log"
            # A warm reader answers a small file in a few tens of milliseconds.
            self._timer.start(CHECK_POLL_MS)
            return
        self._folder = mesh_files.reading_folder()
        self._target = Path(self._folder.name) / mesh_files.RESULT_FILE
        self._log = Path(self._folder.name) / "reader.log"
        self._child = self.start_reader(file, self._target, self._log, self.display_limit)
        self._timer.start()

    def cancel(self) -> None:
        """Stop reading; the child is killed and waited for, and nothing is emitted but finished."""
        if self._child is None:
            return
        self._stop_child()
        self._cleanup()
        self.finished.emit()

    def _stop_child(self) -> None:
        assert self._child is not None
        mesh_files.stop_reader(self._child)

    def _cleanup(self) -> None:
        self._timer.stop()
        self._timer.setInterval(POLL_MS)
        if self._child is not None:
            self._processes.discard(self._child)
            mesh_files.release_reader(self._child)
        self._child = None
        if self._keep_warm:
            self.warm_up()
        checking, self._checking = self._checking, None
        if self._folder is not None:
            folder, self._folder = self._folder, None
            if checking is not None and not checking.done():
                # Cancelled while the arrays were being checked: their folder goes after.
                checking.add_done_callback(lambda _: folder.cleanup())
            else:
                # A million triangles' arrays take a few milliseconds to remove: the
                # worker thread removes them, after any check it still has to finish.
                try:
                    self._processes.checker.submit(folder.cleanup)
                except RuntimeError:  # the interpreter is shutting down
                    folder.cleanup()

    def _poll(self) -> None:
        child = self._child
        if child is None:
            return
        name = display_name(self._path)
        if child.poll() is None:
            reason = mesh_files.watch_reader(child, self._started, name)
            if reason is not None:
                self._cleanup()
                self.failed.emit(self._path, reason)
                self.finished.emit()
            return
        if child.returncode == 0 and self._checking is None:
            axis = self.axis_source() if self.axis_source is not None else None
            if _size(self._target) <= INLINE_CHECK_BYTES:
                self._checking = _checked_now(self._target, name, axis)
            else:
                # Reading and checking a million triangles' arrays takes a few hundred
                # milliseconds: a worker thread does it (numpy lets go of the GIL), and
                # the timer picks up the result.
                self._checking = self._processes.checker.submit(
                    _checked_result, self._target, name, axis
                )
                self._timer.setInterval(CHECK_POLL_MS)
                return
        if self._checking is not None and not self._checking.done():
            return
        stderr = self._log.read_bytes()
        try:
            if child.returncode != 0:
                raise ModelLoadError(mesh_files.failure_reason(name, child.returncode, stderr))
            assert self._checking is not None
            mesh, display, faint, vertices = self._checking.result()
        except ModelLoadError as error:
            self._cleanup()
            self.failed.emit(self._path, str(error))
        else:
            self._cleanup()
            self.display, self.faint, self.vertices = display, faint, vertices
            self.loaded.emit(self._path, mesh)
        self.finished.emit()


def _size(path: Path) -> int:
    try:
        return path.stat().st_size
    except OSError:
        return 0


def _checked_now(target: Path, name: str, axis: fr.Axis | None = None) -> Future[CheckedMesh]:
    """:func:`_checked_result` on this thread, as a finished future."""
    done: Future[CheckedMesh] = Future()
    try:
        done.set_result(_checked_result(target, name, axis))
    except ModelLoadError as error:
        done.set_exception(error)
    return done


def _discard(
    warm: tuple[subprocess.Popen[bytes], tempfile.TemporaryDirectory[str]],
    processes: ReaderProcesses,
) -> None:
    child, folder = warm
    processes.discard(child)
    _stop_waiting_reader(child)
    with contextlib.suppress(OSError):
        folder.cleanup()


def _stop_all(children: list[subprocess.Popen[bytes]]) -> None:
    """Stop the waiting readers in ``children``: a deleted loader's, which no one else holds."""
    for child in children:
        _stop_waiting_reader(child)
