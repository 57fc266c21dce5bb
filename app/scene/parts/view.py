"""Which parts a lesson's view options show. No Qt."""

from __future__ import annotations

from typing import Any

from app.core.lesson import Lesson
from app.scene.parts.base import Part


def apply_view(actors: dict[str, Any], lesson: Lesson, orbit: Part, world: Part) -> None:
    """Show what the lesson's view options ask for, and hide the rest."""
    view = lesson.view
    shown = {
        "ghost": (view.ghost, ("ghost", "label_ghost_0")),
        "wrong_ghost": (view.wrong_ghost, ("wrong_ghost", "label_wrong_0")),
        "probe": (lesson.probe_point is not None, ("probe", "label_probe_0")),
    }
    for visible, roles in shown.values():
        for role in roles:
            if role in actors:
                actors[role].SetVisibility(visible)
    orbit.show(view.orbit)
    world.show(view.world_axes)
    for name in "abc":
        for role in (f"frame_{name}", f"label_frame_{'abc'.index(name)}"):
            if role in actors:
                actors[role].SetVisibility(view.frame)
        if f"coordinate_{name}" in actors:
            actors[f"coordinate_{name}"].SetVisibility(view.coordinates)
