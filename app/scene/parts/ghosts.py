"""The ghosts: the start pose, the errata's printed formula's and a mistake's. No Qt.

A ghost is faint and translucent, and told from the model by a word as well.
Its lighter copy looks the same as the model, and a translucent million
triangles would cost as much as the model again; while the scene moves it
draws a fainter copy still, through a mapper of its own, so that a switch
uploads nothing.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pyvista as pv
from numpy.typing import NDArray
from vtkmodules.vtkRenderingCore import vtkPolyDataMapper

from app.core.palette import Palette
from app.scene.parts.base import Part, Stage

FloatArray = NDArray[np.float64]

#: The labels of the ghosts' words: the start pose, the printed formula, a mistake, and
#: two steps swapped.
GHOST_WORDS = ("ghost_0", "wrong_0", "mistake_0", "swapped_0")


class GhostPart(Part):
    """One ghost of the model and its word.

    Parameters
    ----------
    stage : Stage
    role : str
        ``"ghost"`` (the start pose), ``"wrong_ghost"`` (the printed formula's pose) or
        ``"mistake_ghost"`` (a common mistake's pose, in the errata ghost's colour).
    words : str
        The key of its word among the labels: ``"ghost"``, ``"wrong"`` or ``"mistake"``.
    opacity : float
    group : str or None
        Its motion group: None for one that stays at rest.
    """

    def __init__(
        self, stage: Stage, role: str, words: str, opacity: float, group: str | None
    ) -> None:
        super().__init__(stage)
        self.role, self.words, self.opacity, self.group = role, words, opacity, group
        self.roles = (role, f"label_{words}_0")
        self._mappers: tuple[Any, Any] | None = None

    def build(self, shadow: pv.PolyData, faint: pv.PolyData | None, colour: str) -> None:
        """Make the ghost of ``shadow``; ``faint``, if any, is drawn instead while moving."""
        self.remove(self.role)
        actor = self.add(self.role, shadow, colour, self.group, opacity=self.opacity)
        self._mappers = None
        if faint is not None:
            mapper = vtkPolyDataMapper()
            mapper.SetInputData(faint)
            mapper.ScalarVisibilityOff()
            self._mappers = (actor.GetMapper(), mapper)

    def set_words(self, point: FloatArray, text: str) -> None:
        """Its word at ``point``: the model's point farthest from the axis, where poses part."""
        self.set_labels(self.words, point[None, :], [text], (self.stage.text_colour,))

    def set_moving(self, moving: bool) -> None:
        """Draw the fainter copy while the scene moves, the ghost itself at rest."""
        if self._mappers is not None:
            rest, faint = self._mappers
            self.stage.actors[self.role].SetMapper(faint if moving else rest)

    def colours(self, palette: Palette) -> dict[str, str]:
        """The ghost in its colour in ``palette``."""
        colour = palette.ghost if self.role == "ghost" else palette.wrong_ghost
        return {self.role: colour}

    def follow(self, shown: bool, matrix: FloatArray) -> None:
        """Show the ghost and its word where ``matrix`` puts them, or hide both."""
        self.show(shown)
        label = self.stage.actors.get(f"label_{self.words}_0")
        if label is not None:
            label.SetVisibility(shown)
        if shown:
            self.stage.labels.move(f"{self.words}_", matrix)
