"""The whole window, headless under Xvfb."""

import ast
import ctypes
import ctypes.util
import resource
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QApplication, QTabWidget

import freerot as fr
from app.qt.controls.numbers import number


def _rss_mib():
    """The resident size, after glibc gives back its free heap: memory kept, not fragments."""
    name = ctypes.util.find_library("c")
    trim = getattr(ctypes.CDLL(name), "malloc_trim", None) if name else None
    if trim is not None:
        trim(0)
    with open("/proc/self/statm") as handle:
        pages = int(handle.read().split()[1])
    return pages * resource.getpagesize() / 2**20


def test_matrix_panel_and_model_actor_agree_with_freerot(window, drawn):
    window.state.set_axis((1, 2, 3), (0, 1, 1))
    window.state.set_angle(30.0)
    expected = fr.transform_about_axis(fr.Axis((1, 2, 3), (0, 1, 1)), 30, degrees=True)
    np.testing.assert_allclose(window.scene.actors["model"].user_matrix, expected, atol=1e-12)
    np.testing.assert_array_equal(window.scene.actors["ghost"].user_matrix, np.eye(4))
    np.testing.assert_array_equal(window.scene.actors["axis"].user_matrix, np.eye(4))
    drawn(window.matrix_panel.updates, window.status_updates)
    for i in range(4):
        for j in range(4):
            assert window.matrix_panel.matrix.text_at(i, j) == number(expected[i, j])
    assert "θ = 30.0°" in window.status.full_text()
    assert window.windowTitle() == "Untitled lesson[*] — freerot"  # Qt shows * when modified
    assert window.isWindowModified()


def test_the_axis_arrow_passes_through_u_along_c(window):
    window.state.set_axis((0.3, -0.2, 0.1), (1, 2, 2))
    place = window.scene.placement
    c = window.state.axis.direction
    for end in (place.arrow_start, place.arrow_end):
        offset = end - np.array([0.3, -0.2, 0.1])
        np.testing.assert_allclose(offset - (offset @ c) * c, 0, atol=1e-12)
    assert (
        (place.arrow_start - np.array([0.3, -0.2, 0.1])) @ c
        < 0
        < (place.arrow_end - np.array([0.3, -0.2, 0.1])) @ c
    )


def test_an_angle_change_only_moves_actors(window):
    scene = window.scene
    meshes = {
        role: actor.GetMapper().GetInput()
        for role, actor in scene.actors.items()
        if not role.startswith("label_")
    }
    camera = window.plotter.camera_position
    for angle in (10.0, 20.0, -300.0):
        window.state.set_angle(angle)
    after = {
        role: actor.GetMapper().GetInput()
        for role, actor in scene.actors.items()
        if not role.startswith("label_")
    }
    assert all(after[role] is mesh for role, mesh in meshes.items())
    assert window.plotter.camera_position == camera


def test_a_model_change_fits_the_camera(window):
    camera = window.plotter.camera
    camera.focal_point = (40.0, 40.0, 40.0)
    camera.position = (400.0, 0.0, 0.0)
    window.state.set_model("die")
    assert window.scene.actors["model"].mapper.dataset.n_points > 100
    assert window.model_actions["die"].isChecked()
    np.testing.assert_allclose(camera.focal_point, window.scene.placement.centre, atol=1e-9)
    distance = np.linalg.norm(np.subtract(camera.position, camera.focal_point))
    assert 1.0 < distance < 20.0 * window.scene.placement.radius, "the model fills the view"
    # Every corner of the model's box is in front of the camera, inside its view cone.
    box = window.scene.actors["model"].GetBounds()
    corners = np.array([(x, y, z) for x in box[:2] for y in box[2:4] for z in box[4:]])
    look = np.subtract(camera.focal_point, camera.position) / distance
    rays = corners - camera.position
    cosines = rays @ look / np.linalg.norm(rays, axis=1)
    assert np.all(cosines > np.cos(np.radians(camera.view_angle / 2)))


