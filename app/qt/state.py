"""The one QObject that holds the current Lesson and tells the views when it changes.

Views ask for changes through the methods here; each is validated through
freerot, stored as a new Lesson and announced with ``changed(lesson)``. Views
never call each other.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from PySide6.QtCore import QObject, Signal

import freerot as fr
from app.core.lesson import ANGLE_LIMIT, COORDINATE_LIMIT, Lesson, ViewOptions, check_lesson


class RotationState(QObject):
    """The current lesson, and the changes a user can make to it.

    Signals
    -------
    changed(Lesson)
        After every change, with the new lesson.
    """

    changed = Signal(object)

    def __init__(self, lesson: Lesson | None = None, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._lesson = lesson if lesson is not None else Lesson()
        self._lesson.axis  # noqa: B018 - refuse an invalid lesson at once

    @property
    def lesson(self) -> Lesson:
        """The current lesson."""
        return self._lesson

    @property
    def axis(self) -> fr.Axis:
        """The current axis."""
        return self._lesson.axis

    def _store(self, lesson: Lesson, *, checked: bool = False) -> None:
        # The limits a file is opened with: what the state holds can always be saved.
        # ``checked``: the caller checked the one field it changed against those limits.
        if not checked:
            check_lesson(lesson)
        if lesson != self._lesson:
            self._lesson = lesson
            self.changed.emit(lesson)

    def set_lesson(self, lesson: Lesson) -> None:
        """Replace the whole lesson, as when one is opened.

        Raises
        ------
        ValueError
            For a lesson that could not be saved and opened again.
        """
        lesson.axis  # noqa: B018 - raises ValueError for an invalid axis
        self._store(lesson)

    def set_axis(self, point: Sequence[float], direction: Sequence[float]) -> None:
        """Set the axis through ``point`` along ``direction``.

        The direction is kept as given while it is within the lesson's limits,
        and otherwise scaled to unit length, as :class:`freerot.Axis` stores it.

        Raises
        ------
        ValueError
            From :class:`freerot.Axis`, naming what is wrong, or for a point
            beyond the lesson's limits; the lesson is then unchanged.
        """
        axis = fr.Axis(point, direction)
        self._store(
            self._lesson.replace(
                point=_checked_point(point, "point"), direction=_kept_direction(direction, axis)
            )
        )

    def set_axis_through(self, p: Sequence[float], q: Sequence[float]) -> None:
        """Set the axis through ``p`` towards ``q``.

        Raises
        ------
        ValueError
            When p and q are the same point, or not points.
        """
        axis = fr.Axis.through(p, q)
        _checked_point(q, "q")
        difference = tuple(float(b) - float(a) for a, b in zip(p, q, strict=True))
        self._store(
            self._lesson.replace(
                point=_checked_point(axis.point.tolist(), "point"),
                direction=_kept_direction(difference, axis),
            )
        )

    def set_angle(self, degrees: float) -> None:
        """Set θ in degrees, within ±360°.

        Raises
        ------
        ValueError
            For an angle that is not a finite number in [-360, 360].
        """
        # The angle is checked against the file's limit (ANGLE_LIMIT), and the rest was
        # checked when stored: a drag of the angle skips the whole lesson's check each frame.
        self._store(self._lesson.replace(angle=_checked_angle(degrees)), checked=True)

    def set_turn(self, point: Sequence[float], direction: Sequence[float], degrees: float) -> None:
        """Set the axis and θ together, as one change (one undo step).

        Raises
        ------
        ValueError
            As :meth:`set_axis` and :meth:`set_angle` do; the lesson is then unchanged.
        """
        axis = fr.Axis(point, direction)
        angle = _checked_angle(degrees)
        self._store(
            self._lesson.replace(
                point=_checked_point(point, "point"),
                direction=_kept_direction(direction, axis),
                angle=angle,
            )
        )

    def set_model(self, model: str) -> None:
        """Show another model, a built-in's name or a file's path; its points start afresh.

        Raises
        ------
        ValueError
            For a name that a lesson file cannot hold: empty, over 4096
            characters or with control characters.
        """
        self._store(self._lesson.replace(model=model, orbit_point=None, probe_point=None))

    def set_method(self, method: str) -> None:
        """Choose the derivation shown step by step; the step goes back to 0."""
        if method not in fr.DECOMPOSITIONS:
            raise ValueError(f"method: expected one of {fr.DECOMPOSITIONS}, got {method!r}")
        self._store(self._lesson.replace(method=method, step=0, fraction=1.0, swapped=0))

    def set_swapped(self, first: int) -> None:
        """Let steps ``first`` and ``first + 1`` act in each other's place; 0 for the paper's order.

        Raises
        ------
        ValueError
            For a step that has no next one in the lesson's derivation.
        """
        count = fr.STEP_COUNTS[self._lesson.method]
        if isinstance(first, bool) or not isinstance(first, int) or not 0 <= first < count:
            raise ValueError(f"swapped: expected 0 or a step from 1 to {count - 1}, got {first!r}")
        self._store(self._lesson.replace(swapped=first))

    def set_step(self, step: int, fraction: float = 1.0) -> None:
        """Show the scene after ``step`` steps of the derivation; 0 is the whole rotation.

        Parameters
        ----------
        step : int
            From 0 to the method's step count.
        fraction : float
            How far that step has run, in [0, 1], while it is animated.
        """
        count = fr.STEP_COUNTS[self._lesson.method]
        if isinstance(step, bool) or not isinstance(step, int) or not 0 <= step <= count:
            raise ValueError(f"step: expected a whole number from 0 to {count}, got {step!r}")
        if not 0.0 <= fraction <= 1.0:
            raise ValueError(f"step fraction: expected 0 to 1, got {fraction!r}")
        self._store(self._lesson.replace(step=step, fraction=float(fraction)))

    def set_orbit_point(self, point: Sequence[float] | None) -> None:
        """Draw the orbit of ``point``, or of the model's point farthest from the axis."""
        if point is None:
            self._store(self._lesson.replace(orbit_point=None))
            return
        self._store(self._lesson.replace(orbit_point=_checked_point(point, "orbit point")))

    def set_probe_point(self, point: Sequence[float] | None) -> None:
        """Follow ``point`` in §4 and §1, or with None the orbit point.

        Raises
        ------
        ValueError
            For anything but three finite numbers within the lesson's limits.
        """
        if point is None:
            self._store(self._lesson.replace(probe_point=None))
            return
        self._store(self._lesson.replace(probe_point=_checked_point(point, "probe point")))

    def set_mistake(self, name: str | None) -> None:
        """Draw the common mistake ``name``'s wrong pose beside the right one, or with None none.

        Raises
        ------
        ValueError
            For a name not in :data:`app.core.mistakes.MISTAKE_NAMES`, listing them (the
            lesson's own check, as a file would be refused).
        """
        self._store(self._lesson.replace(mistake=name))

    def set_view(self, **options: bool) -> None:
        """Show or hide parts of the scene: the fields of :class:`ViewOptions`."""
        current = self._lesson.view
        names = tuple(ViewOptions.__dataclass_fields__)
        unknown = set(options) - set(names)
        if unknown:
            raise ValueError(f"view: expected some of {', '.join(names)}, got {sorted(unknown)}")
        self._store(self._lesson.replace(view=ViewOptions(**{**current.__dict__, **options})))


