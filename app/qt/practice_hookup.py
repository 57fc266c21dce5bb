"""The Practice panel as the window builds it: its backwards exercises drawn in the scene.

The panel poses the exercise; what the scene shows of it (p, the landing, the
pose to reach) and the Mistakes panel a matched mistake opens are the window's,
so they are wired here rather than in the panel, which knows neither.
"""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QMainWindow

from app.qt.backwards_practice import BackwardsPractice, BackwardsScene
from app.qt.colours import Colours
from app.qt.documents import LessonDocument
from app.qt.mistakes_menu import MistakesMenu
from app.qt.scene_view import SceneView
from app.qt.state import RotationState
from app.qt.widgets.practice_panel import PracticePanel
from app.scene.scene import Scene

#: The decimals a marked point's coordinates are rounded to, so that p is worked by hand.
MARKED_DECIMALS = 1


def practice_panel(
    window: QMainWindow, state: RotationState, colours: Colours, view: SceneView
) -> PracticePanel:
    """The Practice panel of ``window``, its backwards exercises shown in ``view``'s scene.

    Parameters
    ----------
    window : QMainWindow
        The panel's parent, whose Common mistakes menu opens its panel for a matched mistake.
    state : RotationState
    colours : Colours
    view : SceneView
        The scene kept showing the lesson, and drawn again by it.
    """
    panel = PracticePanel(state, parent=window, colours=colours)
    scene = view.scene
    shown = BackwardsScene(scene, view.render_soon.request, panel)
    backwards = panel.backwards
    backwards.shown.connect(shown.show_exercise)
    backwards.landing_typed.connect(shown.show_landing)
    backwards.marked_point = lambda: marked_point(scene)
    backwards.mistake_requested.connect(lambda _name: _open_mistakes(window))
    # The window makes its document after its panels: found once an exercise is posed.
    backwards.shown.connect(lambda *_: _follow_opened_lessons(window, backwards))
    return panel


def _follow_opened_lessons(window: QMainWindow, backwards: BackwardsPractice) -> None:
    """Have a lesson opened from a file end the loan, so that no exercise gives back over it."""
    document = window.findChild(LessonDocument)
    if isinstance(document, LessonDocument):
        document.opened.connect(backwards.lesson_opened, Qt.ConnectionType.UniqueConnection)


def marked_point(scene: Scene) -> tuple[float, float, float] | None:
    """A point of the model shown, in round numbers: the one farthest along +X (a nose, a tip).

    None without a model; the exercise then marks one of its own.
    """
    mesh = scene.mesh
    if mesh is None or mesh.n_points == 0:
        return None
    points = np.asarray(mesh.points, dtype=np.float64)
    x, y, z = (round(float(v), MARKED_DECIMALS) for v in points[int(np.argmax(points[:, 0]))])
    return (x + 0.0, y + 0.0, z + 0.0)  # + 0.0: no −0 in the statement


def _open_mistakes(window: QMainWindow) -> None:
    """Show the Mistakes panel, as choosing the mistake from its menu does."""
    menu = window.findChild(MistakesMenu)
    if isinstance(menu, MistakesMenu):
        menu.show_panel()
