"""Open hostile lessons, models and command lines, and count how each ended.

Run from the repository root::

    python scripts/hostile_run.py [--lessons N] [--commands N] [--no-models]

Every case runs in a worker process that reports one outcome per case, so a
case that hangs (no answer within the time limit) or crashes the worker is
counted as such and the run goes on with the next case in a new worker.
Outcomes: loaded (for a lesson: it also saved and read back equal), clean
refusal (the app's own error, one line), unclean refusal (the app's error
but several lines or over 400 characters), uncaught (any other exception),
hang, crash.

The models include the eight files that crashed VTK's readers (issue 36) and
their kin; a reader child that crashed is listed under the table even when
its refusal was clean. The command lines include animate --from/--to and
export-html LESSON with hostile axis options. Defaults take about two and a
half minutes on two cores. For the faults (kills, signals, links, the window)
see ``scripts/fault_battery.py``.
"""

from __future__ import annotations

import argparse
import copy
import json
import os
import random
import re
import struct
import subprocess
import sys
import tempfile
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUTCOMES = ("loaded", "clean refusal", "unclean refusal", "uncaught", "hang", "crash")

WORKER = r"""
import contextlib, io, json, sys
sys.path.insert(0, sys.argv[1])
kind = sys.argv[2]
cases = json.loads(open(sys.argv[3], encoding="utf-8", errors="surrogateescape").read())
start = int(sys.argv[4])

def clean(message):
    return "\n" not in message and len(message) <= 400

for index in range(start, len(cases)):
    case = cases[index]
    try:
        if kind == "lesson":
            from app.core.lesson import LessonError, load_lesson, save_lesson
            try:
                lesson = load_lesson(case)
            except LessonError as error:
                outcome = "clean refusal" if clean(str(error)) else "unclean refusal"
            else:
                save_lesson(lesson, sys.argv[5])
                outcome = "loaded" if load_lesson(sys.argv[5]) == lesson else "uncaught"
        elif kind == "model":
            from app.io.mesh_files import ModelLoadError, read_mesh
            try:
                read_mesh(case)
                outcome = "loaded"
            except ModelLoadError as error:
                outcome = "clean refusal" if clean(str(error)) else "unclean refusal"
                if "reader crashed" in str(error):  # contained in the child, but a crash of VTK's
                    print(f"#{index} {str(error)[:200]!r}", file=sys.stderr)
        else:
            from app.cli import main
            out, err = io.StringIO(), io.StringIO()
            with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
                status = main(case)
            text = err.getvalue()
            if status == 0:
                outcome = "loaded"
            elif status == 2 and text.count("\n") == 1 and text.endswith("\n") and len(text) <= 401:
                outcome = "clean refusal"
            elif status == 2:
                outcome = "unclean refusal"
            else:
                outcome = "uncaught"
    except BaseException as error:
        outcome = "uncaught"
        print(f"#{index} {type(error).__name__}: {str(error)[:200]!r}", file=sys.stderr)
    print(index, outcome, flush=True)
"""


def run_cases(kind: str, cases: list, folder: Path, timeout: float) -> tuple[Counter, list[str]]:
    """Run ``cases`` in workers, restarting after a hang or a crash."""
    counts: Counter = Counter()
    notes: list[str] = []
    listing = folder / f"{kind}-cases.json"
    listing.write_text(json.dumps(cases), encoding="utf-8", errors="surrogateescape")
    start = 0
    while start < len(cases):
        worker = subprocess.Popen(
            [sys.executable, "-c", WORKER, str(ROOT), kind, str(listing), str(start),
             str(folder / "saved.json")],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            cwd=folder,
        )  # fmt: skip
        assert worker.stdout is not None
        import selectors

        selector = selectors.DefaultSelector()
        selector.register(worker.stdout, selectors.EVENT_READ)
        while True:
            if not selector.select(timeout):
                counts["hang"] += 1
                notes.append(f"{kind} #{start}: hang")
                worker.kill()
                worker.wait()
                start += 1
                break
            line = worker.stdout.readline()
            if not line:
                worker.wait()
                if start < len(cases):
                    counts["crash"] += 1
                    notes.append(f"{kind} #{start}: crash ({worker.returncode})")
                    start += 1
                break
            index, outcome = line.rstrip("\n").split(" ", 1)
            counts[outcome] += 1
            start = int(index) + 1
        selector.close()
        errors = worker.stderr.read() if worker.stderr else ""
        notes.extend(line for line in errors.splitlines() if line.startswith("#"))
        worker.stdout.close()
        if worker.stderr:
            worker.stderr.close()
    return counts, notes


