"""Presentation entered and left, and its panels shown large, on a real desktop.

The scene's view is an OpenGL widget laid into the window's picture when the window
is painted. A window painted while the view was held was laid out without the
scene, and the scene stayed blank after leaving presentation, about one toggle in
ten, until a menu was opened. The keys come from xdotool through openbox, as a
teacher's do (see ``desktop_session``).
"""

#: Toggles per screen: the blank scene came about once in ten at 1366×768.
ROUNDS = 15


def test_the_scene_shows_after_each_presentation_left_with_esc(desktop):
    # The window's size outside presentation, which it must have again after each.
    normal = desktop.report()["size"]
    for round_ in range(ROUNDS):
        # In, to step 3, undo twice and out, at a teacher's pace on a clicker: the window
        # manager's resizes then fall among the keys.
        desktop.key("F11", "Next", "Next", "Next", delay_ms=250)
        desktop.key("ctrl+z", "ctrl+z", "Escape")
        # The hold can end before the window manager has given the window its size back
        # (the hold waits only for the resizes that have come): until then nothing holds
        # or settles, and the window, still full screen, looked back and drawn.
        desktop.wait_for(
            lambda state: (
                state["size"] == normal
                and not (
                    state["presenting"]
                    or state["playing"]
                    or state["holding"]
                    or state["layout_busy"]
                )
            ),
            "the window back at its size, laid out and drawn",
        )
        # A turn of 1° and back, which draws the scene twice more and did not bring it back.
        angle = desktop.report()["theta"]
        desktop.key("Right")
        desktop.wait_for(lambda state, a=angle: state["theta"] == a + 1, "a turn of 1°")
        desktop.key("Left")
        state = desktop.wait_for(lambda state, a=angle: state["theta"] == a, "a turn back")
        assert state["scene_colours"] > 2, f"the scene is blank after presentation {round_ + 1}"


def test_each_panel_can_be_presented_large_and_the_steps_digits_read_from_the_back(desktop):
    # A test of presentation.py driven as a teacher does; it shares this file's desktops.
    from app.qt.presentation import FILLED, LARGE_PANELS, LEGIBLE_TYPE

    desktop.key("F11")
    for step in (1, 2, 3):
        desktop.key("Next")
        desktop.wait_for(lambda state, s=step: state["step"] == s and not state["playing"])
    for name in LARGE_PANELS:
        desktop.key("l")
        state = desktop.wait_for(
            lambda state, n=name: (
                state["large"] == n
                and list(state["type_sizes"]) == [n]
                and not (state["holding"] or state["fitting"])
            ),
            f"{name} large",
        )
        # Every panel's digits, measured on its labels, fields and buttons, not only the
        # type it was fitted to: the matrix panel's were 17 points, frame A's 16.
        assert state["digit_points"][name] >= LEGIBLE_TYPE, (name, state["digit_points"])
        assert state["cut"][name] == [], (name, state["cut"])
        if name == "steps":
            # S₃ and P₃, which were 8 pixels high beside the scene.
            assert state["step_digit_points"] >= LEGIBLE_TYPE, state
            desktop.key("ctrl+plus")
            desktop.wait_for(lambda state: state["type_offset"] == 2, "Ctrl + to take")
            # Back, so that each panel after is measured at the type it was fitted to.
            desktop.key("ctrl+minus")
            desktop.wait_for(lambda state: state["type_offset"] == 0, "Ctrl − to take")
    desktop.key("l")
    state = desktop.wait_for(
        lambda state: (
            state["large"] is None
            and len(state["type_sizes"]) == 2
            and not (state["holding"] or state["fitting"])
        )
    )
    # Beside the scene the steps' digits were 10 points with the column's lower half empty,
    # and R and M's 12: now R and M fill the column under the steps, in larger type.
    assert state["filled"]["steps"] >= FILLED, state["filled"]
    assert min(state["digit_points"].values()) >= 13, state["digit_points"]
    assert state["cut"] == {"steps": [], "matrix": []}, state["cut"]
    desktop.key("Escape")
    desktop.wait_for(lambda state: not state["presenting"] and not state["holding"])


def test_draw_soon_draws_once_at_the_next_turn_however_often_asked(qtbot):
    from PySide6.QtCore import QObject

    from app.qt.settle import DrawSoon

    owner = QObject()
    drawn = []
    soon = DrawSoon(owner, lambda: drawn.append(len(drawn)))
    for _ in range(50):
        soon.request()
    assert soon.pending and not drawn, "nothing is drawn in the turn that asks"
    qtbot.waitUntil(lambda: not soon.pending, timeout=2000)
    assert drawn == [0] and soon.count == 1
    soon.request()
    soon.flush()
    assert drawn == [0, 1] and not soon.pending, "a flush draws at once what waits"
    soon.flush()
    assert drawn == [0, 1], "and nothing when nothing waits"


def test_draw_soon_draws_at_each_request_while_asked_to_draw_at_once(qtbot):
    from PySide6.QtCore import QObject

    from app.qt.settle import DrawSoon

    owner = QObject()
    playing = [True]
    drawn = []
    soon = DrawSoon(owner, lambda: drawn.append(len(drawn)), lambda: playing[0])
    soon.request()
    soon.request()
    assert drawn == [0, 1] and not soon.pending, "a play's ticks are drawn as they come"
    playing[0] = False
    soon.request()
    soon.request()
    assert drawn == [0, 1] and soon.pending
    qtbot.waitUntil(lambda: not soon.pending, timeout=2000)
    assert drawn == [0, 1, 2]
