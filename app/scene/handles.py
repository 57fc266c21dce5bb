"""Two handles in the scene, at u and at the tip u + L·c, that drag the axis in 3D."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
import pyvista as pv

import freerot as fr
from app.core.lesson import Lesson
from app.core.placement import Placement

Vector = tuple[float, float, float]

# Yellow stands out from the orange axis and the blue model; green while dragged.
HANDLE_COLOUR = "#ffd000"
SELECTED_COLOUR = "#2bd96b"

#: Shift snaps the direction to this many degrees of azimuth and of elevation.
SNAP_DEGREES = 15.0


def _cos_sin_degrees(degrees: float) -> tuple[float, float]:
    # freerot's quarter turns are exact, so that a snapped axis is exactly a world axis.
    turn = fr.rot_z(degrees, degrees=True)
    return float(turn[0, 0]), float(turn[1, 0])


def snap_direction(direction: Vector, step: float = SNAP_DEGREES) -> Vector:
    """The unit direction nearest ``direction`` with azimuth and elevation in ``step``° steps.

    The world axes ±X, ±Y and ±Z are among them, exactly.
    """
    x, y, z = (float(v) for v in fr.Axis((0, 0, 0), direction).direction)
    elevation = round(math.degrees(math.asin(max(-1.0, min(1.0, z)))) / step) * step
    azimuth = round(math.degrees(math.atan2(y, x)) / step) * step
    cos_e, sin_e = _cos_sin_degrees(elevation)
    cos_a, sin_a = _cos_sin_degrees(azimuth)
    return (cos_e * cos_a + 0.0, cos_e * sin_a + 0.0, sin_e + 0.0)


class AxisHandles:
    """The handles on a plotter, and what their drags mean.

    Parameters
    ----------
    plotter : pyvista plotter
    on_move : callable
        ``on_move(point, direction)`` with the axis the drag asks for.
    shift_pressed : callable
        Whether Shift is held, to snap the direction.
    """

    def __init__(
        self,
        plotter: pv.BasePlotter,
        on_move: Callable[[Vector, Vector], None],
        shift_pressed: Callable[[], bool],
    ) -> None:
        self.plotter = plotter
        self.on_move = on_move
        self.shift_pressed = shift_pressed
        self.enabled = True
        self.length = 1.0
        self._point: Vector = (0.0, 0.0, 0.0)
        self._direction: Vector = (0.0, 0.0, 1.0)
        self._shown: tuple[object, ...] = ()
        self._lesson: Lesson | None = None
        self._size = 0.07
        self._widgets: tuple[Any, Any] | None = None

    def realize(self) -> None:
        """Make the two VTK sphere widgets, where the last lesson shown puts them.

        A VTK widget switched on before its window has a GL context makes pyvistaqt
        build one off screen for it, 28 ms of every start, and the widgets' module
        costs as much again; so the window makes them after its first frame. Asking
        for a widget makes them at once.
        """
        if self._widgets is not None:
            return
        interactor = getattr(self.plotter.iren, "interactor", None)
        # Each widget switched on draws a frame of its own: draw once, with both.
        if interactor is not None:
            interactor.EnableRenderOff()
        try:
            self._widgets = (self._handle(self._moved_point), self._handle(self._moved_tip))
            self._place()
        finally:
            if interactor is not None:
                interactor.EnableRenderOn()
        self.plotter.render()

    @property
    def point_widget(self) -> Any:
        """The VTK sphere widget at u."""
        return self.widgets[0]

    @property
    def tip_widget(self) -> Any:
        """The VTK sphere widget at the tip u + L·c."""
        return self.widgets[1]

    def _handle(self, on_drag: Callable[[Vector], None]) -> Any:
        """One sphere widget that calls ``on_drag`` with its centre at every move."""
        return self.plotter.add_sphere_widget(
            on_drag,  # type: ignore[arg-type] # pyvista's decorator hides the signature
            center=(0.0, 0.0, 0.0),
            radius=0.05,
            color=HANDLE_COLOUR,
            selected_color=SELECTED_COLOUR,
            test_callback=False,
            interaction_event="always",
        )

    @property
    def widgets(self) -> tuple[Any, Any]:
        """The VTK sphere widgets at u and at the tip."""
        self.realize()
        assert self._widgets is not None
        return self._widgets

    def footprint(self) -> list[tuple[np.ndarray, float]]:
        """The shown handles as spheres, (centre in the world, shape (3,), radius) each.

        Labels keep off them: a label over a handle hides what the user would grab.
        """
        return [
            (np.array(widget.GetCenter(), dtype=np.float64), float(widget.GetRadius()))
            for widget in self._widgets or ()
            if widget.GetEnabled()
        ]

    def show(self, lesson: Lesson, place: Placement | None) -> None:
        """Put the handles on the lesson's axis; hide them while a step is shown."""
        key = (lesson.point, lesson.direction, lesson.step, self.enabled, place and place.radius)
        if key == self._shown:
            return  # an angle change moves nothing here
        self._shown = key
        self._lesson = lesson
        axis = lesson.axis
        self._point = (float(axis.point[0]), float(axis.point[1]), float(axis.point[2]))
        c = axis.direction
        self._direction = (float(c[0]), float(c[1]), float(c[2]))
        if place is not None:
            self.length = 0.9 * place.radius
        self._size = 0.07 * (place.radius if place is not None else 1.0)
        self._place()

    def set_enabled(self, enabled: bool, lesson: Lesson) -> None:
        """Show or hide the handles."""
        self.enabled = enabled
        self._shown = ()
        self._lesson = lesson
        for widget in self._widgets or ():
            widget.SetEnabled(int(enabled and lesson.step == 0))

    def _place(self) -> None:
        if self._widgets is None:
            return
        point = np.array(self._point)
        tip = point + self.length * np.array(self._direction)
        # The handles belong to the axis at rest: during the steps it is carried away.
        at_rest = self._lesson is None or self._lesson.step == 0
        for widget, centre in zip(self._widgets, (point, tip), strict=True):
            widget.SetRadius(self._size)
            widget.SetCenter(*centre)
            widget.SetEnabled(int(self.enabled and at_rest))

    def _moved_point(self, centre: Vector) -> None:
        """U was dragged: the axis moves with it and keeps its direction."""
        point = (float(centre[0]), float(centre[1]), float(centre[2]))
        self.on_move(point, self._direction)

    def _moved_tip(self, centre: Vector) -> None:
        """The tip was dragged: the direction turns towards it, snapped with Shift."""
        u = np.array(self._point)
        difference = np.array(centre, dtype=np.float64) - u
        if not np.any(difference):
            return  # the tip on u gives no direction: keep the last one
        direction = (float(difference[0]), float(difference[1]), float(difference[2]))
        if self.shift_pressed():
            direction = snap_direction(direction)
        self.on_move(self._point, direction)
