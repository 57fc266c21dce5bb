"""A lesson's scene in Jupyter, with widgets for the axis, the angle and the step. No Qt.

``show(lesson)`` draws the same :class:`app.scene.scene.Scene` as the window,
either interactively through pyvista's trame backend (``backend="trame"``) or
as an off-screen image that is redrawn when a widget changes
(``backend="static"``). The static one needs no browser connection to the
kernel, so it is what runs where nothing can display a trame view: on a
headless server, under nbclient, in an exported HTML notebook. ``"auto"``
takes the static one unless ``FREEROT_NOTEBOOK_BACKEND=trame``: the trame
view is there for those who ask for it, since its kernel has been seen to die
where no front end connects to it.

Widgets change the lesson only through :meth:`NotebookView.set`, which checks
it as the window's state does: a bad entry is reported beside the widgets
and the lesson shown stays as it was.
"""

from __future__ import annotations

import html
import io
import os
from typing import Any

import numpy as np
import pyvista as pv

import freerot as fr
from app.core import formatting as fmt
from app.core.lesson import ANGLE_LIMIT, Lesson, check_lesson
from app.core.palette import DEFAULT, Palette
from app.core.placement import caption, model_matrix
from app.io import models
from app.scene.offscreen import OffscreenScene
from app.scene.scene import Scene

BACKENDS = ("auto", "trame", "static")
#: The scene's size in pixels, for a notebook's column.
DEFAULT_SIZE = (760, 480)


def choose_backend(backend: str = "auto") -> str:
    """The backend ``show`` uses: ``"trame"`` or ``"static"``.

    Parameters
    ----------
    backend : str
        One of :data:`BACKENDS`. ``"auto"`` reads ``FREEROT_NOTEBOOK_BACKEND``
        and otherwise takes the static image, which works in every kernel.
    """
    if backend not in BACKENDS:
        raise ValueError(f"backend: expected one of {BACKENDS}, got {backend!r}")
    if backend != "auto":
        return backend
    chosen = os.environ.get("FREEROT_NOTEBOOK_BACKEND", "").strip().lower()
    if chosen in ("trame", "static"):
        return chosen
    return "static"


class Matrices:
    """R and M of a lesson as a rich display: HTML tables, or LaTeX for nbconvert and MathJax.

    Parameters
    ----------
    lesson : Lesson
    digits : int
        Digits after the point.
    """

    def __init__(self, lesson: Lesson, digits: int = 4) -> None:
        self.lesson = lesson
        self.digits = digits
        self.rotation = fr.matrix_from_axis_angle(lesson.direction, lesson.angle, degrees=True)
        self.matrix = model_matrix(lesson)

    @property
    def _matrix_name(self) -> str:
        if self.lesson.step == 0:
            return "M"
        return "·".join(f"S{k}" for k in range(self.lesson.step, 0, -1))

    def _table(self, matrix: np.ndarray) -> str:
        rows = "".join(
            "<tr>"
            + "".join(
                f'<td style="padding:1px 8px;text-align:right">'
                f"{fmt.number(v, self.digits).replace('-', '−')}</td>"
                for v in row
            )
            + "</tr>"
            for row in matrix
        )
        style = "border-left:2px solid;border-right:2px solid;font-family:monospace"
        return f'<table style="{style}">{rows}</table>'

    def _repr_html_(self) -> str:
        heading = html.escape(caption(self.lesson))
        cell = 'style="vertical-align:middle;padding-right:6px"'
        return (
            f"<div><b>{heading}</b>"
            f"<table><tr><td {cell}>R =</td><td>{self._table(self.rotation)}</td>"
            f"<td {cell}>&nbsp; {html.escape(self._matrix_name)} =</td>"
            f"<td>{self._table(self.matrix)}</td></tr></table>"
            "<small>R from formula (3); M moves p to R(p − u) + u.</small></div>"
        )

    def _repr_latex_(self) -> str:
        name = self._matrix_name.replace("·", r" \cdot ").replace("S", "S_")
        for k in range(9, 0, -1):
            name = name.replace(f"S_{k}", f"S_{{{k}}}")
        return (
            f"$$R = {fmt.latex_matrix(self.rotation, self.digits)}, \\quad "
            f"{name} = {fmt.latex_matrix(self.matrix, self.digits)}$$"
        )


def _vector(text: str, name: str) -> tuple[float, float, float]:
    parts = [part.strip() for part in text.replace("(", "").replace(")", "").split(",")]
    try:
        values = [float(part) for part in parts]
    except ValueError:
        raise ValueError(f"{name}: expected three numbers X,Y,Z, got {text!r}") from None
    if len(values) != 3 or not all(np.isfinite(values)):
        raise ValueError(f"{name}: expected three finite numbers X,Y,Z, got {text!r}")
    return values[0], values[1], values[2]


