"""The steps panel on a bare RotationState: each step, the product so far, exact entries."""

import math

import numpy as np
import pytest
from PySide6.QtWidgets import QApplication

import freerot as fr
from app.qt.i18n import library_text
from tests.app.qt.helpers import in_side_dock, last_columns_outside, shown_values


def steps_panel(qtbot, state):
    from app.qt.animation import StepPlayer
    from app.qt.widgets.steps_panel import StepsPanel

    player = StepPlayer(state)
    panel = StepsPanel(state, player)
    qtbot.addWidget(panel)
    return panel


@pytest.mark.parametrize("method", fr.DECOMPOSITIONS)
def test_steps_panel_shows_each_step_and_the_product_so_far(qtbot, state, method):
    panel = steps_panel(qtbot, state)
    state.set_axis((1, 2, 3), (0, 1, 1))
    state.set_method(method)
    decomposition = fr.decompose(state.axis, state.lesson.angle, method, degrees=True)
    count = fr.STEP_COUNTS[method]
    assert panel.list.count() == count + 1
    assert panel.method.currentData() == method
    for k in range(1, count + 1):
        state.set_step(k)
        assert panel.list.currentRow() == k
        step = decomposition.steps[k - 1]
        assert f"Step {k} of {count}: {step.name}" in panel.title.text()
        assert panel.explanation.text() == library_text(step.explanation)
        np.testing.assert_allclose(shown_values(panel.step_matrix, 4, 4), step.matrix, atol=5e-5)
        np.testing.assert_allclose(
            shown_values(panel.product_matrix, 4, 4), decomposition.product(k), atol=5e-5
        )
    assert "P<sub>" in panel.product_heading.text()
    assert "is M, the whole rotation" in panel.check.text()


def test_steps_panel_lists_degenerate_steps_as_identity_with_the_reason(qtbot, state):
    panel = steps_panel(qtbot, state)
    state.set_axis((0, 0, 0), (0, 0, 1))
    titles = [panel.list.item(row).text() for row in range(panel.list.count())]
    assert titles[1].endswith("— identity") and "Translate by −u" in titles[1]
    assert titles[2].endswith("— identity") and "α" in titles[2]
    assert "already lies along +Z" in panel.list.item(3).toolTip()
    assert not titles[4].endswith("— identity")


def test_the_list_of_steps_is_left_alone_while_the_angle_changes(qtbot, state):
    """A list whose text changes is laid out and painted again, 5 ms each frame of a play."""
    panel = steps_panel(qtbot, state)
    state.set_angle(30.0)
    panel.updates.flush()
    titles = [panel.list.item(row).text() for row in range(panel.list.count())]
    changes = []
    panel.list.model().dataChanged.connect(lambda *args: changes.append(args))
    for angle in (31.5, 90.0, 275.25):
        state.set_angle(angle)
        panel.updates.flush()
    assert changes == []
    assert [panel.list.item(row).text() for row in range(panel.list.count())] == titles
    # α and β follow from the axis and keep their numbers; θ's step is named by θ alone.
    assert "°)" in titles[2] and "θ" in titles[4] and "°" not in titles[4]
    # A turn of 0 makes θ's step the identity, which the list says.
    state.set_angle(0.0)
    panel.updates.flush()
    assert panel.list.item(4).text().endswith("— identity")


def test_choosing_a_row_or_a_method_goes_through_the_state(qtbot, state):
    panel = steps_panel(qtbot, state)
    panel.list.setCurrentRow(4)
    assert state.lesson.step == 4
    panel.method.setCurrentIndex(panel.method.findData("frame"))
    assert (state.lesson.method, state.lesson.step) == ("frame", 0)
    assert panel.list.count() == 6


def test_steps_panel_shades_what_the_step_changed(qtbot, state):
    panel = steps_panel(qtbot, state)
    state.set_axis((1, 2, 3), (0, 1, 1))
    state.set_step(2)
    shaded = {(i, j) for i in range(4) for j in range(4) if panel.step_matrix.cells[i][j].shading()}
    assert shaded == {(1, 1), (1, 2), (2, 1), (2, 2)}, "Rx(α) is made of the Y–Z block"
    state.set_step(1)
    shaded = {(i, j) for i in range(4) for j in range(4) if panel.step_matrix.cells[i][j].shading()}
    assert shaded == {(0, 3), (1, 3), (2, 3)}, "a translation is its last column"


