"""Where a lesson puts things: the axis items about the model, the model's matrix, the caption.

Pure numpy and freerot, so that the scene, the off-screen renderer and the
panels compute the same numbers.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

import freerot as fr
from app.core.camera_views import fit
from app.core.formatting import number
from app.core.lesson import Lesson
from app.core.step_order import swap_ghost

FloatArray = NDArray[np.float64]

#: What each step aims the axis at, drawn faintly while that step is shown:
#: the composite turns the axis into the XZ plane (step 2), onto Z (step 3) and
#: turns about Z (step 4); the frame method carries c onto Z (Aᵀ) and turns about it.
GUIDES: dict[str, dict[int, tuple[str, ...]]] = {
    "composite": {2: ("guide_xz",), 3: ("guide_z",), 4: ("guide_z",)},
    "frame": {2: ("guide_z",), 3: ("guide_z",)},
}


@dataclass(frozen=True)
class Placement:
    """Where the axis-related items stand, computed from the model and the axis.

    Attributes
    ----------
    centre : ndarray, shape (3,)
        The model's centre.
    radius : float
        The model's bounding radius about its centre.
    foot : ndarray, shape (3,)
        The model centre's foot on the axis.
    arrow_start, arrow_end : ndarray, shape (3,)
        The axis arrow, through u and across the model.
    orbit_point : ndarray, shape (3,)
        The point whose orbit is drawn.
    orbit_foot : ndarray, shape (3,)
        Its foot on the axis, the orbit's centre.
    orbit_radius : float
    frame : ndarray, shape (3, 3)
        A, with columns a, b, c.
    farthest : ndarray, shape (3,)
        The model's vertex farthest from the axis: the orbit point unless the
        lesson names its own.
    """

    centre: FloatArray
    radius: float
    foot: FloatArray
    arrow_start: FloatArray
    arrow_end: FloatArray
    orbit_point: FloatArray
    orbit_foot: FloatArray
    orbit_radius: float
    frame: FloatArray
    farthest: FloatArray

    @property
    def distance(self) -> float:
        """How far the model's centre is from the axis."""
        return float(np.linalg.norm(self.centre - self.foot))

    @property
    def far_from_axis(self) -> bool:
        """Whether the model is so far from the axis that beside its orbit it cannot be seen."""
        return self.distance > FAR_FROM_AXIS * self.radius


#: A model this many times its radius from the axis is drawn too small to see: the camera
#: frames its orbit, and beside the orbit the model is a fiftieth across or less.
FAR_FROM_AXIS = 50.0

#: From this many vertices on, the farthest one is looked for in float32 first.
_SINGLE_PRECISION_FROM = 4096


def bounds(points: NDArray[np.floating]) -> tuple[FloatArray, FloatArray]:
    """The smallest and largest coordinate along each axis.

    Parameters
    ----------
    points : ndarray, shape (N, 3)
        N ≥ 1 vertices, float32 or float64.

    Returns
    -------
    low, high : ndarray, shape (3,)
        In float64; the values are those of ``points`` exactly.
    """
    points = np.asarray(points)
    if points.ndim != 2 or points.shape[1] != 3 or len(points) == 0:
        raise ValueError(f"expected vertices of shape (N, 3) with N ≥ 1, got shape {points.shape}")
    # A column at a time: numpy reduces one strided column about ten times faster than
    # it reduces an (N, 3) array along axis 0 (1.4 ms against 26 ms for 500 000 vertices).
    low = np.array([points[:, k].min() for k in range(3)], dtype=np.float64)
    high = np.array([points[:, k].max() for k in range(3)], dtype=np.float64)
    return low, high


def _squared_distances(points: NDArray[np.floating], u: FloatArray, c: FloatArray) -> FloatArray:
    relative = points - u.astype(points.dtype)
    heights = relative @ c.astype(points.dtype)
    squared: FloatArray = np.einsum("ij,ij->i", relative, relative)
    squared -= heights * heights
    return squared


