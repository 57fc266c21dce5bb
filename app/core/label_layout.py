"""Where labels go on the screen, after projection: never on one another, never off the scene.

Pure numpy: the scene projects each label's 3D anchor to pixels and asks
here for a place; the tests check the boxes it gives. Each label takes the
free place nearest its anchor, searched outwards in screen space; where a
place a little further is off the model, it takes that, so that it reads on
the background rather than on the surface. A label that must sit further
than a short distance away is drawn with a leader line to its anchor, and
no leader crosses another label while a place is left where none would.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray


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
        rows, columns = self.cells.shape
        # A summed-area table: :meth:`counts` answers each box in four look-ups, however large.
        self._table = np.zeros((rows + 1, columns + 1), dtype=np.int64)
        self._table[1:, 1:] = self.cells.cumsum(axis=0).cumsum(axis=1)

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

    def counts(self, boxes: NDArray[np.float64]) -> NDArray[np.int64]:
        """How many cells under each box are taken, as :meth:`covers` counts them.

        Parameters
        ----------
        boxes : ndarray, shape (N, 4)
            (x0, y0, x1, y1) of each box, in pixels.

        Returns
        -------
        counts : ndarray of int, shape (N,)
        """
        boxes = np.asarray(boxes, dtype=np.float64).reshape(-1, 4)
        rows, columns = self.cells.shape
        table = self._table
        # The four edges at once, clipped with one pair of ufuncs (np.clip costs more).
        cell = np.floor(boxes / self.size) + (0, 0, 1, 1)
        limits = np.array([columns, rows, columns, rows], dtype=np.float64)
        edges = np.minimum(np.maximum(cell, 0.0), limits).astype(np.int64)
        column0, row0, column1, row1 = edges.T
        row1, column1 = np.maximum(row0, row1), np.maximum(column0, column1)
        counts: NDArray[np.int64] = (
            table[row1, column1]
            - table[row0, column1]
            - table[row1, column0]
            + table[row0, column0]
        )
        return counts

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
    """Boxes for labels as near their anchors as they can be, apart and inside the view.

    Labels are placed in the order given, so the first keep the places
    nearest their anchors. For each label the places around its anchor are
    tried nearest first, measured from the anchor to the box's nearest edge:
    the first that covers no other label, no place kept clear and no line is
    taken, unless one a little further (:data:`MODEL_COST` label heights at
    most) is also off the model. Only where nothing within
    :data:`NEAR_REACH` label heights is free does the search go over the whole
    view, nearest first; a label so far away needs a leader line
    (:func:`needs_leader`).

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
        Where the model is on the screen: a label keeps off it where a place
        off it is at most :data:`MODEL_COST` label heights further than the
        nearest free one.
    lines : Occupancy, optional
        Where thin lines are drawn (the angles' arcs, the axes): a label on a
        line reads as crossed out, so no label covers one while any place in
        the view is free of them.

    Returns
    -------
    boxes : list of Box
        One per label, in the order given.
    """
    if len(anchors) != len(sizes):
        raise ValueError(f"sizes: expected one per anchor ({len(anchors)}), got {len(sizes)}")
    taken = _Taken(keep_clear or [], gap, lines)
    placed: list[Box] = []
    for anchor, size in zip(anchors, sizes, strict=True):
        label = _fitted(anchor, size, view, margin)
        choice = _nearest_free(label, taken, avoid)
        taken.add(choice, label[:2])
        placed.append(choice)
    return placed


class _Taken:
    """What a label may not cover: the labels placed, their leader lines, the lines drawn.

    Parameters
    ----------
    boxes : list of Box
        Places kept clear from the start.
    gap : float
        Kept free about each label.
    lines : Occupancy or None
        The thin lines drawn.
    """

    def __init__(self, boxes: list[Box], gap: float, lines: Occupancy | None) -> None:
        self.boxes = np.array([(b.x0, b.y0, b.x1, b.y1) for b in boxes], dtype=np.float64)
        self.boxes = self.boxes.reshape(-1, 4)
        #: Points along the leader lines drawn so far, shape (N, 2).
        self.leaders = np.zeros((0, 2))
        self.gap = gap
        self.lines = lines

    def add(self, box: Box, anchor: tuple[float, float]) -> None:
        """Take ``box``, and its leader line to ``anchor`` if it needs one."""
        self.boxes = np.vstack((self.boxes, (box.x0, box.y0, box.x1, box.y1)))
        if needs_leader(box, anchor):
            self.leaders = np.vstack(
                (
                    self.leaders,
                    _leader_points(np.array([box.x0, box.y0, box.x1, box.y1])[None, :], anchor)[0],
                )
            )

    def free(self, boxes: NDArray[np.float64], lines: bool = True) -> NDArray[np.bool_]:
        """Which of ``boxes`` (N, 4) cover no label, no leader and, if ``lines``, no line."""
        free = ~_overlapping(boxes, self.boxes, self.gap)
        if len(self.leaders):
            free &= ~_overlapping(boxes, np.hstack((self.leaders, self.leaders)), 1.0)
        if lines and self.lines is not None:
            free &= self.lines.counts(boxes) == 0
        return free

    def first_uncrossed(self, boxes: NDArray[np.float64], anchor: tuple[float, float]) -> int:
        """The first of ``boxes`` whose leader to ``anchor``, if it needs one, crosses no label.

        A leader across another label would join the wrong words. The boxes are
        checked in slices, in their order, since the first usually needs no leader.

        Returns
        -------
        index : int
            -1 if every one of them would cross.
        """
        # A place that holds the anchor (a grip's about its own point) every leader must
        # leave: it is no crossing, and counted as one it would leave no place uncrossed.
        x, y = anchor
        taken = self.boxes
        taken = taken[
            ~((taken[:, 0] < x) & (x < taken[:, 2]) & (taken[:, 1] < y) & (y < taken[:, 3]))
        ]
        start, length = 0, 16
        while start < len(boxes):
            part = boxes[start : start + length]
            height = part[:, 3] - part[:, 1]
            ok = _distances(part, anchor) <= LEADER_AT * height
            led = np.flatnonzero(~ok)
            if len(led) and len(taken):
                points = _leader_points(part[led], anchor).reshape(-1, 2)
                crossed = _overlapping(np.hstack((points, points)), taken, 0.0)
                ok[led] = ~crossed.reshape(len(led), -1).any(axis=1)
            elif len(led):
                ok[led] = True
            if ok.any():
                return start + int(np.argmax(ok))
            start, length = start + length, 4 * length
        return -1


def _overlapping(
    boxes: NDArray[np.float64], others: NDArray[np.float64], gap: float
) -> NDArray[np.bool_]:
    """Which of ``boxes`` (N, 4) share area with any of ``others`` (K, 4) grown by ``gap``.

    Returns
    -------
    overlapping : ndarray of bool, shape (N,)
    """
    if not len(others) or not len(boxes):
        return np.zeros(len(boxes), dtype=bool)
    b, o = boxes[:, None, :], others[None, :, :]
    hit = (
        (b[..., 0] - gap < o[..., 2])
        & (o[..., 0] - gap < b[..., 2])
        & (b[..., 1] - gap < o[..., 3])
        & (o[..., 1] - gap < b[..., 3])
    )
    overlapping: NDArray[np.bool_] = np.asarray(hit.any(axis=1), dtype=np.bool_)
    return overlapping


def _distances(boxes: NDArray[np.float64], anchor: tuple[float, float]) -> NDArray[np.float64]:
    """:func:`distance_to` for many boxes, shape (N, 4), at once."""
    x, y = anchor
    dx = np.maximum(np.maximum(boxes[:, 0] - x, x - boxes[:, 2]), 0.0)
    dy = np.maximum(np.maximum(boxes[:, 1] - y, y - boxes[:, 3]), 0.0)
    distances: NDArray[np.float64] = np.hypot(dx, dy)
    return distances


#: The most points along a leader line where it is checked for crossing labels.
_LEADER_SAMPLES = 96


def _leader_points(boxes: NDArray[np.float64], anchor: tuple[float, float]) -> NDArray[np.float64]:
    """Points a few pixels apart along each leader from ``anchor`` to its box, (N, S, 2).

    The ends are left out, as the leader drawn stops short of its point and of its letters.
    """
    x, y = anchor
    ends = np.column_stack(
        (np.clip(x, boxes[:, 0], boxes[:, 2]), np.clip(y, boxes[:, 1], boxes[:, 3]))
    )
    lengths = np.hypot(ends[:, 0] - x, ends[:, 1] - y)
    count = int(min(max(np.ceil(lengths.max(initial=0.0) / 3.0), 2), _LEADER_SAMPLES))
    # From 3 pixels after the point to 2 before the box, as the leader is drawn.
    share = np.linspace(0.0, 1.0, count)[None, :]
    first = np.minimum(3.0, lengths / 3)[:, None]
    last = (lengths - np.minimum(2.0, lengths / 3))[:, None]
    along = (first + share * (last - first)) / np.maximum(lengths, 1e-9)[:, None]
    points: NDArray[np.float64] = (
        np.array([x, y])[None, None, :] + along[:, :, None] * (ends - (x, y))[:, None, :]
    )
    return points


def distance_to(box: Box, anchor: tuple[float, float]) -> float:
    """How far ``anchor`` is from the nearest point of ``box``, in pixels (0 inside it)."""
    x, y = anchor
    dx = max(box.x0 - x, 0.0, x - box.x1)
    dy = max(box.y0 - y, 0.0, y - box.y1)
    return float(np.hypot(dx, dy))


def needs_leader(box: Box, anchor: tuple[float, float]) -> bool:
    """Whether a label at ``box`` is far enough from ``anchor`` to be joined to it by a line."""
    return distance_to(box, anchor) > LEADER_AT * (box.y1 - box.y0)


#: A label this many of its heights or more from its anchor is joined to it by a leader line.
LEADER_AT = 1.0
#: Kept between a label and its own anchor, in label heights: the point stays in sight.
CLEARANCE = 0.15
#: How far the search near an anchor reaches, in label heights, before it takes the whole view.
NEAR_REACH = 4.0
#: How much nearer, in label heights, a place on the model must be to win over one off it.
MODEL_COST = 1.5


@functools.lru_cache(maxsize=64)
def _offsets(width: float, height: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Box corners about an anchor, nearest first, and their distances to it.

    A grid of a sixth of the label's height out to :data:`NEAR_REACH` heights
    on every side; among places equally far, those above and to the right of
    the anchor (where a reader looks first) come first.

    Returns
    -------
    corners : ndarray, shape (N, 2)
        (x0, y0) of each box relative to the anchor.
    distances : ndarray, shape (N,)
        Rounded to the grid's step, with the small cost of leaning left or down.
    """
    step = max(1.0, height / 6)
    reach = NEAR_REACH * height
    xs = np.arange(-width - reach, reach + 1e-9, step)
    ys = np.arange(-height - reach, reach + 1e-9, step)
    x0, y0 = (grid.ravel() for grid in np.meshgrid(xs, ys))
    dx = np.maximum.reduce([x0, np.zeros_like(x0), -(x0 + width)])
    dy = np.maximum.reduce([y0, np.zeros_like(y0), -(y0 + height)])
    distances = np.hypot(dx, dy)
    keep = distances >= CLEARANCE * height
    x0, y0, distances = x0[keep], y0[keep], distances[keep]
    # Up and right of the anchor first: a small cost for the box's middle lying left or below.
    lean = 0.02 * step * ((x0 + width / 2 < 0).astype(float) + (y0 + height / 2 < 0))
    key = np.round(distances / step) * step + lean
    order = np.argsort(key, kind="stable")
    corners = np.column_stack((x0[order], y0[order]))
    corners.setflags(write=False)
    ordered = key[order]
    ordered.setflags(write=False)
    return corners, ordered


def _nearest_free(label: _Label, taken: _Taken, avoid: Occupancy | None) -> Box:
    """The place for ``label``: nearest its anchor and free, off the model if not much further."""
    ax, ay, w, h, width, height, margin = label
    corners, distances = _offsets(round(w, 1), round(h, 1))
    best: tuple[float, NDArray[np.float64]] | None = None
    # Nearest first, in growing slices: most labels find their place in the first.
    start, length = 0, 256
    while start < len(corners) and (best is None or distances[start] < best[0]):
        part = slice(start, start + length)
        start, length = start + length, 4 * length
        boxes = np.column_stack((corners[part] + (ax, ay), corners[part] + (ax + w, ay + h)))
        inside = (
            (boxes[:, 0] >= margin)
            & (boxes[:, 1] >= margin)
            & (boxes[:, 2] <= width - margin)
            & (boxes[:, 3] <= height - margin)
        )
        boxes, cost = boxes[inside], distances[part][inside]
        free = taken.free(boxes)
        if not free.any():
            continue
        boxes, cost = boxes[free], cost[free].copy()
        if avoid is not None:
            cost += MODEL_COST * h * (avoid.counts(boxes) > 0)
        order = np.argsort(cost, kind="stable")
        index = taken.first_uncrossed(boxes[order], (ax, ay))
        if index >= 0 and (best is None or cost[order[index]] < best[0]):
            best = (float(cost[order[index]]), boxes[order[index]])
    if best is not None:
        x0, y0, x1, y1 = best[1]
        return Box(float(x0), float(y0), float(x1), float(y1))
    far = _everywhere(*label)
    # Off the lines if it can be, and with a leader that crosses no label if it can be.
    for lines, crossing in ((True, False), (False, False), (False, True)):
        if not len(far):
            break
        places = far[taken.free(far, lines)]
        index = (0 if len(places) else -1) if crossing else taken.first_uncrossed(places, (ax, ay))
        if index >= 0:
            x0, y0, x1, y1 = places[index]
            return Box(float(x0), float(y0), float(x1), float(y1))
    # A view too small for every label: the last one goes where it is nearest.
    return _clamped(*label)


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
    # Plain min and max: np.clip on a number costs 25 µs, a tenth of a label's layout.
    ax = min(max(float(ax), margin), width - margin) if math.isfinite(ax) else width / 2
    ay = min(max(float(ay), margin), height - margin) if math.isfinite(ay) else height / 2
    return ax, ay, w, h, width, height, margin


def _clamped(
    x0: float, y0: float, w: float, h: float, width: float, height: float, margin: float
) -> Box:
    x0 = min(max(x0, margin), width - margin - w)
    y0 = min(max(y0, margin), height - margin - h)
    return Box(x0, y0, x0 + w, y0 + h)


def _everywhere(
    ax: float, ay: float, w: float, h: float, width: float, height: float, margin: float
) -> NDArray[np.float64]:
    """Every box on a grid of half a label's height over the view, nearest the anchor first.

    Returns
    -------
    boxes : ndarray, shape (N, 4)
        (x0, y0, x1, y1) of each.
    """
    step = max(2.0, h / 2)
    xs = np.arange(margin, width - margin - w + 1e-9, step)
    ys = np.arange(margin, height - margin - h + 1e-9, step)
    x0, y0 = (grid.ravel() for grid in np.meshgrid(xs, ys))
    dx = np.maximum.reduce([x0 - ax, np.zeros_like(x0), ax - x0 - w])
    dy = np.maximum.reduce([y0 - ay, np.zeros_like(y0), ay - y0 - h])
    order = np.argsort(np.hypot(dx, dy), kind="stable")
    return np.column_stack((x0[order], y0[order], x0[order] + w, y0[order] + h))
