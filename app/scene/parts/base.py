"""What every part of the scene shares: the stage it draws on, and how it adds an actor. No Qt."""

from __future__ import annotations

import contextlib
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pyvista as pv
from numpy.typing import NDArray

from app.core.palette import Palette, readable
from app.scene.actors import PartActor, surface_actor
from app.scene.labels import ScreenLabels
from app.scene.motion import Motion

FloatArray = NDArray[np.float64]

#: Which labels are placed first, and so stay nearest their points, by group.
LABEL_PRIORITY = {"angle": 0, "frame": 1, "probe": 1, "world": 2, "guide": 3, "fixed": 4}


@dataclass
class Stage:
    """Where the parts draw, and what they share.

    Attributes
    ----------
    plotter : pyvista.BasePlotter
        Its renderer holds every actor.
    labels : ScreenLabels
    motion : Motion
    actors : dict of str to actor
        Every actor by role, the scene's registry.
    background : str
        The background's colour.
    text_colour : str
        The colour of words, as the theme sets it.
    font : str or None
        A font with every letter of the interface's language, for CJK labels.
    """

    plotter: pv.BasePlotter
    labels: ScreenLabels
    motion: Motion
    actors: dict[str, Any] = field(default_factory=dict)
    background: str = "white"
    text_colour: str = "black"
    font: str | None = None


class Part:
    """Actors the scene draws as one thing, each built once and then only moved.

    Parameters
    ----------
    stage : Stage
    """

    #: The roles of the part's actors.
    roles: tuple[str, ...] = ()

    def __init__(self, stage: Stage) -> None:
        self.stage = stage

    def add(
        self, role: str, mesh: pv.PolyData, colour: str, group: str | None = None, **style: Any
    ) -> PartActor:
        """Give ``role``'s actor a new mesh, making the actor (in ``group``) the first time.

        Its style is set when it is made; a later palette recolours it through
        :meth:`recolour`.
        """
        actor = self.stage.actors.get(role)
        if actor is None:
            actor = surface_actor(mesh, colour, **style)
            if group is not None:
                # The group's one matrix: a new angle updates it, never the actor.
                actor.SetUserMatrix(self.stage.motion.matrix(group))
                actor.source = self.stage.motion.source(group)
            self.stage.plotter.renderer.AddActor(actor)
            self.stage.actors[role] = actor
        else:
            actor.GetMapper().SetInputData(mesh)
        return actor

    def remove(self, role: str) -> None:
        """Take ``role``'s actor off the stage, if it is there."""
        actor = self.stage.actors.pop(role, None)
        if actor is not None:
            self.stage.plotter.renderer.RemoveActor(actor)

    def colours(self, palette: Palette) -> dict[str, str]:
        """The colour of each of the part's actors in ``palette``."""
        return {}

    def recolour(self, palette: Palette) -> None:
        """Draw the part's actors in ``palette``."""
        for role, colour in self.colours(palette).items():
            actor = self.stage.actors.get(role)
            if actor is not None:
                actor.GetProperty().SetColor(pv.Color(colour).float_rgb)

    def show(self, visible: bool) -> None:
        """Show or hide every actor of the part."""
        for role in self.roles:
            actor = self.stage.actors.get(role)
            if actor is not None:
                actor.SetVisibility(visible)

    def set_labels(
        self, group: str, points: FloatArray, texts: list[str], colours: tuple[str, ...]
    ) -> None:
        """Labels at 3D points, one text actor per label so that each keeps its colour."""
        stage = self.stage
        stage.labels.wide_font = stage.font
        for index, (point, text) in enumerate(zip(points, texts, strict=True)):
            key = f"{group}_{index}"
            # The letters must read on the background, as a thin line of the same hue need not.
            colour = readable(colours[index], stage.background)
            actor = stage.labels.set(key, point, text, colour, LABEL_PRIORITY.get(group, 5))
            stage.actors[f"label_{key}"] = actor


def label_colours(palette: Palette) -> dict[str, str]:
    """The colour of each label drawn in its thing's colour, by key, in ``palette``."""
    colours = {f"frame_{i}": palette.frame[i] for i in range(3)}
    colours |= {f"world_{i}": palette.world[i] for i in range(3)}
    colours |= {"guide_0": palette.guide}
    angles = ("theta", "alpha", "beta")
    return colours | {f"angle_{i}": palette.angles[name] for i, name in enumerate(angles)}


def colour_labels(labels: ScreenLabels, colours: dict[str, str]) -> None:
    """Set each label's letters, by key, in its colour; labels not drawn yet are left."""
    for key, colour in colours.items():
        with contextlib.suppress(KeyError):  # not drawn yet: drawn in the new colours
            labels.actor(key).GetTextProperty().SetColor(pv.Color(colour).float_rgb)


def veil_labels(labels: ScreenLabels, keys: tuple[str, ...], background: str) -> None:
    """A veil of ``background`` behind the labels' words (the ghosts', which lie over the model)."""
    for key in keys:
        with contextlib.suppress(KeyError):
            labels.veil(key, pv.Color(background).float_rgb, 0.6)