def test_invalid_axis_input_is_refused_in_the_window(window):
    editor = window.axis_editor
    editor.direction.boxes[0].setValue(0.0)
    editor.direction.boxes[1].setValue(0.0)
    before = window.state.lesson
    editor.direction.boxes[2].setValue(0.0)
    assert editor.message.isVisible()
    assert "expected a nonzero vector" in editor.message.text()
    assert window.state.lesson == before
    assert window.state.lesson.direction == (0.0, 0.0, 1.0)


def test_keyboard_steps_and_resets_the_angle(window, qtbot, activate):
    activate(window)
    scene = window.plotter
    assert scene.hasFocus(), "the scene should have the focus at start, so the keys act at once"
    qtbot.keyClick(scene, Qt.Key.Key_Right)
    assert window.state.lesson.angle == 61.0
    qtbot.keyClick(scene, Qt.Key.Key_Left, Qt.KeyboardModifier.ShiftModifier)
    assert window.state.lesson.angle == 51.0
    qtbot.keyClick(scene, Qt.Key.Key_Home)
    assert window.state.lesson.angle == 0.0
    qtbot.keyClick(scene, Qt.Key.Key_Space)
    assert window.animator.playing
    qtbot.keyClick(scene, Qt.Key.Key_Space)
    assert not window.animator.playing


def test_view_toggles_hide_scene_parts(window):
    window.view_actions["ghost"].trigger()
    assert window.state.lesson.view.ghost is False
    assert not window.scene.actors["ghost"].GetVisibility()
    window.view_actions["ghost"].trigger()
    assert window.scene.actors["ghost"].GetVisibility()


def test_docks_can_close_and_come_back(window):
    dock = window.docks["matrix"]
    dock.toggleViewAction().trigger()
    assert not dock.isVisible()
    dock.toggleViewAction().trigger()
    assert dock.isVisible()


def test_geometry_and_layout_are_remembered(qtbot, settings):
    from app.core.lesson import Lesson
    from app.qt.state import RotationState
    from app.qt.window import MainWindow

    first = MainWindow(RotationState(Lesson()), settings)
    first.resize(1200, 800)
    first.show()
    qtbot.waitExposed(first)
    first.docks["frame"].hide()
    first.close()
    second = MainWindow(RotationState(Lesson()), settings)
    second.show()
    qtbot.waitExposed(second)
    assert second.size().width() == 1200
    assert not second.docks["frame"].isVisible()
    second.close()


def _slide_and_play(window, count):
    """``count`` slider changes, then ``count`` ticks of a play."""
    for k in range(count):
        window.angle_control.slider.setValue((k * 37) % 7200 - 3600)
    window.animator.start()
    for k in range(count):
        window.animator.show_time(k / 60.0)
    window.animator.stop()


def test_memory_stays_flat_over_slider_changes_and_ticks(window):
    # Warm-up of both kinds of change: a play's first frames make what every later one
    # reuses (its lighter drawing, its timers), which is not memory kept per change.
    _slide_and_play(window, 200)
    growths: list[float] = []
    # Memory kept per change grows in every round; a one-off block that the allocator or
    # llvmpipe's threads take in passing (seen once in several runs, 6 MiB) does not: a
    # second round is run only after a first that grew.
    while len(growths) < 2 and (not growths or growths[-1] > 5.0):
        start = _rss_mib()
        _slide_and_play(window, 1000)
        growths.append(_rss_mib() - start)
    assert min(growths) <= 5.0, f"resident memory grew by {growths} MiB in each round"


