"""The mistake panel: the wrong matrix beside the right one, marked, or why they agree."""

import numpy as np
import pytest

from app.core import mistakes
from app.qt.widgets.mistake_panel import MISTAKE_STRINGS, MistakePanel
from tests.app.core.paper_factors import independent_wrong, right


def shown(view):
    return np.array(
        [[float(view.text_at(i, j).replace("−", "-")) for j in range(4)] for i in range(4)]
    )


def marked(view):
    return {(i, j) for i in range(4) for j in range(4) if view.cells[i][j].shading()}


@pytest.fixture
def panel(qtbot, state):
    made = MistakePanel(state)
    qtbot.addWidget(made)
    made.show()
    return made


def test_the_wrong_matrix_stands_beside_the_right_one_marked_where_they_differ(qtbot, panel, state):
    state.set_axis((1.0, -2.0, 0.5), (1.0, 2.0, 3.0))
    state.set_angle(50.0)
    state.set_mistake("undo-order")
    qtbot.waitUntil(lambda: panel.reading is not None)
    expected = independent_wrong("undo-order", (1.0, -2.0, 0.5), (1.0, 2.0, 3.0), 50.0)
    np.testing.assert_allclose(shown(panel.wrong), expected, atol=5e-5)
    np.testing.assert_allclose(
        shown(panel.right), right((1.0, -2.0, 0.5), (1, 2, 3), 50.0), atol=5e-5
    )
    assert marked(panel.wrong) == marked(panel.right) == set(panel.reading.differing) != set()
    assert not panel.matrices.isHidden()
    assert "undone in the wrong order" in panel.title.text()
    assert panel.chooser.currentData() == "undo-order"


def test_a_mistake_right_for_this_axis_says_so_instead_of_showing_two_equal_matrices(
    qtbot, panel, state
):
    state.set_axis((0.0, 0.0, 0.0), (0.0, 1.0, 2.0))
    state.set_mistake("origin")
    qtbot.waitUntil(lambda: panel.reading is not None)
    assert panel.reading.same_as_right
    assert panel.matrices.isHidden()
    assert panel.verdict.text().startswith("For this axis this mistake gives the right matrix: ")


def test_choosing_in_the_panel_changes_the_lesson_and_none_clears_it(qtbot, panel, state):
    index = panel.chooser.findData("inverse")
    panel.chooser.setCurrentIndex(index)
    panel.chooser.activated.emit(index)
    assert state.lesson.mistake == "inverse"
    panel.chooser.activated.emit(0)
    assert state.lesson.mistake is None
    qtbot.waitUntil(lambda: panel.matrices.isHidden())


def test_turn_order_asks_for_the_second_turn_and_uses_it_when_given(qtbot, state):
    second = mistakes.Turn((0.0, 1.0, 1.0), (0.0, 0.0, 1.0), 70.0)
    turns = {"second": None}
    made = MistakePanel(state, second_turn=lambda: turns["second"])
    qtbot.addWidget(made)
    made.show()
    state.set_mistake("turn-order")
    qtbot.waitUntil(lambda: "needs a second turn" in made.verdict.text())
    turns["second"] = second
    state.set_angle(40.0)
    qtbot.waitUntil(lambda: made.reading is not None)
    first = right(state.lesson.point, state.lesson.direction, 40.0)
    m2 = right(second.point, second.direction, second.degrees)
    np.testing.assert_allclose(shown(made.wrong), first @ m2, atol=5e-5)
    np.testing.assert_allclose(shown(made.right), m2 @ first, atol=5e-5)


def test_every_mistakes_words_are_marked_for_the_translation():
    from app.qt.i18n import template

    for each in mistakes.MISTAKES:
        for text in (each.title, each.explanation, each.same_when, each.formula):
            assert template(text)[0] in MISTAKE_STRINGS, text


def test_the_title_stands_as_a_heading_and_a_list_entry_capitalised(qtbot, panel, state):
    state.set_mistake("origin")
    qtbot.waitUntil(lambda: "origin" in panel.title.text())
    heading = "Rotating about the origin instead of about the axis through u"
    assert panel.title.text() == f"<b>{heading}</b>"
    assert panel.chooser.itemText(panel.chooser.findData("origin")) == heading
    # A symbol opening a title keeps its case: c is the axis's direction.
    state.set_mistake("not-unit")
    qtbot.waitUntil(lambda: "unit vector" in panel.title.text())
    assert panel.title.text().startswith("<b>c not made a unit vector")


def test_the_chinese_titles_read_as_they_are_translated(qtbot, state):
    from PySide6.QtCore import QCoreApplication

    from app.qt.i18n import LIBRARY, Translations

    translations = Translations()
    assert translations.install("zh_CN")
    try:
        made = MistakePanel(state)
        qtbot.addWidget(made)
        made.show()
        state.set_mistake("inverse")
        chinese = QCoreApplication.translate(LIBRARY, mistakes.mistake("inverse").title)
        assert chinese.startswith("逆旋转")
        qtbot.waitUntil(lambda: chinese in made.title.text())
        assert made.chooser.itemText(made.chooser.findData("inverse")) == chinese
    finally:
        translations.remove()
