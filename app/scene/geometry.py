"""The scene's shapes as meshes made by numpy: arrows, balls, tubes, a square. No Qt.

pyvista's sources build and turn each shape through VTK's filters, a few ms a
shape, and a change of the axis makes a dozen: these make the same points from
cached templates.
"""

from __future__ import annotations

import functools
from typing import Any

import numpy as np
import pyvista as pv
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

#: Where the shaft of :func:`_unit_arrow` ends and its tip begins.
_TIP_START = 0.5


@functools.cache
def _unit_arrow(shaft_share: float) -> tuple[FloatArray, NDArray[np.int64]]:
    """``pv.Arrow``'s arrow along x from 0 to 1, tip radius 1, shaft radius ``shaft_share``.

    Its points lie at x = 0, :data:`_TIP_START` and 1 only, so one template of each
    shape stretches to every length exactly.
    """
    source = pv.ArrowSource(
        tip_length=1.0 - _TIP_START,
        tip_radius=1.0,
        shaft_radius=shaft_share,
        tip_resolution=24,
        shaft_resolution=24,
    ).output
    return np.asarray(source.points, dtype=np.float64), np.asarray(source.faces, dtype=np.int64)


def arrow(start: FloatArray, end: FloatArray, shaft: float, tip: float) -> pv.PolyData:
    """An arrow from ``start`` to ``end``: a shaft of radius ``shaft``, a tip of radius ``tip``.

    ``pv.Arrow``'s shape (its tip at most a quarter of the length, and 3.5 tip radii
    long), made from a cached template by numpy: ``pv.Arrow`` builds and turns each one
    through VTK's filters, 3 ms an arrow, and a change of the axis makes four.
    """
    vector = np.asarray(end, dtype=np.float64) - start
    length = float(np.linalg.norm(vector))
    tip_length = min(0.25 * length, 3.5 * tip)
    points, faces = _unit_arrow(round(shaft / tip, 9))
    x = points[:, 0]
    shaft_length = length - tip_length
    along = np.where(
        x <= _TIP_START,
        x / _TIP_START * shaft_length,
        shaft_length + (x - _TIP_START) / (1.0 - _TIP_START) * tip_length,
    )
    local = np.column_stack((along, tip * points[:, 1], tip * points[:, 2]))
    # pv.Arrow's turn of x onto the arrow, so that its facets stand where they did.
    normx = vector / length
    up = np.array([0.0, 1.0, 0.0])
    if np.allclose(normx, [0.0, 1.0, 0.0]):
        up = np.array([-1.0, 0.0, 0.0])
    elif np.allclose(normx, [0.0, -1.0, 0.0]):
        up = np.array([1.0, 0.0, 0.0])
    normz = np.cross(normx, up)
    normz /= np.linalg.norm(normz)
    normy = np.cross(normz, normx)
    turn = np.column_stack((normx, normy, normz))
    # In float32, as pv.Arrow's, so that the scene's bounds and depth range are the same.
    world = (local @ turn.T + start).astype(np.float32)
    return pv.PolyData(world, faces.copy())


@functools.cache
def _unit_sphere() -> pv.PolyData:
    return pv.Sphere(radius=1.0)


def spheres(centres: FloatArray, radius: float) -> pv.PolyData:
    """Balls of ``radius`` about each of ``centres``, shape (K, 3) or (3,), as one mesh.

    ``pv.Sphere``'s balls, scaled and moved by numpy: ``pv.Sphere`` makes each one
    through VTK's transform filters, 3.5 ms a ball, and a change of the axis makes
    a dozen.
    """
    unit = _unit_sphere()
    centres = np.atleast_2d(np.asarray(centres, dtype=np.float64))
    count = len(centres)
    points = (np.asarray(unit.points)[None] * radius + centres[:, None]).reshape(-1, 3)
    triangles = np.asarray(unit.faces).reshape(-1, 4)
    faces = np.tile(triangles, (count, 1, 1))
    faces[:, :, 1:] += (np.arange(count) * unit.n_points)[:, None, None]
    mesh = pv.PolyData(points, faces.reshape(-1))
    mesh.point_data["Normals"] = np.tile(np.asarray(unit.point_data["Normals"]), (count, 1))
    mesh.GetPointData().SetActiveNormals("Normals")
    return mesh


@functools.cache
def _unit_xz_square() -> pv.PolyData:
    return pv.Plane(center=(0.0, 0.0, 0.0), direction=(0.0, 1.0, 0.0), i_size=1.0, j_size=1.0)


