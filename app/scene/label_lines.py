"""The thin lines the labels keep off: the arcs, the axes, the orbit, X, Y and Z. No Qt.

A label printed over a line reads as crossed out ("θ = 90.0°" on its own arc).
The labels' layout asks, at each render, for points along every such line as
it is drawn now; :class:`app.scene.labels.ScreenLabels` projects them and keeps
labels off the pixels they fall in where there is room.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray

from app.core.placement import Placement

FloatArray = NDArray[np.float64]

#: Points along each line: on a 1920-pixel view a few pixels apart, so that the
#: label layout's cells (6 pixels) see an unbroken line.
SAMPLES = 400
#: The polylines drawn as they are, by role.
POLYLINES = ("arc_theta", "arc_alpha", "arc_beta", "world_x", "world_y", "world_z")
#: The straight tubes drawn about a line, by role: the step's Z guide, the screw's axes.
TUBES = ("guide_z", "screw_axis", "second_axis")


def resample(points: FloatArray, count: int = SAMPLES) -> FloatArray:
    """``count`` points evenly along the polyline through ``points``, shape (N, 3)."""
    points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if len(points) < 2:
        alone: FloatArray = points.copy()
        return alone
    lengths = np.linalg.norm(np.diff(points, axis=0), axis=1)
    along = np.concatenate(([0.0], np.cumsum(lengths)))
    if along[-1] <= 0:
        first: FloatArray = points[:1].copy()
        return first
    wanted = np.linspace(0.0, along[-1], count)
    return np.column_stack([np.interp(wanted, along, points[:, k]) for k in range(3)])


def _middle_line(points: Any) -> FloatArray:
    """The ends of the line a straight tube is drawn about, shape (2, 3), from its points."""
    points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    middle = points.mean(axis=0)
    # The tube's length is its points' widest spread: the first principal direction.
    direction = np.linalg.svd(points - middle, full_matrices=False)[2][0]
    along = (points - middle) @ direction
    ends: FloatArray = middle + np.outer((along.min(), along.max()), direction)
    return ends


def _moved(points: FloatArray, actor: Any) -> FloatArray:
    matrix = np.asarray(actor.user_matrix, dtype=np.float64)
    moved: FloatArray = points @ matrix[:3, :3].T + matrix[:3, 3]
    return moved


def drawn_lines(actors: Mapping[str, Any], place: Placement | None) -> FloatArray | None:
    """Points along every thin line shown now, in the world, shape (N, 3), or None for none.

    Parameters
    ----------
    actors : mapping of role to actor
        The scene's actors; hidden ones are left out.
    place : Placement or None
        Where the axis and the orbit stand at rest.
    """
    parts = []
    for role in POLYLINES:
        actor = actors.get(role)
        if actor is not None and actor.GetVisibility():
            points = np.asarray(actor.mapper.dataset.points, dtype=np.float64)
            parts.append(_moved(resample(points), actor))
    for role in TUBES:
        actor = actors.get(role)
        if actor is not None and actor.GetVisibility():
            parts.append(_moved(resample(_middle_line(actor.mapper.dataset.points)), actor))
    if place is not None:
        axis = actors.get("axis")
        if axis is not None and axis.GetVisibility():
            parts.append(_moved(resample(np.vstack((place.arrow_start, place.arrow_end))), axis))
        orbit = actors.get("orbit")
        if orbit is not None and orbit.GetVisibility():
            turn = np.linspace(0.0, 2 * np.pi, SAMPLES)
            ring = np.outer(np.cos(turn), place.frame[:, 0]) + np.outer(
                np.sin(turn), place.frame[:, 1]
            )
            parts.append(_moved(place.orbit_foot + place.orbit_radius * ring, orbit))
    return np.vstack(parts) if parts else None
