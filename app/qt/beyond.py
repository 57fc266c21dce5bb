"""Beyond the paper: the "Two turns make one" panel and the "From matrix to axis" dialog."""

from __future__ import annotations

import functools

from PySide6.QtWidgets import QDockWidget, QMainWindow

from app.qt.layout import LayoutPolicy
from app.qt.mistakes_menu import MistakesMenu
from app.qt.state import RotationState
from app.qt.two_turns import MatrixToAxisDialog, TwoTurnsPanel
from app.scene.scene import Scene
from app.scene.screw_display import ScrewDisplay


class BeyondDialogs:
    """The window's Beyond menu: each of its dialogs built when first asked for.

    At start they would cost 20 ms of the window's build for what most lessons never open.

    Parameters
    ----------
    state : RotationState
    scene : Scene
        Where the screw axis they find is drawn.
    window : QMainWindow
        Their parent; the panel is docked in it.
    beside : QDockWidget
        The dock the panel is tabbed with, beside the scene.
    layout_policy : LayoutPolicy
        Which fits the tabs' titles again once the panel is there.
    """

    def __init__(
        self,
        state: RotationState,
        scene: Scene,
        window: QMainWindow,
        beside: QDockWidget,
        layout_policy: LayoutPolicy,
    ) -> None:
        self.state = state
        self.window = window
        self.beside = beside
        self.layout_policy = layout_policy
        self.screw_display = ScrewDisplay(scene)

    @functools.cached_property
    def two_turns(self) -> TwoTurnsPanel:
        """The "Two turns make one" panel, tabbed with the steps beside the scene."""
        panel = TwoTurnsPanel(self.state, self.screw_display, self.window, beside=self.beside)
        menu = self.window.findChild(MistakesMenu)
        if menu is not None:
            # The Mistakes panel's turn-order mistake follows the M₂ typed here.
            menu.follow_second_turn(panel)
        return panel

    @functools.cached_property
    def matrix_to_axis(self) -> MatrixToAxisDialog:
        """The "From matrix to axis" dialog."""
        return MatrixToAxisDialog(self.state, self.screw_display, self.window)

    def show_two_turns(self) -> None:
        """Show the "Two turns make one" panel."""
        self.two_turns.show()
        self.layout_policy.fit_tabs_later()

    def show_matrix_to_axis(self) -> None:
        """Show the "From matrix to axis" dialog."""
        self.matrix_to_axis.show()