# The hostile lessons.

_VALUES = [
    None, True, False, 0, -1, 1, 7, 1.0, 0.5, -0.0, 360.0, 360.0001, 1e6, 1e6 + 1, -1e308,
    1e308, "", "x", "\udcff", "a\nb", "composite", "frame", [], [1, 2], [0, 0, 0], [1, 2, 3],
    [1, "2", 3], [1e308, 0, 0], {}, {"a": 1}, "y" * 400_000,
]  # fmt: skip
_RAW = ["NaN", "Infinity", "-Infinity", "1e400", "9" * 309, "9" * 400, "1" * 4300, "1" * 5000,
        "1.0", "-0", "1E2", "1e18", "1e308"]  # fmt: skip


def _paths(data, prefix=()):
    yield prefix
    if isinstance(data, dict):
        for key, value in data.items():
            yield from _paths(value, (*prefix, key))
    elif isinstance(data, list):
        for index, value in enumerate(data):
            yield from _paths(value, (*prefix, index))


def lesson_cases(folder: Path, count: int, seed: int = 14) -> list[str]:
    """Write ``count`` mutated lessons and the hostile files, and return their paths."""
    sys.path.insert(0, str(ROOT))
    from app.core.lesson import Lesson

    rng = random.Random(seed)
    bases = [
        Lesson(),
        Lesson(camera=((4.0, -5.0, 3.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)), step=3),
        Lesson(orbit_point=(1.0, 2.0, 3.0), method="frame", title="标题"),
    ]
    paths = []
    lessons = folder / "lessons"
    lessons.mkdir()
    for number in range(count):
        data = rng.choice(bases).to_dict()
        for _ in range(rng.randint(1, 3)):
            path = rng.choice([p for p in _paths(data) if p])
            parent = data
            for part in path[:-1]:
                parent = parent[part]
            action = rng.random()
            if action < 0.15 and isinstance(parent, dict):
                del parent[path[-1]]
            elif action < 0.25 and isinstance(parent, dict):
                parent[rng.choice(["extra", "Title", "__proto__"])] = 1
            else:
                parent[path[-1]] = copy.deepcopy(
                    rng.choice([*_VALUES, f"@RAW{rng.randrange(len(_RAW))}@"])
                )
        text = json.dumps(data)
        text = re.sub(r'"@RAW(\d+)@"', lambda m: _RAW[int(m.group(1))], text)
        if rng.random() < 0.1:
            text = text.replace('"model"', '"model": "die", "model"', 1)
        if rng.random() < 0.05:
            text = text[: rng.randrange(len(text))]
        target = lessons / f"{number}.json"
        target.write_text(text, encoding="utf-8")
        paths.append(str(target))
    special = lessons / "special"
    special.mkdir()
    if hasattr(os, "mkfifo"):
        os.mkfifo(special / "fifo.json")
        paths.append(str(special / "fifo.json"))
    (special / "deep.json").write_text("[" * 100_000, encoding="utf-8")
    (special / "binary.json").write_bytes(bytes(range(256)) * 10)
    with open(special / "sparse.json", "wb") as handle:
        handle.truncate(10 << 30)
    os.symlink("loop.json", special / "loop.json")
    paths += [str(special / n) for n in ("deep.json", "binary.json", "sparse.json", "loop.json")]
    paths += [str(special), "/dev/zero", "/dev/urandom", "/dev/null", str(special / "missing.json")]
    paths.append(str(special / ("n" * 5000 + ".json")))
    return paths


