"""The arcs of θ, α and β, a faint sector under each, and their values. No Qt.

An angle change moves the arcs' points in place: the meshes stay, and only
their points are uploaded again. A new θ alone redraws θ's arc alone: α and β
depend on the axis and the step, and stay as drawn. Near ±X, where α is undefined
(c2 = c3 = 0), α's label says so, and a jump of α is swept through over
:data:`~app.core.angles.SWEEP_SECONDS` rather than snapped to: the window
draws the frames between (:class:`AlphaSweep` has the clock).
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable

import numpy as np
import pyvista as pv
from numpy.typing import NDArray

import freerot as fr
from app.core.angles import (
    ALPHA_JUMP,
    ARC_POINTS,
    SCENE_GIMBAL_NEARNESS,
    SWEEP_SECONDS,
    AngleMark,
    alpha_mark,
    angle_marks,
    eased,
    theta_mark,
    theta_step,
    x_axis_nearness,
)
from app.core.formatting import TRUE_MINUS, number
from app.core.lesson import Lesson
from app.core.palette import Palette
from app.core.placement import Placement
from app.scene.parts.base import Part, Stage

FloatArray = NDArray[np.float64]

#: The angles in the order of their labels' keys, ``angle_0`` … ``angle_2``.
ANGLES = ("theta", "alpha", "beta")

#: What α's label says near ±X, in English; the window hands in its own language's. %1 is
#: an angle in degrees.
GIMBAL_WORDS = {
    "undefined": "α undefined here\n(c on X: 0° taken)",
    "near": "α = %1\n(c %2 from X, where α is undefined)",
    "jumped": "α jumped %1\n(c near X)",
}
#: Two directions closer than this, in degrees, are nearby: α jumping between them is the gimbal.
NEARBY_DEGREES = 10.0
#: α's arc near ±X is drawn this faint: the angle it shows is about to be undefined.
FAINT_ARC = 0.45


def _degrees(radians: float) -> str:
    return number(math.degrees(radians), 1, minus=TRUE_MINUS) + "°"


class AlphaSweep:
    """α as the scene draws it: swept through a jump, and said undefined near ±X. No Qt.

    Parameters
    ----------
    clock : callable
        Seconds on a monotonic clock (:func:`time.monotonic`); a test hands in its own.

    Attributes
    ----------
    words : dict of str to str
        The label's words near X, as :data:`GIMBAL_WORDS`.
    jump : float or None
        The last change of α, in radians, when it was a jump between two nearby c.
    """

    def __init__(self, clock: Callable[[], float] = time.monotonic) -> None:
        self.clock = clock
        self.words = dict(GIMBAL_WORDS)
        self.jump: float | None = None
        self._target: float | None = None
        self._direction: FloatArray | None = None
        self._from = 0.0
        self._started = -math.inf
        #: Draws the arcs again, as they stand now: set by the arcs' part.
        self.redraw: Callable[[], None] = lambda: None

    @property
    def sweeping(self) -> bool:
        """Whether the arc is still on its way from the old α to the new."""
        return self.clock() - self._started < SWEEP_SECONDS

    @property
    def running(self) -> bool:
        """Whether a sweep has frames left to draw, its last, at the new α, included."""
        return self._started != -math.inf

    def shown(self) -> float:
        """The α, in radians, that the arc shows now."""
        if self._target is None:
            return 0.0
        return eased(self._from, self._target, (self.clock() - self._started) / SWEEP_SECONDS)

    def follow(self, direction: FloatArray, shown: bool = True) -> None:
        """Make c's α the arc's; a jump of it starts a sweep from the α shown now, if ``shown``."""
        alpha = float(fr.composite_angles(direction).alpha)
        previous, before = self._target, self._direction
        if previous is not None and alpha != previous:
            assert before is not None
            # Only between nearby c is a jump the gimbal's: a new c typed or loaded moves
            # α as far, and its arc is drawn at once, as every other item's is.
            nearby = float(before @ direction) > math.cos(math.radians(NEARBY_DEGREES))
            jumped = shown and nearby and abs(alpha - previous) > ALPHA_JUMP
            self.jump = alpha - previous if jumped else None
            if jumped:
                self._from, self._started = self.shown(), self.clock()
        self._target, self._direction = alpha, np.array(direction, dtype=np.float64)

    def mark(self, lesson: Lesson, size: float) -> AngleMark:
        """α's arc and label for ``lesson`` (of the composite method) at the clock's time."""
        direction = lesson.axis.direction
        self.follow(direction)
        shown = self.shown()
        visible = lesson.step == 2
        mark = alpha_mark(direction, shown, lesson.fraction if visible else 1.0, size, visible)
        near = x_axis_nearness(direction) < SCENE_GIMBAL_NEARNESS
        if self.jump is not None:
            text = self.words["jumped"].replace("%1", _degrees(self.jump))
        elif direction[1] == 0.0 and direction[2] == 0.0:
            text = self.words["undefined"]
        elif near:
            off = math.asin(min(1.0, x_axis_nearness(direction)))
            text = self.words["near"].replace("%1", _degrees(shown)).replace("%2", _degrees(off))
        else:
            text = mark.text
        return dataclasses.replace(mark, text=text, label_alone=visible and near)

    def advance(self) -> bool:
        """Draw the arc where the sweep is now, if one runs; whether it sweeps on."""
        if self._started == -math.inf:
            return False  # nothing moves: a frame of the scene costs the arcs nothing
        self.redraw()
        if not self.sweeping:
            self._started = -math.inf  # arrived: the arc is drawn at the new α
        return self.sweeping


class ArcsPart(Part):
    """θ turns with the triad (it is measured about c); α and β stand in the world."""

    roles = (
        *(f"arc_{name}" for name in ANGLES),
        *(f"sector_{name}" for name in ANGLES),
        *(f"label_angle_{index}" for index in range(3)),
    )

    def __init__(self, stage: Stage) -> None:
        super().__init__(stage)
        #: Each arc's and sector's mesh, whose points an angle change moves.
        self._meshes: dict[str, pv.PolyData] = {}
        self._views: dict[str, np.ndarray] = {}
        #: What the arcs were last drawn for: the lesson, its placement, the step that turns by θ.
        self._drawn: tuple[Lesson, Placement, int] | None = None
        #: The last update's arguments, for the sweep's frames, which draw α again.
        self._last: tuple[Lesson, Placement, Palette] | None = None
        self.sweep = AlphaSweep()
        self.sweep.redraw = self._draw_again

    def _draw_again(self) -> None:
        if self._last is not None:
            self.update(*self._last)

    def _marks(self, lesson: Lesson, place: Placement) -> dict[str, AngleMark]:
        """The marks to draw anew: θ's alone when only the angle changed."""
        drawn = self._drawn
        if (
            drawn is not None
            and drawn[1] is place
            and lesson.replace(angle=drawn[0].angle) == drawn[0]
        ):
            # α and β depend on the axis and the step alone: a new θ leaves them drawn.
            self._drawn = (lesson, place, drawn[2])
            return {"theta": theta_mark(lesson, place, drawn[2])}
        decomposition = fr.decompose(lesson.axis, lesson.angle, lesson.method, degrees=True)
        self._drawn = (lesson, place, theta_step(decomposition))
        return angle_marks(lesson, place, decomposition)

    def update(self, lesson: Lesson, place: Placement, palette: Palette) -> None:
        """Draw the arcs for the lesson's angle and step."""
        self._last = (lesson, place, palette)
        actors = self.stage.actors
        labels = self.stage.labels
        marks = self._marks(lesson, place)
        if lesson.method == "composite" and lesson.step == 2:
            # α's own step: drawn anew with the axis or the step, and on a sweep's frames.
            if "alpha" in marks or self.sweep.running:
                marks["alpha"] = self.sweep.mark(lesson, 0.8 * place.radius)
        elif lesson.method == "composite":
            # α hidden: only followed, so that a jump is known when its step comes (60 µs less
            # a frame of a play).
            self.sweep.follow(lesson.axis.direction, shown=False)
        for name, mark in marks.items():
            index = ANGLES.index(name)
            role, key = f"arc_{name}", f"angle_{index}"
            labelled = mark.visible or mark.label_alone
            if not labelled and role in actors:
                # α and β are hidden but in their own steps: a play moves nothing of theirs.
                for hidden in (role, f"sector_{name}", f"label_{key}"):
                    actors[hidden].SetVisibility(False)
                continue
            # The arc's line, and a faint sector from the centre so that the angle reads
            # at a glance; both keep their meshes and only move their points.
            sector_points = np.vstack((mark.centre[None, :], mark.points))
            if role not in actors:
                self._build(name, mark.points, sector_points, palette.angles[name])
            else:
                for part, points in ((role, mark.points), (f"sector_{name}", sector_points)):
                    mesh = self._meshes[part]
                    # The points' array itself, kept: pyvista's wrapper costs more than the copy.
                    view = self._views.get(part)
                    if view is None:
                        view = self._views[part] = np.asarray(mesh.points)
                    view[:] = points
                    # The points' time as well as the mesh's, so that the mapper uploads them.
                    mesh.GetPoints().Modified()
                    mesh.Modified()
            for part in (role, f"sector_{name}"):
                actors[part].SetVisibility(mark.visible)
            actors[role].GetProperty().SetOpacity(FAINT_ARC if mark.label_alone else 1.0)
            label = labels.set(key, mark.label_point, mark.text, palette.angles[name], 0)
            actors[f"label_{key}"] = label
            group = "triad" if name == "theta" else None
            labels.move(key, np.eye(4) if group is None else self.stage.motion.array(group))
            label.SetVisibility(labelled)

    def _build(self, name: str, points: np.ndarray, sector_points: np.ndarray, colour: str) -> None:
        group = "triad" if name == "theta" else None
        arc = self._meshes[f"arc_{name}"] = pv.lines_from_points(points)
        self.add(f"arc_{name}", arc, colour, group, line_width=5.0)
        fan = np.array([(3, 0, i, i + 1) for i in range(1, ARC_POINTS)], dtype=np.int64).ravel()
        sector = self._meshes[f"sector_{name}"] = pv.PolyData(sector_points, faces=fan)
        self.add(f"sector_{name}", sector, colour, group, opacity=0.25, lighting=False)

    def colours(self, palette: Palette) -> dict[str, str]:
        """Each arc and its sector in its angle's colour."""
        roles = {}
        for name, colour in palette.angles.items():
            roles[f"arc_{name}"] = roles[f"sector_{name}"] = colour
        return roles
