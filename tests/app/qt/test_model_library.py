"""Bringing a model into the window: open, drop, recent files, large models, the gallery."""

import os
import threading

import numpy as np
import pytest
import pyvista as pv
from PySide6.QtCore import QMimeData, QPointF, Qt, QUrl
from PySide6.QtGui import QDropEvent

from app.core.placement import Vertices
from app.io import models
from app.io.mesh_reader import FAINT_SHARE
from app.qt.drops import dropped_path
from app.qt.loader import INLINE_CHECK_BYTES
from tests.app.io.fuzz_cases import write_valid
from tests.app.io.test_mesh_files import reader_children


@pytest.fixture
def messages(window):
    shown = []
    window.library.show_error = shown.append
    return shown


def load(window, qtbot, path):
    window.library.open_model(str(path))
    qtbot.waitUntil(lambda: not window.library.busy, timeout=20000)


def test_an_opened_model_becomes_the_lesson_model_in_its_own_coordinates(
    window, qtbot, tmp_path, messages
):
    part = pv.Cube(center=(10.0, -4.0, 2.0), x_length=2.0, y_length=1.0, z_length=0.5).triangulate()
    path = tmp_path / "part.stl"
    part.save(path)
    load(window, qtbot, path)
    assert not messages
    assert window.state.lesson.model == str(path)
    shown = window.scene.actors["model"].GetMapper().GetInput()
    assert shown.bounds[0] == pytest.approx(9.0) and shown.bounds[1] == pytest.approx(11.0)
    focal = window.plotter.camera.focal_point
    assert abs(focal[0] - 10.0) < 3.0, "the camera looks at the model"
    assert str(path.resolve()) in window.library.recent()
    assert window.recent_menu.isEnabled()
    # The status line, as the panels, is drawn at most ten times a second.
    qtbot.waitUntil(lambda: "part.stl (12 triangles)" in window.status.full_text(), timeout=1000)


