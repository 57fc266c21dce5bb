"""The window on a first launch on classroom screens, in normal and presentation modes.

Each screen is its own Xvfb server, because a QApplication fixes the screen's size and
``QT_SCALE_FACTOR`` when it starts; ``layout_probe`` opens the window, enters and leaves
presentation, and reports what fits.
"""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.app.scene.label_boxes import assert_apart_and_inside

ROOT = Path(__file__).resolve().parents[3]

#: (screen width, height, QT_SCALE_FACTOR, the scene's least share of the screen in normal mode)
SCREENS = [
    (1024, 768, "1", 0.35),
    (1366, 768, "1", 0.40),
    (1600, 1000, "1", 0.40),
    (1920, 1080, "1.5", 0.40),
]


def _start(width, height, scale, folder):
    environment = {
        **os.environ,
        "QT_SCALE_FACTOR": scale,
        "QT_QPA_PLATFORM": "xcb",
        "LIBGL_ALWAYS_SOFTWARE": "1",
    }
    environment.pop("DISPLAY", None)
    command = [sys.executable, "-m", "tests.app.qt.layout_probe", str(folder / "settings.ini")]
    if shutil.which("openbox"):
        # A window manager, as on a real desktop, so that maximising and frames are real.
        # The window must not be mapped before the manager runs, or it stays unmanaged and
        # a later full-screen request is decorated instead: wait for the manager's mark and
        # for the list of what it supports, which Qt reads once, when it connects.
        wait_for_manager = (
            "openbox >/dev/null 2>&1 & "
            "for _ in $(seq 300); do "
            "xprop -root _NET_SUPPORTING_WM_CHECK 2>/dev/null | grep -q 'window id' && "
            "xprop -root _NET_SUPPORTED 2>/dev/null | grep -q _NET_WM_STATE_FULLSCREEN && "
            "break; sleep 0.1; done; "
            'exec "$@"'
        )
        command = ["sh", "-c", wait_for_manager, "sh", *command]
    return subprocess.Popen(
        ["xvfb-run", "-a", "-s", f"-screen 0 {width}x{height}x24 -nolisten tcp", *command],
        cwd=ROOT,
        env=environment,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


@pytest.fixture(scope="module")
def probes(tmp_path_factory):
    """Every screen's report, the screens run side by side."""
    if shutil.which("xvfb-run") is None:
        pytest.fail("xvfb-run is missing: run scripts/system-deps.sh")
    running = {screen: _start(*screen[:3], tmp_path_factory.mktemp("layout")) for screen in SCREENS}
    reports = {}
    for screen, process in running.items():
        stdout, stderr = process.communicate(timeout=180)
        lines = [line for line in stdout.splitlines() if line.startswith("{")]
        reports[screen] = (process.returncode, lines, stderr)
    return reports


@pytest.fixture(params=SCREENS, ids=lambda s: f"{s[0]}x{s[1]}@{s[2]}")
def probe(request, probes):
    returncode, lines, stderr = probes[request.param]
    assert returncode == 0, stderr[-3000:]
    assert lines, stderr[-3000:]
    width, _, _, least = request.param
    return json.loads(lines[-1]), least, width


def test_the_first_launch_fits_the_screen_with_the_scene_largest(probe):
    result, least, _width = probe
    normal = result["normal"]
    assert normal["fits"], f"frame {normal['frame']} outside {normal['available']}"
    assert normal["scene_share"] >= least, normal
    assert normal["cut"] == []
    assert normal["minimum_width"] <= 800
    assert normal["compact"] == (normal["available"][2] < 1400)


def test_on_a_projector_and_a_laptop_nothing_scrolls_sideways(probe):
    # The two screens a class meets most.
    result, _, width = probe
    normal = result["normal"]
    if width not in (1024, 1366):
        pytest.skip("a 1024×768 projector and a 1366×768 laptop")
    assert normal["sideways"] == [], normal
    # Formula (3)'s three columns of long entries fold onto two lines each to fit.
    assert normal["sideways_in_front"] == [], normal["sideways_in_front"]


def test_every_tab_reads_whole_on_every_screen(probe):
    # At 1280×720 logical (1920×1080 at 150 %) with 11-point type, seven tabs on end
    # need more than the side has at the window's type: theirs is made a little smaller.
    result, _, _ = probe
    normal = result["normal"]
    assert normal["elided_tabs"] == [], normal
    assert min(normal["tab_points"]) >= 9.0, normal["tab_points"]


def test_the_bottom_dock_shows_r_whole_in_the_wide_layout(probe):
    result, _, _ = probe
    normal = result["normal"]
    if normal["compact"]:
        pytest.skip("the wide layout has the matrix beneath the scene")
    assert normal["r_shown"], normal


def test_presentation_shows_the_panels_whole_with_the_scene_over_half(probe):
    result, _, width = probe
    shown = result["presentation"]
    assert shown["fits_screen"], shown
    assert shown["scene_share"] >= 0.5, shown
    assert shown["cut"] == []
    assert shown["scrolling"] == [], result["type_sizes"]
    assert result["caption_fits"]
    if width == 1024:
        assert result["caption_points"] >= 18


def test_leaving_presentation_restores_the_layout_that_fits(probe):
    result, least, _ = probe
    after = result["after"]
    assert after["fits"]
    assert after["scene_share"] >= least
    assert after["cut"] == []
    assert after["compact"] == result["normal"]["compact"]


def test_the_scenes_labels_as_drawn_keep_apart_and_inside_at_step_3(probe):
    result, _, _ = probe
    for mode in ("normal", "presentation"):
        shown = result[mode]
        boxes, (width, height) = shown["labels"], shown["renderer"]
        assert {"frame_2", "world_2"} <= boxes.keys(), (mode, boxes)
        where = f"{mode} at {width}x{height}"
        assert_apart_and_inside(boxes, (width, height), where)


def test_r_shows_whole_at_a_step_where_no_window_manager_maximises_the_window(qtbot, settings):
    # The step's note above R wraps to a second line only once laid out at its width,
    # after R was first measured; with no maximise to measure again, R stood a line below.
    from PySide6.QtWidgets import QMessageBox

    from app.core.lesson import Lesson
    from app.qt.state import RotationState
    from app.qt.window import MainWindow
    from tests.app.qt.layout_probe import r_shown

    lesson = Lesson(point=(0.2, 0.0, 0.0), direction=(1, 1, 1), angle=60, step=3)
    window = MainWindow(RotationState(lesson), settings)
    window.show()
    try:
        qtbot.waitUntil(lambda: window.started and not window.layout_policy.settling, timeout=30000)
        assert not window.layout_policy.compact, "the wide layout, with R beneath the scene"
        panel = window.matrix_panel
        assert panel.step_note.isVisible()
        view = window.docks["matrix"].widget().viewport()
        assert r_shown(window), (panel.essential_height(), view.height())
    finally:
        window.document.ask_to_save = lambda: QMessageBox.StandardButton.Discard
        window.close()
