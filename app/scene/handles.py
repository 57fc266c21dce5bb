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
        self.point_widget = self._handle(self._moved_point)
        self.tip_widget = self._handle(self._moved_tip)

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
    def widgets(self) -> tuple[object, object]:
        """The VTK sphere widgets at u and at the tip."""
        return self.point_widget, self.tip_widget

    def footprint(self) -> list[tuple[np.ndarray, float]]:
        """The shown handles as spheres, (centre in the world, shape (3,), radius) each.

        Labels keep off them: a label over a handle hides what the user would grab.
        """
        return [
            (np.array(widget.GetCenter(), dtype=np.float64), float(widget.GetRadius()))
            for widget in (self.point_widget, self.tip_widget)
            if widget.GetEnabled()
        ]

    def show(self, lesson: Lesson, place: Placement | None) -> None:
        """Put the handles on the lesson's axis; hide them while a step is shown."""
        key = (lesson.point, lesson.direction, lesson.step, self.enabled, place and place.radius)
        if key == self._shown:
            return  # an angle change moves nothing here
        self._shown = key
        axis = lesson.axis
        self._point = (float(axis.point[0]), float(axis.point[1]), float(axis.point[2]))
        c = axis.direction
        self._direction = (float(c[0]), float(c[1]), float(c[2]))
        if place is not None:
            self.length = 0.9 * place.radius
        size = 0.07 * (place.radius if place is not None else 1.0)
        tip = axis.point + self.length * c
        for widget, centre in ((self.point_widget, axis.point), (self.tip_widget, tip)):
            widget.SetRadius(size)
            widget.SetCenter(*centre)
            # The handles belong to the axis at rest: during the steps it is carried away.
            widget.SetEnabled(int(self.enabled and lesson.step == 0))

    def set_enabled(self, enabled: bool, lesson: Lesson) -> None:
        """Show or hide the handles."""
        self.enabled = enabled
        self._shown = ()
        for widget in self.widgets:
            widget.SetEnabled(int(enabled and lesson.step == 0))  # type: ignore[attr-defined]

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