def xz_square(size: float) -> pv.PolyData:
    """``pv.Plane``'s square of side ``size`` in the XZ plane about O, scaled by numpy.

    ``pv.Plane`` builds and turns it through VTK's filters, 2.3 ms at each change
    of the axis.
    """
    square = _unit_xz_square().copy()
    square.points = np.asarray(square.points) * np.float32(size)
    return square


#: Sides of every tube: the orbit, its radius, the coordinates and the guide along Z.
_TUBE_SIDES = 12


@functools.cache
def _tube_faces(rings: int, caps: bool) -> NDArray[np.int64]:
    """Triangles joining ``rings`` rings of :data:`_TUBE_SIDES` points, and a fan over each end.

    Ring j's points are ``j * sides`` … ``j * sides + sides − 1``; the caps, when
    asked for, have rings of their own after the sides' (their normals differ).
    """
    sides = _TUBE_SIDES
    k = np.arange(sides)
    quads = []
    for ring in range(rings - 1):
        a, b = ring * sides + k, ring * sides + (k + 1) % sides
        quads.append(np.column_stack((a, b, a + sides)))
        quads.append(np.column_stack((a + sides, b, b + sides)))
    if caps:
        for first in (rings * sides, (rings + 1) * sides):
            fan = np.arange(1, sides - 1)
            quads.append(np.column_stack((np.full(sides - 2, first), first + fan, first + fan + 1)))
    triangles = np.vstack(quads)
    return np.column_stack((np.full(len(triangles), 3), triangles)).ravel()


def tube_mesh(
    centres: FloatArray,
    radial: FloatArray,
    across: FloatArray,
    tube: float,
    ends: FloatArray | None,
    dtype: type[np.floating[Any]] = np.float64,
) -> pv.PolyData:
    """A tube of radius ``tube`` through ``centres``, shape (K, 3), as triangles with normals.

    ``radial`` and ``across``, shape (K, 3), are unit vectors across the tube at
    each centre; ``ends``, shape (2, 3), the outward directions of the two caps, or
    None for a tube without caps. The points are of ``dtype``. Built by numpy:
    VTK's tube filter takes 0.5 ms for a segment and 1.4 ms for the orbit, and a
    change of the axis makes six.
    """
    angles = np.arange(_TUBE_SIDES) * (2 * np.pi / _TUBE_SIDES)
    # normals[j, k]: ring j's k-th direction out from the centre line.
    normals = (
        np.cos(angles)[None, :, None] * radial[:, None, :]
        + np.sin(angles)[None, :, None] * across[:, None, :]
    )
    points = (centres[:, None, :] + tube * normals).reshape(-1, 3)
    normals = normals.reshape(-1, 3)
    if ends is not None:
        first, last = points[:_TUBE_SIDES], points[-_TUBE_SIDES:]
        points = np.vstack((points, first, last))
        normals = np.vstack(
            (normals, np.tile(ends[0], (_TUBE_SIDES, 1)), np.tile(ends[1], (_TUBE_SIDES, 1)))
        )
    mesh = pv.PolyData(points.astype(dtype), _tube_faces(len(centres), ends is not None).copy())
    mesh.point_data["Normals"] = normals
    mesh.GetPointData().SetActiveNormals("Normals")
    return mesh


def circle(centre: FloatArray, frame: FloatArray, radius: float, tube: float) -> pv.PolyData:
    """The orbit: a ring of ``radius`` about ``centre`` in the plane of frame's a and b."""
    angles = np.linspace(0.0, 2 * np.pi, 121)
    outward = np.outer(np.cos(angles), frame[:, 0]) + np.outer(np.sin(angles), frame[:, 1])
    normal = np.tile(frame[:, 2], (len(angles), 1))
    return tube_mesh(centre + radius * outward, outward, normal, tube, None)


def segment(start: FloatArray, end: FloatArray, tube: float) -> pv.PolyData:
    """A capped tube from ``start`` to ``end``, in float32 as ``pv.Line``'s."""
    axis = np.asarray(end, dtype=np.float64) - np.asarray(start, dtype=np.float64)
    length = float(np.linalg.norm(axis))
    direction = axis / length if length > 0 else np.array([0.0, 0.0, 1.0])
    helper = np.eye(3)[int(np.argmin(np.abs(direction)))]
    radial = np.cross(direction, helper)
    radial /= np.linalg.norm(radial)
    across = np.cross(direction, radial)
    return tube_mesh(
        np.vstack((start, end)),
        np.vstack((radial, radial)),
        np.vstack((across, across)),
        tube,
        np.vstack((-direction, direction)),
        np.float32,
    )
