"""The world's X, Y and Z axes through the origin, with their letters. No Qt."""

from __future__ import annotations

import numpy as np
import pyvista as pv

from app.core.palette import Palette
from app.scene.parts.base import Part, Stage

#: The axes' widths in pixels, usually and on a projector.
LINE_WIDTH = 2.0
PRESENTATION_LINE_WIDTH = 5.0


class WorldAxesPart(Part):
    """X, Y and Z as thin lines 1.25 times as long as the model reaches from O."""

    roles = (
        *(f"world_{name}" for name in "xyz"),
        *(f"label_world_{index}" for index in range(3)),
    )

    def __init__(self, stage: Stage) -> None:
        super().__init__(stage)
        self.line_width = LINE_WIDTH

    def build(self, reach: float, palette: Palette) -> None:
        """Make the three lines from −``reach`` to ``reach`` along each axis."""
        tips = []
        for index, name in enumerate("xyz"):
            direction = np.zeros(3)
            direction[index] = 1.0
            tips.append(reach * direction)
            line = pv.Line(-reach * direction, reach * direction)
            self.add(
                f"world_{name}",
                line,
                palette.world[index],
                line_width=self.line_width,
                opacity=0.7,
            )
        self.set_labels("world", np.array(tips), ["X", "Y", "Z"], palette.world)

    def set_presentation(self, on: bool) -> None:
        """Thick lines for a projector, or the usual ones."""
        self.line_width = PRESENTATION_LINE_WIDTH if on else LINE_WIDTH
        for name in "xyz":
            actor = self.stage.actors.get(f"world_{name}")
            if actor is not None:
                actor.GetProperty().SetLineWidth(self.line_width)

    def colours(self, palette: Palette) -> dict[str, str]:
        """X, Y and Z in the world's colours."""
        return {f"world_{name}": palette.world[index] for index, name in enumerate("xyz")}