def _shown(vector: tuple[float, float, float]) -> str:
    return ", ".join(fmt.number(v) for v in vector)


def checked_lesson(lesson: Lesson) -> Lesson:
    """``lesson`` if the widgets can show it and a file can hold it.

    Raises
    ------
    ValueError
        Naming the argument: ``angle``, ``method``, ``step``, the axis, or a
        field of the lesson file (:func:`app.core.lesson.check_lesson`).
    """
    lesson.axis  # noqa: B018 - a bad axis raises here, before anything is drawn
    if isinstance(lesson.angle, bool) or not isinstance(lesson.angle, (int, float)):
        raise ValueError(f"angle: expected a number of degrees, got {lesson.angle!r}"[:200])
    if not -ANGLE_LIMIT <= lesson.angle <= ANGLE_LIMIT:  # also refuses NaN
        raise ValueError(
            f"angle: expected {-ANGLE_LIMIT:g} to {ANGLE_LIMIT:g} degrees, got {lesson.angle:g}"
        )
    if not isinstance(lesson.method, str) or lesson.method not in fr.DECOMPOSITIONS:
        raise ValueError(
            f"method: expected one of {', '.join(fr.DECOMPOSITIONS)}, got {lesson.method!r}"[:200]
        )
    steps = fr.STEP_COUNTS[lesson.method]
    if isinstance(lesson.step, bool) or not isinstance(lesson.step, int):
        raise ValueError(f"step: expected a whole number, got {lesson.step!r}"[:200])
    if not 0 <= lesson.step <= steps:
        raise ValueError(f"step: expected 0 to {steps}, got {lesson.step}")
    return check_lesson(lesson)


