"""The steps panel on a bare RotationState: each step, the product so far, exact entries."""

import pytest


def steps_panel(qtbot, state):
    from app.qt.animation import StepPlayer
    from app.qt.widgets.steps_panel import StepsPanel

    player = StepPlayer(state)
    panel = StepsPanel(state, player)
    qtbot.addWidget(panel)
    return panel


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
    import math

    import numpy as np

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