def test_steps_panel_shows_the_composites_steps_exactly(qtbot, state):
    panel = steps_panel(qtbot, state)
    panel.show()
    state.set_axis((0, 0, 0), (1, 1, 1))
    state.set_angle(60.0)
    state.set_method("composite")
    panel.exact.setChecked(True)
    state.set_step(3)
    # Step 3 turns about Y by β, cos β = √(2/3): written √6/3, not 0.8165.
    qtbot.waitUntil(lambda: panel.step_matrix.text_at(0, 0) == "√6/3")
    assert panel.step_matrix.text_at(0, 2) == "−√3/3"
    assert panel.exact_note.text() == "The entries are exact."
    state.set_step(7)
    qtbot.waitUntil(lambda: panel.product_matrix.text_at(0, 0) == "2/3")
    assert [panel.product_matrix.text_at(0, j) for j in range(4)] == ["2/3", "−1/3", "2/3", "0"]
    state.set_angle(37.0)
    qtbot.waitUntil(lambda: "θ = 37° is not a multiple of 15°" in panel.exact_note.text())
    assert panel.product_matrix.text_at(0, 3) == "0.0000"
    panel.exact.setChecked(False)
    assert not panel.exact_note.isVisible()


def test_steps_panel_folds_wide_exact_entries_into_a_1024_side_dock(qtbot, state, window_type):
    state.set_axis((1, 2, 3), (1, 1, 1))
    state.set_angle(30.0)
    state.set_method("composite")
    state.set_step(3)
    panel = steps_panel(qtbot, state)
    scroll = in_side_dock(qtbot, panel)
    bar = scroll.horizontalScrollBar()
    qtbot.waitUntil(lambda: bar.maximum() == 0)
    panel.exact.setChecked(True)
    qtbot.waitUntil(lambda: panel.exact_note.text() == "The entries are exact.")
    QApplication.processEvents()
    assert bar.maximum() == 0, (panel.folds.level, panel.minimumSizeHint().width())
    assert not last_columns_outside(scroll, (panel.step_matrix, panel.product_matrix))
    # The whole rotation's M, at step 0, as well.
    state.set_step(0)
    qtbot.waitUntil(lambda: panel.product_matrix.text_at(0, 0) == "(1 + √3)/3")
    QApplication.processEvents()
    assert bar.maximum() == 0, (panel.folds.level, panel.minimumSizeHint().width())
    assert not last_columns_outside(scroll, (panel.product_matrix,))
    # Unticked, the decimals stand unfolded again.
    panel.exact.setChecked(False)
    qtbot.waitUntil(lambda: panel.folds.level == 0)
    assert bar.maximum() == 0


def test_steps_panel_shows_the_frame_methods_steps_exactly_and_right(qtbot, state):
    from tests.app.core.exact_text import value_of

    panel = steps_panel(qtbot, state)
    panel.show()
    state.set_method("frame")
    panel.exact.setChecked(True)
    point = (0.5, 0.0, -1.0)
    for direction in [(1, 0, 0), (0, 0, 1), (1, 1, 0), (1, 1, 1), (1, 2, 2), (2, -1, 2)]:
        state.set_axis(point, direction)
        for degrees in range(0, 360, 15):
            state.set_angle(float(degrees))
            numeric = fr.decompose(fr.Axis(point, direction), degrees, "frame", degrees=True)
            for k in range(1, 6):
                state.set_step(k)
                # Drawn now, not at the pace of a play: 720 lessons.
                panel.updates.flush()
                assert not panel.updates.pending
                assert panel.exact_note.text() == "The entries are exact.", (direction, degrees)
                expected = (
                    (panel.step_matrix, numeric.steps[k - 1].matrix),
                    (panel.product_matrix, numeric.product(k)),
                )
                for view, values in expected:
                    for i in range(4):
                        for j in range(4):
                            text = view.text_at(i, j)
                            assert "." not in text, (direction, degrees, k, text)
                            assert abs(value_of(text) - values[i, j]) < 1e-12, (text, values[i, j])


@pytest.mark.parametrize("step", [0, 2, 7])
def test_steps_panel_explains_alpha_near_the_x_axis_and_not_elsewhere(qtbot, state, step):
    panel = steps_panel(qtbot, state)
    state.set_step(step)
    state.set_axis((0, 0, 0), (1, 1e-12, 0))
    assert panel.gimbal_note.isVisibleTo(panel)
    text = panel.gimbal_note.text()
    # What the code takes here (α = 90°, the direction of (1e-12, 0)) and why R is smooth.
    assert "α is undefined" in text and "α = 90.00°" in text and "1e−12 of |c|" in text
    assert "formula (3) needs only c and θ" in text and "freerot takes α = 0" in text
    state.set_axis((0, 0, 0), (1, 1, 1))
    assert not panel.gimbal_note.isVisibleTo(panel)