class NotebookView:
    """A lesson's scene with ipywidgets for the axis, the angle and the step.

    Parameters
    ----------
    lesson : Lesson, optional
    mesh : pyvista.PolyData, optional
        The model's mesh; read from ``lesson.model`` if not given.
    backend : str
        One of :data:`BACKENDS`.
    size : (int, int)
        The scene's width and height in pixels.
    colours : Palette
        The scene's colours: :data:`app.core.palette.DEFAULT` or ``CLASSIC``.

    Attributes
    ----------
    lesson : Lesson
        The lesson shown now.
    widget : ipywidgets.VBox
        What the notebook displays.
    backend : str
        ``"trame"`` or ``"static"``.
    """

    def __init__(
        self,
        lesson: Lesson | None = None,
        *,
        mesh: pv.PolyData | None = None,
        backend: str = "auto",
        size: tuple[int, int] = DEFAULT_SIZE,
        colours: Palette = DEFAULT,
    ) -> None:
        import ipywidgets as widgets

        # Checked as set() checks a change: a widget would otherwise clamp or refuse the value.
        self.lesson = checked_lesson(lesson if lesson is not None else Lesson())
        self._mesh = mesh if mesh is not None else models.model_mesh(self.lesson.model)
        self.backend = choose_backend(backend)
        self.size = size
        self.colours = colours
        self._offscreen: OffscreenScene | None = None
        self._viewer: Any = None
        self.scene = self._build_scene()
        wide = widgets.Layout(width="420px")
        self.point = widgets.Text(
            value=_shown(self.lesson.point), description="u", continuous_update=False, layout=wide
        )
        self.direction = widgets.Text(
            value=_shown(self.lesson.direction),
            description="c",
            continuous_update=False,
            layout=wide,
        )
        live = self.backend == "trame"
        self.angle = widgets.FloatSlider(
            value=self.lesson.angle,
            min=-ANGLE_LIMIT,
            max=ANGLE_LIMIT,
            step=0.5,
            description="θ (°)",
            continuous_update=live,
            layout=wide,
        )
        self.method = widgets.Dropdown(
            options=[("the paper's 7 steps", "composite"), ("the frame method", "frame")],
            value=self.lesson.method,
            description="steps",
        )
        self.step = widgets.IntSlider(
            value=self.lesson.step,
            min=0,
            max=fr.STEP_COUNTS[self.lesson.method],
            description="step",
            continuous_update=live,
        )
        self.message = widgets.HTML()
        self.matrices = widgets.HTMLMath()
        self.point.observe(lambda change: self._on_axis_change(), names="value")
        self.direction.observe(lambda change: self._on_axis_change(), names="value")
        self.angle.observe(lambda change: self.set(angle=change["new"]), names="value")
        self.method.observe(lambda change: self._on_method_change(change["new"]), names="value")
        self.step.observe(lambda change: self.set(step=change["new"], fraction=1.0), names="value")
        controls = widgets.VBox(
            [self.point, self.direction, self.angle, widgets.HBox([self.method, self.step])]
        )
        self.widget = widgets.VBox([self._scene_widget(), controls, self.message, self.matrices])
        self._refresh()

    # Changing the lesson

    def set(self, **changes: Any) -> bool:
        """Show the lesson with ``changes``, checked first; report a bad change and keep the lesson.

        Returns
        -------
        changed : bool
        """
        try:
            lesson = checked_lesson(self.lesson.replace(**changes))
        except (ValueError, TypeError) as error:
            self.message.value = f'<span style="color:#c0392b">{html.escape(str(error))}</span>'
            return False
        self.message.value = ""
        self.lesson = lesson
        self._refresh()
        return True

    def _on_axis_change(self) -> None:
        try:
            point = _vector(self.point.value, "u")
            direction = _vector(self.direction.value, "c")
        except ValueError as error:
            self.message.value = f'<span style="color:#c0392b">{html.escape(str(error))}</span>'
            return
        self.set(point=point, direction=direction)

    def _on_method_change(self, method: str) -> None:
        self.step.max = fr.STEP_COUNTS[method]
        self.set(method=method, step=min(self.lesson.step, fr.STEP_COUNTS[method]))

    # Drawing

    def _build_scene(self) -> Scene:
        if self.backend == "static":
            self._offscreen = OffscreenScene(self.size, colours=self.colours)
            return self._offscreen.scene
        plotter = pv.Plotter(notebook=True, window_size=list(self.size))
        scene = Scene(plotter)
        scene.set_palette(self.colours, render=False)
        scene.captions = True
        scene.show(self.lesson, self._mesh, render=False)
        return scene

    def _scene_widget(self) -> Any:
        import ipywidgets as widgets

        if self.backend == "static":
            self._image = widgets.Image(format="png", width=self.size[0], height=self.size[1])
            return self._image
        self._viewer = self.scene.plotter.show(jupyter_backend="trame", return_viewer=True)
        return self._viewer

    def _refresh(self) -> None:
        if self._offscreen is not None:
            self._image.value = self.png()
        else:
            self.scene.show(self.lesson)
            updater = getattr(getattr(self._viewer, "viewer", None), "update", None)
            if callable(updater):
                updater()
        self.matrices.value = Matrices(self.lesson)._repr_latex_()

    def png(self) -> bytes:
        """The scene as it is now, as PNG bytes, drawn off-screen."""
        import imageio.v3 as iio

        if self._offscreen is not None:
            # The mesh goes to the scene once; later frames only move its actors.
            first = self._offscreen.scene.lesson is None
            image = self._offscreen.draw(self.lesson, self._mesh if first else None)
        else:
            with OffscreenScene(self.size, colours=self.colours) as offscreen:
                image = offscreen.draw(self.lesson, self._mesh)
        buffer = io.BytesIO()
        iio.imwrite(buffer, image, extension=".png")
        return buffer.getvalue()

    def snapshot(self) -> Any:
        """The scene as it is now, as an image that stays in a saved or exported notebook."""
        from IPython.display import Image

        return Image(data=self.png(), format="png")  # type: ignore[no-untyped-call]

    def close(self) -> None:
        """Free the render window."""
        if self._offscreen is not None:
            self._offscreen.close()
            self._offscreen = None
        else:
            self.scene.plotter.close()

    def _repr_mimebundle_(self, **kwargs: Any) -> Any:
        return self.widget._repr_mimebundle_(**kwargs)


def show(
    lesson: Lesson | None = None,
    *,
    mesh: pv.PolyData | None = None,
    backend: str = "auto",
    size: tuple[int, int] = DEFAULT_SIZE,
    colours: Palette = DEFAULT,
    **changes: Any,
) -> NotebookView:
    """Show a lesson's scene in a notebook, with widgets for the axis, the angle and the step.

    Parameters
    ----------
    lesson : Lesson, optional
        The default lesson if not given.
    mesh : pyvista.PolyData, optional
        The model's mesh; read from the lesson's model if not given.
    backend : str
        ``"auto"``, ``"trame"`` (interactive, needs a live Jupyter front end) or
        ``"static"`` (an off-screen image, redrawn when a widget changes).
    size : (int, int)
    colours : Palette
        The scene's colours: the colour-blind-safe default, or ``CLASSIC``.
    **changes
        Fields of the lesson to change, such as ``point=(1, 0, 0)``,
        ``direction=(0, 1, 1)``, ``angle=60`` or ``model="die"``.

    Returns
    -------
    view : NotebookView
        Displayed when it is a cell's last expression.

    Raises
    ------
    ValueError
        For a change that :meth:`NotebookView.set` would refuse, such as
        ``angle=1e308`` or ``method="bogus"``, naming it (:func:`checked_lesson`).
    """
    chosen = lesson if lesson is not None else Lesson()
    if changes:
        chosen = checked_lesson(chosen.replace(**changes))
    return NotebookView(chosen, mesh=mesh, backend=backend, size=size, colours=colours)
