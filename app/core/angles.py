"""The angles drawn in the scene: θ about the axis, and α and β while their steps run. No Qt.

Each arc is a polyline of a fixed number of points, so that the scene can
move its points in place as the angle plays, without new meshes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

import freerot as fr
from app.core.formatting import TRUE_MINUS, number
from app.core.lesson import Lesson
from app.core.placement import Placement

FloatArray = NDArray[np.float64]

#: Points along every arc.
ARC_POINTS = 65
#: Below this sweep, in radians, an arc is not drawn: there is no angle to see.
SMALLEST_SWEEP = 1e-6
#: Below this :func:`x_axis_nearness` (the axis within 0.57° of ±X) the Steps panel
#: explains that α is undefined at X. There, one unit of the panels' fourth decimal
#: in c2 or c3 turns α by more than 0.57° (dα ≈ dc/√(c2² + c3²)), and by whole
#: degrees nearer X, while R moves by no more than that unit.
GIMBAL_NEARNESS = 0.01
#: Below this :func:`x_axis_nearness` (the axis within 3° of ±X) the scene's α arc says
#: that α is undefined on X, and that it jumps: a few degrees of c turn α by tens.
SCENE_GIMBAL_NEARNESS = math.sin(math.radians(3.0))
#: α changing by more than this, in radians, from one lesson to the next is a jump, which
#: the scene's arc sweeps through rather than snapping to.
ALPHA_JUMP = math.radians(20.0)
#: How long the α arc takes to sweep through a jump, in seconds.
SWEEP_SECONDS = 0.4


@dataclass(frozen=True)
class AngleMark:
    """One angle in the scene.

    Attributes
    ----------
    name : str
        "theta", "alpha" or "beta".
    centre : ndarray, shape (3,)
        The arc's centre, on its axis.
    points : ndarray, shape (ARC_POINTS, 3)
        The arc, before ``carried`` moves it.
    label_point : ndarray, shape (3,)
        Where its value is written, just outside the arc's middle.
    text : str
        The angle's name and value, such as "θ = 30.0°".
    visible : bool
        Whether it is drawn for this lesson.
    label_alone : bool
        Whether its value is written though no arc is drawn: α with c on ±X,
        where the label says that α is undefined.
    """

    name: str
    centre: FloatArray
    points: FloatArray
    label_point: FloatArray
    text: str
    visible: bool
    label_alone: bool = False


def arc(
    centre: FloatArray,
    axis: FloatArray,
    start: FloatArray,
    sweep: float,
    radius: float,
    count: int = ARC_POINTS,
) -> FloatArray:
    """Points on a circular arc about ``axis`` through ``centre``, right-hand sense.

    Parameters
    ----------
    centre : ndarray, shape (3,)
    axis : ndarray, shape (3,)
        Unit vector about which the arc turns.
    start : ndarray, shape (3,)
        Unit vector perpendicular to ``axis`` where the arc begins.
    sweep : float
        Radians, signed.
    radius : float
    count : int
        How many points, the first at ``start`` and the last at the whole sweep.

    Returns
    -------
    points : ndarray, shape (count, 3)
    """
    angles = np.linspace(0.0, sweep, count)
    # axis × start, written out: np.cross takes 40 µs for one pair, and a play makes
    # six arcs a frame.
    (a1, a2, a3), (s1, s2, s3) = np.asarray(axis).tolist(), np.asarray(start).tolist()
    side = np.array((a2 * s3 - a3 * s2, a3 * s1 - a1 * s3, a1 * s2 - a2 * s1))
    points: FloatArray = centre + radius * (
        np.cos(angles)[:, None] * start + np.sin(angles)[:, None] * side
    )
    return points


def shadow_direction(direction: FloatArray) -> FloatArray:
    """The unit vector along c's shadow (0, c2, c3) on the YZ plane, where α's arc begins.

    Taken from α's own cosine and sine rather than by dividing the shadow by its
    length: near ±X that length is as small as 1e-300, squares to zero, or is
    subnormal with a few bits, and (0, c2, c3)/|…| would be NaN or not of unit
    length. On ±X itself, where there is no shadow, it is +Z, where α = 0 leaves it.

    Parameters
    ----------
    direction : ndarray, shape (3,)
        The unit axis direction c.

    Returns
    -------
    start : ndarray, shape (3,)
        Of unit length within rounding, in the YZ plane.
    """
    angles = fr.composite_angles(direction)
    # cos α = |c3|/d and sin α = sgn(c3)·c2/d, so (c2, c3)/d = sgn(c3)·(sin α, cos α).
    sign = -1.0 if direction[2] < 0.0 else 1.0
    return np.array([0.0, sign * angles.sin_alpha, sign * angles.cos_alpha])


def x_axis_nearness(direction: tuple[float, float, float] | FloatArray) -> float:
    """√(c2² + c3²)/|c|: the sine of the angle between the axis and the X axis.

    α = atan(c2 / c3) is the ratio of these two vanishing numbers as the axis
    turns to ±X (the composite's own gimbal): below :data:`GIMBAL_NEARNESS` the
    panel says so.

    Parameters
    ----------
    direction : sequence of 3 float
        c, of any nonzero length (as typed).

    Returns
    -------
    nearness : float
        In [0, 1]: 0 on ±X, 1 in the YZ plane.
    """
    c1, c2, c3 = (float(value) for value in direction)
    # math.hypot scales: no overflow at 1e300 and no underflow at 1e-300.
    return math.hypot(c2, c3) / math.hypot(c1, c2, c3)


def _degrees(radians: float) -> str:
    return number(float(np.degrees(radians)), 1, minus=TRUE_MINUS) + "°"


def theta_step(decomposition: fr.Decomposition) -> int:
    """The number of the step that turns by θ, counted from 1."""
    for index, step in enumerate(decomposition.steps, start=1):
        if "by θ" in step.name:
            return index
    raise ValueError(f"decomposition: expected a step that turns by θ, got {decomposition!r}")


def _mark(
    name: str,
    symbol: str,
    centre: FloatArray,
    axis: FloatArray,
    start: FloatArray,
    sweep: float,
    radius: float,
    value: float,
    visible: bool,
) -> AngleMark:
    points = arc(centre, axis, start, sweep, radius)
    # The end of an arc of half the sweep: only its two ends are needed.
    middle = arc(centre, axis, start, sweep / 2, 1.18 * radius, count=2)[-1]
    return AngleMark(
        name,
        np.asarray(centre, dtype=np.float64),
        points,
        middle,
        f"{symbol} = {_degrees(value)}",
        bool(visible and abs(sweep) > SMALLEST_SWEEP and radius > 0),
    )


def theta_mark(lesson: Lesson, place: Placement, turn_step: int) -> AngleMark:
    """The θ arc of :func:`angle_marks`, for a method that turns by θ at step ``turn_step``.

    θ's arc needs no decomposition of its own: a new angle, which leaves the
    axis and its α and β as they were, redraws this arc alone.
    """
    c = lesson.axis.direction
    theta = np.radians(lesson.angle)
    if lesson.step == 0 or lesson.step > turn_step:
        theta_shown = theta
    elif lesson.step == turn_step:
        theta_shown = theta * lesson.fraction
    else:
        theta_shown = 0.0
    offset = place.orbit_point - place.orbit_foot
    radius = float(np.linalg.norm(offset))
    start = offset / radius if radius > 0 else place.frame[:, 0]
    visible = lesson.step == 0 or lesson.step >= turn_step
    return _mark(
        "theta", "θ", place.orbit_foot, c, start, theta_shown, 0.8 * radius, theta, visible
    )


def angle_marks(
    lesson: Lesson, place: Placement, decomposition: fr.Decomposition | None = None
) -> dict[str, AngleMark]:
    """The θ, α and β arcs for a lesson, by name.

    θ is drawn at the orbit point's foot, from the point at rest to where it
    turns, in the plane perpendicular to c: whole at step 0, growing during the
    step that turns by θ, whole after it. α (about X, into the XZ plane) and
    β (about Y, onto Z) are drawn at the origin during their own steps of the
    composite method, growing with the step. ``decomposition`` is the lesson's, if
    already made.
    """
    axis = lesson.axis
    c = axis.direction
    if decomposition is None:
        decomposition = fr.decompose(axis, lesson.angle, lesson.method, degrees=True)
    marks = {"theta": theta_mark(lesson, place, theta_step(decomposition))}
    size = 0.8 * place.radius
    origin = np.zeros(3)
    x_axis, y_axis = np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])
    alpha_step = beta_step = None
    if lesson.method == "composite":
        alpha_step, beta_step = decomposition.steps[1], decomposition.steps[2]
    # α turns c's shadow on the YZ plane about X; β turns the result about Y.
    has_shadow = bool(c[1] != 0.0 or c[2] != 0.0)
    alpha = float(alpha_step.angle or 0.0) if alpha_step is not None else 0.0
    marks["alpha"] = _mark(
        "alpha",
        "α",
        origin,
        x_axis,
        shadow_direction(c),
        alpha * (lesson.fraction if lesson.step == 2 else 1.0),
        size,
        alpha,
        alpha_step is not None and lesson.step == 2 and has_shadow,
    )
    in_xz = decomposition.steps[1].matrix[:3, :3] @ c if alpha_step is not None else c
    beta = float(beta_step.angle or 0.0) if beta_step is not None else 0.0
    marks["beta"] = _mark(
        "beta",
        "β",
        origin,
        y_axis,
        in_xz / np.linalg.norm(in_xz),
        beta * (lesson.fraction if lesson.step == 3 else 1.0),
        size,
        beta,
        beta_step is not None and lesson.step == 3,
    )
    return marks


def alpha_mark(
    direction: FloatArray, alpha: float, fraction: float, size: float, visible: bool
) -> AngleMark:
    """α's arc for an α that need not be c's own: the arc sweeping through a jump.

    The arc ends where c's own α arc ends, on +Z (−Z for c3 < 0), and begins α
    before it, so that an α between the old and the new one is drawn as an arc
    between theirs.

    Parameters
    ----------
    direction : ndarray, shape (3,)
        The unit c, whose c3's sign says where the arc ends.
    alpha : float
        The α drawn, in radians.
    fraction : float
        How much of it is drawn, as the step plays.
    size : float
        The arc's radius.
    visible : bool
        Whether α's step is shown.
    """
    sign = -1.0 if direction[2] < 0.0 else 1.0
    start = np.array([0.0, sign * math.sin(alpha), sign * math.cos(alpha)])
    x_axis = np.array([1.0, 0.0, 0.0])
    return _mark("alpha", "α", np.zeros(3), x_axis, start, alpha * fraction, size, alpha, visible)


def eased(start: float, end: float, progress: float) -> float:
    """From ``start`` to ``end`` as ``progress`` goes from 0 to 1, slow at both ends.

    ``end`` itself from ``progress`` 1 on, so that a sweep ends exactly on it.
    """
    if progress >= 1.0:
        return end
    progress = max(0.0, progress)
    smooth = progress * progress * (3.0 - 2.0 * progress)
    return start + (end - start) * smooth