def model_cases(folder: Path) -> list[str]:
    """The broken files of the tests' fuzz cases, and the hostile ones of issue 14."""
    sys.path.insert(0, str(ROOT))
    import numpy as np
    import pyvista as pv

    from tests.app.io.fuzz_cases import cases, write_valid

    models = folder / "models"
    paths = [str(path) for _, _, path in cases(models / "fuzz")]
    hostile = models / "hostile"
    hostile.mkdir()
    (folder / "secret.bin").write_bytes(bytes(48))
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=np.float32)
    (hostile / "mesh.bin").write_bytes(points.tobytes())
    for number, (uri, stride) in enumerate(
        [("../../secret.bin", None), ("/etc/passwd", None), ("file:///etc/passwd", None),
         ("%2e%2e/%2e%2e/secret.bin", None), ("/proc/self/mem", None), ("/dev/zero", None),
         ("http://example.com/x.bin", None), ("mesh.bin", -12), ("mesh.bin", 4096),
         ("mesh.bin", None)]
    ):  # fmt: skip
        view = {"buffer": 0, "byteLength": 36}
        if stride is not None:
            view["byteStride"] = stride
        document = {
            "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
            "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
            "buffers": [{"byteLength": 36, "uri": uri}], "bufferViews": [view],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                           "min": [0, 0, 0], "max": [1, 1, 0]}],
        }  # fmt: skip
        path = hostile / f"uri-{number}.gltf"
        path.write_text(json.dumps(document), encoding="utf-8")
        paths.append(str(path))
    if hasattr(os, "mkfifo"):
        os.mkfifo(hostile / "fifo.stl")
        paths.append(str(hostile / "fifo.stl"))
    os.symlink("/dev/zero", hostile / "zero.ply")
    (hostile / "folder.obj").mkdir()
    liar = hostile / "liar.ply"
    liar.write_bytes(
        b"ply\nformat binary_little_endian 1.0\nelement vertex 10000000\nproperty float x\n"
        b"property float y\nproperty float z\nend_header\n" + bytes(40)
    )
    stl = hostile / "liar.stl"
    stl.write_bytes(bytes(80) + struct.pack("<I", 10_000_000) + bytes(100))
    bomb = hostile / "bomb.vtp"
    pv.Sphere().save(bomb)
    bomb.write_bytes(
        bomb.read_bytes().replace(b'NumberOfPoints="842"', b'NumberOfPoints="25000000"')
    )
    odd = os.fsdecode(os.fsencode(hostile) + b"/caf\xe9 \xff.obj")
    os.rename(write_valid("obj", hostile), odd)
    newline = hostile / "two\nlines.stl"
    write_valid("stl-binary", hostile).rename(newline)
    paths += [str(hostile / n) for n in ("zero.ply", "folder.obj", "liar.ply", "liar.stl")]
    paths += [str(bomb), odd, str(newline), str(hostile / ("m" * 5000 + ".stl"))]
    return paths + crashing_model_cases(models / "crashed-vtk")


def crashing_model_cases(folder: Path, seed: int = 7) -> list[str]:
    """The eight files that crashed VTK's readers (issue 36, item 7), and their kin.

    The kin: PLY face lists of hostile counts, binary and ASCII, and glTF files
    whose primitive modes, node trees and skins are hostile, as the tests build them.
    """
    from tests.app.io import test_hostile_models as hostile

    rng = random.Random(seed)
    counts = [0, 1, 2, 3, 4, 255, -1, 2**31 - 1, 2**32 - 1, 4_000_000_000]
    builds = [build for build, _ in hostile.CRASHING_FILES]
    for count_type in ("uchar", "int", "uint"):
        for ascii_text in (False, True):
            for _ in range(6):
                chosen = [rng.choice(counts) for _ in range(rng.randint(1, 5))]
                if count_type == "uchar":
                    chosen = [c for c in chosen if 0 <= c <= 255] or [255]
                elif count_type == "int":
                    chosen = [c for c in chosen if c < 2**31] or [-1]
                else:
                    chosen = [c for c in chosen if c >= 0] or [2**32 - 1]
                builds.append(
                    lambda case, t=count_type, c=chosen, a=ascii_text: hostile._ply_with_face_lists(
                        case, t, c, ascii_text=a
                    )
                )
    changes = [hostile._primitive(mode=mode) for mode in (-1, 7, 2**31, 2.5, "4", None)]
    changes += [
        hostile._nodes(*nodes)
        for nodes in (
            [{"mesh": 0, "children": [1]}, {"children": [2]}, {"children": [0]}],
            [{"mesh": 0, "children": [-1]}], [{"mesh": 0, "children": [2**40]}],
            [{"mesh": 0, "children": "0"}], [{"mesh": 0}, {"children": [0, 0]}],
            [{"mesh": 0, "children": [1]}, {"children": [1]}],
        )
    ]  # fmt: skip
    marks = hostile.test_a_gltf_whose_nodes_or_skins_name_what_is_not_there_is_refused.pytestmark
    changes += [change for change, _ in marks[0].args[1]]
    builds += [lambda case, c=change: hostile._gltf_changed(case, c) for change in changes]
    paths = []
    for number, build in enumerate(builds):
        case = folder / str(number)
        case.mkdir(parents=True)
        paths.append(str(build(case)))
    return paths


