"""The step guides: the XZ plane and the Z axis through O, shown in the steps that use them."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from app.core.lesson import Lesson
from app.core.palette import Palette
from app.core.placement import GUIDES, Placement
from app.scene.geometry import segment, xz_square
from app.scene.parts.base import Part

FloatArray = NDArray[np.float64]


class GuidesPart(Part):
    """The XZ plane and the Z axis, as large as the scene after step 1. No Qt."""

    roles = ("guide_xz", "guide_z", "label_guide_0")

    def build(self, place: Placement, u: FloatArray, palette: Palette, word: str) -> None:
        """Make the guides for an axis through ``u`` where ``place`` puts it; ``word`` names XZ."""
        reach = 1.15 * max(
            float(np.linalg.norm(place.arrow_start - u)),
            float(np.linalg.norm(place.arrow_end - u)),
            float(np.linalg.norm(place.centre - u)) + place.radius,
        )
        self.add("guide_xz", xz_square(2 * reach), palette.guide, opacity=0.12)
        # Wider than the axis arrow and faint, so that the arrow shows inside it once aligned.
        ends = np.array([[0.0, 0.0, -reach], [0.0, 0.0, reach]])
        line = segment(ends[0], ends[1], 0.03 * place.radius)
        self.add("guide_z", line, palette.guide, opacity=0.15)
        corner = np.array([[0.92 * reach, 0.0, 0.92 * reach]])
        self.set_labels("guide", corner, [word], (palette.guide,))

    def update(self, lesson: Lesson) -> None:
        """Show the guides the lesson's step uses, and only those."""
        guides = GUIDES.get(lesson.method, {}).get(lesson.step, ())
        actors = self.stage.actors
        actors["guide_xz"].SetVisibility("guide_xz" in guides)
        actors["label_guide_0"].SetVisibility("guide_xz" in guides)
        actors["guide_z"].SetVisibility("guide_z" in guides)

    def colours(self, palette: Palette) -> dict[str, str]:
        """Both guides in the guides' colour."""
        return {"guide_xz": palette.guide, "guide_z": palette.guide}
