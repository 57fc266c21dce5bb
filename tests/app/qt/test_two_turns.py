"""Two turns made one and the matrix-to-axis view, in the window with its scene."""

import numpy as np
import pytest
from PySide6.QtCore import QPoint, Qt
from PySide6.QtWidgets import QApplication, QDialogButtonBox

import freerot as fr
from app.qt.two_turns import ScrollingBody


def _set(boxes, values):
    for box, value in zip(boxes, values, strict=True):
        box.setValue(value)


def _axis_line(window):
    points = np.asarray(window.scene.actors["screw_axis"].mapper.dataset.points)
    return points.mean(axis=0), points


def test_two_turns_about_parallel_axes_show_one_turn_and_its_axis(window, qtbot):
    window.state.set_axis((0, 0, 0), (0, 0, 1))
    window.state.set_angle(90.0)
    dialog = window.two_turns
    dialog.show()
    _set(dialog.point, (1.0, 0.0, 0.0))
    _set(dialog.direction, (0.0, 0.0, 1.0))
    dialog.angle.setValue(90.0)
    text = dialog.summary.text()
    assert "θ = 180.0000°" in text and "with no slide: a rotation" in text
    assert "u = (0.5000, −0.5000, 0.0000)" in text
    assert dialog.matrices["product"].text_at(0, 3) == "1.000"
    actor = window.scene.actors["screw_axis"]
    assert actor.GetVisibility() and window.scene.actors["product_model"].GetVisibility()
    _, points = _axis_line(window)
    np.testing.assert_allclose(points[:, :2].mean(axis=0), (0.5, -0.5), atol=0.05)
    np.testing.assert_allclose(
        window.scene.actors["product_model"].user_matrix, dialog.turns.product.matrix
    )
    dialog.angle.setValue(-90.0)
    assert "A pure translation" in dialog.summary.text()
    dialog.close()
    assert not actor.GetVisibility() and not window.scene.actors["product_model"].GetVisibility()
    assert window.state.lesson.angle == 90.0, "the lesson is not changed"


def test_two_turns_about_skew_axes_make_a_screw_that_follows_the_lesson(window, qtbot):
    window.state.set_axis((0, 0, 0), (1, 0, 0))
    window.state.set_angle(180.0)
    dialog = window.two_turns
    dialog.show()
    _set(dialog.point, (0.0, 0.0, 1.0))
    _set(dialog.direction, (0.0, 1.0, 0.0))
    dialog.angle.setValue(180.0)
    assert "a screw motion" in dialog.summary.text()
    assert abs(dialog.turns.product.screw.slide) == pytest.approx(2.0)
    window.state.set_angle(0.0)
    assert "θ = 180.0000°" in dialog.summary.text() and "no slide" in dialog.summary.text()
    _set(dialog.direction, (0.0, 0.0, 0.0))
    assert "Second turn: direction" in dialog.message.text()
    dialog.close()
    assert not window.scene.actors["screw_axis"].GetVisibility()


def test_matrix_to_axis_finds_the_turn_and_can_make_it_the_lesson(window, qtbot):
    dialog = window.matrix_to_axis
    dialog.show()
    motion = fr.transform_about_axis(fr.Axis((1, 2, 3), (0, 1, 1)), 40.0, degrees=True)
    dialog.matrix.setPlainText("\n".join(" ".join(repr(float(v)) for v in r) for r in motion))
    assert dialog.read()
    assert "θ = 40.0000°" in dialog.summary.text() and dialog.use.isEnabled()
    assert window.scene.actors["screw_axis"].GetVisibility()
    dialog.use.click()
    lesson = window.state.lesson
    assert lesson.angle == pytest.approx(40.0)
    np.testing.assert_allclose(
        fr.transform_about_axis(lesson.axis, lesson.angle, degrees=True), motion, atol=1e-12
    )
    assert window.history.stack.count() == 1, "the axis and the angle are one change"
    window.history.stack.undo()
    assert window.state.lesson.angle == 60.0
    assert window.state.lesson.point == (0.2, 0.0, 0.0)
    dialog.close()


