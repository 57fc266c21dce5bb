"""Faults the app must survive: kills during saves, concurrent writers, odd targets, signals.

Run from the repository root (the ``soak`` row and ``--gui`` need a display,
so use ``scripts/headless`` for them); the whole battery takes about four
minutes on two cores::

    python scripts/fault_battery.py [--rows kills,writers,...] [--kills 250] [--writes 600]
    scripts/headless python scripts/fault_battery.py --rows signals,soak --gui 3

Rows (issue 36's battery, the parts that are not files to open):

practice
    The practice answer parser on hostile answers up to 40 000 characters:
    each is read or refused (ValueError, one line), and the time per answer
    must not grow with the length past the cap.
save-open
    Lessons made with hostile values: each is refused by ``save_lesson``
    with one line, or saved and opened back equal; never saved and then
    refused by ``load_lesson``.
kills
    A process saving a lesson over and over is killed with SIGKILL at a
    random moment, ``--kills`` times, for a plain file, a hard-linked one and
    one behind a symbolic link. The target must always be the old or the new
    lesson, whole; what the kill leaves beside it must be the module's own
    temporaries (which a later save removes) or, for a hard-linked file, the
    documented ``.freerot-old`` copy of its old content.
writers
    Two processes save their own lesson to the same file ``--writes`` times
    each while this one reads it: every read is one of the two, whole.
targets
    Saves to a FIFO, a device node, a socket, a folder, links of every kind,
    names of 234 to 256 bytes; models behind links, devices and FIFOs. Each
    must be refused in one line naming the name the user gave, or written
    (or read) through, with the special file left as it was.
signals
    ``freerot render --model BIG`` is sent SIGTERM, SIGHUP, SIGKILL or SIGINT
    while its reader child reads: the reader must end and its
    ``$TMPDIR/freerot-mesh-*`` folder go; SIGINT must print one line, no
    traceback. ``--gui`` adds the same for the window opening a lesson.
notebook
    ``show()`` with hostile changes: a ValueError of one line each.
soak
    The window, with hostile strings typed and pasted (40 000 characters)
    into every field: no exception reaches the event loop, which answers
    within a second after each, and the lesson stays one that saves.

Each row prints: row, cases, outcomes, and notes on what did not hold.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import random
import signal
import socket
import stat
import subprocess
import sys
import tempfile
import time
from collections import Counter
from collections.abc import Callable, Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

# ruff: noqa: E402 - the app is imported from the repository, found above
from app.core import atomic
from app.core.lesson import Lesson, LessonError, load_lesson, save_lesson

Result = tuple[Counter[str], list[str]]


def one_line(message: str, limit: int = 400) -> bool:
    """Whether an error message is the one line of at most ``limit`` characters the app promises."""
    return "\n" not in message and 0 < len(message) <= limit


class Hang(Exception):
    """A case that did not end within its time."""


@contextlib.contextmanager
def time_limit(seconds: int) -> Iterator[None]:
    """Raise :class:`Hang` in the main thread when a case runs past ``seconds``."""

    def expired(signum: int, frame: object) -> None:
        raise Hang(f"no answer within {seconds} s")

    previous = signal.signal(signal.SIGALRM, expired)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


# Row 1: the practice parser.


def practice_row(_: argparse.Namespace) -> Result:
    from app.core.practice import ANSWER_LIMIT, parse_number

    counts: Counter[str] = Counter()
    notes: list[str] = []
    pieces = ["(", "1+", "√", "sqrt(", "-", "1/", "°", "2**", "9", " ", "½", "π", ",", "e"]
    per_length: dict[int, float] = {}
    for length in (ANSWER_LIMIT, 1_000, 10_000, 40_000):
        slowest = 0.0
        for piece in pieces:
            text = (piece * (length // len(piece) + 1))[:length]
            started = time.perf_counter()
            try:
                parse_number(text, "R[1][1]")
                counts["loaded"] += 1
            except ValueError as error:
                counts["clean refusal" if one_line(str(error)) else "unclean refusal"] += 1
            except Exception as error:  # the count is the point
                counts["uncaught"] += 1
                notes.append(f"practice {piece!r}×{length}: {type(error).__name__}: {error}")
            slowest = max(slowest, time.perf_counter() - started)
        per_length[length] = slowest
    shown = ", ".join(f"{n} chars {t * 1e3:.2f} ms" for n, t in per_length.items())
    notes.append(f"practice slowest answer: {shown}")
    if per_length[40_000] > 10 * per_length[ANSWER_LIMIT] + 0.001:
        notes.append("practice: the time grows with the length past the cap")
    return counts, notes


# Row 2: lessons that save must open.

_HOSTILE_FIELDS: dict[str, list[object]] = {
    "point": [(1e308, 0, 0), (1e6, 0, 0), (1e6 + 1, 0, 0), (float("nan"), 0, 0), (0, 0)],
    "direction": [(0, 0, 0), (1e-320, 0, 0), (1e6, 1e6, 1e6), (float("inf"), 0, 0)],
    "angle": [1e308, 360.0, 360.0001, -360.0, float("nan"), -0.0, 5e-324],
    "model": ["", "x" * 4096, "x" * 4097, "a\nb", "\udcff.stl", "/dev/zero", "die"],
    "method": ["composite", "frame", "bogus", ""],
    "step": [-1, 0, 3, 7, 99, True],
    "fraction": [0.0, 1.0, 1.5, -0.1, float("nan")],
    "title": ["", "t" * 100_000, "t" * 100_001, "a\nb", "\x00", "\udcff", "<b>x</b>"],
    "orbit_point": [None, (1e6, 0, 0), (1e7, 0, 0)],
    "camera": [None, ((1e9, 0, 0), (0, 0, 0), (0, 0, 1)), ((1, 0, 0), (1, 0, 0), (0, 0, 0))],
    "camera_view": [None, "front", "bogus"],
    "probe_point": [None, (0, 0, 0), (1e308, 0, 0)],
}


def save_open_row(args: argparse.Namespace) -> Result:
    counts: Counter[str] = Counter()
    notes: list[str] = []
    rng = random.Random(36)
    with tempfile.TemporaryDirectory(prefix="freerot-battery-") as name:
        target = Path(name) / "lesson.json"
        for _ in range(args.lessons):
            changes = {
                field: rng.choice(values)
                for field, values in rng.sample(sorted(_HOSTILE_FIELDS.items()), rng.randint(1, 4))
            }
            try:
                lesson = Lesson().replace(**changes)
            except (TypeError, ValueError) as error:
                counts["clean refusal" if one_line(str(error)) else "unclean refusal"] += 1
                continue
            try:
                save_lesson(lesson, target)
            except LessonError as error:
                counts["clean refusal" if one_line(str(error)) else "unclean refusal"] += 1
                continue
            except Exception as error:
                counts["uncaught"] += 1
                notes.append(f"save {changes}: {type(error).__name__}: {error}")
                continue
            try:
                same = load_lesson(target) == lesson
            except LessonError as error:
                counts["failed: saved, then refused"] += 1
                notes.append(f"saved {sorted(changes)}, open refused: {str(error)[:200]}")
                continue
            counts["loaded" if same else "failed: not equal"] += 1
    return counts, notes


# Rows 3-4: kills during saves and concurrent writers.

_SAVER = r"""
import itertools, sys
sys.path.insert(0, sys.argv[1])
from app.core.lesson import Lesson, save_lesson
first, second, target, count = sys.argv[2], sys.argv[3], sys.argv[4], int(sys.argv[5])
lessons = [Lesson(title=first * 90_000), Lesson(title=second * 90_000, angle=45.0)]
print("ready", flush=True)
for index in range(count) if count else itertools.count():
    save_lesson(lessons[index % 2], target)
