"""The named camera views: along the axis, along X, Y or Z, and isometric. No Qt, no VTK.

Each view is a direction from the focal point towards the camera and a
view-up, so that the scene and the tests compute the same camera.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

import freerot as fr
from app.core.lesson import CAMERA_VIEWS, Camera, Lesson

FloatArray = NDArray[np.float64]

#: Each view's name, the View menu's words and its key.
VIEWS: dict[str, tuple[str, str]] = {
    "axis": ("Look along the axis (down c, from its tip)", "A"),
    "x": ("Look along X (X towards you)", "X"),
    "y": ("Look along Y (Y towards you)", "Y"),
    "z": ("Look along Z, from above", "Z"),
    "iso": ("Isometric", "I"),
}
assert tuple(VIEWS) == CAMERA_VIEWS, "the lesson remembers exactly these views"
#: How far the camera may turn from a named view, in radians, and still keep it:
#: a hand on the mouse turns it further at once, rounding never does.
VIEW_TOLERANCE = 1e-6


def view_direction(name: str, lesson: Lesson) -> tuple[FloatArray, FloatArray]:
    """Where the camera stands for view ``name``, seen from the focal point, and its up.

    Parameters
    ----------
    name : str
        One of :data:`VIEWS`.
    lesson : Lesson

    Returns
    -------
    towards_camera : ndarray, shape (3,)
        A unit vector from the focal point to the camera.
    up : ndarray, shape (3,)
        A unit vector perpendicular to it, up on the screen.

    Notes
    -----
    Along the axis the camera sits at the tip of c looking back towards u, the
    sense in which a positive θ turns counter-clockwise; a points right and b
    up, as X and Y do in §1's plane.
    """
    if name == "axis":
        frame = fr.frame_from_axis(lesson.axis.direction)
        return frame[:, 2].copy(), frame[:, 1].copy()
    fixed = {
        "x": ((1.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
        "y": ((0.0, 1.0, 0.0), (0.0, 0.0, 1.0)),
        "z": ((0.0, 0.0, 1.0), (0.0, 1.0, 0.0)),
        "iso": ((1.0, -1.0, 1.0), (-1.0, 1.0, 2.0)),
    }
    if name not in fixed:
        raise ValueError(f"view: expected one of {', '.join(VIEWS)}, got {name!r}")
    towards, up = (np.array(v) / np.linalg.norm(v) for v in fixed[name])
    return towards, up


def camera_for(name: str, lesson: Lesson, focal: FloatArray, distance: float) -> Camera:
    """The camera of view ``name`` looking at ``focal`` from ``distance`` away.

    Returns
    -------
    camera : (position, focal point, view-up)
        As :attr:`Lesson.camera` stores it.
    """
    towards, up = view_direction(name, lesson)
    focal = np.asarray(focal, dtype=np.float64)
    position = focal + float(distance) * towards
    px, py, pz = (float(v) for v in position)
    fx, fy, fz = (float(v) for v in focal)
    ux, uy, uz = (float(v) for v in up)
    return ((px, py, pz), (fx, fy, fz), (ux, uy, uz))


def keeps_view(name: str, lesson: Lesson, camera: Camera) -> bool:
    """Whether ``camera`` still looks as view ``name`` does for ``lesson``.

    Zooming and panning keep a view; turning the camera by hand does not.
    """
    towards, up = view_direction(name, lesson)
    position, focal, view_up = (np.asarray(v, dtype=np.float64) for v in camera)
    offset = position - focal
    length, up_length = float(np.linalg.norm(offset)), float(np.linalg.norm(view_up))
    if length == 0.0 or up_length == 0.0:
        return False
    # A camera's up need not be perpendicular to its direction: compare its projection.
    seen_up = view_up / up_length - (view_up / up_length @ towards) * towards
    seen = float(np.linalg.norm(seen_up))
    return bool(
        np.linalg.norm(offset / length - towards) <= VIEW_TOLERANCE
        and seen > 0.0
        and np.linalg.norm(seen_up / seen - up) <= VIEW_TOLERANCE
    )


def fit(
    points: FloatArray,
    towards: FloatArray,
    up: FloatArray,
    view_angle: float,
    aspect: float,
    margin: float = 1.1,
) -> tuple[Camera, float]:
    """A camera looking along ``-towards`` that shows every one of ``points``.

    Parameters
    ----------
    points : ndarray, shape (N, 3)
        What must be in view.
    towards, up : ndarray, shape (3,)
        Unit vectors: from the focal point to the camera, and up on the screen.
    view_angle : float
        The perspective camera's vertical angle of view, in degrees.
    aspect : float
        The view's width over its height.
    margin : float
        How much larger than the points' extent the view is.

    Returns
    -------
    camera : (position, focal point, view-up)
        The focal point is the middle of the points' extent across the view,
        so that they are centred; the distance fits them in perspective.
    parallel_scale : float
        Half the view's height for a parallel projection of the same points.
    """
    points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    towards = np.asarray(towards, dtype=np.float64)
    up = np.asarray(up, dtype=np.float64)
    right = np.cross(up, towards)
    low, high = points.min(axis=0), points.max(axis=0)
    size = max(float(np.linalg.norm(high - low)), 1e-9)
    across = points @ np.column_stack((right, up, towards))
    middle = (across.min(axis=0) + across.max(axis=0)) / 2
    focal = np.column_stack((right, up, towards)) @ middle
    x, y, z = (across - middle).T
    aspect = max(float(aspect), 1e-3)
    half_height = margin * max(float(np.abs(y).max()), float(np.abs(x).max()) / aspect, 1e-9 * size)
    slope = float(np.tan(np.radians(view_angle) / 2))
    # In perspective a point at depth z before the focal plane needs the camera further back.
    reach = np.maximum(np.abs(y), np.abs(x) / aspect) * margin / slope + z
    distance = max(float(reach.max()), half_height / slope, 1e-9 * size)
    position = focal + distance * towards
    camera = (
        tuple(float(v) for v in position),
        tuple(float(v) for v in focal),
        tuple(float(v) for v in up),
    )
    return camera, half_height  # type: ignore[return-value]