def test_the_app_opens_and_closes_in_its_own_process(tmp_path):
    code = (
        "import gc, sys\n"
        "from PySide6.QtCore import QTimer\n"
        "from PySide6.QtWidgets import QApplication\n"
        "app = QApplication(sys.argv[:1])\n"
        "from app.cli import main\n"
        "unfrozen = []\n"
        "def count(phase, info):\n"
        "    if phase == 'start' and info['generation'] == 2 and not gc.get_freeze_count():\n"
        "        unfrozen.append(info)\n"
        "gc.callbacks.append(count)\n"
        "def close():\n"
        "    print(gc.isenabled(), len(unfrozen), gc.get_freeze_count(), len(gc.get_objects()))\n"
        "    [w.close() for w in app.topLevelWidgets()]\n"
        # From the window's first turn: the imports come after this line, in main.
        "QTimer.singleShot(0, lambda: QTimer.singleShot(1500, close))\n"
        "sys.exit(main([]))\n"
    )
    result = subprocess.run(
        [sys.executable, "-W", "error", "-c", code],
        capture_output=True,
        text=True,
        timeout=60,
        env={
            **__import__("os").environ,
            "HOME": str(tmp_path),
            "XDG_CACHE_HOME": str(tmp_path / "cache"),
        },
    )
    assert result.returncode == 0, result.stderr
    assert "Traceback" not in result.stderr and "Warning" not in result.stderr
    # The formula it showed is kept for the next start, in the user's cache folder.
    assert list((tmp_path / "cache").rglob("formulas/*.png"))
    # The collector made no full walk while the window started, and is on again after it;
    # what the start made is out of its walks, and what came since is a small part of it.
    enabled, collections, frozen, walked = result.stdout.split()
    assert enabled == "True" and collections == "0", result.stdout
    assert int(frozen) > 100_000 and int(walked) < int(frozen) / 5, (frozen, walked)


def test_a_bad_lesson_file_is_one_line_and_status_2(tmp_path):
    lesson = tmp_path / "broken.json"
    lesson.write_text("{not json", encoding="utf-8")
    result = subprocess.run(
        [sys.executable, "-m", "app", str(lesson)], capture_output=True, text=True, timeout=60
    )
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and "broken.json: not JSON" in result.stderr


@pytest.mark.parametrize("model", ["airplane", "ant", "die", "letter F"])
def test_every_builtin_model_shows(window, model):
    window.state.set_model(model)
    assert window.scene.actors["model"].mapper.dataset.n_cells > 0


def test_vtk_letter_keys_do_not_change_the_scene(window, qtbot):
    model = window.scene.actors["model"]
    style = model.prop.style
    qtbot.keyClick(window.plotter, Qt.Key.Key_W)
    qtbot.keyClick(window.plotter, Qt.Key.Key_E)
    assert model.prop.style == style
    assert window.isVisible()


def test_page_keys_run_the_steps_in_the_scene(window, qtbot, activate, drawn):
    activate(window)
    window.step_player.step_seconds = 0.02
    window.step_player.pause_seconds = 0.0
    qtbot.keyClick(window.plotter, Qt.Key.Key_PageDown)
    qtbot.waitUntil(lambda: not window.step_player.playing, timeout=3000)
    assert (window.state.lesson.step, window.state.lesson.fraction) == (1, 1.0)
    # The other test process's windows may have taken the focus while the step ran.
    activate(window)
    qtbot.keyClick(window.plotter, Qt.Key.Key_PageDown)
    qtbot.waitUntil(lambda: not window.step_player.playing, timeout=3000)
    expected = fr.decompose(window.state.axis, 60.0, degrees=True).product(2)
    np.testing.assert_allclose(window.scene.actors["model"].user_matrix, expected, atol=1e-12)
    np.testing.assert_allclose(window.scene.actors["axis"].user_matrix, expected, atol=1e-12)
    drawn(window.steps_panel.updates, window.matrix_panel.updates)
    assert "Step 2 of 7" in window.steps_panel.title.text()
    assert "scene is at step 2 of 7" in window.matrix_panel.step_note.text()
    activate(window)
    qtbot.keyClick(window.plotter, Qt.Key.Key_PageUp)
    qtbot.waitUntil(lambda: not window.step_player.playing, timeout=3000)
    assert window.state.lesson.step == 1


