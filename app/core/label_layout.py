"""Where labels go on the screen, after projection: never on one another, never off the scene.

Pure numpy: the scene projects each label's 3D anchor to pixels and asks
here for a place; the tests check the boxes it gives. Where there is room
near its anchor, a label also keeps off the model, so that it reads on the
background rather than on the surface.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

#: Offsets from the anchor tried in turn, in units of the label's height:
#: beside it first, then further out all round.
_DIRECTIONS = (
    (0.35, 0.35),
    (0.35, -1.35),
    (-1.0, 0.35),
    (-1.0, -1.35),
    (0.35, -0.5),
    (-1.0, -0.5),
    (-0.5, 0.35),
    (-0.5, -1.35),
)
_RINGS = (1.0, 1.8, 2.8, 4.2, 6.0, 8.5, 12.0)
#: How far out (rings of _RINGS) a label may move to keep off the model: further
#: than this, a label on the model beside its point reads better than one far away.
_AVOID_RINGS = 3


@dataclass(frozen=True)
class Box:
    """A label's box on the screen, in pixels from the bottom left.

    Attributes
    ----------
    x0, y0, x1, y1 : float
        The corners, x0 < x1 and y0 < y1.
    """

    x0: float
    y0: float
    x1: float
    y1: float

    def overlaps(self, other: Box, gap: float = 0.0) -> bool:
        """Whether the two boxes, each grown by ``gap``, share any area."""
        return (
            self.x0 - gap < other.x1
            and other.x0 - gap < self.x1
            and self.y0 - gap < other.y1
            and other.y0 - gap < self.y1
        )

    def inside(self, width: float, height: float, margin: float = 0.0) -> bool:
        """Whether the box lies within a width × height view, ``margin`` from its edges."""
        return (
            self.x0 >= margin
            and self.y0 >= margin
            and self.x1 <= width - margin
            and self.y1 <= height - margin
        )


class Occupancy:
    """Where the model covers the screen, on a grid of square cells.

    Parameters
    ----------
    cells : ndarray of bool, shape (rows, columns)
        Row 0 at the bottom of the view, as the boxes count.
    size : float
        A cell's side in pixels.
    """

    def __init__(self, cells: NDArray[np.bool_], size: float) -> None:
        self.cells = np.asarray(cells, dtype=bool)
        self.size = float(size)

    @classmethod
    def from_points(
        cls,
        points: NDArray[np.float64],
        view: tuple[float, float],
        least: float = 6.0,
        most: float = 32.0,
    ) -> Occupancy:
        """The cells that projected points of a surface fall in, widened by one cell.

        Parameters
        ----------
        points : ndarray, shape (N, 2)
            Points of the surface on the screen, in pixels from the bottom left;
            those off the view or not finite are left out.
        view : (width, height)
        least, most : float
            The smallest and largest cell, in pixels. Cells grow with the points'
            spread, so that samples a few pixels apart leave no holes on a large model.
        """
        width, height = (max(float(v), 1.0) for v in view)
        xy = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        xy = xy[np.isfinite(xy).all(axis=1)]
        xy = xy[(xy[:, 0] >= 0) & (xy[:, 0] < width) & (xy[:, 1] >= 0) & (xy[:, 1] < height)]
        size = float(least)
        if len(xy):
            spread = np.ptp(xy, axis=0)
            # About three samples to a cell where the surface faces the camera.
            size = min(max(size, float(np.sqrt(spread[0] * spread[1] * 3.0 / len(xy)))), most)
        rows, columns = int(np.ceil(height / size)), int(np.ceil(width / size))
        cells = np.zeros((rows, columns), dtype=bool)
        if len(xy):
            cells[(xy[:, 1] // size).astype(int), (xy[:, 0] // size).astype(int)] = True
            grown = cells.copy()
            grown[1:, :] |= cells[:-1, :]
            grown[:-1, :] |= cells[1:, :]
            grown[:, 1:] |= cells[:, :-1]
            grown[:, :-1] |= cells[:, 1:]
            cells = grown
        return cls(cells, size)

    def _under(self, box: Box) -> NDArray[np.bool_]:
        rows, columns = self.cells.shape
        row0, row1 = max(int(box.y0 // self.size), 0), min(int(box.y1 // self.size) + 1, rows)
        column0 = max(int(box.x0 // self.size), 0)
        column1 = min(int(box.x1 // self.size) + 1, columns)
        return self.cells[row0 : max(row0, row1), column0 : max(column0, column1)]

    def covers(self, box: Box) -> bool:
        """Whether any cell under ``box`` is taken."""
        return bool(self._under(box).any())

    def fraction(self, box: Box) -> float:
        """The share of the cells under ``box`` that are taken, in [0, 1]."""
        under = self._under(box)
        return float(under.mean()) if under.size else 0.0


#: The R2 sequence's steps, 1/g and 1/g² for the plastic number g, the real root of
#: x³ = x + 1: the fractional parts of k·(1/g, 1/g²) fill the unit square evenly.
_R2 = (0.7548776662466927, 0.5698402909980532)


def surface_samples(
    points: NDArray[np.float64], triangles: NDArray[np.int64], count: int = 1500
) -> NDArray[np.float64]:
    """About ``count`` points spread over a triangulated surface, the same on every call.

    Points are spread over the triangles by area, so that large faces (a die's)
    are covered as well as finely meshed parts; without triangles every k-th
    vertex stands for the surface. Each sample owns an equal share of the
    surface's area, and its place inside its triangle follows the R2
    low-discrepancy sequence: no part is missed, as random draws can, and a
    start need not import ``numpy.random`` (10 ms).

    Parameters
    ----------
    points : ndarray, shape (N, 3)
    triangles : ndarray, shape (M, 3)
        Indices into ``points``; may be empty.
    count : int

    Returns
    -------
    samples : ndarray, shape (K, 3)
        K ≤ ``count``.
    """
    points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if len(triangles) == 0:
        result: NDArray[np.float64] = points[:: max(1, len(points) // count)].copy()
        return result
    triangles = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    areas = _twice_areas(points, triangles)
    total = float(areas.sum())
    if not total > 0:
        result = points[:: max(1, len(points) // count)].copy()
        return result
    levels = (np.arange(count) + 0.5) * (total / count)
    chosen = np.minimum(np.searchsorted(np.cumsum(areas), levels), len(triangles) - 1)
    steps = np.arange(1, count + 1, dtype=np.float64)
    r1, r2 = (steps * _R2[0]) % 1.0, (steps * _R2[1]) % 1.0
    # Uniform over each triangle: fold the unit square's far half back onto it.
    fold = r1 + r2 > 1
    r1[fold], r2[fold] = 1 - r1[fold], 1 - r2[fold]
    picked = points[triangles[chosen]]
    inside = (
        picked[:, 0]
        + r1[:, None] * (picked[:, 1] - picked[:, 0])
        + r2[:, None] * (picked[:, 2] - picked[:, 0])
    )
    return inside


def _twice_areas(points: NDArray[np.float64], triangles: NDArray[np.int64]) -> NDArray[np.float64]:
    """|(b − a) × (c − a)| of each triangle, shape (M,), one coordinate row at a time.

    numpy works through (M, 3) arrays three values at a time: rows are 4 times
    faster (0.6 ms against 2.9 ms for 35 000 triangles).
    """
    rows = points.T
    first, second, third = (triangles[:, k] for k in range(3))
    ux, uy, uz = (rows[k][second] - rows[k][first] for k in range(3))
    vx, vy, vz = (rows[k][third] - rows[k][first] for k in range(3))
    cross = (uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx)
    areas: NDArray[np.float64] = np.sqrt(cross[0] ** 2 + cross[1] ** 2 + cross[2] ** 2)
    return areas


def place_labels(
    anchors: list[tuple[float, float]],
    sizes: list[tuple[float, float]],
    view: tuple[float, float],
    margin: float = 4.0,
    gap: float = 2.0,
    keep_clear: list[Box] | None = None,
    avoid: Occupancy | None = None,
    lines: Occupancy | None = None,
) -> list[Box]:
    """Boxes for labels near their anchors, apart from one another and inside the view.

    Labels are placed in the order given, so the first keep the places
    nearest their anchors. A label is tried beside its anchor, then ever
    further out; if no place is free it goes to the free place nearest its
    anchor anywhere in the view.

    Parameters
    ----------
    anchors : list of (x, y)
        Each label's point on the screen, in pixels from the bottom left.
    sizes : list of (width, height)
        Each label's size in pixels.
    view : (width, height)
    margin : float
        Kept free along the view's edges.
    gap : float
        Kept free between labels.
    keep_clear : list of Box, optional
        Places already taken, such as a caption, that no label may cover.
    avoid : Occupancy, optional
        Where the model is on the screen. A label keeps off it if a place a few
        label heights from its anchor is free; if none is, it is placed as if
        the model were not there.
    lines : Occupancy, optional
        Where thin lines are drawn (the angles' arcs, the axes): a label on a line
        reads as crossed out. A label keeps off them wherever a place near its
        anchor is free; a label on the model is worse, and is kept off first.

    Returns
    -------
    boxes : list of Box
        One per label, in the order given.
    """
    if len(anchors) != len(sizes):
        raise ValueError(f"sizes: expected one per anchor ({len(anchors)}), got {len(sizes)}")
    taken = list(keep_clear or [])

    def free(box: Box) -> bool:
        return not any(box.overlaps(other, gap) for other in taken)

    placed: list[Box] = []
    for anchor, size in zip(anchors, sizes, strict=True):
        choice = _choose(_fitted(anchor, size, view, margin), free, avoid, lines)
        taken.append(choice)
        placed.append(choice)
    return placed


#: A label to place, as :func:`_near`, :func:`_everywhere` and :func:`_clamped` take it:
#: the anchor (x, y), the label's width and height, the view's width and height, the margin.
_Label = tuple[float, float, float, float, float, float, float]


def _fitted(
    anchor: tuple[float, float], size: tuple[float, float], view: tuple[float, float], margin: float
) -> _Label:
    """The label cut to the view, and its anchor moved into it (to the middle if not finite)."""
    width, height = view
    (ax, ay), (w, h) = anchor, size
    w = min(float(w), width - 2 * margin)
    h = min(float(h), height - 2 * margin)
    ax = float(np.clip(ax, margin, width - margin)) if np.isfinite(ax) else width / 2
    ay = float(np.clip(ay, margin, height - margin)) if np.isfinite(ay) else height / 2
    return ax, ay, w, h, width, height, margin


def _choose(
    label: _Label,
    free: Callable[[Box], bool],
    avoid: Occupancy | None,
    lines: Occupancy | None,
) -> Box:
    """The best free place for ``label``: off the model, then off the lines, then any nearest."""
    choice = _off_model(label, free, avoid, lines) if avoid is not None else None
    if choice is None and lines is not None:
        choice = next((b for b in _near(*label) if not lines.covers(b) and free(b)), None)
    if choice is None:
        choice = next((b for b in _near(*label) if free(b)), None)
    if choice is None:
        choice = next((b for b in _everywhere(*label) if free(b)), None)
    if choice is None:
        # A view too small for every label: the last one goes where it is nearest.
        choice = _clamped(*label)
    return choice


def _off_model(
    label: _Label, free: Callable[[Box], bool], avoid: Occupancy, lines: Occupancy | None
) -> Box | None:
    """A free place off the model a few label heights from the anchor, if there is one."""
    reach = len(_DIRECTIONS) * (_AVOID_RINGS + 1)
    nearest = list(itertools.islice(_near(*label), reach + len(_DIRECTIONS)))
    off_model = [b for b in nearest if not avoid.covers(b) and free(b)]
    # Off the lines and the model, a little further out if need be; else off the
    # model near the anchor, over a thin line at worst.
    choice = next((b for b in off_model if lines is None or not lines.covers(b)), None)
    return choice or next((b for b in off_model if b in nearest[:reach]), None)


def _clamped(
    x0: float, y0: float, w: float, h: float, width: float, height: float, margin: float
) -> Box:
    x0 = min(max(x0, margin), width - margin - w)
    y0 = min(max(y0, margin), height - margin - h)
    return Box(x0, y0, x0 + w, y0 + h)


def _near(
    ax: float, ay: float, w: float, h: float, width: float, height: float, margin: float
) -> Iterator[Box]:
    """The places beside the anchor, ring by ring outwards."""
    for ring in (0.0, *_RINGS):
        for dx, dy in _DIRECTIONS:
            # dx, dy place the box's corner relative to the anchor; the ring pushes it out.
            sx = dx * h * (1 + ring) if dx > 0 else dx * w - ring * h
            sy = dy * h * (1 + ring) if dy > 0 else dy * h - ring * h
            yield _clamped(ax + sx, ay + sy, w, h, width, height, margin)


def _everywhere(
    ax: float, ay: float, w: float, h: float, width: float, height: float, margin: float
) -> Iterator[Box]:
    """Every place on a grid of half a label's height over the view, nearest the anchor first."""
    step = max(2.0, h / 2)
    xs = np.arange(margin, width - margin - w + 1e-9, step)
    ys = np.arange(margin, height - margin - h + 1e-9, step)
    if not len(xs) or not len(ys):
        return
    x0, y0 = (grid.ravel() for grid in np.meshgrid(xs, ys))
    distance = (x0 + w / 2 - ax) ** 2 + (y0 + h / 2 - ay) ** 2
    for index in np.argsort(distance, kind="stable"):
        x, y = float(x0[index]), float(y0[index])
        yield Box(x, y, x + w, y + h)
