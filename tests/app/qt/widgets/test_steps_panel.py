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
