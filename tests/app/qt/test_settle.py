"""The hold on the scene's painting while presentation is entered and left, on a real desktop.

The scene's view is an OpenGL widget laid into the window's picture when the window
is painted. A window painted while the view was held was laid out without the
scene, and the scene stayed blank after leaving presentation, about one toggle in
ten, until a menu was opened. The keys come from xdotool through openbox, as a
teacher's do (see ``desktop_session``).
"""

import pytest

from tests.app.qt.desktop_session import Desktop, missing_programs

#: Toggles per screen: the blank scene came about once in ten at 1366×768.
ROUNDS = 15


@pytest.fixture(params=[(1024, 768), (1366, 768)], ids=lambda size: f"{size[0]}x{size[1]}")
def desktop(request, tmp_path):
    missing = missing_programs()
    if missing:
        pytest.fail(f"missing {', '.join(missing)}: run scripts/system-deps.sh")
    with Desktop(*request.param, tmp_path) as running:
        yield running


def test_the_scene_shows_after_each_presentation_left_with_esc(desktop):
    for round_ in range(ROUNDS):
        # In, to step 3, undo twice and out, at a teacher's pace on a clicker: the window
        # manager's resizes then fall among the keys.
        desktop.key("F11", "Next", "Next", "Next", delay_ms=250)
        desktop.key("ctrl+z", "ctrl+z", "Escape")
        desktop.wait_for(
            lambda state: not (state["presenting"] or state["playing"] or state["holding"]),
            "the window back and drawn",
        )
        # A turn of 1° and back, which draws the scene twice more and did not bring it back.
        angle = desktop.report()["theta"]
        desktop.key("Right")
        desktop.wait_for(lambda state, a=angle: state["theta"] == a + 1, "a turn of 1°")
        desktop.key("Left")
        state = desktop.wait_for(lambda state, a=angle: state["theta"] == a, "a turn back")
        assert state["scene_colours"] > 2, f"the scene is blank after presentation {round_ + 1}"
