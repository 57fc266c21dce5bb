"""Beyond the paper ▸ Common mistakes, in the window: the menu, the panel and the ghost."""

import numpy as np

from app.core import mistakes
from tests.app.core.paper_factors import independent_wrong


def _submenu(window):
    beyond = window.menu_bar.menus["Beyond"]
    found = [a.menu() for a in beyond.actions() if a.menu() is not None]
    assert len(found) == 1
    return found[0]


def test_the_menu_lists_none_and_every_mistake_and_follows_the_lesson(window):
    menu = _submenu(window)
    assert menu.title().replace("&", "") == "Common mistakes"
    texts = [a.text().replace("&", "") for a in menu.actions()]
    assert texts[0] == "None" and len(texts) == 1 + len(mistakes.MISTAKES)
    # Alone in a list, a title is capitalised.
    assert texts[1] == "Rotating about the origin instead of about the axis through u"
    window.state.set_mistake("inverse")
    assert window.menu_bar.mistakes.actions["inverse"].isChecked()
    window.state.set_mistake(None)
    assert window.menu_bar.mistakes.actions[None].isChecked()


def test_choosing_a_mistake_draws_its_ghost_opens_its_panel_and_undo_takes_it_back(window, qtbot):
    window.state.set_axis((0.5, -0.2, 0.3), (1, 2, 3))
    window.state.set_angle(50.0)
    window.menu_bar.mistakes.actions["ry-sign"].trigger()
    lesson = window.state.lesson
    assert lesson.mistake == "ry-sign"
    dock = window.menu_bar.mistakes.dock
    qtbot.waitUntil(dock.isVisible)
    panel = dock.widget().content
    qtbot.waitUntil(lambda: panel.reading is not None)
    expected = independent_wrong("ry-sign", lesson.point, lesson.direction, lesson.angle)
    np.testing.assert_allclose(panel.reading.wrong, expected, atol=1e-12)
    ghost = window.scene.actors["mistake_ghost"]
    qtbot.waitUntil(ghost.GetVisibility)
    np.testing.assert_allclose(ghost.user_matrix, expected, atol=1e-12)
    window.history.stack.undo()
    assert window.state.lesson.mistake is None
    qtbot.waitUntil(lambda: not ghost.GetVisibility())
    assert window.menu_bar.mistakes.actions[None].isChecked()


def test_turn_order_takes_the_two_turns_panels_second_turn(window, qtbot):
    two = window.two_turns
    two.show()
    for box, value in zip(two.point, (0.0, 1.0, 1.0), strict=True):
        box.setValue(value)
    for box, value in zip(two.direction, (0.0, 0.0, 1.0), strict=True):
        box.setValue(value)
    two.angle.setValue(70.0)
    window.menu_bar.mistakes.actions["turn-order"].trigger()
    panel = window.menu_bar.mistakes.dock.widget().content
    qtbot.waitUntil(lambda: panel.reading is not None)
    first = window.state.lesson
    m1 = mistakes.Turn(first.point, first.direction, first.angle).matrix
    m2 = mistakes.Turn((0.0, 1.0, 1.0), (0.0, 0.0, 1.0), 70.0).matrix
    np.testing.assert_allclose(panel.reading.wrong, m1 @ m2, atol=1e-12)
    np.testing.assert_allclose(panel.reading.right, m2 @ m1, atol=1e-12)
