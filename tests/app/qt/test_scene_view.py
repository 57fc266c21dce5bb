"""The scene kept showing the lesson: here, the frames of α's sweep through a jump."""

import math

import numpy as np


def _arc_degrees(window):
    points = np.asarray(window.scene.actors["arc_alpha"].mapper.dataset.points)
    first, last = points[0], points[-1]
    return math.degrees(math.atan2(np.cross(first, last)[0], first @ last))


def test_the_window_draws_alpha_s_sweep_until_the_arc_stands_at_the_new_alpha(window, qtbot):
    window.state.set_method("composite")
    window.state.set_axis((0.0, 0.0, 0.0), (1.0, 0.02, 0.02))
    window.state.set_step(2)
    qtbot.waitUntil(lambda: abs(_arc_degrees(window) - 45.0) < 1e-6)
    drawn = window.render_soon.count
    window.state.set_axis((0.0, 0.0, 0.0), (1.0, 0.02, -0.02))
    label = window.scene.labels.actor("angle_1")
    assert label.GetInput() == "α jumped −90.0°\n(c near X)"
    # The arc stands at 45° still, and the frames that follow carry it to −45°.
    qtbot.waitUntil(lambda: abs(_arc_degrees(window) + 45.0) < 1e-6, timeout=10_000)
    assert window.render_soon.count >= drawn + 2, "frames on the way, not one snap"
    assert not window.scene.alpha_sweep.sweeping