def test_the_teaching_panels_are_docked_as_tabs(window, drawn):
    tabs = window.tabifiedDockWidgets(window.docks["steps"])
    assert {window.docks[name] for name in ("frame", "errata", "practice")} <= set(tabs)
    assert window.docks["compare"] in window.tabifiedDockWidgets(window.docks["matrix"])
    assert not window.compare_panel.comparisons, "a tab behind another is not computed"
    window.docks["compare"].raise_()
    QApplication.processEvents()
    assert window.compare_panel.comparisons, "the comparison is computed once shown"
    window.state.set_angle(12.0)
    drawn(window.compare_panel.updates)
    closed_form = next(r for r in window.compare_panel.comparisons if r.method == "closed_form")
    expected = fr.transform_about_axis(window.state.axis, 12.0, degrees=True)
    np.testing.assert_allclose(closed_form.matrix, expected, atol=1e-15)


def test_the_wrong_ghost_menu_toggle_and_the_errata_checkbox_agree(window):
    window.docks["errata"].raise_()  # a tab behind another is drawn when it is chosen
    window.view_actions["wrong_ghost"].setChecked(True)
    assert window.state.lesson.view.wrong_ghost
    QApplication.processEvents()
    assert window.errata_panel.wrong_ghost.isChecked()
    assert window.scene.actors["wrong_ghost"].GetVisibility()


def test_the_bottom_panels_stack_for_a_narrow_dock_and_spread_again(window):
    panel = window.compare_panel
    grid = panel.grid
    spread = [
        [grid.getItemPosition(grid.indexOf(w))[:2] for w in column] for column in panel._columns
    ]
    panel.set_stacked(True)
    stacked = [
        grid.getItemPosition(grid.indexOf(w))[:2] for column in panel._columns for w in column
    ]
    assert {column for _, column in stacked} == {0}
    assert sorted(row for row, _ in stacked) == list(range(len(stacked)))
    panel.set_stacked(False)
    again = [
        [grid.getItemPosition(grid.indexOf(w))[:2] for w in column] for column in panel._columns
    ]
    assert again == spread
    window.matrix_panel.set_stacked(True)
    QApplication.processEvents()
    numbers = window.matrix_panel.rotation
    readouts = window.matrix_panel.readouts_column
    assert readouts.mapTo(window.matrix_panel, readouts.rect().topLeft()).y() > numbers.y()
    window.matrix_panel.set_stacked(False)


def _tabbed_group(qtbot, titles, front):
    """A window in 11-point type with one group of docks tabbed on its right, shown.

    ``front`` is the index of the dock raised in front; returns the window, its docks
    and the group's tab bar.
    """
    from PySide6.QtWidgets import QDockWidget, QLabel, QMainWindow, QTabBar

    window = QMainWindow()
    qtbot.addWidget(window)
    font = window.font()
    font.setPointSizeF(11.0)
    window.setFont(font)
    window.setCentralWidget(QLabel("scene"))
    window.setTabPosition(Qt.DockWidgetArea.RightDockWidgetArea, QTabWidget.TabPosition.West)
    docks = []
    for title in titles:
        dock = QDockWidget(title, window)
        dock.setWidget(QLabel(title))
        window.addDockWidget(Qt.DockWidgetArea.RightDockWidgetArea, dock)
        if docks:
            window.tabifyDockWidget(docks[0], dock)
        docks.append(dock)
    docks[front].raise_()
    # Not made active: the other tests' windows on the same display keep their keys.
    window.setAttribute(Qt.WidgetAttribute.WA_ShowWithoutActivating)
    window.show()
    qtbot.waitExposed(window)
    (bar,) = [b for b in window.findChildren(QTabBar) if b.isVisible()]
    return window, docks, bar