_TOKENS = [
    "--point", "--direction", "--angle", "--axis-from", "--axis-to", "--method", "--format",
    "--precision", "1,2,3", "0,0,0", "-1,0,2", "1,1", "1,1,1,1", "nan,0,1", "inf,1,1",
    "1e308,1e308,1", "30", "-30", "1e400", "nan", "-inf", "360", "1e18", "9" * 400, "", " ",
    "\n", "a\nb", "\x00", "\udcff", "\x1b[31m", "°", "１,２,３", "closed_form", "composite",
    "frame", "cylindrical", "text", "json", "latex", "numpy", "17", "18", "-1", "x" * 100_000,
    "--", "-", "--unknown", "=", "--point=", "--angle=5", "--direction=1,0,0", "ω" * 100,
]  # fmt: skip


def command_cases(count: int, folder: Path, seed: int = 14) -> list[list[str]]:
    """``count`` argument lists for matrix and steps, and hostile names for the others."""
    rng = random.Random(seed)
    first = ["matrix", "steps", "render", "animate", "/dev/zero", "/nonexistent.json", "n" * 5000]
    cases = []
    for _ in range(count):
        argv = [rng.choice(first)]
        if argv[0] in ("matrix", "steps") and rng.random() < 0.5:
            argv += ["--direction", "1,2,2", "--angle", "30"]
        extra = [rng.choice(_TOKENS) for _ in range(rng.choice((0, 1, 2, 4, 6)))]
        rng.shuffle(extra)
        cases.append(argv + extra)
    out = str(folder / "out.png")
    for model in ("m" * 5000 + ".stl", "/dev/zero", str(folder), "a\nb.stl", "../x.gltf"):
        cases.append(["render", "--model", model, "-o", out])
    cases.append(["render", "--model", "die", "-o", str(folder / ("o" * 5000 + ".png"))])
    cases.append(["render", "--lesson", "/dev/zero", "-o", out])
    return cases + checked_value_cases(folder)


def checked_value_cases(folder: Path) -> list[list[str]]:
    """Values that reached freerot unchecked before (issue 36, item 8), with a saved lesson."""
    sys.path.insert(0, str(ROOT))
    from app.core.lesson import Lesson, save_lesson

    lesson = str(folder / "checked.json")
    save_lesson(Lesson(model="die"), lesson)
    axis = ["--direction", "1,1,1", "--angle", "30"]
    gif, page = str(folder / "out.gif"), str(folder / "out.html")
    ends = [(option, value) for option in ("--from", "--to") for value in ("1e308", "nan", "1e18")]
    cases = [["animate", *axis, option, value, "-o", gif] for option, value in ends]
    for option, value in [("--point", "0,0,0"), ("--point", "1e308,0,0"), ("--point", "1e7,0,0"),
                          ("--direction", "0,0,0"), ("--direction", "1e-320,0,0"),
                          ("--angle", "1e308"), ("--step", "99"), ("--step", "-1"),
                          ("--max-triangles", "0"), ("--max-triangles", "-5")]:  # fmt: skip
        cases.append(["export-html", lesson, option, value, "-o", page])
    return cases


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lessons", type=int, default=10_000)
    parser.add_argument("--commands", type=int, default=3_000)
    parser.add_argument("--no-models", action="store_true")
    parser.add_argument("--timeout", type=float, default=30.0, help="seconds a case may take")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="freerot-hostile-") as name:
        folder = Path(name)
        runs = [("lesson", lesson_cases(folder, args.lessons))]
        if not args.no_models:
            runs.append(("model", model_cases(folder)))
        runs.append(("cli", command_cases(args.commands, folder)))
        print(f"| kind | cases | {' | '.join(OUTCOMES)} |")
        print(f"|---|---:|{'---:|' * len(OUTCOMES)}")
        all_notes = []
        for kind, cases in runs:
            counts, notes = run_cases(kind, cases, folder, args.timeout)
            all_notes += notes
            row = " | ".join(str(counts[outcome]) for outcome in OUTCOMES)
            print(f"| {kind} | {len(cases)} | {row} |", flush=True)
        for note in all_notes[:50]:
            print(note)
    return 0


if __name__ == "__main__":
    sys.exit(main())
