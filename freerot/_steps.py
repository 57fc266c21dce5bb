"""The steps of a derivation as data, for teaching and animation."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from freerot import _display
from freerot._axis import Axis
from freerot._elementary import translation
from freerot._validation import FloatArray, check_unit_interval


@dataclass(frozen=True, eq=False)
class Step:
    r"""One step of a derivation: a translation or a rotation, as a 4x4 matrix.

    Attributes
    ----------
    name : str
        A short label, such as ``"Rotate about X by α"``.
    matrix : ndarray, shape (4, 4)
        The step's homogeneous matrix.
    angle : float or None
        The step's rotation angle in radians, or None for a translation or a
        change of frame.
    explanation : str
        One or two sentences a student can read, with the numbers.
    formula : str
        How the step's parameter follows from the axis, such as
        ``"α = atan(c2 / c3)"``; empty when there is nothing to compute.
    formula_latex : str
        The same formula in LaTeX (matplotlib's mathtext subset), such as
        ``"$\alpha = \arctan(c_2 / c_3)$"``; empty with ``formula``.
    degenerate : bool
        Whether the step is the identity because of the axis or the angle
        (the explanation says why).
    """

    name: str
    matrix: FloatArray
    angle: float | None
    explanation: str
    formula: str = ""
    formula_latex: str = ""
    degenerate: bool = False
    partial: Callable[[float], FloatArray] = field(default=lambda t: np.eye(4), repr=False)

    def at(self, t: float) -> FloatArray:
        """The step's matrix part-way, for animation.

        Parameters
        ----------
        t : float
            In [0, 1]: the translation is scaled by t, the rotation turns by
            t·angle. ``at(0)`` is the identity and ``at(1)`` is ``matrix``.

        Returns
        -------
        M : ndarray, shape (4, 4)
        """
        fraction = check_unit_interval(t, "t")
        if fraction == 0.0:
            return np.eye(4)
        if fraction == 1.0:
            result: FloatArray = self.matrix.copy()
            return result
        return self.partial(fraction)

    def _repr_html_(self) -> str:
        """A table of the step for notebooks: name, angle in degrees, matrix, explanation."""
        return _display.step_html(self)

    def _repr_latex_(self) -> str:
        """The step's matrix as a LaTeX pmatrix, with its name and angle, for notebooks."""
        return _display.step_latex(self)


def translation_step(name: str, offset: FloatArray, explanation: str, when_zero: str) -> Step:
    """A step that moves everything by ``offset``; the identity, said so, when it is zero.

    Parameters
    ----------
    name : str
    offset : ndarray, shape (3,)
    explanation : str
        What the step does.
    when_zero : str
        What to say instead when ``offset`` is zero.

    Returns
    -------
    step : Step
        Part-way, it has moved by t·offset.
    """
    still = not offset.any()
    return Step(
        name=name,
        matrix=translation(offset),
        angle=None,
        explanation=when_zero if still else explanation,
        degenerate=still,
        partial=lambda t: translation(t * offset),
    )


@dataclass(frozen=True, eq=False)
class Decomposition:
    """A rotation about an axis, written as a product of steps.

    Attributes
    ----------
    method : str
        ``"composite"`` (the paper's 7 steps) or ``"frame"`` (5 steps).
    axis : Axis
    angle : float
        θ in radians, reduced to [-π, π].
    steps : tuple of Step
        In the order they act on a point: step 1 first.
    """

    method: str
    axis: Axis
    angle: float
    steps: tuple[Step, ...]

    @property
    def matrix(self) -> FloatArray:
        """The product of all steps, Sₙ···S₂·S₁; equals :func:`transform_about_axis`.

        Returns
        -------
        M : ndarray, shape (4, 4)
        """
        return self.product(len(self.steps))

    def product(self, count: int, t: float = 1.0) -> FloatArray:
        """The product of the first ``count`` steps, the last of them part-way.

        ``product(k)`` is where the scene stands after step k; ``product(k, t)``
        is step k running, at fraction t.

        Parameters
        ----------
        count : int
            From 0 (the identity) to ``len(steps)``.
        t : float, default 1.0
            How far the last of those steps has gone, in [0, 1].

        Returns
        -------
        M : ndarray, shape (4, 4)
        """
        if isinstance(count, bool) or not isinstance(count, (int, np.integer)):
            raise ValueError(f"count: expected an integer, got {count!r}")
        if not 0 <= count <= len(self.steps):
            raise ValueError(f"count: expected 0 to {len(self.steps)}, got {count}")
        matrix = np.eye(4)
        for index in range(count):
            step = self.steps[index]
            factor = step.at(t) if index == count - 1 else step.matrix
            matrix = factor @ matrix
        return matrix

    def _repr_html_(self) -> str:
        """A table of the steps for notebooks, in order, and then their product M."""
        return _display.decomposition_html(self)

    def _repr_latex_(self) -> str:
        """Each step's matrix and M as LaTeX pmatrix lines, for notebooks."""
        return _display.decomposition_latex(self)