def _squared_distances_by_column(
    columns: NDArray[np.float32], u: FloatArray, c: FloatArray
) -> NDArray[np.float32]:
    """:func:`_squared_distances` of points given as their three coordinate rows, shape (3, N).

    The same operations in the same order, on contiguous rows: numpy works through
    an (N, 3) array three values at a time, 13 times slower (15 ms against 1.1 ms
    for 500 000 vertices).
    """
    u32, c32 = u.astype(np.float32), c.astype(np.float32)
    x: NDArray[np.float32] = columns[0] - u32[0]
    y, z = columns[1] - u32[1], columns[2] - u32[2]
    heights = x * c32[0]
    heights += y * c32[1]
    heights += z * c32[2]
    x *= x
    y *= y
    z *= z
    x += y
    x += z
    heights *= heights
    x -= heights
    return x


class Vertices:
    """A model's vertices, with what placing the axis items needs of them kept between lessons.

    The bounds do not change with the axis; the vertex farthest from the axis is
    searched for first in a float32 copy made once, a row per coordinate and without
    a float64 temporary of the whole mesh, and every vertex within the float32
    rounding of the largest distance is then measured again in float64. The answer
    is the one of a float64 search: for 500 000 vertices in 1.2 ms instead of 25, on
    every change of the axis, after a copy of 3 ms at construction.

    Everything is made at construction, so that a worker thread can make it.

    Parameters
    ----------
    points : ndarray, shape (N, 3)
        N ≥ 1 vertices, float32 or float64; kept, not copied.

    Attributes
    ----------
    points : ndarray, shape (N, 3)
    low, high : ndarray, shape (3,)
        :func:`bounds` of the points.
    reach : float
        The largest absolute coordinate.
    """

    def __init__(self, points: NDArray[np.floating]) -> None:
        self.points = np.asarray(points)
        self.low, self.high = bounds(self.points)
        self.reach = float(np.max(np.maximum(np.abs(self.low), np.abs(self.high))))
        self._columns: NDArray[np.float32] | None = None
        self._last_farthest: tuple[tuple[float, ...], int] | None = None
        if len(self.points) >= _SINGLE_PRECISION_FROM:
            with np.errstate(over="ignore"):
                self._columns = np.ascontiguousarray(self.points.T, dtype=np.float32)

    def farthest(self, u: FloatArray, c: FloatArray) -> int:
        """The index of the vertex farthest from the line through ``u`` along the unit ``c``.

        The squared distance is ``|p − u|² − ((p − u)·c)²`` in float64, and of
        equal distances the first vertex is taken. The last answer is kept: a
        worker thread that makes the vertices can find it for the axis shown, so
        that the window's thread need not search a million vertices again.
        """
        u = np.asarray(u, dtype=np.float64)
        c = np.asarray(c, dtype=np.float64)
        key = (*u.tolist(), *c.tolist())
        if self._last_farthest is not None and self._last_farthest[0] == key:
            return self._last_farthest[1]
        index = self._search(u, c)
        self._last_farthest = (key, index)
        return index

    def _search(self, u: FloatArray, c: FloatArray) -> int:
        points = self.points
        if self._columns is None:
            return int(np.argmax(_squared_distances(points.astype(np.float64), u, c)))
        with np.errstate(over="ignore", invalid="ignore"):
            rough = _squared_distances_by_column(self._columns, u, c)
        if not np.isfinite(rough).all():
            # Coordinates or distances past float32's range (1e19 and more) leave no
            # float32 answer to refine: the float64 search alone gives it.
            return int(np.argmax(_squared_distances(points.astype(np.float64), u, c)))
        scale = self.reach * np.sqrt(3) + float(np.linalg.norm(u))
        # A float32 distance, from float32 coordinates, lies within a few units of
        # float32 rounding of scale² of the float64 one; 64 units leave room to spare.
        slack = 64 * float(np.finfo(np.float32).eps) * scale**2
        near = np.flatnonzero(rough >= float(np.max(rough)) - slack)
        exact = _squared_distances(points[near].astype(np.float64), u, c)
        return int(near[int(np.argmax(exact))])


