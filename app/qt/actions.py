"""The window's actions as data: each a row of text, keys and handler, built into a menu.

The texts are the window's own (the ``MainWindow`` context of the translation), marked with
``QT_TRANSLATE_NOOP("MainWindow", …)`` where the tables are written and translated here
when the actions are built, so that the menus read the same in every language wherever
their tables live.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

from PySide6.QtCore import QCoreApplication
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QMenu, QWidget

#: The translation context of the window's menus.
CONTEXT = "MainWindow"


@dataclass(frozen=True)
class ActionSpec:
    """One menu entry.

    Attributes
    ----------
    text : str
        The untranslated text, marked for the ``MainWindow`` context (which PySide's
        stubs type as ``object``).
    handler : callable
        Called with the action's ``triggered`` argument (checked or not).
    keys : sequence of str
        Its shortcuts, the first the one the menu shows; none for an entry without a key.
    name : str, optional
        The name the built action is returned under.
    checkable : bool
        Whether it is a toggle.
    follows : {"triggered", "toggled"}
        The signal ``handler`` is connected to: ``toggled`` also tells it of a toggle set
        from the code, ``triggered`` only of the user's.
    """

    text: object
    handler: Callable[..., object]
    keys: Sequence[str] = ()
    name: str | None = None
    checkable: bool = False
    follows: str = "triggered"


#: A line between entries, in a table of :class:`ActionSpec`.
SEPARATOR = None


def translated(text: object) -> str:
    """``text`` in the language installed, from the window's context."""
    return QCoreApplication.translate(CONTEXT, str(text))


def build_action(owner: QWidget, spec: ActionSpec) -> QAction:
    """The action of ``spec``, held by ``owner`` so that its keys work while menus are closed."""
    action = QAction(translated(spec.text), owner)
    if spec.keys:
        action.setShortcuts([QKeySequence(key) for key in spec.keys])
    action.setCheckable(spec.checkable)
    signal = action.toggled if spec.follows == "toggled" else action.triggered
    signal.connect(spec.handler)
    owner.addAction(action)
    return action


def add_actions(
    owner: QWidget, menu: QMenu, specs: Iterable[ActionSpec | None]
) -> dict[str, QAction]:
    """Build each of ``specs`` into ``menu`` (a separator for None); the named ones by name."""
    named: dict[str, QAction] = {}
    for spec in specs:
        if spec is None:
            menu.addSeparator()
            continue
        action = build_action(owner, spec)
        menu.addAction(action)
        if spec.name is not None:
            named[spec.name] = action
    return named
