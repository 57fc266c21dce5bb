"""The frame triad a, b, c at u, the point p and its coordinates X·a + Y·b + Z·c. No Qt."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

import freerot as fr
from app.core.lesson import Lesson
from app.core.palette import Palette
from app.core.placement import Placement
from app.scene.geometry import arrow, segment, spheres
from app.scene.parts.base import Part

FloatArray = NDArray[np.float64]


class TriadPart(Part):
    """The axis's frame: carried by the steps, but not turned by θ about c."""

    roles = (
        *(f"frame_{name}" for name in "abc"),
        *(f"coordinate_{name}" for name in "abc"),
        "probe",
        *(f"label_frame_{index}" for index in range(3)),
        "label_probe_0",
    )

    def build(self, lesson: Lesson, place: Placement, palette: Palette) -> None:
        """Make a, b, c at u, p's coordinates and p where ``place`` puts them."""
        size = place.radius
        u = lesson.axis.point
        length = 0.55 * size
        tips = []
        for index, name in enumerate("abc"):
            tip = u + length * place.frame[:, index]
            tips.append(tip)
            self.add(
                f"frame_{name}",
                arrow(u, tip, 0.01 * size, 0.03 * size),
                palette.frame[index],
                "triad",
                # Lit mostly by ambient light, so that a, b and c keep their own colours
                # whichever way they point: the colours are how the three are told apart.
                ambient=0.45,
                diffuse=0.6,
            )
        self.set_labels("frame", np.array(tips), ["a", "b", "c"], palette.frame)
        probe = place.orbit_point if lesson.probe_point is None else np.array(lesson.probe_point)
        self._set_coordinates(place, u, probe, 0.006 * size, palette)
        # p stands where §4 takes it, at rest, at the end of its coordinates.
        self.add("probe", spheres(probe, 0.03 * size), palette.mark, "triad")
        self.set_labels("probe", probe[None, :], ["p"], (palette.mark,))

    def _set_coordinates(
        self, place: Placement, u: FloatArray, probe: FloatArray, tube: float, palette: Palette
    ) -> None:
        """§4's p = X·a + Y·b + Z·c + u as three segments from u to p at rest."""
        x = fr.to_frame(place.frame, u, probe)
        corners = [u]
        for index in range(3):
            corners.append(corners[-1] + x[index] * place.frame[:, index])
        for index, name in enumerate("abc"):
            start, end = corners[index], corners[index + 1]
            if float(np.linalg.norm(end - start)) < tube:
                # A coordinate of about 0 is a dot, not an empty mesh.
                end = start + tube * place.frame[:, index]
            mesh = segment(start, end, 0.8 * tube)
            self.add(f"coordinate_{name}", mesh, palette.frame[index], "triad")

    def colours(self, palette: Palette) -> dict[str, str]:
        """Each arrow and coordinate in its axis's colour (p keeps the one it was made in)."""
        roles = {}
        for index, name in enumerate("abc"):
            roles[f"frame_{name}"] = roles[f"coordinate_{name}"] = palette.frame[index]
        return roles
