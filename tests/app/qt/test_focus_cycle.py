"""Tab and F6 on classroom screens, with real keys through openbox (see ``desktop_session``)."""

import pytest

from tests.app.qt.desktop_session import Desktop, missing_programs

#: The screens below the wide layout's width, where the axis and angle bar has no title.
SMALL_SCREENS = [(1024, 768), (1366, 768)]


@pytest.fixture(params=SMALL_SCREENS, ids=lambda size: f"{size[0]}x{size[1]}")
def desktop(request, tmp_path):
    missing = missing_programs()
    if missing:
        pytest.fail(f"missing {', '.join(missing)}: run scripts/system-deps.sh")
    with Desktop(*request.param, tmp_path) as running:
        yield running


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
