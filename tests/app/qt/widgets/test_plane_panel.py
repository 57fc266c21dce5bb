"""The plane panel on a bare RotationState: section 1's numbers from the library."""

import numpy as np

import freerot as fr
from app.qt.controls.numbers import number


def test_the_plane_panel_shows_section_1_numbers_from_the_library(qtbot, state):
    from app.qt.widgets.plane_panel import PlanePanel

    state.set_lesson(state.lesson.replace(point=(1, 2, 3), direction=(0, 1, 1), angle=50.0))
    state.set_orbit_point((2.0, -1.0, 0.5))
    panel = PlanePanel(state)
    qtbot.addWidget(panel)
    panel.show()
    frame = fr.frame_from_axis(state.axis.direction)
    x = frame.T @ (np.array([2.0, -1.0, 0.5]) - np.array([1.0, 2.0, 3.0]))
    x_turned, y_turned = fr.rotate_2d(x[0], x[1], 50.0, degrees=True)
    assert f"= <b>{number(x_turned)}</b>" in panel.numbers.text()
    assert f"= <b>{number(y_turned)}</b>" in panel.numbers.text()
    np.testing.assert_allclose(panel.turn.turned, (x_turned, y_turned), atol=0)
    assert panel.turn.difference < 1e-14
    state.set_angle(-120.0)
    x_turned, _ = fr.rotate_2d(x[0], x[1], -120.0, degrees=True)
    # Shown, it redraws at the next turn of the event loop, once for a burst of changes.
    qtbot.waitUntil(lambda: f"= <b>{number(x_turned)}</b>" in panel.numbers.text(), timeout=2000)