def test_a_broken_model_is_a_message_and_nothing_changes(window, qtbot, tmp_path, messages):
    before = window.state.lesson
    broken = tmp_path / "broken.ply"
    data = write_valid("ply-binary", tmp_path).read_bytes()
    broken.write_bytes(data[: len(data) // 3])
    load(window, qtbot, broken)
    assert window.state.lesson == before
    assert len(messages) == 1 and messages[0].startswith("broken.ply: ")
    assert window.scene.actors["model"].GetMapper().GetInput().GetNumberOfPoints() > 1000


def test_a_cancelled_load_leaves_no_child(window, qtbot, tmp_path, messages):
    before = window.state.lesson
    window.library.open_model(str(write_valid("vtp", tmp_path)))
    assert window.library.busy and window.library.child_pid is not None
    from PySide6.QtWidgets import QPushButton

    window.library.progress.findChild(QPushButton).click()  # the dialog's Cancel
    assert not window.library.busy
    assert not reader_children(ignore=window.library.waiting_pid)
    assert window.state.lesson == before and not messages


def test_dropping_a_file_opens_it(window, qtbot, tmp_path, messages):
    path = write_valid("obj", tmp_path)
    data = QMimeData()
    data.setUrls([QUrl.fromLocalFile(str(path))])
    event = QDropEvent(
        QPointF(50, 50),
        Qt.DropAction.CopyAction,
        data,
        Qt.MouseButton.LeftButton,
        Qt.KeyboardModifier.NoModifier,
    )
    window.dropEvent(event)
    qtbot.waitUntil(lambda: not window.library.busy, timeout=20000)
    assert window.state.lesson.model == str(path)
    other = QMimeData()
    other.setUrls([QUrl.fromLocalFile(str(tmp_path / "notes.txt"))])
    assert dropped_path(other) is None


def test_a_large_model_is_drawn_whole_at_rest_and_lighter_while_it_moves(
    window, qtbot, tmp_path, messages
):
    window.library.display_limit = 400
    path = tmp_path / "ball.ply"
    pv.Sphere(theta_resolution=40, phi_resolution=40).save(path)
    scene = window.scene
    first = []

    def on_loaded(*_):  # after the window has drawn the new model's first frame
        actors = scene.actors
        first.append((scene.moving, window.detail.settling, actors["model_light"].GetVisibility()))
        first.append(actors["model"].GetVisibility())

    window.library.loaded.connect(on_loaded)
    load(window, qtbot, path)
    window.library.loaded.disconnect(on_loaded)
    assert not messages
    full = scene.actors["model"].GetMapper().GetInput()
    light = scene.actors["model_light"].GetMapper().GetInput()
    assert full.GetNumberOfCells() == window.library.original(str(path)).n_cells > 3000
    assert 0.6 * 400 <= light.GetNumberOfCells() <= 400, "the child made the lighter copy"
    assert scene.actors["ghost"].GetMapper().GetInput().GetNumberOfCells() <= 400
    assert first == [(True, True, True), False], "its first frame draws the lighter copy"
    qtbot.waitUntil(lambda: not scene.moving, timeout=2000)
    assert scene.actors["model"].GetVisibility() and not scene.actors["model_light"].GetVisibility()
    assert (
        "ball.ply (3," in window.status.full_text()
        and "while it moves" in window.status.full_text()
    )

    window.state.set_angle(30.0)
    assert scene.moving, "the frame of the change draws the lighter copy"
    assert scene.actors["model_light"].GetVisibility() and not scene.actors["model"].GetVisibility()
    np.testing.assert_allclose(
        scene.actors["model_light"].user_matrix, scene.actors["model"].user_matrix
    )
    window.state.set_angle(40.0)
    assert scene.moving and window.detail.settling, "each change restarts the 150 ms wait"
    qtbot.waitUntil(lambda: not scene.moving, timeout=2000)
    assert scene.actors["model"].GetVisibility() and not scene.actors["model_light"].GetVisibility()


def test_a_large_model_is_set_up_in_one_turn_and_drawn_in_a_later_one(
    window, qtbot, tmp_path, messages
):
    window.library.display_limit = 400
    # The full model comes back once nothing has moved for a while: on a loaded machine that
    # while could pass before the first frame's turn. Here it never passes.
    window.detail._settle.setInterval(3_600_000)
    path = tmp_path / "ball.ply"
    pv.Sphere(theta_resolution=40, phi_resolution=40).save(path)
    frames = []  # whether each frame drew the lighter copy
    window.plotter.ren_win.AddObserver("EndEvent", lambda *_: frames.append(window.scene.moving))
    in_the_turn = []  # the model shown, and the frames drawn so far, at loaded and at finished

    def on_loaded(*_):
        in_the_turn.append((window.scene.lesson.model, len(frames)))

    def on_finished():
        in_the_turn.append((window.scene.lesson.model, len(frames)))

    window.library.loaded.connect(on_loaded)
    window.library.finished.connect(on_finished)
    load(window, qtbot, path)
    window.library.loaded.disconnect(on_loaded)
    window.library.finished.disconnect(on_finished)
    assert not messages
    (shown, before), (still, after) = in_the_turn
    assert shown == still == str(path) and before == after, "set up, and not drawn in that turn"
    qtbot.waitUntil(lambda: len(frames) > after, timeout=2000)
    assert frames[after] is True, "its first frame draws the lighter copy"
    mesh = window.library.original(str(path))
    assert window.library.vertices is not None, "the reader's thread measured the vertices"
    assert window.library.vertices_for(mesh) is window.library.vertices


def test_a_large_models_farthest_vertex_is_found_off_the_windows_thread(
    window, qtbot, tmp_path, messages, monkeypatch
):
    searches = []  # whether each search of the vertices ran on the window's thread
    search = Vertices._search

    def recorded(vertices, u, c):
        searches.append(threading.current_thread() is threading.main_thread())
        return search(vertices, u, c)

    monkeypatch.setattr(Vertices, "_search", recorded)
    path = tmp_path / "ball.ply"
    # Its arrays are past what the window checks on its own thread.
    pv.Sphere(radius=2.0, theta_resolution=300, phi_resolution=300).save(path)
    assert path.stat().st_size > INLINE_CHECK_BYTES
    load(window, qtbot, path)
    assert not messages
    assert searches == [False], "searched once, in the worker that checked the mesh"
    axis = window.state.lesson.axis

    def distance(points):
        points = np.atleast_2d(points).astype(np.float64) - axis.point
        return np.linalg.norm(points - np.outer(points @ axis.direction, axis.direction), axis=1)

    farthest = distance(window.library.original(str(path)).points).max()
    assert distance(window.scene.placement.farthest)[0] == pytest.approx(farthest, rel=1e-12)
    window.state.set_axis((0.0, 0.0, 0.0), (0.0, 0.0, 1.0))
    assert searches == [False, True], "a new axis is searched anew"


def test_the_ghosts_draw_a_fainter_copy_while_the_scene_moves(window, qtbot, tmp_path, messages):
    window.library.display_limit = 2000
    faint = 2000 // FAINT_SHARE
    path = tmp_path / "ball.ply"
    pv.Sphere(theta_resolution=80, phi_resolution=80).save(path)
    load(window, qtbot, path)
    assert not messages
    assert window.library.faint is not None, "the reading child made the ghosts' copy"
    scene = window.scene
    qtbot.waitUntil(lambda: not scene.moving, timeout=2000)

    def cells(role):
        return scene.actors[role].GetMapper().GetInput().GetNumberOfCells()

    light = scene.actors["model_light"].GetMapper().GetInput().GetNumberOfCells()
    assert cells("ghost") == cells("wrong_ghost") == light > faint
    window.state.set_angle(25.0)
    assert scene.moving
    assert 0.5 * faint <= cells("ghost") <= faint and cells("wrong_ghost") == cells("ghost")
    qtbot.waitUntil(lambda: not scene.moving, timeout=2000)
    assert cells("ghost") == cells("wrong_ghost") == light, "at rest the ghosts are whole again"


def test_a_builtin_model_has_no_lighter_copy_and_stays_whole(window, qtbot):
    window.state.set_angle(10.0)
    assert not window.scene.has_light_copy and window.scene.actors["model"].GetVisibility()


def test_the_gallery_sets_a_builtin_model(window, qtbot):
    from app.qt.model_library import Gallery

    gallery = Gallery(window.state, window)
    assert gallery.list.count() == len(models.BUILTIN_MODELS)
    assert not gallery.list.item(4).icon().isNull()
    gallery.list.setCurrentRow(4)
    gallery.accept()
    assert window.state.lesson.model == "chair"


def test_a_file_whose_name_is_not_utf8_opens_once(window, qtbot, tmp_path, messages):
    # Its undecodable byte is a lone surrogate in Python, which a Qt string drops: the
    # mesh was held under another name, and the window read the file again and again.
    path = os.fsdecode(os.fsencode(tmp_path) + b"/caf\xe9.obj")
    with open(os.fsencode(path), "w") as handle:
        handle.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    reads, started = [], []
    window.library.loaded.connect(lambda name, _: reads.append(name))
    read = window.library.read
    # A read the window asks for again starts while the first one's result is handed out.
    window.library.read = lambda name, *args, **options: (
        started.append(name),
        read(name, *args, **options),
    )
    load(window, qtbot, path)
    assert not messages and not window.library.busy
    assert started == [path], "one read, and none again for the lesson's model"
    assert reads == [path] and window.state.lesson.model == path
    assert window.library.holds(path)


def far_part(tmp_path, name="far part.stl"):
    # A unit cube 3000 from the origin, as CAD parts often are: 2449 from the fixture's axis.
    path = tmp_path / name
    pv.Cube(center=(3000.0, 0.0, 0.0)).triangulate().save(path)
    return path


def test_a_model_far_from_the_axis_offers_to_put_u_at_its_centre(window, qtbot, tmp_path, messages):
    direction = window.state.lesson.direction
    load(window, qtbot, far_part(tmp_path))
    qtbot.waitUntil(lambda: window.far_model_question is not None, timeout=2000)
    question = window.far_model_question
    assert question.isVisible()
    text = question.text()
    assert "far part.stl lies 2449 from the axis and is 1.73 across" in text
    assert "(3000.000, 0.000, 0.000)" in text
    assert window.state.lesson.point == pytest.approx((0.2, 0.0, 0.0))
    (move,) = [b for b in question.buttons() if b.text() == "Put u at its centre"]
    move.click()
    qtbot.waitUntil(lambda: window.far_model_question is None, timeout=2000)
    assert window.state.lesson.point == pytest.approx((3000.0, 0.0, 0.0))
    assert window.state.lesson.direction == direction
    assert not window.scene.placement.far_from_axis
    # One step back in the history: the model far away again, as the file put it.
    window.history.stack.undo()
    assert window.state.lesson.point == pytest.approx((0.2, 0.0, 0.0))


def test_keeping_u_leaves_the_lesson_as_it_was(window, qtbot, tmp_path, messages):
    load(window, qtbot, far_part(tmp_path))
    qtbot.waitUntil(lambda: window.far_model_question is not None, timeout=2000)
    before = window.state.lesson
    (keep,) = [b for b in window.far_model_question.buttons() if b.text() == "Keep u"]
    keep.click()
    qtbot.waitUntil(lambda: window.far_model_question is None, timeout=2000)
    assert window.state.lesson == before
    # The menu does it later.
    (action,) = [
        a for a in window.menus["Model"].actions() if a.text() == "Put u at the model's centre"
    ]
    action.trigger()
    assert window.state.lesson.point == pytest.approx((3000.0, 0.0, 0.0))


def test_a_model_near_the_axis_asks_nothing(window, qtbot, tmp_path, messages):
    path = tmp_path / "near.stl"
    pv.Cube(center=(1.0, 0.0, 0.0)).triangulate().save(path)
    # The question is asked, or not, as the opened model is shown.
    with qtbot.waitSignal(window.library.opened, timeout=20000):
        window.library.open_model(str(path))
    assert window.scene.placement is not None and not window.scene.placement.far_from_axis
    assert window.far_model_question is None
    assert window.state.lesson.point == pytest.approx((0.2, 0.0, 0.0))


def test_the_far_model_question_shows_a_name_as_text_never_as_markup(
    window, qtbot, tmp_path, messages
):
    name = "<b>bold<i><img src='passwd'>.stl"
    load(window, qtbot, far_part(tmp_path, name))
    qtbot.waitUntil(lambda: window.far_model_question is not None, timeout=2000)
    question = window.far_model_question
    assert question.textFormat() == Qt.TextFormat.PlainText
    assert question.text().startswith(name + " lies 2449 from the axis")
    question.reject()
    qtbot.waitUntil(lambda: window.far_model_question is None, timeout=2000)
