"""Menus built from tables of actions: order, separators, keys, the signal a toggle follows."""

from PySide6.QtWidgets import QMenu, QWidget

from app.qt.actions import SEPARATOR, ActionSpec, add_actions


def test_a_table_builds_its_menu_in_order_with_its_separators_keys_and_names(qtbot):
    owner = QWidget()
    qtbot.addWidget(owner)
    menu = QMenu(owner)
    calls = []
    named = add_actions(
        owner,
        menu,
        [
            ActionSpec("Open", lambda: calls.append("open"), ("Ctrl+O",)),
            SEPARATOR,
            ActionSpec("Larger", lambda: calls.append("larger"), ("Ctrl++", "Ctrl+="), name="big"),
        ],
    )
    entries = [("----" if a.isSeparator() else a.text()) for a in menu.actions()]
    assert entries == ["Open", "----", "Larger"]
    assert [k.toString() for k in named["big"].shortcuts()] == ["Ctrl++", "Ctrl+="]
    assert list(named) == ["big"]
    # Held by the owner too, so that the keys work while the menu is closed.
    assert named["big"] in owner.actions()
    menu.actions()[0].trigger()
    named["big"].trigger()
    assert calls == ["open", "larger"]


def test_a_toggle_follows_the_signal_its_row_names(qtbot):
    owner = QWidget()
    qtbot.addWidget(owner)
    told = {"toggled": [], "triggered": []}
    named = add_actions(
        owner,
        QMenu(owner),
        [
            ActionSpec(
                "A",
                lambda on: told["toggled"].append(on),
                name="a",
                checkable=True,
                follows="toggled",
            ),
            ActionSpec("B", lambda on: told["triggered"].append(on), name="b", checkable=True),
        ],
    )
    assert named["a"].isCheckable() and named["b"].isCheckable()
    named["a"].setChecked(True)
    named["b"].setChecked(True)
    assert told == {"toggled": [True], "triggered": []}, "set from the code, only toggled tells"
    named["b"].trigger()
    assert told["triggered"] == [False]