def test_a_product_that_is_one_turn_can_become_the_lesson_in_one_undo_step(window, qtbot):
    window.state.set_axis((0, 0, 0), (0, 0, 1))
    window.state.set_angle(90.0)
    before = window.history.stack.count()
    dialog = window.two_turns
    dialog.show()
    _set(dialog.point, (1.0, 0.0, 0.0))
    dialog.angle.setValue(90.0)
    assert dialog.use.isEnabled()
    product = dialog.turns.product.matrix
    dialog.use.click()
    lesson = window.state.lesson
    np.testing.assert_allclose(
        fr.transform_about_axis(lesson.axis, lesson.angle, degrees=True), product, atol=1e-12
    )
    assert window.history.stack.count() == before + 1
    window.history.stack.undo()
    assert window.state.lesson.angle == 90.0 and window.state.lesson.point == (0, 0, 0)
    dialog.angle.setValue(-90.0)
    assert not dialog.use.isEnabled(), "a translation cannot be the lesson"
    dialog.close()


@pytest.mark.parametrize(
    ("matrix", "translation", "words"),
    [
        ("1 0 0\n0 1 0\n0 0 -1", "", "reflection"),
        ("2 0 0\n0 1 0\n0 0 1", "1 2 3", "orthogonal"),
        ("1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 5 1", "", "bottom row"),
        ("1 0 0\n0 1 0", "", "expected 16 numbers"),
    ],
)
def test_matrix_to_axis_refuses_what_is_not_a_rigid_motion(
    window, qtbot, matrix, translation, words
):
    dialog = window.matrix_to_axis
    dialog.show()
    dialog.matrix.setPlainText(matrix)
    dialog.translation.setText(translation)
    before = window.state.lesson
    assert not dialog.read()
    assert words in dialog.message.text()
    assert not dialog.use.isEnabled() and window.state.lesson == before
    dialog.close()


def test_a_screw_read_from_a_matrix_cannot_become_the_lesson(window, qtbot):
    dialog = window.matrix_to_axis
    dialog.show()
    dialog.matrix.setPlainText("-1 0 0 0; 0 -1 0 0; 0 0 1 2; 0 0 0 1")
    assert dialog.read()
    assert "a screw motion" in dialog.summary.text() and not dialog.use.isEnabled()
    dialog.close()


def test_a_closed_dialog_and_a_tab_behind_another_compute_nothing_until_shown(window, qtbot):
    dialog, plane = window.two_turns, window.plane_panel
    assert not dialog.isVisible()
    before, counted = dialog.turns, plane.updates.count
    for angle in (10.0, 20.0, 30.0):
        window.state.set_angle(angle)
        QApplication.processEvents()
    assert dialog.turns is before, "a play changes the lesson every frame"
    assert plane.updates.count == counted, "the §1 tab is behind another"
    dialog.show()
    first = fr.transform_about_axis(window.state.lesson.axis, 30.0, degrees=True)
    np.testing.assert_allclose(dialog.turns.first, first, atol=1e-15)
    dialog.close()
    window.docks["plane"].raise_()
    qtbot.waitUntil(lambda: plane.updates.count > counted, timeout=2000)
    assert plane.turn.coordinates is not None


def test_the_dialogs_are_built_when_first_opened_from_the_menu(window, qtbot):
    # Most lessons never open them, so the window's start does not build them.
    assert "two_turns" not in vars(window) and "matrix_to_axis" not in vars(window)
    actions = {action.shortcut().toString(): action for action in window.menus["Beyond"].actions()}
    actions["Ctrl+2"].trigger()
    qtbot.waitExposed(window.two_turns)
    assert window.two_turns.isVisible() and "matrix_to_axis" not in vars(window)
    window.two_turns.close()
    actions["Ctrl+Shift+M"].trigger()
    qtbot.waitExposed(window.matrix_to_axis)
    assert window.matrix_to_axis.isVisible()
    window.matrix_to_axis.close()


def test_two_turns_scrolls_in_its_side_panel_and_follows_the_focus(window, qtbot, activate):
    window.resize(1024, 768)
    panel = window.two_turns
    panel.show()
    qtbot.waitExposed(panel)
    body = panel.findChild(ScrollingBody)
    # A 768 px screen's side panel is shorter than the panel's content: it scrolls.
    qtbot.waitUntil(lambda: body.verticalScrollBar().maximum() > 0)
    for view in panel.matrices.values():
        assert view.size() == view.sizeHint()
    close = panel.findChild(QDialogButtonBox).button(QDialogButtonBox.StandardButton.Close)
    # Tab to the Close button, out of sight at the end: the area scrolls to it.
    activate(window)
    close.setFocus(Qt.FocusReason.TabFocusReason)
    qtbot.waitUntil(lambda: body.verticalScrollBar().value() > 0)
    seen = body.viewport().rect()
    assert seen.contains(close.mapTo(body.viewport(), close.rect().center()))
    panel.close()


