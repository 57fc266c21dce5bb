"""The orbit: the circle a chosen point travels about the axis, with its foot. No Qt."""

from __future__ import annotations

from app.core.palette import Palette
from app.core.placement import Placement
from app.scene.geometry import circle, segment, spheres
from app.scene.parts.base import Part


class OrbitPart(Part):
    """The circle a chosen point travels about the axis, its foot, its radius and the point."""

    roles = ("orbit", "orbit_foot", "orbit_radius", "orbit_marker")

    def build(self, place: Placement, palette: Palette) -> None:
        """Make the orbit's meshes where ``place`` puts them."""
        size = place.radius
        tube = 0.006 * size
        radius = max(place.orbit_radius, 1e-9 * size)
        colour = palette.orbit
        self.add("orbit", circle(place.orbit_foot, place.frame, radius, tube), colour, "carried")
        self.add("orbit_foot", spheres(place.orbit_foot, 0.022 * size), colour, "carried")
        # The radius and the point turn with the model; the circle and its foot do not.
        radius_mesh = segment(place.orbit_foot, place.orbit_point, tube)
        self.add("orbit_radius", radius_mesh, colour, "moving")
        self.add("orbit_marker", spheres(place.orbit_point, 0.03 * size), colour, "moving")

    def colours(self, palette: Palette) -> dict[str, str]:
        """One colour for all four."""
        return dict.fromkeys(self.roles, palette.orbit)
