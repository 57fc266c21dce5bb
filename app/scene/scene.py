"""Draw a Lesson on any pyvista plotter: the window's QtInteractor or an off-screen one. No Qt.

Meshes are built when what they depend on changes: the model's when the model
changes, the axis arrow's, the orbit's and the frame triad's when the axis
changes. An angle or step change only sets actors' ``user_matrix``, so
animation never re-adds a mesh and the camera stays where the user put it.
"""

from __future__ import annotations

import contextlib
import functools
from collections.abc import Callable
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np
import pyvista as pv
import vtkmodules.vtkRenderingFreeType  # noqa: F401 - the text renderer's implementation
from numpy.typing import NDArray
from vtkmodules.vtkCommonCore import VTK_FONT_FILE
from vtkmodules.vtkRenderingCore import vtkPolyDataMapper, vtkTextProperty, vtkTextRenderer

import freerot as fr
from app.core.angles import ARC_POINTS, angle_marks
from app.core.camera_views import fit, keeps_view, view_direction
from app.core.label_layout import Box, surface_samples
from app.core.lesson import Camera, Lesson
from app.core.palette import (
    BACKGROUND,
    DEFAULT,
    TEXT_COLOUR,
    Palette,
    on_background,
    readable,
)
from app.core.placement import (
    GUIDES,
    Placement,
    Vertices,
    caption,
    fit_below,
    frame_matrix,
    model_matrix,
    placement,
    printed_matrix,
    step_corners,
    vertices_of,
)
from app.scene.label_lines import drawn_lines
from app.scene.labels import ScreenLabels

FloatArray = NDArray[np.float64]


def caption_lines(text: str, lines: int) -> str:
    """A caption on one line, on two after the step number, or on three before the angle."""
    if lines >= 2:
        text = text.replace(": ", ":\n", 1)
    if lines < 3:
        return text
    if " (" in text.split("\n", 1)[-1]:
        head, _, angle = text.rpartition(" (")
        return f"{head}\n({angle}"
    if "\n" not in text and " " in text:
        # The whole turn's caption has no step number: it breaks at the first space past
        # its middle, which keeps "θ = 60°" together.
        spaces = [at for at, letter in enumerate(text) if letter == " "]
        middle = next((at for at in spaces if at >= len(text) / 2), spaces[-1])
        return f"{text[:middle]}\n{text[middle + 1 :]}"
    return text


