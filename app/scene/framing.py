"""Where the scene's camera stands: stored cameras, named views and the fit. No Qt.

The camera frames the model at rest, as shown and at every step of its method,
and the axis near it, so that a camera framed once keeps the whole
decomposition in view.
"""

from __future__ import annotations

from typing import Any, overload

import numpy as np
import pyvista as pv
from numpy.typing import NDArray

from app.core.camera_views import fit, keeps_view, view_direction
from app.core.lesson import Camera, Lesson
from app.core.palette import BACKGROUND
from app.core.placement import (
    Placement,
    fit_below,
    model_matrix,
    step_corners,
    swept_corners,
)
from app.scene.labels import ScreenLabels
from app.scene.parts.caption import CaptionPart

FloatArray = NDArray[np.float64]

#: The usual view's direction from the model towards the camera.
_OBLIQUE = np.array([2.6, -3.4, 2.2])


#: The least ratio of the near clipping plane to the far one.
NEAR_PLANE_TOLERANCE = 1e-5


def prepare_plotter(plotter: pv.BasePlotter) -> Any:
    """Light ``plotter`` and set its background and clipping; its corner axes are returned."""
    # The axis may stand far from a small model (u at the origin, a part at 3000): VTK
    # keeps the near plane at least a thousandth of the far one, which then lies
    # between the camera and the model, and the model is not drawn. A hundred
    # thousandth keeps such a model in view; the usual scene's near plane comes from
    # its bounds, not from this.
    plotter.renderer.SetNearClippingPlaneTolerance(NEAR_PLANE_TOLERANCE)
    plotter.set_background(BACKGROUND)  # type: ignore[arg-type]
    plotter.enable_lightkit()
    # VTK's order-independent translucency adds passes over the whole view to every
    # frame (8 ms of a 1 M-triangle model's 90 ms on llvmpipe, for any model). The
    # translucent parts here are one-colour ghosts, planes and sectors, which plain
    # blending draws alike within a few levels of grey.
    plotter.renderer.SetUseOIT(False)
    # pyvista's decorator hides add_axes's signature from mypy.
    return plotter.add_axes(  # type: ignore[call-arg]
        color="black", line_width=3, labels_off=False, interactive=False
    )


def letter_corner_axes(axes: Any, colour: str) -> None:
    """Write the corner axes' letters X, Y and Z in ``colour``."""
    for name in ("GetXAxisCaptionActor2D", "GetYAxisCaptionActor2D", "GetZAxisCaptionActor2D"):
        getter = getattr(axes, name, None)
        if getter is not None:
            getter().GetCaptionTextProperty().SetColor(pv.Color(colour).float_rgb)


def colour_corner_axes(axes: Any, world: tuple[str, str, str]) -> None:
    """Draw the corner axes' arrows in the world axes' colours, X, Y and Z."""
    for name, colour in zip("XYZ", world, strict=True):
        for piece in ("Shaft", "Tip"):
            getter = getattr(axes, f"Get{name}Axis{piece}Property", None)
            if getter is not None:
                getter().SetColor(pv.Color(colour).float_rgb)