def _scene_image(window):
    QApplication.processEvents()
    return np.asarray(window.plotter.screenshot(return_img=True), dtype=np.int16)


def _changed(image, lesson_image):
    """How many pixels of the scene differ from the lesson's own picture."""
    if image.shape != lesson_image.shape:
        return image.size
    return int((image != lesson_image).any(axis=-1).sum())


def _wait_for_the_lesson_image(window, qtbot, lesson_image):
    # The scene's redraw waits for the window's redraw clock, which a loaded machine
    # may not reach within one pass of the event loop.
    try:
        qtbot.waitUntil(lambda: _changed(_scene_image(window), lesson_image) == 0, timeout=10_000)
    finally:
        np.testing.assert_array_equal(_scene_image(window), lesson_image)


def _screw_pixels(image):
    """How many pixels of the scene are drawn in the screw axis's crimson."""
    crimson = np.array([0xC2, 0x18, 0x5B], dtype=np.int16)
    return int((np.abs(image[..., :3] - crimson).max(axis=-1) < 40).sum())


def _open_from_the_menu(window, qtbot, activate):
    activate(window)
    qtbot.keyClick(window, Qt.Key.Key_2, Qt.KeyboardModifier.ControlModifier)
    qtbot.waitExposed(window.two_turns)
    return window.two_turns