def test_tab_titles_too_long_for_their_group_are_set_smaller_and_back_when_there_is_room(qtbot):
    from app.qt.layout import TAB_LEAST_POINTS, fit_tab_titles

    titles = ("Steps", "Frame A", "§1 Plane", "Errata", "Practice", "Matrix", "Compare")
    window, docks, bar = _tabbed_group(qtbot, titles, front=0)

    def front():
        return next(d for d in docks if d.windowTitle() == bar.tabText(bar.currentIndex()))

    def spare():  # the tabs' room along the group less their length
        hints = sum(bar.tabSizeHint(i).height() for i in range(bar.count()))
        return front().height() - hints

    window.resize(700, 520)
    qtbot.waitUntil(lambda: front().height() <= 520 and spare() < 0)
    fit_tab_titles(window, docks)
    assert spare() >= 0 and TAB_LEAST_POINTS <= bar.font().pointSizeF() < 11.0
    window.resize(700, 900)
    qtbot.waitUntil(lambda: front().height() > 800)
    fit_tab_titles(window, docks)
    assert bar.font().pointSizeF() == 11.0 and spare() >= 0


def test_a_group_is_fitted_when_a_dock_added_later_is_in_front(qtbot):
    # Two turns make one joins the side group when first opened, in front of the others.
    from app.qt.layout import fit_tab_titles

    titles = ("Steps", "Frame A", "§1 Plane", "Errata", "Practice", "Two turns make one")
    window, docks, bar = _tabbed_group(qtbot, titles, front=-1)
    later = docks.pop()

    def spare():
        hints = sum(bar.tabSizeHint(i).height() for i in range(bar.count()))
        return later.height() - hints

    window.resize(700, 560)
    qtbot.waitUntil(lambda: later.height() <= 560 and spare() < 0)
    fit_tab_titles(window, docks)  # the window's own list, which lacks the later dock
    assert spare() >= 0 and bar.font().pointSizeF() < 11.0


def test_what_can_wait_comes_after_the_first_frame_is_on_the_screen(qtbot, settings):
    from PySide6.QtCore import QEvent, QObject
    from PySide6.QtWidgets import QMessageBox

    from app.core.lesson import Lesson
    from app.qt.state import RotationState
    from app.qt.window import MainWindow

    window = MainWindow(RotationState(Lesson()), settings)
    order = []

    class FirstFrames(QObject):
        def eventFilter(self, watched, event):  # noqa: N802 - Qt's name
            handle = window.windowHandle()
            if event.type() == QEvent.Type.UpdateRequest and handle and handle.isExposed():
                order.append("frame on screen")
            return False

    frames = FirstFrames()
    window.installEventFilter(frames)
    realize = window.handles.realize
    window.handles.realize = lambda: (order.append("handles made"), realize())
    window.resize(1280, 800)
    window.show()
    try:
        qtbot.waitUntil(lambda: "handles made" in order, timeout=5000)
        assert order[0] == "frame on screen" and order.count("handles made") == 1, order
    finally:
        window.removeEventFilter(frames)
        window.document.ask_to_save = lambda: QMessageBox.StandardButton.Discard
        window.close()


def _one_column_height(menu):
    """The height ``menu`` needs to show every entry in one column, in pixels."""
    from PySide6.QtWidgets import QStyle

    menu.ensurePolished()
    menu.adjustSize()
    rows = sum(menu.actionGeometry(action).height() for action in menu.actions())
    style = menu.style()
    frame = style.pixelMetric(QStyle.PixelMetric.PM_MenuPanelWidth, None, menu)
    margin = style.pixelMetric(QStyle.PixelMetric.PM_MenuVMargin, None, menu)
    return rows + 2 * (frame + margin)