class Framing:
    """The scene's camera: a base of :class:`app.scene.scene.Scene`.

    Attributes
    ----------
    view_name : str or None
        The named view the camera keeps (along the axis it follows the axis), or None.
    """

    plotter: pv.BasePlotter
    labels: ScreenLabels
    actors: dict[str, Any]
    captions: bool
    view_name: str | None
    #: Where the last fit put the camera, so that a change that takes the model out of view
    #: fits it again; a hand on the camera since then keeps it where the hand left it.
    _fitted_camera: Camera | None
    _lesson: Lesson | None
    _placement: Placement | None
    _mesh: pv.PolyData | None
    _caption: CaptionPart
    #: The fitted camera a caption's refit replaced, restored when captions end.
    _camera_before_caption: Camera | None
    #: For which axis, step and camera the view holds the steps at every θ, and whether it does.
    _every_angle: tuple[object, bool] | None = None

    def _steps_leave_the_view(self, previous: Lesson, lesson: Lesson) -> bool:
        """Whether a new axis, angle, step or method takes what a fit frames out of the view.

        Only for a camera the user has not moved since its last fit: the fit frames
        every step, but of the axis it was made for, and after a new u the model
        would leave the view, at step 3 or at once. A camera moved by hand stays.
        """
        if self._fitted_camera is None or self.camera() != self._fitted_camera:
            return False
        if (previous.axis, previous.angle, previous.step, previous.method) == (
            lesson.axis,
            lesson.angle,
            lesson.step,
            lesson.method,
        ):
            return False
        if self._in_view_at_every_angle(lesson):
            return False
        return not self._holds(self.framed_points())

    def _holds(self, points: FloatArray, margin: float = 0.0) -> bool:
        """Whether the view holds every one of ``points``, ``margin`` pixels inside its edges."""
        width, height = self.plotter.window_size
        xy = self.labels.project(points)
        inside = (xy >= margin) & (xy <= (width - margin, height - margin))
        return bool(np.all(np.isfinite(xy) & inside))

    def _in_view_at_every_angle(self, lesson: Lesson) -> bool:
        """Whether the view holds what a fit frames at every θ, for this axis, step and camera.

        Worked out once for each axis, method, step and camera (from the hull of each
        point's path as θ turns, :func:`swept_corners`), so that a drag of the angle
        projects nothing. The view's edges are lines in the camera's homogeneous
        coordinates, so a view that holds a hull's corners holds the hull.
        """
        camera = self.plotter.camera
        key = (
            (lesson.axis, lesson.method, lesson.step, lesson.fraction, self.camera()),
            (camera.parallel_projection, camera.parallel_scale, camera.view_angle),
            (self.plotter.window_size, id(self._mesh), id(self._placement)),
        )
        if self._every_angle is None or self._every_angle[0] != key:
            swept = self.framed_points(every_angle=True)
            # A pixel inside the edges: what holds the hull to rounding holds each angle.
            self._every_angle = (key, swept is not None and self._holds(swept, margin=1.0))
        return self._every_angle[1]

    def camera(self) -> Camera:
        """Where the scene is seen from now, as a lesson stores it."""
        camera = self.plotter.camera
        position, focal, up = (
            (float(x), float(y), float(z))
            for x, y, z in (camera.position, camera.focal_point, camera.up)
        )
        return (position, focal, up)

    def set_camera(self, camera: Camera) -> None:
        """Look from a stored camera; in parallel projection, at the same size as in perspective."""
        self.plotter.camera_position = [tuple(v) for v in camera]
        pv_camera = self.plotter.camera
        if pv_camera.parallel_projection:
            distance = float(np.linalg.norm(np.subtract(camera[0], camera[1])))
            pv_camera.parallel_scale = distance * np.tan(np.radians(pv_camera.view_angle) / 2)
        self.plotter.reset_camera_clipping_range()

    def _restore_camera(self, lesson: Lesson) -> None:
        """The lesson's camera and named view: the view wins over a camera that left it."""
        name, camera = lesson.camera_view, lesson.camera
        if camera is not None and (name is None or keeps_view(name, lesson, camera)):
            self.set_camera(camera)
            self.view_name = name
        elif name is not None:
            self.look(name)
        else:
            self.fit_camera()

    def active_view(self) -> str | None:
        """The named view the camera keeps now, or None once it was turned by hand."""
        if self.view_name is not None and (
            self._lesson is None or not keeps_view(self.view_name, self._lesson, self.camera())
        ):
            self.view_name = None
        return self.view_name

    def look(self, name: str) -> None:
        """Turn the camera to a named view of :data:`app.core.camera_views.VIEWS`.

        The camera looks at the middle of what :meth:`framed_points` gives and
        stands back just far enough to show it all.
        """
        if self._placement is None or self._lesson is None:
            return
        towards, up = view_direction(name, self._lesson)
        self._frame(towards, up)
        self.view_name = name

    def _frame(self, towards: FloatArray, up: FloatArray) -> None:
        camera = self.plotter.camera
        width, height = self.plotter.window_size
        # A widget not yet laid out reports a size such as 1 × 480: fit a usual shape then.
        aspect = width / height if min(width, height) >= 64 else 4 / 3
        position, scale = fit(
            self.framed_points(), towards, up, float(camera.view_angle), min(max(aspect, 0.5), 3.0)
        )
        caption = self._caption.boxes()
        if caption and min(width, height) >= 64:
            # Below the caption, with the Z guide the steps aim at: it must not be covered.
            z0, z1 = self.actors["guide_z"].GetBounds()[4:]
            points = np.vstack((self.framed_points(), [(0.0, 0.0, z0), (0.0, 0.0, z1)]))
            top = height - caption[0].y0
            position, scale = fit_below(  # type: ignore[assignment]
                points,
                towards,
                up,
                camera.view_angle,
                (width, height),
                top,
                camera.parallel_projection,
            )
        self.plotter.camera_position = [tuple(v) for v in position]
        camera.parallel_scale = scale
        self.plotter.reset_camera_clipping_range()

    @overload
    def framed_points(self) -> FloatArray: ...

    @overload
    def framed_points(self, *, every_angle: bool) -> FloatArray | None: ...

    def framed_points(self, *, every_angle: bool = False) -> FloatArray | None:
        """What the camera frames: the model at rest, as shown and at every step, and the axis.

        Returns
        -------
        points : ndarray, shape (N, 3)
            The corners of the model's box at rest, moved as the lesson shows
            it and moved by every step of its method (so that a camera framed
            once keeps the whole decomposition in view), the axis from 1.35
            model radii before the foot of the model's centre to as far after
            it, and the orbit when it is no larger than the model. A far u or a
            far orbit is left out, so that a far axis does not shrink the model
            to a dot, and so are steps that carry the model far from its place.
            With ``every_angle``, the moved corners are replaced by points whose
            hull holds them at every θ (:func:`swept_corners`), or None is given
            where there are none.
        """
        assert self._placement is not None and self._mesh is not None
        place = self._placement
        x0, x1, y0, y1, z0, z1 = self._mesh.bounds
        corners = np.array([(x, y, z) for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)])
        parts = [corners]
        if self._lesson is not None and every_angle:
            swept = swept_corners(corners, self._lesson)
            if swept is None:
                return None
            parts.append(swept)
        elif self._lesson is not None:
            matrix = model_matrix(self._lesson)
            parts.append(corners @ matrix[:3, :3].T + matrix[:3, 3])
            parts.append(self._step_box())
        c = place.frame[:, 2]
        parts.append(place.foot + np.outer((-1.35 * place.radius, 1.35 * place.radius), c))
        if place.orbit_radius <= 3 * place.radius:
            ring = place.orbit_radius * np.vstack((place.frame[:, 0], place.frame[:, 1]))
            parts.append(place.orbit_foot + np.vstack((ring, -ring)))
        return np.vstack(parts)

    def set_parallel(self, on: bool) -> None:
        """Parallel projection or perspective, keeping what is at the focal point the same size."""
        camera = self.plotter.camera
        if bool(camera.parallel_projection) == on:
            return
        if on:
            distance = float(np.linalg.norm(np.array(camera.position) - camera.focal_point))
            camera.parallel_scale = distance * np.tan(np.radians(camera.view_angle) / 2)
        camera.parallel_projection = on

    def fit_camera(self, *, render: bool = True) -> None:
        """Look at the model and the axis from the usual oblique view, rendering if ``render``.

        An axis far from the model (or a u far along it) would make the usual
        bounds many times the model's size: then only the model and the axis
        near it are framed.
        """
        self.view_name = None
        if self._placement is None:
            return
        centre, radius = self._placement.centre, self._placement.radius
        bounds = self._scene_bounds()
        spread = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
        # A caption takes the view's top: only _frame fits the scene below it.
        if spread > 6 * radius or (self.captions and "caption" in self.actors):
            towards = _OBLIQUE / np.linalg.norm(_OBLIQUE)
            up = np.array([0.0, 0.0, 1.0]) - towards[2] * towards
            self._frame(towards, up / np.linalg.norm(up))
            self._fitted_camera = self.camera()
            if render:
                self.plotter.render()
            return
        camera = self.plotter.camera
        camera.focal_point = tuple(centre)
        camera.position = tuple(centre + radius * _OBLIQUE)
        camera.up = (0.0, 0.0, 1.0)
        # The renderer's, since the plotter's renders: a frame of the full mesh
        # before the new model's first frame would double the wait for a big one.
        self.plotter.renderer.reset_camera(render=False, bounds=bounds)
        camera.zoom(1.1)  # type: ignore[no-untyped-call]
        self.plotter.reset_camera_clipping_range()
        self._fitted_camera = self.camera()
        if render:
            self.plotter.render()

    def _fit_below_caption(self) -> None:
        """Refit a camera fitted before the caption came, which would show the scene under it."""
        if self._fitted_camera is not None and self.camera() == self._fitted_camera:
            before = self._fitted_camera
            self.fit_camera(render=False)
            self._camera_before_caption = self._camera_before_caption or before

    def _camera_back_from_caption(self) -> None:
        """The camera fitted below the caption, once the caption is gone, back as it was."""
        before, self._camera_before_caption = self._camera_before_caption, None
        if before is not None and self.camera() == self._fitted_camera:
            self.set_camera(before)
            self._fitted_camera = before

    def _scene_bounds(self) -> tuple[float, ...]:
        assert self._placement is not None
        place = self._placement
        steps = () if self._lesson is None else (self._step_box(),)
        points = np.vstack(
            (
                place.arrow_start,
                place.arrow_end,
                place.centre - place.radius,
                place.centre + place.radius,
                place.orbit_foot + place.orbit_radius,
                place.orbit_foot - place.orbit_radius,
                *steps,
            )
        )
        # Symmetric about the model's centre, so that the model is in the middle of
        # the view and the axis, wherever it is, within it.
        reach = np.max(np.abs(points - place.centre), axis=0)
        low, high = place.centre - reach, place.centre + reach
        return (low[0], high[0], low[1], high[1], low[2], high[2])

    def _step_box(self) -> FloatArray:
        """The corners of the model's box as every step of the lesson's method leaves it."""
        assert self._placement is not None and self._lesson is not None
        assert self._mesh is not None
        place = self._placement
        x0, x1, y0, y1, z0, z1 = self._mesh.bounds
        corners = np.array([(x, y, z) for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)])
        return step_corners(corners, self._lesson, place.centre, place.radius)
