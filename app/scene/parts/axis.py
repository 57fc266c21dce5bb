"""The axis arrow, the point u, and the fixed points along the axis with their word. No Qt."""

from __future__ import annotations

import numpy as np

from app.core.lesson import Lesson
from app.core.palette import Palette
from app.core.placement import Placement
from app.scene.geometry import arrow, spheres
from app.scene.parts.base import Part


class AxisPart(Part):
    """The axis: still for the whole rotation, carried with the scene by the steps."""

    roles = ("axis", "axis_point", "fixed_points", "label_fixed_0")

    def build(self, lesson: Lesson, place: Placement, palette: Palette) -> None:
        """Make the arrow and u for the lesson's axis where ``place`` puts them."""
        size = place.radius
        shaft = arrow(place.arrow_start, place.arrow_end, 0.012 * size, 0.04 * size)
        self.add("axis", shaft, palette.axis, "carried", specular=0.4)
        self.add("axis_point", spheres(lesson.axis.point, 0.035 * size), palette.point, "carried")

    def build_fixed(self, place: Placement, palette: Palette, fixed_text: str) -> None:
        """Make the fixed points along the axis and their word.

        Made after the triad, as they always were, so that the renderer draws
        the actors in the same order and the pixels stay the same.
        """
        size = place.radius
        # Points on the axis stay where they are while everything else turns.
        marks = np.linspace(place.arrow_start, place.arrow_end, 7)[1:-1]
        self.add("fixed_points", spheres(marks, 0.018 * size), palette.point, "carried")
        # The word, unlike the dots, is text: it takes the theme's text colour to stay readable.
        self.set_labels("fixed", marks[-1:], [fixed_text], (self.stage.text_colour,))

    def colours(self, palette: Palette) -> dict[str, str]:
        """The arrow's colour and its points'."""
        return {"axis": palette.axis, "axis_point": palette.point, "fixed_points": palette.point}
