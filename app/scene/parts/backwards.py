"""The paper run backwards: a marked point p, the student's landing, and the pose to reach. No Qt.

*Where does it land* shows p as a ball on the model, carried by the model's
motion group with its word "p", and the landing the student typed as a cube
that stays where it was put. *Find the turn* shows the pose the exercise's
turn M gives as a ghost of its own colour, told by its word from the start
pose (the scene's start ghost) and from the model, which follows the
student's own u, c and θ. Everything is built once per exercise; the target
ghost has one matrix, set once, that nothing else shares.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pyvista as pv
from numpy.typing import NDArray

from app.core.palette import DEFAULT, Palette
from app.scene.actors import matrix_of
from app.scene.geometry import spheres
from app.scene.parts.base import Part, Stage, veil_labels

FloatArray = NDArray[np.float64]

#: The kinds whose things this part draws; "step" draws none.
DRAWN_KINDS = ("land", "turn")
#: The labels of the part's words: p, the landing and the target pose.
BACKWARDS_WORDS = ("marked_0", "landing_0", "target_0")
#: The target ghost's opacity: a little more than the start ghost's, so that it reads
#: as where the model should end, not as where it began.
TARGET_OPACITY = 0.45


@dataclass(frozen=True)
class BackwardsWords:
    """The part's words in the interface's language."""

    marked: str = "p"
    landing: str = "your p′"
    target: str = "target"


class BackwardsPart(Part):
    """p and its landing for *where does it land*, the target pose for *find the turn*.

    Parameters
    ----------
    stage : Stage
    words : BackwardsWords, optional
    """

    roles = ("marked", "landing", "target_pose", *(f"label_{key}" for key in BACKWARDS_WORDS))

    def __init__(self, stage: Stage, words: BackwardsWords | None = None) -> None:
        super().__init__(stage)
        self.words = words if words is not None else BackwardsWords()
        #: The kind shown, or None when practice is on none of the backwards kinds.
        self.kind: str | None = None
        self.marked = np.zeros(3)
        #: The exercise's turn M, the target ghost's one matrix.
        self.target = np.eye(4)
        self._target_matrix = matrix_of(self.target)
        self._landing: FloatArray | None = None
        self._shadow: pv.PolyData | None = None
        #: The palette the scene draws in now, as :meth:`recolour` was last given it.
        self.palette = DEFAULT

    @property
    def size(self) -> float:
        """The model's size, which the ball and the cube are drawn to."""
        if self._shadow is None or self._shadow.n_points == 0:
            return 1.0
        return float(max(self._shadow.length, 1e-9))

    def set_model(self, shadow: pv.PolyData) -> None:
        """Take the model's copy the ghosts are made from; rebuild what is shown from it."""
        self._shadow = shadow
        if self.kind is not None:
            self.show_exercise(self.kind, self.marked, self.target)

    def show_exercise(
        self, kind: str | None, marked: Sequence[float] | FloatArray, target: FloatArray
    ) -> None:
        """Draw what ``kind`` shows: p at ``marked`` (world, at rest), the pose ``target`` gives.

        Parameters
        ----------
        kind : str or None
            ``"land"``, ``"turn"`` or ``"step"``; None hides everything.
        marked : 3 floats
        target : (4, 4) array
            The exercise's turn M.
        """
        self.kind = kind if kind in DRAWN_KINDS else None
        self.marked = np.array(marked, dtype=np.float64)
        self.target = np.array(target, dtype=np.float64)
        matrix_of(self.target, self._target_matrix)
        self._landing = None
        self.show(False)
        if self.kind is None or self._shadow is None:
            return
        palette = self.palette
        if self.kind == "land":
            self._build_marked(palette)
        else:
            self._build_target(palette)
        self._label_colours()
        self.follow(self.stage.motion.array("moving"))

    def _build_marked(self, palette: Palette) -> None:
        ball = self.add("marked", spheres(self.marked, 0.03 * self.size), palette.mark, "moving")
        ball.SetVisibility(True)
        self.set_labels("marked", self.marked[None, :], [self.words.marked], (palette.mark,))
        self.stage.actors["label_marked_0"].SetVisibility(True)

    def _build_target(self, palette: Palette) -> None:
        assert self._shadow is not None
        colour = self.colours(palette)["target_pose"]
        actor = self.add("target_pose", self._shadow, colour, opacity=TARGET_OPACITY)
        # Its own matrix, set once for the exercise: the pose to reach does not move.
        actor.SetUserMatrix(self._target_matrix)
        actor.source = lambda: self.target
        actor.SetVisibility(True)
        farthest = _farthest(np.asarray(self._shadow.points))
        self.set_labels("target", farthest[None, :], [self.words.target], (colour,))
        self.stage.labels.move("target_", self.target)
        self.stage.actors["label_target_0"].SetVisibility(True)
        veil_labels(self.stage.labels, ("target_0",), self.stage.background)

    def set_landing(self, point: Sequence[float] | None) -> None:
        """Put the student's landing at ``point`` (world), or take it away with None."""
        if self.kind != "land" or point is None:
            self._landing = None
            for role in ("landing", "label_landing_0"):
                if role in self.stage.actors:
                    self.stage.actors[role].SetVisibility(False)
            return
        self._landing = np.array(point, dtype=np.float64)
        palette = self.palette
        side = 0.05 * self.size
        cube = pv.Cube(center=self._landing, x_length=side, y_length=side, z_length=side)
        self.add("landing", cube, palette.point).SetVisibility(True)
        self.set_labels("landing", self._landing[None, :], [self.words.landing], (palette.point,))
        self.stage.actors["label_landing_0"].SetVisibility(True)
        self._label_colours()

    @property
    def landing(self) -> FloatArray | None:
        """Where the student's landing stands, or None."""
        return self._landing

    def follow(self, moving: FloatArray) -> None:
        """Carry p's word with the model by ``moving``, the moving group's matrix."""
        if self.kind is None:
            return
        self.stage.labels.move("marked_", moving)

    def _label_colours(self) -> None:
        # The words, unlike the ball and the ghost, take the theme's text colour to stay readable.
        for key in BACKWARDS_WORDS:
            if f"label_{key}" in self.stage.actors:
                prop = self.stage.labels.actor(key).GetTextProperty()
                prop.SetColor(pv.Color(self.stage.text_colour).float_rgb)
                prop.SetBold(True)

    def recolour(self, palette: Palette) -> None:
        """Draw in ``palette``, and build in it from now on."""
        self.palette = palette
        super().recolour(palette)

    def colours(self, palette: Palette) -> dict[str, str]:
        """The ball p in the mark's colour, the landing in the points', the target in pink."""
        # The orbit's pink is the hue farthest from the model's blue, the start ghost's grey
        # and the mistakes' vermilion in both palettes (a teal, b's, read as the model's blue
        # where the two overlap).
        return {"marked": palette.mark, "landing": palette.point, "target_pose": palette.orbit}


def _farthest(points: FloatArray) -> FloatArray:
    """The point of ``points`` farthest from their centre, where the target's word goes."""
    if len(points) == 0:
        return np.zeros(3)
    centre = points.mean(axis=0)
    found: FloatArray = points[int(np.argmax(np.linalg.norm(points - centre, axis=1)))]
    return found