def _checked_point(point: Sequence[float], name: str) -> tuple[float, float, float]:
    values = tuple(float(v) for v in point)
    if len(values) != 3 or not all(math.isfinite(v) and abs(v) <= COORDINATE_LIMIT for v in values):
        raise ValueError(
            f"{name}: expected three finite numbers within ±{COORDINATE_LIMIT:g}, "
            f"got {tuple(point)!r}"
        )
    return (values[0], values[1], values[2])


def _kept_direction(direction: Sequence[float], axis: fr.Axis) -> tuple[float, float, float]:
    """The direction as given if a lesson file can hold it, else the axis's unit vector."""
    values = tuple(float(v) for v in direction)
    if all(abs(v) <= COORDINATE_LIMIT for v in values):
        return (values[0], values[1], values[2])
    x, y, z = (float(v) for v in axis.direction)
    return (x, y, z)


def _checked_angle(degrees: float) -> float:
    if isinstance(degrees, bool) or not isinstance(degrees, (int, float)):
        raise ValueError(f"angle: expected a number of degrees, got {degrees!r}")
    value = float(degrees)
    if not math.isfinite(value):
        raise ValueError(f"angle: expected a finite number, got {value!r}")
    if not -ANGLE_LIMIT <= value <= ANGLE_LIMIT:
        raise ValueError(f"angle: expected -360 to 360 degrees, got {value:g}")
    return value