def _on_the_box(check_box):
    """A point on a check box's square, which the row's width may leave far from its middle."""
    return QPoint(check_box.height() // 2, check_box.height() // 2)


def _click_close(panel, qtbot):
    body = panel.findChild(ScrollingBody)
    close = panel.findChild(QDialogButtonBox).button(QDialogButtonBox.StandardButton.Close)
    body.ensureWidgetVisible(close)
    qtbot.mouseClick(close, Qt.MouseButton.LeftButton)


def test_two_turns_is_a_panel_beside_the_scene_and_close_gives_the_scene_back(
    window, qtbot, activate
):
    window.resize(1024, 768)
    qtbot.waitUntil(lambda: window.width() == 1024 and not window.layout_policy.settling)
    lesson_image = _scene_image(window)
    panel = _open_from_the_menu(window, qtbot, activate)
    # A panel tabbed with the steps, in front of them, and nowhere over the scene.
    assert window.dockWidgetArea(panel) == window.dockWidgetArea(window.docks["steps"])
    assert panel in window.tabifiedDockWidgets(window.docks["steps"])
    assert not panel.visibleRegion().isEmpty()
    scene = window.plotter.geometry()
    scene.moveTopLeft(window.plotter.mapTo(window, window.plotter.rect().topLeft()))
    placed = panel.geometry()
    assert not placed.intersects(scene), (placed, scene)
    assert window.plotter.width() >= 0.6 * window.width(), "the scene stays the largest"
    with_screw = _scene_image(window)
    assert _changed(with_screw, lesson_image) > 1000, "the screw axis and the moved model"
    assert window.scene.actors["product_model"].GetVisibility()
    _click_close(panel, qtbot)
    assert not panel.isVisible()
    for role in ("screw_axis", "second_axis", "product_model", "label_screw_0"):
        assert not window.scene.actors[role].GetVisibility(), role
    _wait_for_the_lesson_image(window, qtbot, lesson_image)


def test_a_kept_screw_stays_after_close_follows_the_lesson_and_goes_when_unticked(
    window, qtbot, activate
):
    qtbot.waitUntil(lambda: not window.layout_policy.settling)
    lesson_image = _scene_image(window)
    panel = _open_from_the_menu(window, qtbot, activate)
    assert _changed(_scene_image(window), lesson_image) > 1000
    panel.findChild(ScrollingBody).ensureWidgetVisible(panel.keep)
    qtbot.mouseClick(panel.keep, Qt.MouseButton.LeftButton, pos=_on_the_box(panel.keep))
    assert panel.keep.isChecked()
    _click_close(panel, qtbot)
    assert not panel.isVisible()
    assert window.scene.actors["screw_axis"].GetVisibility()
    assert _changed(_scene_image(window), lesson_image) > 1000, "the screw is kept"
    assert _screw_pixels(_scene_image(window)) > 50
    window.state.set_angle(-30.0)
    first = fr.transform_about_axis(window.state.lesson.axis, -30.0, degrees=True)
    np.testing.assert_allclose(panel.turns.first, first, atol=1e-15)
    np.testing.assert_allclose(
        window.scene.actors["product_model"].user_matrix, panel.turns.product.matrix
    )
    window.state.set_angle(60.0)
    panel = _open_from_the_menu(window, qtbot, activate)
    panel.findChild(ScrollingBody).ensureWidgetVisible(panel.keep)
    qtbot.mouseClick(panel.keep, Qt.MouseButton.LeftButton, pos=_on_the_box(panel.keep))
    assert not panel.keep.isChecked()
    _click_close(panel, qtbot)
    for role in ("screw_axis", "second_axis", "product_model", "label_screw_0"):
        assert not window.scene.actors[role].GetVisibility(), role
    # The camera may have framed the turn at −30° anew, so the picture is not the first
    # one again: the screw's own colour is what must be gone from it.
    qtbot.waitUntil(lambda: _screw_pixels(_scene_image(window)) == 0, timeout=10_000)


def test_a_turn_found_with_rounding_residue_becomes_the_lesson_without_it(window, qtbot):
    # Two turns about parallel axes along (1, 1, 0) make a half turn whose direction
    # comes out with a z of 1.5e-17 and whose point has residue too.
    window.state.set_axis((0, 0, 0), (1, 1, 0))
    window.state.set_angle(60.0)
    dialog = window.two_turns
    dialog.show()
    _set(dialog.point, (1.0, 0.0, 0.0))
    _set(dialog.direction, (1.0, 1.0, 0.0))
    dialog.angle.setValue(120.0)
    screw = dialog.turns.product.screw
    assert 0 < abs(screw.axis.direction[2]) < 1e-15, "the case has residue"
    product = dialog.turns.product.matrix
    dialog.use.click()
    lesson = window.state.lesson
    assert lesson.direction[2] == 0.0
    assert all(v == 0 or abs(v) > 1e-12 for v in (*lesson.point, *lesson.direction))
    np.testing.assert_allclose(
        fr.transform_about_axis(lesson.axis, lesson.angle, degrees=True), product, atol=1e-12
    )
    shown = [box.text() for box in window.axis_editor.direction.boxes]
    assert shown[2] == "0" and not any("e" in text for text in shown)
    dialog.close()


def _button_places(dialog):
    from PySide6.QtWidgets import QPushButton

    return {
        button.text(): button.mapTo(dialog, button.rect().topLeft())
        for button in dialog.findChildren(QPushButton)
        if button.isVisible()
    }


def test_matrix_to_axis_reads_freerots_numpy_output_and_its_buttons_stay_put(window, qtbot):
    from app.core import report

    dialog = window.matrix_to_axis
    dialog.show()
    qtbot.waitExposed(dialog)
    QApplication.processEvents()
    places = _button_places(dialog)
    axis = fr.Axis((1, 2, 3), (0, 1, 1))
    dialog.matrix.setPlainText(report.matrix_report(axis, 40.0, "closed_form", "numpy"))
    assert dialog.read(), dialog.message.text()
    assert "θ = 40.0000°" in dialog.summary.text()
    QApplication.processEvents()
    assert _button_places(dialog) == places, "the result moved the buttons"
    dialog.matrix.setPlainText("M = np.array([[1, 2], [3, x]])")
    assert not dialog.read()
    assert "expected numbers, got 'x'" in dialog.message.text()
    QApplication.processEvents()
    assert _button_places(dialog) == places, "the error moved the buttons"
    dialog.matrix.setPlainText("1 0 0\n0 1 0\n0 0 -1")
    assert not dialog.read() and "reflection" in dialog.message.text()
    QApplication.processEvents()
    assert _button_places(dialog) == places
    dialog.close()


def test_at_1024_by_768_the_matrices_keep_the_usual_room_at_brackets_and_between_columns(
    window, qtbot
):
    from itertools import pairwise

    from app.qt.controls.matrix_view import MatrixView

    spacing, margin = MatrixView(4, 4).room()
    # As a first launch on a 1024×768 screen lays the window out: the compact arrangement.
    window.layout_policy.arrange(True)
    window.resize(1024, 768)
    window.layout_policy.size_docks(1024, 768)
    qtbot.waitUntil(lambda: window.width() == 1024 and not window.layout_policy.settling)
    panel = window.two_turns
    panel.show()
    qtbot.waitExposed(panel)
    for name, view in panel.matrices.items():
        qtbot.waitUntil(lambda view=view: view.size() == view.sizeHint())
        for row in view.cells:
            boxes = [cell.geometry() for cell in row]
            # The brackets are drawn in the view's side margins.
            assert boxes[0].left() >= margin, (name, boxes[0].left())
            assert view.width() - 1 - boxes[-1].right() >= margin, (name, view.width(), boxes[-1])
            for left, right in pairwise(boxes):
                assert right.left() - left.right() - 1 >= spacing, (name, left, right)
    assert panel.widget().viewport().width() >= view.width(), "the matrices fit the panel"
    panel.close()


def _marked(view):
    return {(i, j) for i in range(4) for j in range(4) if view.cells[i][j].shading()}


def _shown(view):
    return np.array(
        [[float(view.text_at(i, j).replace("−", "-")) for j in range(4)] for i in range(4)]
    )


def test_the_turns_in_the_wrong_order_are_drawn_as_the_mistake_ghost_beside_the_product(
    window, qtbot
):
    from tests.app.core.paper_factors import right

    window.state.set_axis((1.0, -2.0, 0.5), (1.0, 2.0, 3.0))
    window.state.set_angle(50.0)
    panel = window.two_turns
    panel.show()
    _set(panel.point, (0.0, 1.0, 1.0))
    _set(panel.direction, (0.0, 0.0, 1.0))
    panel.angle.setValue(70.0)
    ghost = window.scene.actors.get("turn_order_ghost")
    assert ghost is None or not ghost.GetVisibility(), "no ghost before the mistake is chosen"
    panel.wrong_order.setChecked(True)
    assert window.state.lesson.mistake == "turn-order"
    # M₁ and M₂ from the paper's factors, T(u)·Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)·T(−u).
    first = right((1.0, -2.0, 0.5), (1.0, 2.0, 3.0), 50.0)
    second = right((0.0, 1.0, 1.0), (0.0, 0.0, 1.0), 70.0)
    ghost = window.scene.actors["turn_order_ghost"]
    assert ghost.GetVisibility() and window.scene.actors["product_model"].GetVisibility()
    np.testing.assert_allclose(ghost.user_matrix, first @ second, atol=1e-12)
    np.testing.assert_allclose(
        window.scene.actors["product_model"].user_matrix, second @ first, atol=1e-12
    )
    assert window.scene.actors["label_turn_order_0"].GetVisibility()
    np.testing.assert_allclose(_shown(panel.wrong_view), first @ second, atol=5e-4)
    differing = set(panel.reading.differing)
    assert differing
    assert _marked(panel.wrong_view) == _marked(panel.matrices["product"]) == differing
    assert "of the 16 entries differ" in panel.wrong_verdict.text()
    panel.wrong_order.setChecked(False)
    assert window.state.lesson.mistake is None
    assert not ghost.GetVisibility() and not _marked(panel.matrices["product"])


def test_two_turns_about_one_line_commute_so_the_panels_say_so_and_draw_no_ghost(window, qtbot):
    window.state.set_axis((1.0, 2.0, 0.0), (0.0, 0.0, 1.0))
    window.state.set_angle(50.0)
    panel = window.two_turns
    panel.show()
    _set(panel.point, (1.0, 2.0, 5.0))
    _set(panel.direction, (0.0, 0.0, 2.0))
    panel.angle.setValue(70.0)
    window.menu_bar.mistakes.actions["turn-order"].trigger()
    assert panel.wrong_order.isChecked()
    assert "they are about the same line" in panel.wrong_verdict.text()
    assert panel.wrong_view.isHidden() and panel.reading is None
    ghost = window.scene.actors.get("turn_order_ghost")
    assert ghost is None or not ghost.GetVisibility()
    mistakes_panel = window.menu_bar.mistakes.dock.widget().widget()
    qtbot.waitUntil(lambda: "they are about the same line" in mistakes_panel.verdict.text())
    # M₂ typed anew about another line: the Mistakes panel follows it.
    window.menu_bar.mistakes.dock.show()
    _set(panel.point, (0.0, 0.0, 0.0))
    qtbot.waitUntil(lambda: "of the 16 entries differ" in mistakes_panel.verdict.text())
