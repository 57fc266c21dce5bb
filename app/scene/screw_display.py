"""A rigid motion's screw in the scene: its axis, the second axis, the model moved. No Qt.

Shown while the "two turns" or "matrix to axis" views are open; it is not
part of the lesson, so it draws over the scene and leaves it as it was. With
the two turns composed the wrong way round (the "turn-order" mistake) it
draws that product's pose too, as the mistake ghost is drawn.
"""

from __future__ import annotations

import numpy as np
import pyvista as pv
from numpy.typing import NDArray

import freerot as fr
from app.core.palette import readable
from app.scene.actors import matrix_of
from app.scene.parts.base import Part, veil_labels
from app.scene.scene import Scene

FloatArray = NDArray[np.float64]

#: The key of the turn-order ghost's word among the labels.
GHOST_WORD = "turn_order_0"
SCREW_COLOUR = "#c2185b"
SECOND_AXIS_COLOUR = "#6d4c41"
PRODUCT_COLOUR = "#2e7d32"
ROLES = ("screw_axis", "second_axis", "product_model", "turn_order_ghost")
#: The turn-order ghost's opacity: the scene's mistake ghost's.
GHOST_OPACITY = 0.35


def screw_colours(background: str) -> dict[str, str]:
    """The screw axis's, the second axis's and the moved model's colours on ``background``.

    Each keeps its hue, lifted towards white on a dark background just enough to be seen.
    """
    colours = {"screw_axis": SCREW_COLOUR, "second_axis": SECOND_AXIS_COLOUR}
    colours["product_model"] = PRODUCT_COLOUR
    return {role: readable(colour, background) for role, colour in colours.items()}


def label_point(axis: fr.Axis, centre: FloatArray, radius: float) -> FloatArray:
    """Where the screw axis's label stands: on the axis, a little past the model.

    The point of the axis nearest the model's centre, moved along it by 1.2
    model radii, so that the label is by the part of the line in view. The
    axis's own point (the nearest the origin) or its far end would leave the
    label off the view, where it is not drawn, for a model far from O.

    Parameters
    ----------
    axis : freerot.Axis
    centre : ndarray, shape (3,)
        The model's centre.
    radius : float
        The model's bounding radius.
    """
    point = np.asarray(axis.point, dtype=np.float64)
    direction = np.asarray(axis.direction, dtype=np.float64)
    nearest = point + float((np.asarray(centre) - point) @ direction) * direction
    placed: FloatArray = nearest + 1.2 * radius * direction
    return placed


class ScrewDisplay:
    """Draws a screw axis and the model moved by a whole motion on a :class:`Scene`, as a part.

    Parameters
    ----------
    scene : Scene
    """

    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        self.shown = False
        self._part = Part(scene.stage)

    def show(
        self,
        screw: fr.Screw,
        motion: FloatArray,
        second_axis: fr.Axis | None = None,
        *,
        label: str = "screw axis",
        ghost: FloatArray | None = None,
        render: bool = True,
    ) -> None:
        """Draw the screw axis of ``motion``, and the model moved by it.

        Parameters
        ----------
        screw : freerot.Screw
        motion : ndarray, shape (4, 4)
        second_axis : freerot.Axis, optional
            The second turn's axis, drawn thin, when the motion is a product.
        label : str
            The words beside the screw axis.
        ghost : ndarray, shape (4, 4), optional
            Where the two turns composed the wrong way round put the model: drawn
            as the scene's mistake ghost, in its colour and with its word.
        """
        scene = self.scene
        place = scene.placement
        if place is None or scene.mesh is None:
            return
        reach = 1.6 * place.radius + float(np.linalg.norm(place.centre - screw.axis.point))
        colours = screw_colours(scene.background_colour)
        self._line(
            "screw_axis", screw.axis, reach, 0.014 * place.radius, colours["screw_axis"], 1.0
        )
        if second_axis is not None:
            self._line(
                "second_axis", second_axis, reach, 0.008 * place.radius, colours["second_axis"], 0.8
            )
        elif "second_axis" in scene.actors:
            scene.actors["second_axis"].SetVisibility(False)
        self._part.add("product_model", scene.mesh, colours["product_model"], opacity=0.45)
        product = scene.actors["product_model"]
        product.GetProperty().SetColor(*pv.Color(colours["product_model"]).float_rgb)
        # Its own matrix, set on the actor once; a new motion is copied into it.
        moved = np.array(motion, dtype=np.float64)
        if product.GetUserMatrix() is None:
            product.SetUserMatrix(matrix_of(moved))
        else:
            matrix_of(moved, product.GetUserMatrix())
        product.source = lambda: moved
        product.SetVisibility(True)
        self._ghost(ghost)
        scene.actors["label_screw_0"] = scene.labels.set(
            "screw_0",
            label_point(screw.axis, place.centre, place.radius),
            label,
            colours["screw_axis"],
            priority=0,
        )
        scene.actors["label_screw_0"].SetVisibility(True)
        self.shown = True
        if render:
            scene.plotter.render()

    def hide(self, *, render: bool = True) -> None:
        """Remove the screw from the scene."""
        for role in (*ROLES, "label_screw_0", f"label_{GHOST_WORD}"):
            if role in self.scene.actors:
                self.scene.actors[role].SetVisibility(False)
        self.shown = False
        if render:
            self.scene.plotter.render()

    def _ghost(self, matrix: FloatArray | None) -> None:
        """The wrong product's pose, faint in the mistake ghost's colour, with its word."""
        scene = self.scene
        word = f"label_{GHOST_WORD}"
        if matrix is None or scene.placement is None or scene.mesh is None:
            for role in ("turn_order_ghost", word):
                if role in scene.actors:
                    scene.actors[role].SetVisibility(False)
            return
        colour = scene.colours.wrong_ghost
        actor = self._part.add("turn_order_ghost", scene.mesh, colour, opacity=GHOST_OPACITY)
        actor.GetProperty().SetColor(*pv.Color(colour).float_rgb)
        moved = np.array(matrix, dtype=np.float64)
        if actor.GetUserMatrix() is None:
            actor.SetUserMatrix(matrix_of(moved))
        else:
            matrix_of(moved, actor.GetUserMatrix())
        actor.source = lambda: moved
        actor.SetVisibility(True)
        # Its word where the poses part most, as the scene's own ghosts have theirs.
        farthest = moved[:3, :3] @ scene.placement.farthest + moved[:3, 3]
        text = scene.mistake_ghost_text
        scene.actors[word] = scene.labels.set(GHOST_WORD, farthest, text, scene.text_colour)
        veil_labels(scene.labels, (GHOST_WORD,), scene.background_colour)
        scene.actors[word].SetVisibility(True)

    def _line(
        self, role: str, axis: fr.Axis, reach: float, radius: float, colour: str, opacity: float
    ) -> None:
        start = axis.point - reach * axis.direction
        end = axis.point + reach * axis.direction
        mesh = pv.Line(start, end).tube(radius=radius, n_sides=12)
        # The theme may have changed since it was drawn.
        actor = self._part.add(role, mesh, colour, opacity=opacity)
        actor.GetProperty().SetColor(*pv.Color(colour).float_rgb)
        actor.SetVisibility(True)