#: The longest caption, "Step 6 of 7: Undo the X rotation: −α (−45.0°)" and its like.
CAPTION_CHARACTERS = 48
#: How many points of the model's surface stand for it when labels keep off it.
SURFACE_SAMPLES = 1500
#: Up to this many cells (the light copy's are fewer) they are drawn over the faces.
SURFACE_CELLS = 300_000
#: The least ratio of the near clipping plane to the far one.
NEAR_PLANE_TOLERANCE = 1e-5
#: The usual view's direction from the model towards the camera.
_OBLIQUE = np.array([2.6, -3.4, 2.2])
#: VTK's own fonts lack Greek letters; matplotlib's DejaVu Sans has them.
CAPTION_FONT = str(Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSans.ttf")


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


def _arrow(start: FloatArray, end: FloatArray, shaft: float, tip: float) -> pv.PolyData:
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


def _spheres(centres: FloatArray, radius: float) -> pv.PolyData:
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


def _xz_square(size: float) -> pv.PolyData:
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


def _tube(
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


def _circle(centre: FloatArray, frame: FloatArray, radius: float, tube: float) -> pv.PolyData:
    """The orbit: a ring of ``radius`` about ``centre`` in the plane of frame's a and b."""
    angles = np.linspace(0.0, 2 * np.pi, 121)
    outward = np.outer(np.cos(angles), frame[:, 0]) + np.outer(np.sin(angles), frame[:, 1])
    normal = np.tile(frame[:, 2], (len(angles), 1))
    return _tube(centre + radius * outward, outward, normal, tube, None)


def _segment(start: FloatArray, end: FloatArray, tube: float) -> pv.PolyData:
    """A capped tube from ``start`` to ``end``, in float32 as ``pv.Line``'s."""
    axis = np.asarray(end, dtype=np.float64) - np.asarray(start, dtype=np.float64)
    length = float(np.linalg.norm(axis))
    direction = axis / length if length > 0 else np.array([0.0, 0.0, 1.0])
    helper = np.eye(3)[int(np.argmin(np.abs(direction)))]
    radial = np.cross(direction, helper)
    radial /= np.linalg.norm(radial)
    across = np.cross(direction, radial)
    return _tube(
        np.vstack((start, end)),
        np.vstack((radial, radial)),
        np.vstack((across, across)),
        tube,
        np.vstack((-direction, direction)),
        np.float32,
    )


class Scene:
    """The 3D view of a lesson on a pyvista plotter.

    Parameters
    ----------
    plotter : pyvista.Plotter or pyvistaqt.QtInteractor
        Anything with pyvista's plotter API.

    Attributes
    ----------
    actors : dict of str to actor
        Every actor by role: ``"model"``, ``"ghost"``, ``"axis"``, ``"axis_point"``,
        ``"orbit"``, ``"orbit_foot"``, ``"orbit_radius"``, ``"orbit_marker"``,
        ``"frame_a"``, ``"frame_b"``, ``"frame_c"``, ``"world_x"`` …
    """

    def __init__(self, plotter: pv.BasePlotter) -> None:
        self.plotter = plotter
        self.actors: dict[str, pv.Actor] = {}
        # The axis may stand far from a small model (u at the origin, a part at 3000): VTK
        # keeps the near plane at least a thousandth of the far one, which then lies
        # between the camera and the model, and the model is not drawn. A hundred
        # thousandth keeps such a model in view; the usual scene's near plane comes from
        # its bounds, not from this.
        plotter.renderer.SetNearClippingPlaneTolerance(NEAR_PLANE_TOLERANCE)
        #: Every label, placed on the screen after projection at each render.
        self.labels = ScreenLabels(plotter)
        self.labels.keep_clear = self._caption_box
        self.labels.avoid = self._model_surface
        self.labels.lines = lambda: drawn_lines(self.actors, self._placement)
        self._surface = np.zeros((0, 3))
        self._caption_rect: Box | None = None
        #: The fitted camera a caption's refit replaced, restored when captions end.
        self._camera_before_caption: Camera | None = None
        self._lesson: Lesson | None = None
        self._mesh: pv.PolyData | None = None
        self._vertices: Vertices | None = None
        self._placement: Placement | None = None
        self.presentation = False
        #: The lighter copy of a mesh to draw while the scene moves, or None for none.
        self.light_source: Callable[[pv.PolyData], pv.PolyData | None] | None = None
        #: A still lighter copy of that copy for the ghosts while the scene moves, or None.
        self.faint_source: Callable[[pv.PolyData], pv.PolyData | None] | None = None
        #: ``vertices_source(mesh)`` gives its Vertices (None without any), made ahead
        #: of time; without it the scene makes them.
        self.vertices_source: Callable[[pv.PolyData], Vertices | None] | None = None
        #: Each ghost's mapper at rest and while moving, by role.
        self._ghost_mappers: dict[str, tuple[Any, Any]] = {}
        self._moving = False
        self.captions = False
        self._caption_shown: tuple[object, ...] | None = None
        self._blanked: dict[str, bool] | None = None
        #: What the caption says for a lesson; the window passes one in the user's language.
        self.caption_text: Callable[[Lesson], str] = caption
        #: The word beside the axis's fixed points, in the interface's language.
        self.fixed_text = "fixed"
        #: The words beside the ghost of the start pose and beside the printed formula's ghost.
        self.ghost_text = "start"
        self.printed_ghost_text = "as printed"
        #: A font with the caption's and labels' letters: Greek, and CJK where needed.
        self.caption_font = CAPTION_FONT
        self.text_colour = TEXT_COLOUR
        self.background_colour = BACKGROUND
        #: The palette chosen in the settings, and the colours of the axes, the triad, the
        #: ghosts and the arcs drawn from it on the background (lighter on a dark one).
        self.chosen_colours: Palette = DEFAULT
        self.colours: Palette = DEFAULT
        self.caption_points = 0
        #: How much larger than usual the labels and captions are set, from the system's font.
        self.text_scale = 1.0
        self.caption_fits = True
        #: The named view the camera keeps (along the axis it follows the axis), or None.
        self.view_name: str | None = None
        #: Where the last fit put the camera, so that a change that takes the model out of view
        #: fits it again; a hand on the camera since then keeps it where the hand left it.
        self._fitted_camera: Camera | None = None
        plotter.set_background(BACKGROUND)  # type: ignore[arg-type]
        plotter.enable_lightkit()
        # VTK's order-independent translucency adds passes over the whole view to every
        # frame (8 ms of a 1 M-triangle model's 90 ms on llvmpipe, for any model). The
        # translucent parts here are one-colour ghosts, planes and sectors, which plain
        # blending draws alike within a few levels of grey.
        plotter.renderer.SetUseOIT(False)
        # pyvista's decorator hides add_axes's signature from mypy.
        self._orientation = plotter.add_axes(  # type: ignore[call-arg]
            color="black", line_width=3, labels_off=False, interactive=False
        )
        self.set_palette(self.colours, render=False)

    @property
    def lesson(self) -> Lesson | None:
        """The lesson shown now."""
        return self._lesson

    @property
    def mesh(self) -> pv.PolyData | None:
        """The model's mesh shown now."""
        return self._mesh

    @property
    def placement(self) -> Placement | None:
        """Where the axis items stand now."""
        return self._placement

    def show(self, lesson: Lesson, mesh: pv.PolyData | None = None, *, render: bool = True) -> None:
        """Draw ``lesson``, rebuilding only what changed since the last call.

        Parameters
        ----------
        lesson : Lesson
        mesh : pyvista.PolyData, optional
            The model's mesh, needed when ``lesson.model`` is not the one shown.
            The scene reads no file: its owner hands it the mesh.
        render : bool
            Whether to render now.
        """
        if self._blanked is not None:
            # A change of the lesson brings the scene back, as it was before the blank.
            self.blank(None, render=False)
        previous = self._lesson
        new_model = previous is None or previous.model != lesson.model or mesh is not None
        if new_model:
            if mesh is None:
                raise ValueError(f"mesh: expected the mesh of model {lesson.model!r}, got none")
            self._set_model(mesh)
        axis_changed = (
            new_model
            or previous is None
            or (previous.point, previous.direction, previous.orbit_point, previous.probe_point)
            != (lesson.point, lesson.direction, lesson.orbit_point, lesson.probe_point)
        )
        # Looking down the axis follows the axis, until the camera is turned by hand.
        follow = (
            self.view_name == "axis"
            and previous is not None
            and (previous.point, previous.direction) != (lesson.point, lesson.direction)
            and keeps_view("axis", previous, self.camera())
        )
        kept_view = self.active_view() if new_model and previous is not None else None
        self._lesson = lesson
        if axis_changed:
            self._set_axis(lesson)
        if previous is None or axis_changed or previous.view != lesson.view:
            self._set_visibility(lesson)
        if previous is None or previous.view.parallel != lesson.view.parallel:
            self.set_parallel(lesson.view.parallel)
        self.set_motion(lesson)
        if self.captions:
            self.refresh_caption(lesson)
        stored = (lesson.camera, lesson.camera_view)
        if previous is None or (previous.camera, previous.camera_view) != stored:
            self._restore_camera(lesson)
        elif follow:
            self.look("axis")
        elif kept_view is not None:
            self.look(kept_view)
        elif new_model or self._steps_leave_the_view(previous, lesson):
            self.fit_camera(render=False)
        if render:
            self.plotter.render()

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
        width, height = self.plotter.window_size
        xy = self.labels.project(self.framed_points())
        return not bool(np.all(np.isfinite(xy) & (xy >= 0) & (xy <= (width, height))))

    def set_motion(self, lesson: Lesson) -> None:
        """Move the actors for the lesson's angle and step; the meshes stay."""
        moving = model_matrix(lesson)
        # The axis stays put for the whole rotation; the steps carry it with the scene.
        carried = np.eye(4) if lesson.step == 0 else moving
        for role in ("model", "model_light", "orbit_marker", "orbit_radius"):
            if role in self.actors:
                self.actors[role].user_matrix = moving
        for role in ("axis", "axis_point", "orbit", "orbit_foot", "fixed_points"):
            self.actors[role].user_matrix = carried
        # The triad is the axis's: carried by the steps, but not turned by θ about c.
        triad = frame_matrix(lesson)
        for name in "abc":
            self.actors[f"frame_{name}"].user_matrix = triad
            self.actors[f"coordinate_{name}"].user_matrix = triad
        # p stands where §4 takes it, at rest, at the end of its coordinates.
        self.actors["probe"].user_matrix = triad
        self.labels.move("frame_", triad)
        self.labels.move("probe_", triad)
        self.labels.move("fixed_", carried)
        self._set_angles(lesson, triad)
        if lesson.view.wrong_ghost:
            printed = printed_matrix(lesson)
            self.actors["wrong_ghost"].user_matrix = printed
            self.labels.move("wrong_", printed)
        guides = GUIDES.get(lesson.method, {}).get(lesson.step, ())
        self.actors["guide_xz"].SetVisibility("guide_xz" in guides)
        self.actors["label_guide_0"].SetVisibility("guide_xz" in guides)
        self.actors["guide_z"].SetVisibility("guide_z" in guides)

    @property
    def moving(self) -> bool:
        """Whether the lighter copy of the model is drawn, as while the scene moves."""
        return self._moving

    @property
    def has_light_copy(self) -> bool:
        """Whether the model has a lighter copy to draw while moving."""
        return "model_light" in self.actors

    def set_moving(self, moving: bool) -> None:
        """Draw the model's lighter copy (while moving) or the model itself (at rest).

        Both stay on the plotter, each with its own buffers, so a switch costs
        no upload: only which one is drawn changes. Nothing is rendered here.
        """
        self._moving = moving
        if "model_light" in self.actors:
            self.actors["model"].SetVisibility(not moving)
            self.actors["model_light"].SetVisibility(moving)
        # A mapper each keeps its own buffers: a switch uploads nothing.
        for role, (rest, faint) in self._ghost_mappers.items():
            self.actors[role].SetMapper(faint if moving else rest)

    def mark(self, point: FloatArray) -> None:
        """Mark a picked point in the scene."""
        size = 0.03 * (self._placement.radius if self._placement is not None else 1.0)
        self._replace("picked", _spheres(point, size), color=self.colours.mark)

    def _model_surface(self) -> FloatArray | None:
        """Sample points of the model's surface where it is drawn now, for the labels."""
        model = self.actors.get("model_light" if self._moving else "model")
        if model is None or not model.GetVisibility() or not len(self._surface):
            return None
        matrix = np.asarray(model.user_matrix, dtype=np.float64)
        result: FloatArray = self._surface @ matrix[:3, :3].T + matrix[:3, 3]
        return result

    def _caption_box(self) -> list[Box]:
        """Where the caption stands, in the renderer's pixels, so that labels keep off it."""
        if "caption" not in self.actors or self._caption_rect is None:
            return []
        return [self._caption_rect]

    def refresh_caption(self, lesson: Lesson) -> None:
        """Write the caption for ``lesson``, or remove it when captions are off."""
        if not self.captions:
            if "caption" in self.actors:
                self.plotter.remove_actor(self.actors.pop("caption"), render=False)
            self._caption_shown = None
            self._caption_rect = None
            # The camera fitted below the caption goes back to the one it replaced.
            before, self._camera_before_caption = self._camera_before_caption, None
            if before is not None and self.camera() == self._fitted_camera:
                self.set_camera(before)
                self._fitted_camera = before
            return
        text = self.caption_text(lesson)
        width, height = self.plotter.window_size
        key = (text, width, height, self.presentation, self.caption_font, self.text_colour)
        if self._caption_shown == key:
            return
        self._caption_shown = key
        size, lines = self._caption_layout(lesson, width)
        shown = caption_lines(text, lines)
        scale = self._dpi_scale()
        bottom = height - lines * 2.6 * size * scale - 14
        self._caption_rect = Box(8.0, bottom - 6, 24 + self._caption_width(shown, size), height)
        self.actors["caption"] = self.plotter.add_text(
            shown,
            position=(16, bottom),
            font_size=size,
            color=self.text_colour,
            name="caption",
            font_file=self.caption_font,
            render=False,
        )
        # A veil of the background behind the letters, so that the caption reads over the model.
        prop = self.actors["caption"].GetTextProperty()
        prop.SetBackgroundColor(pv.Color(self.background_colour).float_rgb)
        prop.SetBackgroundOpacity(0.7)
        self.caption_points = size
        self.caption_fits = self._caption_width(shown, size) <= width - 24
        # A camera fitted before the caption came would show the scene under it: refitted.
        if self._fitted_camera is not None and self.camera() == self._fitted_camera:
            before = self._fitted_camera
            self.fit_camera(render=False)
            self._camera_before_caption = self._camera_before_caption or before

    def set_colours(self, background: str, text: str) -> None:
        """Draw on ``background`` with captions and the corner axes' letters in ``text``."""
        self.text_colour = text
        self.background_colour = background
        if self._blanked is None:
            self.plotter.set_background(background)  # type: ignore[arg-type]
        axes = self._orientation
        for name in ("GetXAxisCaptionActor2D", "GetYAxisCaptionActor2D", "GetZAxisCaptionActor2D"):
            getter = getattr(axes, name, None)
            if getter is not None:
                getter().GetCaptionTextProperty().SetColor(pv.Color(text).float_rgb)
        for key in ("fixed_0", "ghost_0", "wrong_0"):
            with contextlib.suppress(KeyError):  # the axis, and its labels, may not be drawn yet
                self.labels.actor(key).GetTextProperty().SetColor(pv.Color(text).float_rgb)
        self._veil_ghost_labels()
        if on_background(self.chosen_colours, background) != self.colours:
            self.set_palette(self.chosen_colours, render=False)
        if self.captions and self._lesson is not None:
            self.refresh_caption(self._lesson)

    def set_palette(self, colours: Palette, *, render: bool = True) -> None:
        """Draw everything in ``colours`` from now on, recolouring the actors in place."""
        self.chosen_colours = colours
        colours = on_background(colours, self.background_colour)
        self.colours = colours
        if self._mesh is not None and "part" in self._mesh.cell_data:
            # A model of two parts is coloured through a lookup table: add it again.
            self._set_model(self._mesh)
            if self._lesson is not None:
                self._set_visibility(self._lesson)
                self.set_motion(self._lesson)
        for role, colour in self._role_colours().items():
            if role in self.actors:
                self.actors[role].prop.color = colour
        labels = {f"frame_{i}": colours.frame[i] for i in range(3)}
        labels |= {f"world_{i}": colours.world[i] for i in range(3)}
        labels |= {"guide_0": colours.guide}
        labels |= {
            f"angle_{i}": colours.angles[n] for i, n in enumerate(("theta", "alpha", "beta"))
        }
        for key, colour in labels.items():
            with contextlib.suppress(KeyError):  # not drawn yet: drawn in the new colours
                self.labels.actor(key).GetTextProperty().SetColor(pv.Color(colour).float_rgb)
        # The corner axes too, so that X, Y and Z are one colour each wherever they are drawn.
        for name, colour in zip("XYZ", colours.world, strict=True):
            for part in ("Shaft", "Tip"):
                getter = getattr(self._orientation, f"Get{name}Axis{part}Property", None)
                if getter is not None:
                    getter().SetColor(pv.Color(colour).float_rgb)
        if render:
            self.plotter.render()

    def _role_colours(self) -> dict[str, str]:
        """The colour of each actor by its role, in the scene's palette."""
        colours = self.colours
        roles = {
            "axis": colours.axis,
            "axis_point": colours.point,
            "fixed_points": colours.point,
            "ghost": colours.ghost,
            "wrong_ghost": colours.wrong_ghost,
            "guide_xz": colours.guide,
            "guide_z": colours.guide,
            "picked": colours.mark,
        }
        roles |= dict.fromkeys(
            ("orbit", "orbit_foot", "orbit_radius", "orbit_marker"), colours.orbit
        )
        if self._mesh is None or "part" not in self._mesh.cell_data:
            roles |= dict.fromkeys(("model", "model_light"), colours.model)
        for index, name in enumerate("abc"):
            roles[f"frame_{name}"] = roles[f"coordinate_{name}"] = colours.frame[index]
        for index, name in enumerate("xyz"):
            roles[f"world_{name}"] = colours.world[index]
        for name, colour in colours.angles.items():
            roles[f"arc_{name}"] = roles[f"sector_{name}"] = colour
        return roles

    def _dpi_scale(self) -> float:
        window = getattr(self.plotter, "render_window", None)
        return float(window.GetDPI()) / 72.0 if window is not None else 1.0

    def _caption_width(self, text: str, size: int) -> float:
        """The width in pixels of ``text`` set by ``add_text`` at ``font_size=size``."""
        prop = vtkTextProperty()
        # add_text doubles the size it is given for its text actors.
        prop.SetFontSize(2 * size)
        prop.SetFontFamily(VTK_FONT_FILE)
        prop.SetFontFile(self.caption_font)
        box = [0, 0, 0, 0]
        vtkTextRenderer().GetBoundingBox(prop, text, box, round(72 * self._dpi_scale()))
        return float(box[1] - box[0])

    def _caption_layout(self, lesson: Lesson, width: int) -> tuple[int, int]:
        """One type size and line count for every step, chosen so that the longest caption fits.

        The size follows the scene's width, as large as a projector needs; a
        caption too long for one line at that size is set on two, after the
        step number, and only if even that does not fit is the type made smaller.
        """
        count = fr.STEP_COUNTS[lesson.method]
        texts = [self.caption_text(lesson.replace(step=k, fraction=1.0)) for k in range(count + 1)]
        scale = self._dpi_scale()
        largest = round((26 if self.presentation else 14) * self.text_scale)
        size = int(max(8, min(largest, width / (34 * scale))))
        room = width - 32
        widest = max(self._caption_width(t, size) for t in texts)
        if widest <= room:
            return size, 1
        split = [caption_lines(t, 2) for t in texts]
        widest = max(self._caption_width(t, size) for t in split)
        if widest > room and self.presentation:
            # Beside presentation's column of steps and R and M the scene is too narrow for
            # two lines in a projector's type: the angle goes on a third.
            split = [caption_lines(t, 3) for t in texts]
            widest = max(self._caption_width(t, size) for t in split)
            lines = 3
        else:
            lines = 2
        while widest > room and size > 8:
            size = max(8, int(size * room / widest))
            widest = max(self._caption_width(t, size) for t in split)
        return size, lines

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
        if self._caption_rect is not None and "caption" in self.actors and min(width, height) >= 64:
            # Below the caption, with the Z guide the steps aim at: it must not be covered.
            z0, z1 = self.actors["guide_z"].GetBounds()[4:]
            points = np.vstack((self.framed_points(), [(0.0, 0.0, z0), (0.0, 0.0, z1)]))
            top = height - self._caption_rect.y0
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

    def framed_points(self) -> FloatArray:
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
        """
        assert self._placement is not None and self._mesh is not None
        place = self._placement
        x0, x1, y0, y1, z0, z1 = self._mesh.bounds
        corners = np.array([(x, y, z) for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)])
        parts = [corners]
        if self._lesson is not None:
            matrix = model_matrix(self._lesson)
            parts.append(corners @ matrix[:3, :3].T + matrix[:3, 3])
            parts.append(self._step_box())
        c = place.frame[:, 2]
        parts.append(place.foot + np.outer((-1.35 * place.radius, 1.35 * place.radius), c))
        if place.orbit_radius <= 3 * place.radius:
            ring = place.orbit_radius * np.vstack((place.frame[:, 0], place.frame[:, 1]))
            parts.append(place.orbit_foot + np.vstack((ring, -ring)))
        return np.vstack(parts)

    def blank(self, colour: str | None, *, render: bool = True) -> None:
        """Blank the scene to one colour ("black", "white"), or with None show it again."""
        if colour is None:
            if self._blanked is None:
                return
            for role, visible in self._blanked.items():
                if role in self.actors:
                    self.actors[role].SetVisibility(visible)
            self._blanked = None
            self.plotter.set_background(self.background_colour)  # type: ignore[arg-type]
            self.plotter.show_axes()  # type: ignore[call-arg]
        else:
            if self._blanked is None:
                self._blanked = {
                    role: bool(actor.GetVisibility()) for role, actor in self.actors.items()
                }
            for actor in self.actors.values():
                actor.SetVisibility(False)
            self.plotter.set_background(colour)  # type: ignore[arg-type]
            self.plotter.hide_axes()  # type: ignore[call-arg]
        if render:
            self.plotter.render()

    @property
    def blanked(self) -> bool:
        """Whether the scene is blanked."""
        return self._blanked is not None

    def set_parallel(self, on: bool) -> None:
        """Parallel projection or perspective, keeping what is at the focal point the same size."""
        camera = self.plotter.camera
        if bool(camera.parallel_projection) == on:
            return
        if on:
            distance = float(np.linalg.norm(np.array(camera.position) - camera.focal_point))
            camera.parallel_scale = distance * np.tan(np.radians(camera.view_angle) / 2)
        camera.parallel_projection = on

    @property
    def _line_width(self) -> float:
        return 5.0 if self.presentation else 2.0

    def set_presentation(self, on: bool) -> None:
        """Thick lines and large labels for a projector, or the usual ones."""
        self.presentation = on
        for name in "xyz":
            if f"world_{name}" in self.actors:
                self.actors[f"world_{name}"].prop.line_width = self._line_width
        self.labels.set_font_size(round((34 if on else 22) * self.text_scale))

    def set_text_scale(self, scale: float) -> None:
        """Labels and captions ``scale`` times their usual size, as the system's text scaling asks.

        Raises
        ------
        ValueError
            For a scale that is not finite or not in [0.5, 4].
        """
        if not (0.5 <= scale <= 4.0):
            raise ValueError(f"scale: expected a number from 0.5 to 4, got {scale!r}")
        self.text_scale = float(scale)
        self.set_presentation(self.presentation)
        self._caption_shown = None
        if self.captions and self._lesson is not None:
            self.refresh_caption(self._lesson)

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

    def _set_model(self, mesh: pv.PolyData) -> None:
        self._mesh = mesh
        if self.vertices_source is not None:
            self._vertices = self.vertices_source(mesh)
        else:
            self._vertices = vertices_of(mesh.points)
        self._ghost_mappers = {}
        for role in ("model", "model_light", "ghost", "wrong_ghost"):
            if role in self.actors:
                self.plotter.remove_actor(self.actors.pop(role), render=False)
        light = self.light_source(mesh) if self.light_source is not None else None
        detail = "part" in mesh.cell_data
        if light is mesh or detail:
            light = None
        # A mesh heavy enough for a lighter copy has facets too small to see: flat
        # shading looks the same and spares a copy of it with normals.
        smooth = not detail and light is None
        style: dict[str, Any] = {"smooth_shading": smooth, "show_scalar_bar": False}
        if detail:
            style |= {
                "scalars": "part",
                "cmap": [self.colours.model, self.colours.model_detail],
                "clim": (0, 1),
            }
        else:
            style |= {"color": self.colours.model}
        self.actors["model"] = self.plotter.add_mesh(
            mesh, name="model", specular=0.3, reset_camera=False, render=False, **style
        )
        if light is not None:
            self.actors["model_light"] = self.plotter.add_mesh(
                light, name="model_light", specular=0.3, reset_camera=False, render=False, **style
            )
        # Labels keep off the model: points spread over its surface stand for it on the
        # screen. Over the faces, by area, since a die's large faces have no vertices inside.
        shadow = light if light is not None else mesh
        triangles = np.zeros((0, 3), dtype=np.int64)
        if shadow.n_cells <= SURFACE_CELLS:
            faces = np.asarray(shadow.triangulate().faces, dtype=np.int64)
            triangles = faces.reshape(-1, 4)[:, 1:]
        self._surface = surface_samples(np.asarray(shadow.points), triangles, SURFACE_SAMPLES)
        # The ghosts are faint and translucent: their lighter copy looks the same, and
        # a translucent million triangles would cost as much as the model again. While
        # the scene moves they draw a fainter copy still, through a mapper of its own.
        faint = None
        if light is not None and self.faint_source is not None:
            faint = self.faint_source(light)
        for role, colour, opacity in (
            ("ghost", self.colours.ghost, 0.22),
            ("wrong_ghost", self.colours.wrong_ghost, 0.35),
        ):
            self.actors[role] = self.plotter.add_mesh(
                shadow, name=role, color=colour, opacity=opacity, reset_camera=False, render=False
            )
            if faint is not None:
                mapper = vtkPolyDataMapper()
                mapper.SetInputData(faint)
                mapper.ScalarVisibilityOff()
                self._ghost_mappers[role] = (self.actors[role].GetMapper(), mapper)
        self.set_moving(self._moving)
        self._set_world_axes()

    def _replace(self, role: str, mesh: pv.PolyData, **style: Any) -> None:
        """Give the actor for ``role`` a new mesh, adding the actor the first time."""
        actor = self.actors.get(role)
        if actor is None:
            self.actors[role] = self.plotter.add_mesh(
                mesh, name=role, reset_camera=False, render=False, **style
            )
        else:
            actor.mapper.dataset = mesh

    def _set_axis(self, lesson: Lesson) -> None:
        assert self._mesh is not None
        place = placement(
            self._vertices if self._vertices is not None else self._mesh.points, lesson
        )
        self._placement = place
        size = place.radius
        u = lesson.axis.point
        self._replace(
            "axis",
            _arrow(place.arrow_start, place.arrow_end, 0.012 * size, 0.04 * size),
            color=self.colours.axis,
            specular=0.4,
        )
        self._replace("axis_point", _spheres(u, 0.035 * size), color=self.colours.point)
        tube = 0.006 * size
        radius = max(place.orbit_radius, 1e-9 * size)
        self._replace(
            "orbit", _circle(place.orbit_foot, place.frame, radius, tube), color=self.colours.orbit
        )
        self._replace(
            "orbit_foot",
            _spheres(place.orbit_foot, 0.022 * size),
            color=self.colours.orbit,
        )
        self._replace(
            "orbit_radius",
            _segment(place.orbit_foot, place.orbit_point, tube),
            color=self.colours.orbit,
        )
        self._replace(
            "orbit_marker",
            _spheres(place.orbit_point, 0.03 * size),
            color=self.colours.orbit,
        )
        length = 0.55 * size
        tips = []
        for index, name in enumerate("abc"):
            tip = u + length * place.frame[:, index]
            tips.append(tip)
            self._replace(
                f"frame_{name}",
                _arrow(u, tip, 0.01 * size, 0.03 * size),
                color=self.colours.frame[index],
                # Lit mostly by ambient light, so that a, b and c keep their own colours
                # whichever way they point: the colours are how the three are told apart.
                ambient=0.45,
                diffuse=0.6,
            )
        self._set_labels("frame", np.array(tips), ["a", "b", "c"], self.colours.frame)
        probe = place.orbit_point if lesson.probe_point is None else np.array(lesson.probe_point)
        self._set_coordinates(place, u, probe, tube)
        self._replace("probe", _spheres(probe, 0.03 * size), color=self.colours.mark)
        self._set_labels("probe", probe[None, :], ["p"], (self.colours.mark,))
        # Points on the axis stay where they are while everything else turns.
        marks = np.linspace(place.arrow_start, place.arrow_end, 7)[1:-1]
        self._replace("fixed_points", _spheres(marks, 0.018 * size), color=self.colours.point)
        # The word, unlike the dots, is text: it takes the theme's text colour to stay readable.
        self._set_labels("fixed", marks[-1:], [self.fixed_text], (self.text_colour,))
        # A ghost is told from the model by a word as well as by being faint: at the
        # model's point farthest from the axis, where the poses lie farthest apart.
        far = place.farthest[None, :]
        self._set_labels("ghost", far, [self.ghost_text], (self.text_colour,))
        self._set_labels("wrong", far, [self.printed_ghost_text], (self.text_colour,))
        self._veil_ghost_labels()
        self._set_guides(place, u)

    def _veil_ghost_labels(self) -> None:
        """A veil of the background behind the ghosts' words, which often lie over the model."""
        for key in ("ghost_0", "wrong_0"):
            with contextlib.suppress(KeyError):
                prop = self.labels.actor(key).GetTextProperty()
                prop.SetBackgroundColor(pv.Color(self.background_colour).float_rgb)
                prop.SetBackgroundOpacity(0.6)

    def _set_guides(self, place: Placement, u: FloatArray) -> None:
        """The XZ plane and the Z axis through O, as large as the scene after step 1."""
        reach = 1.15 * max(
            float(np.linalg.norm(place.arrow_start - u)),
            float(np.linalg.norm(place.arrow_end - u)),
            float(np.linalg.norm(place.centre - u)) + place.radius,
        )
        self._replace(
            "guide_xz",
            _xz_square(2 * reach),
            color=self.colours.guide,
            opacity=0.12,
            show_edges=False,
        )
        # Wider than the axis arrow and faint, so that the arrow shows inside it once aligned.
        self._replace(
            "guide_z",
            _segment(
                np.array([0.0, 0.0, -reach]), np.array([0.0, 0.0, reach]), 0.03 * place.radius
            ),
            color=self.colours.guide,
            opacity=0.15,
        )
        corner = np.array([[0.92 * reach, 0.0, 0.92 * reach]])
        self._set_labels("guide", corner, ["XZ plane"], (self.colours.guide,))

    def _set_world_axes(self) -> None:
        assert self._mesh is not None
        reach = 1.25 * self._vertices.reach if self._vertices is not None else 1.0
        tips = []
        for index, name in enumerate("xyz"):
            direction = np.zeros(3)
            direction[index] = 1.0
            tips.append(reach * direction)
            line = pv.Line(-reach * direction, reach * direction)
            role = f"world_{name}"
            if role in self.actors:
                self.actors[role].mapper.dataset = line
            else:
                self.actors[role] = self.plotter.add_mesh(
                    line,
                    name=role,
                    color=self.colours.world[index],
                    line_width=self._line_width,
                    opacity=0.7,
                    reset_camera=False,
                    render=False,
                )
        self._set_labels("world", np.array(tips), ["X", "Y", "Z"], self.colours.world)

    def _set_labels(
        self, group: str, points: FloatArray, texts: list[str], colours: tuple[str, ...]
    ) -> None:
        """Labels at 3D points, one text actor per label so that each keeps its colour."""
        priority = {"angle": 0, "frame": 1, "probe": 1, "world": 2, "guide": 3, "fixed": 4}.get(
            group, 5
        )
        self.labels.wide_font = self.caption_font
        for index, (point, text) in enumerate(zip(points, texts, strict=True)):
            key = f"{group}_{index}"
            # The letters must read on the background, as a thin line of the same hue need not.
            colour = readable(colours[index], self.background_colour)
            actor = self.labels.set(key, point, text, colour, priority)
            self.actors[f"label_{key}"] = actor

    def _set_coordinates(
        self, place: Placement, u: FloatArray, probe: FloatArray, tube: float
    ) -> None:
        """§4's p = X·a + Y·b + Z·c + u as three segments from u to p at rest."""
        x = fr.to_frame(place.frame, u, probe)
        corners = [u]
        for index in range(3):
            corners.append(corners[-1] + x[index] * place.frame[:, index])
        for index, name in enumerate("abc"):
            start, end = corners[index], corners[index + 1]
            if float(np.linalg.norm(end - start)) < tube:
                # A coordinate of about 0 is a dot: VTK's tube filter drops a line
                # shorter than its tolerance and would leave an empty mesh.
                end = start + tube * place.frame[:, index]
            self._replace(
                f"coordinate_{name}",
                _segment(start, end, 0.8 * tube),
                color=self.colours.frame[index],
            )

    def _set_angles(self, lesson: Lesson, triad: FloatArray) -> None:
        """The θ, α and β arcs and their values; arc points move in place, no new meshes."""
        assert self._placement is not None
        marks = angle_marks(lesson, self._placement)
        for index, (name, mark) in enumerate(marks.items()):
            role = f"arc_{name}"
            key = f"angle_{index}"
            if not mark.visible and role in self.actors:
                # α and β are hidden but in their own steps: a play moves nothing of theirs.
                for part in (role, f"sector_{name}", f"label_{key}"):
                    self.actors[part].SetVisibility(False)
                continue
            # The arc's line, and a faint sector from the centre so that the angle reads
            # at a glance; both keep their meshes and only move their points.
            sector_points = np.vstack((mark.centre[None, :], mark.points))
            if role not in self.actors:
                self.actors[role] = self.plotter.add_mesh(
                    pv.lines_from_points(mark.points),
                    name=role,
                    color=self.colours.angles[name],
                    line_width=5,
                    reset_camera=False,
                    render=False,
                )
                fan = np.array(
                    [(3, 0, i, i + 1) for i in range(1, ARC_POINTS)], dtype=np.int64
                ).ravel()
                self.actors[f"sector_{name}"] = self.plotter.add_mesh(
                    pv.PolyData(sector_points, faces=fan),
                    name=f"sector_{name}",
                    color=self.colours.angles[name],
                    opacity=0.25,
                    lighting=False,
                    reset_camera=False,
                    render=False,
                )
            else:
                for part, points in ((role, mark.points), (f"sector_{name}", sector_points)):
                    dataset = self.actors[part].mapper.dataset
                    dataset.points[:] = points
                    dataset.Modified()
            carried = triad if name == "theta" else np.eye(4)
            for part in (role, f"sector_{name}"):
                self.actors[part].user_matrix = carried
                self.actors[part].SetVisibility(mark.visible)
            label = self.labels.set(key, mark.label_point, mark.text, self.colours.angles[name], 0)
            self.actors[f"label_{key}"] = label
            self.labels.move(key, carried)
            label.SetVisibility(mark.visible)

    def _set_visibility(self, lesson: Lesson) -> None:
        view = lesson.view
        groups = {
            "ghost": (view.ghost, ("ghost", "label_ghost_0")),
            "orbit": (view.orbit, ("orbit", "orbit_foot", "orbit_radius", "orbit_marker")),
            "frame": (
                view.frame,
                (
                    "frame_a",
                    "frame_b",
                    "frame_c",
                    "label_frame_0",
                    "label_frame_1",
                    "label_frame_2",
                ),
            ),
            "wrong_ghost": (view.wrong_ghost, ("wrong_ghost", "label_wrong_0")),
            "coordinates": (view.coordinates, ("coordinate_a", "coordinate_b", "coordinate_c")),
            "probe": (lesson.probe_point is not None, ("probe", "label_probe_0")),
            "world": (
                view.world_axes,
                (
                    "world_x",
                    "world_y",
                    "world_z",
                    "label_world_0",
                    "label_world_1",
                    "label_world_2",
                ),
            ),
        }
        for visible, roles in groups.values():
            for role in roles:
                if role in self.actors:
                    self.actors[role].SetVisibility(visible)
