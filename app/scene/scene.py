"""Draw a Lesson on any pyvista plotter: the window's QtInteractor or an off-screen one. No Qt.

The scene is made of parts (:mod:`app.scene.parts`), each owning its plain VTK
actors. Meshes are built when what they depend on changes: the model's when
the model changes, the axis's, the orbit's and the triad's when the axis
changes. An angle or step change copies the lesson's matrices into the motion
groups' shared VTK matrices (:mod:`app.scene.motion`), so animation never adds
an actor and the camera stays where the user put it.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pyvista as pv
from numpy.typing import NDArray

from app.core.camera_views import keeps_view
from app.core.lesson import Camera, Lesson
from app.core.palette import BACKGROUND, DEFAULT, TEXT_COLOUR, Palette, on_background
from app.core.placement import Placement, Vertices, caption, placement, vertices_of
from app.scene.framing import Framing, colour_corner_axes, letter_corner_axes, prepare_plotter
from app.scene.geometry import spheres
from app.scene.label_lines import drawn_lines
from app.scene.labels import ScreenLabels
from app.scene.motion import Motion, moves_only
from app.scene.parts.arcs import ArcsPart
from app.scene.parts.axis import AxisPart
from app.scene.parts.backwards import BACKWARDS_WORDS, BackwardsPart
from app.scene.parts.base import Part, Stage, colour_labels, label_colours, veil_labels
from app.scene.parts.caption import CAPTION_FONT, CaptionPart, CaptionStyle, caption_lines
from app.scene.parts.ghosts import GHOST_WORDS, GhostPart
from app.scene.parts.guides import GuidesPart
from app.scene.parts.model import ModelPart
from app.scene.parts.orbit import OrbitPart
from app.scene.parts.triad import TriadPart
from app.scene.parts.view import apply_view
from app.scene.parts.world_axes import WorldAxesPart

FloatArray = NDArray[np.float64]

__all__ = ["CAPTION_FONT", "Scene", "caption_lines"]


class Scene(Framing):
    """The 3D view of a lesson on a pyvista plotter.

    Parameters
    ----------
    plotter : pyvista.Plotter or pyvistaqt.QtInteractor
        Anything with pyvista's plotter API.
    light_source, faint_source : callable, optional
        ``source(mesh)`` gives the lighter copy of a mesh drawn while the scene
        moves, and a still lighter copy of that for the ghosts; None for none.
    vertices_source : callable, optional
        ``vertices_source(mesh)`` gives its Vertices made ahead of time (or None);
        without it the scene makes them.
    caption_text : callable
        What the caption says for a lesson, in the user's language.
    fixed_text, ghost_text, printed_ghost_text, mistake_ghost_text, swapped_ghost_text : str
        The words beside the fixed points and each ghost, in the interface's language.
    plane_text : str
        The XZ plane's name beside its guide.
    caption_font : str
        A font file with the caption's and labels' letters: Greek, and CJK where needed.
    grips : callable, optional
        ``grips()`` gives the handles' footprints, which the labels keep off.

    Each is also an attribute of the same name (``grips`` as ``labels.grips``),
    which may be set later.

    Attributes
    ----------
    actors : dict of str to actor
        Every actor by role: ``"model"``, ``"ghost"``, ``"axis"``, ``"axis_point"``,
        ``"orbit"``, ``"orbit_foot"``, ``"orbit_radius"``, ``"orbit_marker"``,
        ``"frame_a"``, ``"frame_b"``, ``"frame_c"``, ``"world_x"`` …
    """

    def __init__(
        self,
        plotter: pv.BasePlotter,
        *,
        light_source: Callable[[pv.PolyData], pv.PolyData | None] | None = None,
        faint_source: Callable[[pv.PolyData], pv.PolyData | None] | None = None,
        vertices_source: Callable[[pv.PolyData], Vertices | None] | None = None,
        caption_text: Callable[[Lesson], str] = caption,
        fixed_text: str = "fixed",
        ghost_text: str = "start",
        printed_ghost_text: str = "as printed",
        mistake_ghost_text: str = "mistake",
        swapped_ghost_text: str = "steps swapped",
        plane_text: str = "XZ plane",
        caption_font: str = CAPTION_FONT,
        grips: Callable[[], list[tuple[FloatArray, float]]] | None = None,
    ) -> None:
        self.plotter = plotter
        #: Every label, placed on the screen after projection at each render.
        self.labels = ScreenLabels(plotter)
        self.labels.grips = grips
        #: What the parts share: the plotter, the labels, the motion groups, the actors.
        self.stage = Stage(plotter, self.labels, Motion(), background=BACKGROUND)
        self.stage.text_colour = TEXT_COLOUR
        self.actors: dict[str, Any] = self.stage.actors
        self._model = ModelPart(self.stage)
        self._caption = CaptionPart(self.stage)
        self._ghost = GhostPart(self.stage, "ghost", "ghost", 0.22, None)
        self._wrong_ghost = GhostPart(self.stage, "wrong_ghost", "wrong", 0.35, "printed")
        self._mistake_ghost = GhostPart(self.stage, "mistake_ghost", "mistake", 0.35, "mistake")
        self._swapped_ghost = GhostPart(self.stage, "swapped_ghost", "swapped", 0.35, "swapped")
        self._ghosts = (self._ghost, self._wrong_ghost, self._mistake_ghost, self._swapped_ghost)
        self._world = WorldAxesPart(self.stage)
        self._axis = AxisPart(self.stage)
        self._orbit = OrbitPart(self.stage)
        self._triad = TriadPart(self.stage)
        self._guides = GuidesPart(self.stage)
        self._arcs = ArcsPart(self.stage)
        #: α's arc sweeping through a jump near ±X, whose frames the window draws.
        self.alpha_sweep = self._arcs.sweep
        self._marks = Part(self.stage)
        self.backwards = BackwardsPart(self.stage)
        self._parts: tuple[Part, ...] = (self._model, *self._ghosts, self._world, self._axis)
        self._parts += (self._orbit, self._triad, self._guides, self._arcs, self.backwards)
        self.labels.keep_clear = self._caption.boxes
        self.labels.avoid = self._model.surface
        self.labels.lines = lambda: drawn_lines(self.actors, self._placement)
        self._camera_before_caption: Camera | None = None
        self._lesson: Lesson | None = None
        self._mesh: pv.PolyData | None = None
        self._vertices: Vertices | None = None
        self._placement: Placement | None = None
        self.light_source, self.faint_source = light_source, faint_source
        self.vertices_source = vertices_source
        self.presentation, self.captions = False, False
        self._blanked: dict[str, bool] | None = None
        self.caption_text = caption_text
        self.fixed_text, self.ghost_text, self.plane_text = fixed_text, ghost_text, plane_text
        self.printed_ghost_text, self.mistake_ghost_text = printed_ghost_text, mistake_ghost_text
        self.swapped_ghost_text, self.caption_font = swapped_ghost_text, caption_font
        self.text_colour, self.background_colour = TEXT_COLOUR, BACKGROUND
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
        self._fitted_camera: Camera | None = None
        self._orientation = prepare_plotter(plotter)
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
        if not moves_only(previous, lesson):
            self.labels.invalidate()  # a new angle carries the labels laid out; all else lays out
        if axis_changed:
            self._set_axis(lesson)
        if previous is None or axis_changed or previous.view != lesson.view:
            apply_view(self.actors, lesson, self._orbit, self._world)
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

    def set_motion(self, lesson: Lesson) -> None:
        """Move the actors for the lesson's angle and step; the meshes stay."""
        motion = self.stage.motion
        # One copy into each group's shared matrix moves every actor of the group.
        motion.update(lesson)
        self.labels.move("frame_", motion.array("triad"))
        self.labels.move("probe_", motion.array("triad"))
        self.labels.move("fixed_", motion.array("carried"))
        assert self._placement is not None
        self._arcs.update(lesson, self._placement, self.colours)
        self._wrong_ghost.follow(lesson.view.wrong_ghost, motion.array("printed"))
        self._mistake_ghost.follow(motion.mistake_shown, motion.array("mistake"))
        self._swapped_ghost.follow(motion.swap_shown, motion.array("swapped"))
        self._guides.update(lesson)
        self.backwards.follow(motion.array("moving"))

    @property
    def moving(self) -> bool:
        """Whether the lighter copy of the model is drawn, as while the scene moves."""
        return self._model.moving

    @property
    def has_light_copy(self) -> bool:
        """Whether the model has a lighter copy to draw while moving."""
        return "model_light" in self.actors

    def set_moving(self, moving: bool) -> None:
        """Draw the model's lighter copy (while moving) or the model itself (at rest).

        Both stay on the plotter, each with its own buffers, so a switch costs
        no upload: only which one is drawn changes. Nothing is rendered here.
        """
        for part in (self._model, *self._ghosts):
            part.set_moving(moving)

    def mark(self, point: FloatArray) -> None:
        """Mark a picked point in the scene."""
        size = 0.03 * (self._placement.radius if self._placement is not None else 1.0)
        self._marks.add("picked", spheres(point, size), self.colours.mark)

    def refresh_caption(self, lesson: Lesson) -> None:
        """Write the caption for ``lesson``, or remove it when captions are off."""
        if not self.captions:
            self._caption.clear()
            self._camera_back_from_caption()
            return
        self._caption.style = CaptionStyle(self.caption_font, self.presentation, self.text_scale)
        if self._caption.refresh(lesson, self.caption_text):
            self._fit_below_caption()
        self.caption_points = self._caption.points
        self.caption_fits = self._caption.fits

    def set_colours(self, background: str, text: str) -> None:
        """Draw on ``background`` with captions and the corner axes' letters in ``text``."""
        self.text_colour = self.stage.text_colour = text
        self.background_colour = self.stage.background = background
        if self._blanked is None:
            self.plotter.set_background(background)  # type: ignore[arg-type]
        letter_corner_axes(self._orientation, text)
        colour_labels(self.labels, dict.fromkeys(("fixed_0", *GHOST_WORDS, *BACKWARDS_WORDS), text))
        veil_labels(self.labels, (*GHOST_WORDS, "target_0"), self.background_colour)
        if on_background(self.chosen_colours, background) != self.colours:
            self.set_palette(self.chosen_colours, render=False)
        if self.captions and self._lesson is not None:
            self.refresh_caption(self._lesson)

    def set_palette(self, colours: Palette, *, render: bool = True) -> None:
        """Draw everything in ``colours`` from now on, recolouring the actors in place."""
        self.chosen_colours = colours
        colours = on_background(colours, self.background_colour)
        self.colours = colours
        for part in self._parts:
            part.recolour(colours)
        if "picked" in self.actors:
            self.actors["picked"].GetProperty().SetColor(pv.Color(colours.mark).float_rgb)
        colour_labels(self.labels, label_colours(colours))
        # The corner axes too, so that X, Y and Z are one colour each wherever they are drawn.
        colour_corner_axes(self._orientation, colours.world)
        if render:
            self.plotter.render()

    def _set_model(self, mesh: pv.PolyData) -> None:
        self._mesh = mesh
        if self.vertices_source is not None:
            self._vertices = self.vertices_source(mesh)
        else:
            self._vertices = vertices_of(mesh.points)
        model = self._model
        light = model.build(mesh, self.colours, self.light_source)
        faint = None
        if light is not None and self.faint_source is not None:
            faint = self.faint_source(light)
        assert model.shadow is not None
        for ghost in self._ghosts:
            ghost.build(model.shadow, faint, ghost.colours(self.colours)[ghost.role])
            ghost.set_moving(model.moving)
        model.set_moving(model.moving)
        self.backwards.set_model(model.shadow)
        self.stage.font = self.caption_font
        reach = 1.25 * self._vertices.reach if self._vertices is not None else 1.0
        self._world.build(reach, self.colours)

    def _set_axis(self, lesson: Lesson) -> None:
        assert self._mesh is not None
        points = self._vertices if self._vertices is not None else self._mesh.points
        place = placement(points, lesson)
        self._placement = place
        self.stage.font = self.caption_font
        # In the order they were always made, so that the renderer draws them in the same order.
        self._axis.build(lesson, place, self.colours)
        self._orbit.build(place, self.colours)
        self._triad.build(lesson, place, self.colours)
        self._axis.build_fixed(place, self.colours, self.fixed_text)
        # A ghost is told from the model by a word as well as by being faint: at the
        # model's point farthest from the axis, where the poses lie farthest apart.
        words = (self.ghost_text, self.printed_ghost_text, self.mistake_ghost_text)
        for ghost, text in zip(self._ghosts, (*words, self.swapped_ghost_text), strict=True):
            ghost.set_words(place.farthest, text)
        veil_labels(self.labels, GHOST_WORDS, self.background_colour)
        self._guides.build(place, lesson.axis.point, self.colours, self.plane_text)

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

    def set_presentation(self, on: bool) -> None:
        """Thick lines and large labels for a projector, or the usual ones."""
        self.presentation = on
        self._world.set_presentation(on)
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
        self._caption.forget()
        if self.captions and self._lesson is not None:
            self.refresh_caption(self._lesson)