def vertices_of(points: NDArray[np.floating]) -> Vertices | None:
    """:class:`Vertices` of ``points``, shape (N, 3), or None when N is 0."""
    return Vertices(points) if len(points) else None


def placement(points: NDArray[np.floating] | Vertices, lesson: Lesson) -> Placement:
    """Lay out the axis arrow, the orbit and the frame for a model's points and a lesson.

    Parameters
    ----------
    points : ndarray, shape (N, 3), or Vertices
        The model's N ≥ 1 vertices, float32 or float64; :class:`Vertices` of
        them keep what does not change with the lesson.
    lesson : Lesson
    """
    axis = lesson.axis
    u, c = axis.point, axis.direction
    vertices = points if isinstance(points, Vertices) else Vertices(points)
    low, high = vertices.low, vertices.high
    centre = (low + high) / 2
    radius = max(float(np.linalg.norm(high - low)) / 2, 1e-9)
    foot = u + float((centre - u) @ c) * c
    # The arrow spans the model and reaches past u, so that u is on it.
    along_u = float((u - foot) @ c)
    start = min(-1.35 * radius, along_u - 0.15 * radius)
    end = max(1.35 * radius, along_u + 0.15 * radius)
    farthest = np.array(vertices.points[vertices.farthest(u, c)], dtype=np.float64)
    if lesson.orbit_point is not None:
        orbit_point = np.array(lesson.orbit_point, dtype=np.float64)
    else:
        orbit_point = farthest
    orbit_foot = u + float((orbit_point - u) @ c) * c
    return Placement(
        centre=centre,
        radius=radius,
        foot=foot,
        arrow_start=foot + start * c,
        arrow_end=foot + end * c,
        orbit_point=orbit_point,
        orbit_foot=orbit_foot,
        orbit_radius=float(np.linalg.norm(orbit_point - orbit_foot)),
        frame=fr.frame_from_axis(c),
        farthest=farthest,
    )


def model_matrix(lesson: Lesson) -> FloatArray:
    """The model's 4x4 matrix: the whole rotation, or the steps taken so far.

    Parameters
    ----------
    lesson : Lesson
        With ``step`` 0 the model shows the whole rotation by ``angle``;
        with step k, the product of the first k steps of ``method``, the
        last of them run to ``fraction``.
    """
    if lesson.step == 0:
        return fr.transform_about_axis(lesson.axis, lesson.angle, degrees=True)
    return fr.decompose(lesson.axis, lesson.angle, lesson.method, degrees=True).product(
        lesson.step, lesson.fraction
    )


def frame_matrix(lesson: Lesson) -> FloatArray:
    """The 4x4 matrix that carries the frame triad through the steps.

    The triad belongs to the axis, not to the model: the steps move it (to the
    origin, onto Z and back), but the turn by θ about its own c does not, so the
    triad after the last step is the triad of step 0. It is the product of
    the steps so far with θ = 0; the whole rotation (step 0) leaves it at rest.
    """
    if lesson.step == 0:
        return np.eye(4)
    return fr.decompose(lesson.axis, 0.0, lesson.method).product(lesson.step, lesson.fraction)