def test_steps_panel_gimbal_note_follows_alpha_and_the_derivation(qtbot, state):
    panel = steps_panel(qtbot, state)
    state.set_axis((0, 0, 0), (1, 0, 1e-300))
    assert panel.gimbal_note.isVisibleTo(panel) and "α = 0.00°" in panel.gimbal_note.text()
    state.set_axis((0, 0, 0), (-1, 1e-9, 1e-9))
    assert "α = 45.00°" in panel.gimbal_note.text()
    # The change of frame has no α to explain.
    state.set_method("frame")
    assert not panel.gimbal_note.isVisibleTo(panel)
    state.set_method("composite")
    state.set_axis((0, 0, 0), (1, 0.001, 0))
    assert panel.gimbal_note.isVisibleTo(panel) and "0.001 of |c|" in panel.gimbal_note.text()
    # Past the threshold, 0.01 of |c| from X, the steps are explained as ever.
    state.set_axis((0, 0, 0), (1, 0, 0.02))
    assert not panel.gimbal_note.isVisibleTo(panel)


def _shown_matrix(view):
    return [[float(view.text_at(i, j).replace("−", "-")) for j in range(4)] for i in range(4)]


def test_swap_with_next_shows_where_the_model_ends_up_and_that_it_is_not_the_rotation(qtbot, state):
    panel = steps_panel(qtbot, state)
    state.set_axis((1, -2, 3), (1, 2, 2))
    state.set_angle(50.0)
    assert not panel.swap_view.isVisibleTo(panel)
    state.set_step(0)
    assert not panel.swap_button.isEnabled()
    state.set_step(3)
    assert panel.swap_button.isEnabled() and "Swap with next" in panel.swap_button.text()
    panel.swap_button.click()
    assert state.lesson.swapped == 3
    assert panel.swap_view.isVisibleTo(panel)
    # θ about Z before β about Y: T(u)·Rx(−α)·Rz(θ)·Rx(α)·T(−u), written out.
    alpha, theta = math.atan(2 / 2), math.radians(50.0)
    ca, sa, ct, st = math.cos(alpha), math.sin(alpha), math.cos(theta), math.sin(theta)
    rx = np.array([[1, 0, 0, 0], [0, ca, -sa, 0], [0, sa, ca, 0], [0, 0, 0, 1]])
    rz = np.array([[ct, -st, 0, 0], [st, ct, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    shift = np.eye(4)
    shift[:3, 3] = (1, -2, 3)
    expected = shift @ rx.T @ rz @ rx @ np.linalg.inv(shift)
    np.testing.assert_allclose(_shown_matrix(panel.swap_view.matrix), expected, atol=5e-5)
    assert panel.swap_view.matrix.shaded()
    verdict = panel.swap_view.verdict.text()
    assert "Not the rotation by θ about the axis" in verdict and "another line" in verdict
    assert "order matters" in verdict
    assert "special cases" in panel.swap_view.cases.text()
    assert panel.list.item(3).text().endswith("⇅") and panel.list.item(4).text().endswith("⇅")
    assert not panel.list.item(5).text().endswith("⇅")
    state.set_step(7)
    assert panel.swap_button.isEnabled() and "paper's order" in panel.swap_button.text()
    panel.swap_button.click()
    assert state.lesson.swapped == 0 and not panel.swap_view.isVisibleTo(panel)
    assert not panel.swap_button.isEnabled()
    assert not panel.list.item(3).text().endswith("⇅")


def test_a_swap_that_commutes_names_why_it_is_still_the_rotation(qtbot, state):
    panel = steps_panel(qtbot, state)
    state.set_axis((2, 0, 0), (1, 2, 2))
    state.set_swapped(1)
    verdict = panel.swap_view.verdict.text()
    assert "Still the rotation" in verdict and "steps 1 and 2 commute" in verdict
    assert "along the turn's own axis" in verdict
    assert not panel.swap_view.matrix.shaded()
    state.set_axis((1, 1, 1), (3, 0, 4))
    state.set_swapped(2)
    assert "identity for this axis" in panel.swap_view.verdict.text()


def test_a_steps_context_menu_swaps_it_with_the_next_and_then_restores(qtbot, state):
    panel = steps_panel(qtbot, state)
    for row in (0, 7):
        assert not panel.step_menu(row).actions()[0].isEnabled()
    (swap,) = panel.step_menu(5).actions()
    assert swap.text() == "Swap with next" and swap.isEnabled()
    swap.trigger()
    assert state.lesson.swapped == 5 and panel.swap_view.isVisibleTo(panel)
    (restore,) = panel.step_menu(2).actions()
    assert "paper's order" in restore.text()
    restore.trigger()
    assert state.lesson.swapped == 0
