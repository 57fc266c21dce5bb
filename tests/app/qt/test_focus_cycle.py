"""Tab and F6 on classroom screens, with real keys through openbox (see ``desktop_session``)."""


def _focus_is(name):
    return lambda state: state["focus"] == name


def test_tab_goes_from_u_to_c_in_the_bar_on_a_small_screen(desktop):
    desktop.click("u.x")
    desktop.wait_for(_focus_is("u.x"), "u.x to take the click")
    desktop.key("ctrl+a")
    desktop.type("1")
    for field, digit in (("u.y", "2"), ("u.z", "3")):
        desktop.key("Tab")
        desktop.wait_for(_focus_is(field), f"Tab to reach {field}")
        desktop.type(digit)
    for field in ("c.x", "c.y", "c.z"):
        desktop.key("Tab")
        desktop.wait_for(_focus_is(field), f"Tab to reach {field}")
    desktop.wait_for(lambda state: state["u"] == [1.0, 2.0, 3.0], "u = (1, 2, 3)")


def test_f6_into_the_bar_then_tab_reaches_u(desktop):
    desktop.wait_for(_focus_is("scene"), "the scene to hold the keys at start")
    desktop.key("F6")
    desktop.wait_for(lambda state: state["focus"].startswith("controls:"), "F6 to the bar")
    desktop.key("Tab")
    desktop.wait_for(_focus_is("u.x"), "Tab to reach u.x")


#: The panes F6 visits after the scene, by their docks' names.
PANES = ("controls", "steps", "frame", "plane", "errata", "practice", "matrix", "compare")


def test_a_whole_lesson_from_the_keyboard(desktop):
    """Set u, c and θ, play, step, visit every panel, present and leave: no mouse."""
    desktop.wait_for(_focus_is("scene"), "the scene to hold the keys at start")
    desktop.key("F6", "Tab")
    desktop.wait_for(_focus_is("u.x"), "F6 and Tab to u.x")
    # Each field's value typed, then Tab to the next field.
    for text, field in (("1", "u.y"), ("2", "u.z"), ("0.5", "c.x"), ("0", "c.y"), ("0", "c.z")):
        desktop.type(text)
        desktop.key("Tab")
        desktop.wait_for(_focus_is(field), f"Tab to {field}")
    desktop.type("1")
    # Past the presets X, Y, Z, (1, 1, 1) and "Through two points…" to θ.
    desktop.key(*["Tab"] * 6)
    desktop.wait_for(_focus_is("theta"), "Tab to θ")
    desktop.type("90")
    desktop.key("Return")
    desktop.wait_for(
        lambda state: (
            state["focus"] == "scene"
            and state["theta"] == 90.0
            and state["u"] == [1.0, 2.0, 0.5]
            and state["c"] == [0.0, 0.0, 1.0]
        ),
        "u = (1, 2, 0.5), c = (0, 0, 1), θ = 90° and the keys back in the scene",
    )
    desktop.key("space")
    desktop.wait_for(lambda state: state["playing"], "Space to play")
    desktop.wait_for(lambda state: not state["playing"], "the play to end")
    for step in (1, 2, 3):
        desktop.key("Next")
        desktop.wait_for(
            lambda state, s=step: state["step"] == s and not state["playing"],
            f"Page Down to step {step}, run",
        )
    for pane in PANES:
        desktop.key("F6")
        desktop.wait_for(lambda state, p=pane: state["focus"].startswith(f"{p}:"), f"F6 to {pane}")
    desktop.key("F6")
    desktop.wait_for(_focus_is("scene"), "F6 back to the scene")
    desktop.key("F11")
    desktop.wait_for(lambda state: state["presenting"], "F11 to present")
    desktop.key("l")
    desktop.wait_for(lambda state: state["large"] == "steps", "L to show the steps large")
    desktop.key("Escape")
    desktop.wait_for(
        lambda state: not (state["presenting"] or state["holding"]) and state["scene_colours"] > 2,
        "Esc back to the window, with the scene",
    )