def caption(lesson: Lesson) -> str:
    """One line on what the scene shows, for exported images and the presentation.

    With two steps swapped it says so, as the ghost that shows where they leave the model.
    """
    swapped = ""
    if lesson.swapped:
        # Steps that commute for this axis leave the rotation as it is, and draw no ghost.
        seen = "see the ghost" if swap_ghost(lesson) is not None else "still the rotation"
        swapped = f" · steps {lesson.swapped} and {lesson.swapped + 1} swapped, {seen}"
    if lesson.step == 0:
        return f"Rotation by θ = {number(lesson.angle, significant=6)}° about the axis{swapped}"
    decomposition = fr.decompose(lesson.axis, lesson.angle, lesson.method, degrees=True)
    count = len(decomposition.steps)
    step = decomposition.steps[lesson.step - 1]
    text = f"Step {lesson.step} of {count}: {step.name}"
    if step.angle is not None:
        text += f" ({number(float(np.degrees(step.angle)), 1)}°)"
    return text.replace("-", "−") + swapped


def printed_matrix(lesson: Lesson) -> FloatArray:
    """The 4x4 matrix that formula (3) *as printed* gives, about the lesson's axis.

    Returns
    -------
    M : ndarray, shape (4, 4)
        ``(P  u − P·u; 0  1)`` with P = :func:`freerot.paper_formula_as_printed`;
        P is not a rotation, so it shears the model.
    """
    axis = lesson.axis
    printed = fr.paper_formula_as_printed(axis.direction, lesson.angle, degrees=True)
    matrix = np.eye(4)
    matrix[:3, :3] = printed
    matrix[:3, 3] = axis.point - printed @ axis.point
    return matrix


#: Steps' poses whose model centre lies further than this many model radii from the model
#: at rest are not framed: with u far from O (a part at 3000, u beside it), the steps carry
#: the model to O and back, and a view of both would shrink the model to a dot.
FRAMED_STEP_REACH = 5.0


def step_poses(lesson: Lesson, centre: FloatArray, radius: float) -> list[FloatArray]:
    """The model's 4x4 matrices the camera frames: every step of the method, and between.

    Parameters
    ----------
    lesson : Lesson
    centre : ndarray, shape (3,)
        The model's centre at rest.
    radius : float
        The model's bounding radius.

    Returns
    -------
    poses : list of ndarray, shape (4, 4)
        The whole rotation, then each step's end and its halfway point (a turn
        sweeps the model through an arc, of which the ends alone do not show
        the middle), whatever step the lesson shows: a camera fitted once keeps
        the whole decomposition in view as the steps play. Poses farther than
        :data:`FRAMED_STEP_REACH` radii from the model at rest are left out.
    """
    decomposition = fr.decompose(lesson.axis, lesson.angle, lesson.method, degrees=True)
    poses = [fr.transform_about_axis(lesson.axis, lesson.angle, degrees=True)]
    # Each step's poses from the product of the steps before it, as Decomposition.product
    # makes them, but with that product kept from one step to the next.
    before = np.eye(4)
    for step in decomposition.steps:
        poses.append(step.at(0.5) @ before)
        before = step.matrix @ before
        poses.append(before)
    stacked = np.array(poses)
    # Where each pose puts the centre, all at once: a frame asks for them at every new angle.
    offsets = stacked[:, :3, :3] @ centre + stacked[:, :3, 3] - centre
    near = (offsets * offsets).sum(axis=1) <= (FRAMED_STEP_REACH * radius) ** 2
    return [pose for pose, kept in zip(poses, near, strict=True) if kept]


def step_corners(
    corners: FloatArray, lesson: Lesson, centre: FloatArray, radius: float
) -> FloatArray:
    """``corners``, shape (N, 3), moved by each of :func:`step_poses`, stacked: shape (K·N, 3)."""
    poses = step_poses(lesson, centre, radius)
    if not poses:
        unmoved: FloatArray = np.array(corners, dtype=np.float64)
        return unmoved
    stacked = np.array(poses)
    moved: FloatArray = corners @ stacked[:, :3, :3].transpose(0, 2, 1) + stacked[:, None, :3, 3]
    return moved.reshape(-1, 3)


#: Sides of the polygon drawn about each circle a turn by θ takes a point round: its corners
#: hold the circle, so a view that holds them holds the point at every θ.
SWEEP_SIDES = 16


