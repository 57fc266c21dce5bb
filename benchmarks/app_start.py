"""The window against a bare QtInteractor window, each in a new process, taking turns.

Start to first frame: from starting the process until the window has drawn its
first frame of the scene (the airplane), both at 1600x1000. The window starts as
``freerot`` starts it, with Python's collector off until its first frame (app.cli,
``run_app``), and with its formula images kept in a folder of the run's own:
the rounds find the images of the run before, as every start but a user's first
does, and the first start is timed apart with an empty folder each round. The
app's modules load from their compiled bytecode, as an installed app's do (pip
compiles them at install, and a source checkout writes them at its first run):
the rounds run without PYTHONDONTWRITEBYTECODE, which some shells set, and
which would have every start compile freerot's sources again (0.1 s). Memory:
the resident set after each has loaded the same 1 M-triangle STL and drawn it.
The bare window runs as a plain program does, with the collector on; a
comparison, not a goal, has it off too, to show what the rest of the start costs,
and another has the app against itself with the collector on from its first line,
to show what ``app.core.start_collector``'s switch buys.
Run under scripts/headless (Xvfb, Mesa's llvmpipe here).
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from benchmarks import summary
from benchmarks.big_model import sphere_stl
from benchmarks.window_harness import spread

ROUNDS = 5

_RSS = """
def rss_mib():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
"""

APP = (
    """
import gc
gc.disable()  # as app.cli does before it imports the window (app.core.start_collector)
import sys, tempfile
from pathlib import Path
from PySide6.QtCore import QSettings, QTimer
from app.core.lesson import Lesson
from app.qt.context import AppContext
from app.qt.state import RotationState
from app.core.start_collector import collect_after_start
from app.qt.window import MainWindow, prepare_application
application = prepare_application()
settings = QSettings(tempfile.mktemp(suffix=".ini"), QSettings.Format.IniFormat)
window = MainWindow(RotationState(Lesson()), settings, AppContext(Path(sys.argv[1])))
window.resize(1600, 1000)
window.show()
QTimer.singleShot(0, collect_after_start)
"""
    + _RSS
    + """
def done(*_):
    application.processEvents()
    print(rss_mib(), flush=True)
    import os; os._exit(0)
if len(sys.argv) > 2:
    window.library.loaded.connect(lambda *_: QTimer.singleShot(0, done))
    QTimer.singleShot(0, lambda: window.library.open_model(sys.argv[2]))
else:
    QTimer.singleShot(0, done)
application.exec()
"""
)

BARE = (
    """
import sys
import pyvista as pv
from PySide6.QtCore import QTimer
from PySide6.QtWidgets import QApplication, QMainWindow
from pyvistaqt import QtInteractor
application = QApplication([])
window = QMainWindow()
plotter = QtInteractor(window, multi_samples=0, auto_update=False)
window.setCentralWidget(plotter)
window.resize(1600, 1000)
if len(sys.argv) > 2:
    plotter.add_mesh(pv.read(sys.argv[2]), color="#3b78c2")
else:
    from pyvista import examples
    plotter.add_mesh(examples.load_airplane(), color="#3b78c2", smooth_shading=True)
window.show()
"""
    + _RSS
    + """
def done():
    plotter.render()
    application.processEvents()
    print(rss_mib(), flush=True)
    import os; os._exit(0)
QTimer.singleShot(0, done)
application.exec()
"""
)


def _environment() -> dict[str, str]:
    """The rounds' environment: the checkout on the path, and bytecode kept as a user's is."""
    environment = dict(os.environ, PYTHONPATH=str(Path(__file__).resolve().parents[1]))
    environment.pop("PYTHONDONTWRITEBYTECODE", None)
    return environment


def _run(script: str, *arguments: str) -> tuple[float, float]:
    start = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-c", script, *arguments],
        check=True,
        capture_output=True,
        text=True,
        env=_environment(),
    )
    return time.perf_counter() - start, float(done.stdout.split()[-1])


#: The bare window with the collector off from its first line, as the app starts.
BARE_UNCOLLECTED = "import gc\ngc.disable()\n" + BARE

#: The app with the collector on from its first line: what app.core.start_collector buys.
APP_COLLECTED = APP.replace("\ngc.disable()", "\n# the collector stays on", 1)
assert APP_COLLECTED != APP


def _compare(
    label: str,
    arguments: tuple[str, ...],
    use: int,
    unit: str,
    first: bool = False,
    bare_script: str = BARE,
    bare_name: str = "bare",
) -> list[float]:
    """App ÷ bare over the rounds; ``first``: each app round with an empty formula folder."""
    app: list[float] = []
    bare: list[float] = []
    with tempfile.TemporaryDirectory() as kept:
        # A start before the rounds fills the folder, as the user's first start did (the
        # first-start rounds use empty folders of their own), and writes the bytecode that
        # pip would have written at install.
        _run(APP, kept, *arguments)
        for index in range(ROUNDS):
            order = ((APP, app), (bare_script, bare))
            for script, values in order if index % 2 == 0 else reversed(order):
                if first and script is APP:
                    with tempfile.TemporaryDirectory() as empty:
                        values.append(_run(script, empty, *arguments)[use])
                else:
                    values.append(_run(script, kept, *arguments)[use])
    ratios = [a / b for a, b in zip(app, bare, strict=True)]
    print(
        f"  {label}: app {statistics.median(app):.2f} {unit}, {bare_name} "
        f"{statistics.median(bare):.2f} {unit}, app ÷ {bare_name} {spread(ratios)}"
    )
    return ratios


def collector_gain() -> list[float]:
    """The app's start with the collector off until its first frame, ÷ the same with it on."""
    return _compare(
        "start to first frame, the app's collector on instead",
        (),
        0,
        "s",
        bare_script=APP_COLLECTED,
        bare_name="collector on",
    )


def main() -> None:
    """Print the start-to-first-frame and memory ratios."""
    print(f"The window against a bare QtInteractor window, new processes, {ROUNDS} rounds")
    ratios = _compare("start to first frame (goal ≤ 1.15)", (), 0, "s")
    summary.record(
        "start to first frame ÷ bare `QtInteractor` window", "≤ 1.15", summary.ratio(ratios)
    )
    ratios = _compare("the first start, no formula images kept", (), 0, "s", first=True)
    summary.record(
        "the first start to first frame, no formula images kept, ÷ bare", "", summary.ratio(ratios)
    )
    ratios = _compare(
        "start to first frame, the bare window's collector off too",
        (),
        0,
        "s",
        bare_script=BARE_UNCOLLECTED,
    )
    summary.record("start to first frame ÷ bare, its collector off too", "", summary.ratio(ratios))
    ratios = collector_gain()
    summary.record(
        "start to first frame, collector off until the first frame ÷ on",
        "< 1",
        summary.ratio(ratios),
    )
    with tempfile.TemporaryDirectory() as folder:
        path = sphere_stl(Path(folder), 1_000_000)
        ratios = _compare("RSS with the 1 M model (goal ≤ 1.25)", (str(path),), 1, "MiB")
    summary.record("RSS with the 1 M model ÷ bare `QtInteractor`", "≤ 1.25", summary.ratio(ratios))


if __name__ == "__main__":
    main()
