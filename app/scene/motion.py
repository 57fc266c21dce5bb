"""The scene's motion groups: one VTK matrix each, shared by every actor of the group. No Qt.

What moves together shares one ``vtkMatrix4x4``, set on each of its actors
once, when the actor is made; a new angle or step copies the lesson's numpy
matrices into the four matrices, and nothing reads a matrix back from an actor.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray
from vtkmodules.vtkCommonMath import vtkMatrix4x4

from app.core.lesson import Lesson
from app.core.mistakes import lesson_ghost
from app.core.placement import frame_matrix, model_matrix, printed_matrix
from app.core.step_order import swap_ghost
from app.scene.actors import matrix_of

FloatArray = NDArray[np.float64]

#: The groups: the model turned by θ and the steps; the axis, carried by the steps
#: but not by θ; the triad a, b, c, carried by the steps; the printed formula's pose;
#: the pose a common mistake gives; where the steps put the model with two of them swapped.
GROUPS = ("moving", "carried", "triad", "printed", "mistake", "swapped")


class Motion:
    """The matrices of the motion groups, in numpy and in VTK."""

    def __init__(self) -> None:
        self._arrays: dict[str, FloatArray] = {group: np.eye(4) for group in GROUPS}
        self._matrices = {group: matrix_of(np.eye(4)) for group in GROUPS}
        #: Whether the lesson's mistake has a ghost to draw: none where it is right.
        self.mistake_shown = False
        #: Whether the swapped steps have a ghost to draw: none where they commute.
        self.swap_shown = False
        #: The triad's matrix and what it was made for: θ leaves it as it is.
        self._triad_for: tuple[object, FloatArray] | None = None

    def update(self, lesson: Lesson) -> None:
        """Set every group's matrix for the lesson's angle and step."""
        moving = model_matrix(lesson)
        self._set("moving", moving)
        self._set("carried", np.eye(4) if lesson.step == 0 else moving)
        self._set("triad", self._triad(lesson))
        if lesson.view.wrong_ghost:
            self._set("printed", printed_matrix(lesson))
        mistake = lesson_ghost(lesson)
        self.mistake_shown = mistake is not None
        if mistake is not None:
            self._set("mistake", mistake)
        swapped = swap_ghost(lesson)
        self.swap_shown = swapped is not None
        if swapped is not None:
            self._set("swapped", swapped)

    def _triad(self, lesson: Lesson) -> FloatArray:
        """The triad's matrix, decomposed again only for a new axis, method or step."""
        key = (lesson.point, lesson.direction, lesson.method, lesson.step, lesson.fraction)
        if self._triad_for is None or self._triad_for[0] != key:
            self._triad_for = (key, frame_matrix(lesson))
        return self._triad_for[1]

    def _set(self, group: str, array: FloatArray) -> None:
        if np.array_equal(array, self._arrays[group]):
            return  # an unchanged matrix keeps its time, so VTK re-uploads nothing for it
        self._arrays[group] = np.array(array, dtype=np.float64)
        # DeepCopy marks the matrix modified: every actor of the group redraws.
        matrix_of(self._arrays[group], self._matrices[group])

    def array(self, group: str) -> FloatArray:
        """The group's 4x4 matrix as the lesson gave it."""
        return self._arrays[group]

    def matrix(self, group: str) -> vtkMatrix4x4:
        """The group's shared VTK matrix."""
        return self._matrices[group]

    def source(self, group: str) -> Callable[[], FloatArray]:
        """A function giving the group's numpy matrix as it is when called."""
        return lambda: self._arrays[group]


def moves_only(previous: Lesson | None, lesson: Lesson) -> bool:
    """Whether ``lesson`` differs from ``previous`` in its angle or its step's progress alone.

    Such a change only moves what the motion groups carry, as every frame of a
    play or a drag of the angle does.
    """
    if previous is None:
        return False
    return lesson.replace(angle=previous.angle, fraction=previous.fraction) == previous