def swept_corners(corners: FloatArray, lesson: Lesson) -> FloatArray | None:
    """Points whose hull holds ``corners`` moved as the model is shown, and by every step, at any θ.

    The model as shown (:func:`model_matrix`) and every pose of :func:`step_poses`
    (unfiltered) are, as functions of θ, ``A·Rz(φ)·B`` with A and B fixed by the
    axis, the method and the step, and φ = θ or a fraction of it: the turn by θ
    takes each point ``B·p`` round a circle about Z, whose circumscribed polygon
    holds it. So what holds these points holds the framed corners for every θ,
    and a camera need not check each new angle.

    Returns
    -------
    points : ndarray, shape (M, 3), or None
        None when the method's θ step is not a turn about Z through the origin.
    """
    rest = fr.decompose(lesson.axis, 0.0, lesson.method)
    turned = fr.decompose(lesson.axis, 90.0, lesson.method, degrees=True)
    varying = [
        index
        for index, (a, b) in enumerate(zip(rest.steps, turned.steps, strict=True))
        if not np.array_equal(a.matrix, b.matrix)
    ]
    quarter = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    if len(varying) != 1 or not np.allclose(turned.steps[varying[0]].matrix[:3, :3], quarter):
        return None
    turn = varying[0]
    before = rest.product(turn)
    # The poses at θ = 0 that θ moves: the whole rotation, each step's from the turn on, as
    # step_poses makes them, and the model as shown when its step is past the turn.
    poses = [np.eye(4)]
    fixed: list[FloatArray] = []
    for index, step in enumerate(rest.steps):
        pair = (step.at(0.5) @ rest.product(index), rest.product(index + 1))
        (poses if index >= turn else fixed).extend(pair)
    shown = model_matrix(lesson.replace(angle=0.0))
    (poses if lesson.step == 0 or lesson.step > turn else fixed).append(shown)
    inner = np.asarray(corners, dtype=np.float64) @ before[:3, :3].T + before[:3, 3]
    spokes = np.linspace(0.0, 2.0 * np.pi, SWEEP_SIDES, endpoint=False)
    reach = np.hypot(inner[:, 0], inner[:, 1]) / np.cos(np.pi / SWEEP_SIDES)
    ring = np.stack(
        (
            np.outer(reach, np.cos(spokes)),
            np.outer(reach, np.sin(spokes)),
            np.repeat(inner[:, 2:], SWEEP_SIDES, axis=1),
        ),
        axis=-1,
    ).reshape(-1, 3)
    outer = np.array([pose @ np.linalg.inv(before) for pose in poses])
    swept = ring @ outer[:, :3, :3].transpose(0, 2, 1) + outer[:, None, :3, 3]
    still = np.array(fixed) if fixed else np.empty((0, 4, 4))
    held = np.asarray(corners) @ still[:, :3, :3].transpose(0, 2, 1) + still[:, None, :3, 3]
    points: FloatArray = np.vstack((swept.reshape(-1, 3), held.reshape(-1, 3)))
    return points


#: How near the model as shown, in its radii, the model at rest, u and the orbit must be to
#: be framed in a single picture: further, they would shrink the model.
POSE_REACH = 3.0
#: How much of the axis a single picture frames, in model radii each side of the model's foot.
AXIS_REACH = 1.1