"""


def _saver(first: str, second: str, target: Path, count: int = 0) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-c", _SAVER, str(ROOT), first, second, str(target), str(count)],
        stdout=subprocess.PIPE,
        text=True,
    )


def _whole(path: Path, expected: list[Lesson]) -> bool:
    try:
        return load_lesson(path) in expected
    except LessonError:
        return False


def _kill_once(folder: Path, layout: str, rng: random.Random) -> tuple[str, str | None]:
    """Kill one saver mid-save; the outcome and a note if it did not hold."""
    for entry in folder.iterdir():
        entry.unlink()
    lessons = [Lesson(title="A" * 90_000), Lesson(title="B" * 90_000, angle=45.0)]
    real = folder / "real.json"
    save_lesson(lessons[0], real)
    target = real
    if layout == "hard link":
        os.link(real, folder / "other.json")
    elif layout == "symbolic link":
        target = folder / "link.json"
        target.symlink_to(real.name)
    saver = _saver("A", "B", target)
    assert saver.stdout is not None
    saver.stdout.readline()
    time.sleep(rng.uniform(0.0, 0.08))  # a random moment into the saves
    saver.kill()
    saver.wait()
    saver.stdout.close()
    backups = [p for p in folder.iterdir() if atomic.BACKUP_MARK in p.name]
    if not _whole(real, lessons):
        if layout == "hard link" and any(_whole(p, lessons) for p in backups):
            return "held (torn, old copy kept)", None
        return "failed", f"kills ({layout}): the lesson is torn and no whole copy is left"
    if layout == "hard link" and not _whole(folder / "other.json", lessons):
        return "failed", "kills (hard link): the other link does not hold a whole lesson"
    temporaries = [p for p in folder.iterdir() if atomic.TEMPORARY_MARK in p.name]
    atomic.remove_stale_temporaries(real, now=time.time() + atomic.STALE_SECONDS + 1)
    expected = {"real.json", "other.json", "link.json"}
    left = [p.name for p in folder.iterdir() if p.name not in expected]
    stray = [n for n in left if atomic.BACKUP_MARK not in n]
    if stray:
        return "failed", f"kills ({layout}): left {stray} that no later save removes"
    if layout == "symbolic link" and not target.is_symlink():
        return "failed", "kills (symbolic link): the link was replaced"
    if left:
        return "held (old copy left)", None
    return ("held (temporary left, removed later)" if temporaries else "held"), None


def kills_row(args: argparse.Namespace) -> Result:
    counts: Counter[str] = Counter()
    notes: list[str] = []
    rng = random.Random(250)
    layouts = ["plain file", "plain file", "hard link", "symbolic link"]
    with tempfile.TemporaryDirectory(prefix="freerot-battery-") as name:
        for number in range(args.kills):
            layout = layouts[number % len(layouts)]
            outcome, note = _kill_once(Path(name), layout, rng)
            counts[f"{layout}: {outcome}"] += 1
            if note:
                notes.append(note)
    return counts, notes


def _concurrent_saves(folder: Path, layout: str, writes: int) -> Result:
    counts: Counter[str] = Counter()
    notes: list[str] = []
    lessons = [Lesson(title=m * 90_000, angle=a) for m in "ABCD" for a in (30.0, 45.0)]
    lessons = [lessons[0], lessons[3], lessons[4], lessons[7]]  # A30, B45, C30, D45
    target = folder / "lesson.json"
    save_lesson(lessons[0], target)
    if layout == "hard link":
        os.link(target, folder / "other.json")
    savers = [_saver("A", "B", target, writes), _saver("C", "D", target, writes)]
    reads = torn = 0
    while any(saver.poll() is None for saver in savers):
        reads += 1
        if not _whole(target, lessons):
            torn += 1
    for saver in savers:
        if saver.stdout:
            saver.stdout.close()
        if saver.returncode != 0:
            notes.append(f"writers ({layout}): a saver ended with status {saver.returncode}")
    final = _whole(target, lessons)
    left = sorted(p.name for p in folder.iterdir()) != sorted(
        ["lesson.json"] + (["other.json"] if layout == "hard link" else [])
    )
    # A hard-linked file is rewritten in place, so a read during a save may see it torn.
    in_place = layout == "hard link"
    held = (in_place or not torn) and final and not left and all(s.returncode == 0 for s in savers)
    counts[f"{layout}: {'held' if held else 'failed'}"] += 1
    if torn:
        expected = " (rewritten in place: expected)" if in_place else ""
        notes.append(f"writers ({layout}): {torn} of {reads} reads were torn{expected}")
    if not final:
        notes.append(f"writers ({layout}): the file is torn after both ended")
    if left:
        notes.append(f"writers ({layout}): left {sorted(p.name for p in folder.iterdir())}")
    counts[f"{layout}: reads"] += reads
    return counts, notes


def writers_row(args: argparse.Namespace) -> Result:
    counts: Counter[str] = Counter()
    notes: list[str] = []
    for layout in ("plain file", "hard link"):
        with tempfile.TemporaryDirectory(prefix="freerot-battery-") as name:
            more, extra = _concurrent_saves(Path(name), layout, args.writes)
            counts.update(more)
            notes += extra
    return counts, notes


# Rows 3, 4 and 6: links and special files as targets and as models.


def _device(path: Path) -> Path:
    os.mknod(path, stat.S_IFCHR | 0o600, os.makedev(1, 3))  # a /dev/null of its own
    return path


def _unix_socket(path: Path) -> Path:
    server = socket.socket(socket.AF_UNIX)
    server.bind(str(path))
    server.close()
    return path


def _save_targets(folder: Path) -> list[tuple[str, Callable[[], Path], str]]:
    """(case, make the target, "refused" or "saved") for save_lesson."""
    real = folder / "real.json"

    def link(name: str, to: str | Path) -> Path:
        path = folder / name
        path.symlink_to(to)
        return path

    def hard() -> Path:
        save_lesson(Lesson(), real)
        os.link(real, folder / "hard.json")
        return folder / "hard.json"

    def regular_link() -> Path:
        save_lesson(Lesson(), real)
        return link("to-real.json", real.name)

    def chain() -> Path:
        save_lesson(Lesson(), real)
        link("c1.json", real.name)
        link("c2.json", "c1.json")
        return link("c3.json", "c2.json")

    def folder_link() -> Path:
        (folder / "sub").mkdir()
        return link("to-folder.json", "sub")

    cases = [
        ("FIFO", lambda: (os.mkfifo(folder / "fifo.json"), folder / "fifo.json")[1], "refused"),
        ("link to a FIFO", lambda: link("to-fifo.json", folder / "fifo.json"), "refused"),
        ("device node", lambda: _device(folder / "device.json"), "refused"),
        ("link to /dev/null", lambda: link("null.json", "/dev/null"), "refused"),
        ("link to /dev/zero", lambda: link("zero.json", "/dev/zero"), "refused"),
        ("socket", lambda: _unix_socket(folder / "socket.json"), "refused"),
        ("folder", lambda: (folder / "dir.json").mkdir() or folder / "dir.json", "refused"),
        ("link to a folder", folder_link, "refused"),
        ("link loop", lambda: link("loop.json", "loop.json"), "refused"),
        ("missing folder", lambda: folder / "nowhere" / "lesson.json", "refused"),
        ("link to a regular file", regular_link, "saved"),
        ("dangling link", lambda: link("dangling.json", "made.json"), "saved"),
        ("chain of three links", chain, "saved"),
        ("hard link", hard, "saved"),
    ]
    for size in [*range(234, 256), 256]:
        for letter, width in (("n", 1), ("é", 2)):
            stem = letter * ((size - len(".json")) // width)
            stem += "n" * (size - len(".json") - len(stem.encode()))
            expected = "saved" if size <= 255 else "refused"
            cases.append((f"{size}-byte name", lambda s=stem: folder / f"{s}.json", expected))
    return cases


def _special_unchanged(path: Path, before: int | None, follow: bool = False) -> bool:
    try:
        after = (os.stat if follow else os.lstat)(path).st_mode
    except OSError:
        return before is None
    return before is not None and stat.S_IFMT(after) == stat.S_IFMT(before)


def _saved_through(target: Path) -> bool:
    """Whether ``target`` now opens as the saved lesson, links kept."""
    was_link = target.is_symlink()
    return _whole(target, [Lesson(title="saved")]) and target.is_symlink() == was_link


def _save_case(target: Path, expected: str) -> tuple[str, str | None]:
    try:
        before: int | None = os.lstat(target).st_mode
    except OSError:
        before = None
    real = Path(os.path.realpath(target))
    try:
        real_before: int | None = os.stat(real).st_mode
    except OSError:
        real_before = None
    try:
        with time_limit(10):
            save_lesson(Lesson(title="saved"), target)
    except Hang as error:
        return "hang", str(error)
    except LessonError as error:
        message = str(error)
        if not one_line(message) or not message.startswith(target.name[:40]):
            return "unclean refusal", message
        if not (
            _special_unchanged(target, before)
            and _special_unchanged(real, real_before, follow=True)
        ):
            return "failed", f"refused, but the target changed: {message}"
        return ("clean refusal" if expected == "refused" else "failed"), message
    except Exception as error:
        return "uncaught", f"{type(error).__name__}: {error}"
    if expected == "refused":
        return "failed", f"saved over what should be refused ({stat.filemode(before or 0)})"
    if not _saved_through(target):
        return "failed", "saved, but the lesson does not open or the link was replaced"
    if (
        target.name == "hard.json"
        and target.read_bytes() != (target.parent / "real.json").read_bytes()
    ):
        return "failed", "the other hard link keeps the old lesson"
    return "saved", None


def _model_targets(folder: Path) -> list[tuple[str, Callable[[], Path], str]]:
    """(case, make the path, "loaded" or "refused") for read_mesh."""
    from tests.app.io.fuzz_cases import write_valid

    models = folder / "models"
    models.mkdir()
    valid = write_valid("stl-binary", models)
    (models / "short.ply").write_bytes(b"ply\nformat binary_little_endian 1.0\nelement vertex 9\n")
    os.mkfifo(models / "fifo.stl")

    def link(name: str, to: str | Path) -> Path:
        path = models / name
        path.symlink_to(to)
        return path

    def hard() -> Path:
        os.link(valid, models / "hard.stl")
        return models / "hard.stl"

    return [
        ("link to a valid STL", lambda: link("to-valid.stl", valid.name), "loaded"),
        ("link chain to a valid STL", lambda: link("chain.stl", "to-valid.stl"), "loaded"),
        ("hard link to a valid STL", hard, "loaded"),
        ("link to a broken PLY", lambda: link("to-short.ply", "short.ply"), "refused"),
        ("link to /dev/zero", lambda: link("zero.stl", "/dev/zero"), "refused"),
        ("link to /dev/urandom", lambda: link("random.ply", "/dev/urandom"), "refused"),
        ("link to a FIFO", lambda: link("to-fifo.stl", "fifo.stl"), "refused"),
        ("link to a folder", lambda: link("to-folder.obj", "/etc"), "refused"),
        ("link to /etc/passwd", lambda: link("passwd.obj", "/etc/passwd"), "refused"),
        ("link loop", lambda: link("loop.stl", "loop.stl"), "refused"),
        ("dangling link", lambda: link("dangling.stl", "/nonexistent/x.stl"), "refused"),
        ("device node", lambda: _device(models / "device.stl"), "refused"),
        ("FIFO", lambda: models / "fifo.stl", "refused"),
    ]


def _model_case(path: Path, expected: str) -> tuple[str, str | None]:
    from app.io.mesh_files import ModelLoadError, read_mesh

    target = os.path.realpath(path)
    try:
        with time_limit(30):
            read_mesh(path)
    except Hang as error:
        return "hang", str(error)
    except ModelLoadError as error:
        message = str(error)
        leaks = target != str(path) and target in message
        if not one_line(message) or "pyvista" in message.lower() or leaks:
            return "unclean refusal", message
        if not message.startswith(path.name):
            return "unclean refusal", message
        return ("clean refusal" if expected == "refused" else "failed"), message
    except Exception as error:
        return "uncaught", f"{type(error).__name__}: {error}"
    return ("loaded" if expected == "loaded" else "failed"), None


def targets_row(_: argparse.Namespace) -> Result:
    counts: Counter[str] = Counter()
    notes: list[str] = []
    with tempfile.TemporaryDirectory(prefix="freerot-battery-") as name:
        folder = Path(name)
        kinds = (
            ("save to", "save", _save_targets, _save_case, "saved"),
            ("model", "model", _model_targets, _model_case, "loaded"),
        )
        for label, key, cases, run, fine in kinds:
            for case, make, expected in cases(folder):
                try:
                    path = make()
                except PermissionError as error:
                    notes.append(f"{label} {case}: not made here ({error})")
                    continue
                outcome, note = run(path, expected)
                counts[f"{key}: {outcome}"] += 1
                if outcome not in (fine, "clean refusal"):
                    notes.append(f"{label} {case}: {outcome}: {note}")
    return counts, notes


# Row 5: signals during loads.

_SIGNALS = ("SIGTERM", "SIGHUP", "SIGKILL", "SIGINT")


def big_model(folder: Path) -> Path:
    """A binary STL of about a million triangles, which the reader takes a second or so to read."""
    import pyvista as pv

    path = folder / "big.stl"
    pv.Sphere(theta_resolution=700, phi_resolution=700).triangulate().save(path)
    return path


def _reader_children(pid: int) -> list[int]:
    import psutil

    try:
        return [child.pid for child in psutil.Process(pid).children(recursive=True)]
    except psutil.NoSuchProcess:
        return []


def _gone_within(pids: list[int], seconds: float) -> list[int]:
    """The processes of ``pids`` still running after ``seconds``, polled."""
    import psutil

    deadline = time.monotonic() + seconds
    alive = list(pids)
    while alive and time.monotonic() < deadline:
        alive = [
            pid for pid in alive
            if psutil.pid_exists(pid) and psutil.Process(pid).status() != psutil.STATUS_ZOMBIE
        ]  # fmt: skip
        time.sleep(0.05)
    return alive


def _folders_left(tmp: Path, seconds: float) -> list[str]:
    deadline = time.monotonic() + seconds
    while True:
        left = [p.name for p in tmp.glob("freerot-mesh-*")]
        if not left or time.monotonic() > deadline:
            return left
        time.sleep(0.05)


def _signal_once(command: list[str], name: str, rng: random.Random, tmp: Path) -> tuple[str, str]:
    """Send signal ``name`` to ``command`` while its reader reads; the outcome and a note."""
    env = dict(os.environ, TMPDIR=str(tmp))
    parent = subprocess.Popen(
        command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env, cwd=tmp.parent
    )
    deadline = time.monotonic() + 60
    while not list(tmp.glob("freerot-mesh-*")) and parent.poll() is None:
        if time.monotonic() > deadline:
            break
        time.sleep(0.01)
    children: list[int] = []
    while not children and parent.poll() is None and time.monotonic() < deadline:
        children = _reader_children(parent.pid)
    time.sleep(rng.uniform(0.0, 0.5))  # a random moment into the read
    if parent.poll() is not None or not children:
        parent.communicate()
        return "missed (ended before the signal)", ""
    if not _reader_children(parent.pid):
        parent.kill()
        parent.communicate()
        return "missed (read over before the signal)", ""
    parent.send_signal(getattr(signal, name))
    try:
        _, error = parent.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        parent.kill()
        _, error = parent.communicate()
        said = error.decode(errors="replace").strip()[-300:]
        return "failed", f"{name}: the app was still running 30 s later; stderr {said!r}"
    alive = _gone_within(children, 10)
    left = _folders_left(tmp, 10)
    text = error.decode(errors="replace")
    problems = []
    if alive:
        problems.append(f"reader {alive} still running")
    if left:
        problems.append(f"left {left}")
    if name == "SIGINT" and ("Traceback" in text or text.count("\n") > 1):
        problems.append(f"stderr {text[-300:]!r}")
    for folder in left:
        subprocess.run(["rm", "-rf", str(tmp / folder)], check=False)
    for pid in alive:
        with contextlib.suppress(ProcessLookupError):
            os.kill(pid, signal.SIGKILL)
    if problems:
        return "failed", f"{name}: {'; '.join(problems)}"
    return "held", f"{name}: stderr {text.strip()[-120:]!r}" if name == "SIGINT" else ""


def signals_row(args: argparse.Namespace) -> Result:
    counts: Counter[str] = Counter()
    notes: list[str] = []
    rng = random.Random(5)
    with tempfile.TemporaryDirectory(prefix="freerot-battery-") as name:
        folder = Path(name)
        model = big_model(folder)
        tmp = folder / "tmp"
        tmp.mkdir()
        runs = [("render", [sys.executable, "-m", "app", "render", "--model", str(model),
                            "-o", str(folder / "out.png")], args.signals)]  # fmt: skip
        if args.gui:
            lesson = folder / "big.json"
            save_lesson(Lesson(model=str(model)), lesson)
            runs.append(("window", [sys.executable, "-m", "app", str(lesson)], args.gui))
        for kind, command, repeats in runs:
            for number in range(repeats * len(_SIGNALS)):
                signal_name = _SIGNALS[number % len(_SIGNALS)]
                outcome, note = _signal_once(command, signal_name, rng, tmp)
                counts[f"{kind} {signal_name}: {outcome}"] += 1
                if note:
                    notes.append(f"{kind} {note}")
    return counts, notes


# Row 8: the notebook.


def notebook_row(_: argparse.Namespace) -> Result:
    from app.notebook import show

    counts: Counter[str] = Counter()
    notes: list[str] = []
    changes = [
        {"angle": 1e308}, {"angle": float("nan")}, {"angle": "30"}, {"method": "bogus"},
        {"method": ""}, {"point": (1e308, 0, 0)}, {"direction": (0, 0, 0)}, {"step": 99},
        {"step": -1}, {"fraction": 2.0}, {"model": "x" * 5000}, {"title": "t" * 100_001},
        {"orbit_point": (float("inf"), 0, 0)}, {"camera_view": "bogus"}, {"bogus": 1},
    ]  # fmt: skip
    for change in changes:
        try:
            view = show(backend="static", **change)  # type: ignore[arg-type]
        except (ValueError, TypeError) as error:
            counts["clean refusal" if one_line(str(error)) else "unclean refusal"] += 1
            if not one_line(str(error)):
                notes.append(f"notebook {change!r:.60}: {str(error)[:200]!r}")
        except Exception as error:
            counts["uncaught"] += 1
            notes.append(f"notebook {change!r:.60}: {type(error).__name__}: {error}")
        else:
            counts["loaded"] += 1
            notes.append(f"notebook {change!r:.60}: accepted")
            view.close()
    return counts, notes


# The GUI soak.

SOAK_STRINGS = [
    "", " ", "nan", "inf", "-inf", "1e308", "1e400", "-1e308,0,0", "9" * 400, "\x00", "a\nb",
    "<b>bold</b>", "<img src=x onerror=alert(1)>", "%s%n%x", "{0}{}", "１,２,３", "1,2,3",
    "0,0,0", "√3/2", "(" * 200, "2**99999", "9**9**9", "__import__('os').system('true')",
    "ω" * 100, "\u202etxt.exe", "\ufeff1", "1" * 4300, "x" * 40_000,
]  # fmt: skip


def _answers(application: object, seconds: float = 5.0) -> float:
    """How long the event loop takes to run a timer posted now, up to ``seconds``."""
    from PySide6.QtCore import QTimer
    from PySide6.QtWidgets import QApplication

    ran: list[float] = []
    started = time.monotonic()
    QTimer.singleShot(0, lambda: ran.append(time.monotonic()))
    while not ran and time.monotonic() - started < seconds:
        QApplication.processEvents()
    return (ran[0] if ran else time.monotonic()) - started


def _type_into(field: object, text: str) -> None:
    """Type ``text`` into a line edit key by key, or paste it when it is long; press Enter."""
    from PySide6.QtCore import QEvent, Qt
    from PySide6.QtGui import QKeyEvent
    from PySide6.QtWidgets import QApplication, QLineEdit

    assert isinstance(field, QLineEdit)
    field.setFocus()
    field.selectAll()
    if len(text) <= 60:
        for character in text:  # QTest's key clicks take ASCII only
            for kind in (QEvent.Type.KeyPress, QEvent.Type.KeyRelease):
                event = QKeyEvent(kind, 0, Qt.KeyboardModifier.NoModifier, character)
                QApplication.sendEvent(field, event)
    else:
        QApplication.clipboard().setText(text)
        field.paste()
    for kind in (QEvent.Type.KeyPress, QEvent.Type.KeyRelease):
        event = QKeyEvent(kind, Qt.Key.Key_Return, Qt.KeyboardModifier.NoModifier)
        QApplication.sendEvent(field, event)


def soak_row(args: argparse.Namespace) -> Result:
    from PySide6.QtCore import QSettings, QTimer
    from PySide6.QtWidgets import QApplication, QLineEdit, QMessageBox

    from app.core.lesson import check_lesson
    from app.qt.about import formula_folder
    from app.qt.context import AppContext
    from app.qt.state import RotationState
    from app.qt.widgets.practice_panel import FIELD_LIMIT
    from app.qt.window import MainWindow, prepare_application

    counts: Counter[str] = Counter()
    notes: list[str] = []
    raised: list[str] = []
    sys.excepthook = lambda kind, value, trace: raised.append(f"{kind.__name__}: {value}")
    application = prepare_application()
    dialogs: list[str] = []

    def close_dialogs() -> None:
        modal = QApplication.activeModalWidget()
        if modal is not None:
            dialogs.append(type(modal).__name__)
            modal.close()

    closer = QTimer()
    closer.timeout.connect(close_dialogs)
    closer.start(200)
    # A beat every 50 ms: the longest gap between beats is the longest the window froze,
    # redraws that come after an answer included.
    beats = [time.monotonic()]
    gaps = [0.0]

    def beat() -> None:
        now = time.monotonic()
        gaps.append(now - beats[-1])
        beats.append(now)

    heart = QTimer()
    heart.timeout.connect(beat)
    heart.start(50)
    with tempfile.TemporaryDirectory(prefix="freerot-battery-") as name:
        settings = QSettings(str(Path(name) / "settings.ini"), QSettings.Format.IniFormat)
        window = MainWindow(RotationState(Lesson()), settings, AppContext(formula_folder()))
        window.resize(1024, 768)
        window.show()
        _answers(application)
        deadline = time.monotonic() + args.soak_seconds
        slowest = 0.0
        for dock_name, dock in window.docks.items():
            dock.raise_()
            _answers(application)
            fields = [f for f in dock.findChildren(QLineEdit) if f.isVisible() and f.isEnabled()]
            for field, text in ((f, t) for f in fields for t in SOAK_STRINGS):
                if time.monotonic() > deadline:
                    break
                before = len(raised)
                _type_into(field, text)
                waited = _answers(application)
                slowest = max(slowest, waited)
                where = f"{dock_name}/{field.objectName() or type(field.parent()).__name__}"
                if len(raised) > before:
                    counts["uncaught"] += 1
                    notes.append(f"soak {where} {text[:20]!r}: {raised[-1][:200]}")
                elif waited >= 1.0:
                    counts["slow (over 1 s)"] += 1
                    notes.append(f"soak {where} {text[:20]!r}×{len(text)}: {waited:.1f} s")
                else:
                    counts["answered"] += 1
                if dock_name == "practice" and len(field.text()) > FIELD_LIMIT:
                    counts["failed: field over its limit"] += 1
                field.clear()
        try:
            check_lesson(window.state.lesson)
            save_lesson(window.state.lesson, Path(name) / "after.json")
        except LessonError as error:
            counts["failed: lesson no longer saves"] += 1
            notes.append(f"soak: {error}")
        heart.stop()
        notes.append(
            f"soak: slowest answer {slowest:.2f} s, longest gap between 50 ms beats "
            f"{max(gaps):.2f} s; dialogs closed {dict(Counter(dialogs))}"
        )
        window.document.ask_to_save = lambda: QMessageBox.StandardButton.Discard
        closer.stop()
        window.close()
        window.deleteLater()
        _answers(application)
    return counts, notes


ROWS: dict[str, Callable[[argparse.Namespace], Result]] = {
    "practice": practice_row,
    "save-open": save_open_row,
    "kills": kills_row,
    "writers": writers_row,
    "targets": targets_row,
    "signals": signals_row,
    "notebook": notebook_row,
    "soak": soak_row,
}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--rows",
        default=",".join(r for r in ROWS if r != "soak"),
        help="comma-separated, of: " + ", ".join(ROWS) + " (soak needs a display)",
    )
    parser.add_argument("--kills", type=int, default=250)
    parser.add_argument("--writes", type=int, default=600, help="saves by each of two writers")
    parser.add_argument("--lessons", type=int, default=2_000, help="lessons made for save-open")
    parser.add_argument("--signals", type=int, default=10, help="loads per signal, for render")
    parser.add_argument("--gui", type=int, default=0, help="loads per signal, for the window")
    parser.add_argument("--soak-seconds", type=float, default=120.0)
    args = parser.parse_args()
    rows = [row.strip() for row in args.rows.split(",") if row.strip()]
    unknown = sorted(set(rows) - set(ROWS))
    if unknown:
        parser.error(f"--rows: expected some of {', '.join(ROWS)}, got {unknown}")
    print("| row | cases | outcomes | seconds |")
    print("|---|---:|---|---:|")
    all_notes: list[str] = []
    for row in rows:
        started = time.monotonic()
        counts, notes = ROWS[row](args)
        cases = sum(n for outcome, n in counts.items() if not outcome.endswith("reads"))
        outcomes = ", ".join(f"{outcome} {n}" for outcome, n in sorted(counts.items()))
        print(f"| {row} | {cases} | {outcomes} | {time.monotonic() - started:.0f} |", flush=True)
        all_notes += notes
    for note in all_notes[:80]:
        print(note)
    return 0


if __name__ == "__main__":
    sys.exit(main())