def test_every_menu_fits_a_768_pixel_screen_in_one_column(window):
    from PySide6.QtGui import QFont
    from PySide6.QtWidgets import QApplication, QMenu

    # The app's type is at least 11 points (prepare_application); a menu in it on a
    # projector of 768 pixels, less the title bar's and the taskbar's rows.
    font = QFont(QApplication.font())
    font.setPointSizeF(max(font.pointSizeF(), 11.0))
    room = 768 - 60
    menus = [action.menu() for action in window.menuBar().actions()]
    heights = {}
    while menus:
        menu = menus.pop()
        menu.setFont(font)
        heights[menu.title()] = _one_column_height(menu)
        menus.extend(a.menu() for a in menu.actions() if isinstance(a.menu(), QMenu))
    too_tall = {title: height for title, height in heights.items() if height > room}
    assert not too_tall, f"taller than {room} px: {too_tall}"


#: Runs the app as ``freerot`` does, saying on stdout when its event loop has started.
_APP_SAYING_WHEN_IT_LOOPS = """
import sys
from PySide6.QtCore import QTimer
from app.cli import main
from app.qt.window import prepare_application
prepare_application()
QTimer.singleShot(0, lambda: print("looping", flush=True))
sys.exit(main([]))
"""


@pytest.mark.parametrize("moment", ["while it starts", "while it waits in its loop"])
def test_ctrl_c_in_the_terminal_closes_the_window_with_one_line(tmp_path, moment):
    """SIGINT, as Ctrl-C sends, ends the app at once, idle in Qt's loop or not, with one line."""
    import os
    import signal

    import psutil

    env = dict(os.environ, TMPDIR=str(tmp_path), XDG_CONFIG_HOME=str(tmp_path / "config"))
    app = subprocess.Popen(
        [sys.executable, "-c", _APP_SAYING_WHEN_IT_LOOPS],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        env=env,
        cwd=tmp_path,
    )
    try:
        if moment == "while it starts":
            # The window starts a mesh reader while it is built.
            parent = psutil.Process(app.pid)
            while not parent.children() and app.poll() is None:
                pass
        else:
            assert app.stdout is not None
            assert app.stdout.readline() == b"looping\n"
        app.send_signal(signal.SIGINT)
        _, err = app.communicate(timeout=60)
    finally:
        if app.poll() is None:
            app.kill()
            app.communicate()
    assert app.returncode == 128 + signal.SIGINT, err.decode()
    assert err.decode().splitlines()[-1:] == ["freerot: interrupted"], err.decode()
    assert b"Traceback" not in err and b"Exception ignored" not in err, err.decode()


def _window_class() -> ast.ClassDef:
    import app.qt.window

    tree = ast.parse(Path(app.qt.window.__file__).read_text(encoding="utf-8"))
    return next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "MainWindow")


def test_the_window_builds_parts_and_stays_short():
    window = _window_class()
    methods = [n for n in window.body if isinstance(n, ast.FunctionDef)]
    assert window.end_lineno is not None
    lines = window.end_lineno - window.lineno + 1
    assert lines <= 300 and len(methods) <= 25, (
        f"expected MainWindow in at most 300 lines and 25 methods, got {lines} and {len(methods)}"
    )


#: What the window still sets on the scene after building it: its caption's words and font,
#: which change while it runs, when the language or the theme does. Everything else the
#: scene is handed in its constructor.
SCENE_ATTRIBUTES = {"caption_text", "caption_font"}


def test_the_window_sets_no_attribute_of_another_object_but_the_scenes():
    assigned = []
    for node in ast.walk(_window_class()):
        targets = node.targets if isinstance(node, ast.Assign) else []
        for target in targets:
            for element in target.elts if isinstance(target, ast.Tuple) else [target]:
                # self.x = … is the window's own; self.a.b = … or a.b = … is another's.
                if isinstance(element, ast.Attribute) and ast.unparse(element.value) != "self":
                    assigned.append(ast.unparse(element))
    others = [name for name in assigned if name.split(".")[-1] not in SCENE_ATTRIBUTES]
    assert not others, f"expected collaborators handed over when built, got {others} set after"
    assert {name.split(".")[0] + "." + name.split(".")[1] for name in assigned} <= {"self.scene"}