def pose_points(lesson: Lesson, corners: FloatArray, place: Placement) -> FloatArray:
    """What a single picture of ``lesson`` frames: the pose shown and the axis beside it.

    A window's camera frames every step, so that it keeps the whole
    decomposition in view as the steps play (:func:`step_corners`). One picture
    shows one pose, and a frame of all of them would draw it small: with u
    ten model sizes away, the steps carry the model ten sizes off and back. So
    a picture frames the model as the lesson shows it and the axis as drawn
    at that step, from :data:`AXIS_REACH` model radii before the foot of the
    model's centre to as far after it (however far u is along the axis). The model at rest
    (the ghost), u and the orbit are framed too when they lie within
    :data:`POSE_REACH` radii of the model shown, so that a turn at step 0 shows
    where it started; further, they are left to the picture's edge.

    Parameters
    ----------
    lesson : Lesson
    corners : ndarray, shape (8, 3)
        The corners of the model's box at rest.
    place : Placement

    Returns
    -------
    points : ndarray, shape (N, 3)
    """
    moving = model_matrix(lesson)
    carried = np.eye(4) if lesson.step == 0 else moving
    shown = corners @ moving[:3, :3].T + moving[:3, 3]
    centre = moving[:3, :3] @ place.centre + moving[:3, 3]
    u = carried[:3, :3] @ np.asarray(lesson.axis.point, dtype=np.float64) + carried[:3, 3]
    c = carried[:3, :3] @ place.frame[:, 2]
    foot = u + float((centre - u) @ c) * c
    parts = [shown, foot + np.outer((-AXIS_REACH * place.radius, AXIS_REACH * place.radius), c)]
    near = POSE_REACH * place.radius
    if np.linalg.norm(place.centre - centre) <= near:
        parts.append(corners)
    if np.linalg.norm(u - centre) <= near:
        parts.append(u[None, :])
    orbit_foot = carried[:3, :3] @ place.orbit_foot + carried[:3, 3]
    if place.orbit_radius <= near and np.linalg.norm(orbit_foot - centre) <= near:
        ring = place.orbit_radius * np.vstack((place.frame[:, 0], place.frame[:, 1]))
        ring = ring @ carried[:3, :3].T
        parts.append(orbit_foot + np.vstack((ring, -ring)))
    return np.vstack(parts)


def fit_below(
    points: FloatArray,
    towards: FloatArray,
    up: FloatArray,
    view_angle: float,
    view: tuple[float, float],
    top: float = 0.0,
    parallel: bool = False,
    margin: float = 1.1,
) -> tuple[tuple[tuple[float, ...], ...], float]:
    """A camera that shows ``points`` in the view below its top ``top`` pixels (a caption's).

    The points are fitted, as :func:`app.core.camera_views.fit` does, into a
    view as wide as the whole and ``top`` pixels less tall, and the camera is
    moved up the screen by half of ``top``, so that they stand centred in the
    band below the caption and none of them under it.

    Parameters
    ----------
    points : ndarray, shape (N, 3)
    towards, up : ndarray, shape (3,)
        Unit vectors: from the focal point to the camera, and up on the screen.
    view_angle : float
        The perspective camera's vertical angle of view, in degrees.
    view : (width, height)
        The view's size in pixels.
    top : float
        How much of the view's top is taken, in pixels; at most two thirds are left out.
    parallel : bool
        Whether the camera projects in parallel, which moves by its scale, not its distance.
    margin : float
        How much larger than the points' extent the view is.

    Returns
    -------
    camera : (position, focal point, view-up)
    parallel_scale : float
        Half the whole view's height for a parallel projection.
    """
    width, height = (max(float(v), 1.0) for v in view)
    free = max(height - max(float(top), 0.0), height / 3)
    share = free / height
    slope = float(np.tan(np.radians(view_angle) / 2))
    narrower = float(np.degrees(2 * np.arctan(share * slope)))
    (position, focal, view_up), half = fit(points, towards, up, narrower, width / free, margin)
    scale = half / share
    distance = float(np.linalg.norm(np.subtract(position, focal)))
    per_pixel = 2 * (scale if parallel else distance * slope) / height
    shift = np.asarray(view_up, dtype=np.float64) * (height - free) / 2 * per_pixel
    camera = (
        tuple(float(v) for v in np.add(position, shift)),
        tuple(float(v) for v in np.add(focal, shift)),
        tuple(float(v) for v in view_up),
    )
    return camera, scale
