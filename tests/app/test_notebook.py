"""The notebook front end: the example notebook run headless, and the view's widgets."""

import re
from pathlib import Path

import nbformat
import numpy as np
import pytest
import pyvista as pv
from nbclient import NotebookClient

import freerot as fr
from app.core.lesson import Lesson
from app.notebook import Matrices, NotebookView, choose_backend, show

EXAMPLE = Path(__file__).parents[2] / "examples" / "free_rotation.ipynb"


def test_the_example_notebook_runs_headless_without_errors(tmp_path, monkeypatch):
    # nbclient has no front end to connect a trame view to: the scene cell draws off-screen.
    monkeypatch.setenv("FREEROT_NOTEBOOK_BACKEND", "static")
    notebook = nbformat.read(EXAMPLE, as_version=4)
    NotebookClient(
        notebook,
        timeout=120,
        kernel_name="python3",
        resources={"metadata": {"path": str(tmp_path)}},
    ).execute()
    outputs = [
        output for cell in notebook.cells if cell.cell_type == "code" for output in cell.outputs
    ]
    assert not [output for output in outputs if output.output_type == "error"]
    # The Decomposition and the Matrices show themselves as tables, not as their repr.
    tables = [
        output for output in outputs if "<table" in output.get("data", {}).get("text/html", "")
    ]
    assert len(tables) >= 3
    images = [output for output in outputs if "image/png" in output.get("data", {})]
    assert images, "the snapshot cell shows the scene as a PNG"
    text = "".join(output.get("text", "") for output in outputs)
    assert "same as §5: True" in text and "printedᵀ·printed = I: False" in text
    assert (tmp_path / "free_rotation.html").stat().st_size > 100_000


@pytest.fixture
def view():
    shown = show(
        direction=(0.0, 1.0, 1.0), angle=45.0, model="letter F", backend="static", size=(320, 200)
    )
    yield shown
    shown.close()


def test_the_widgets_change_the_lesson_and_the_scene(view):
    before = view._image.value
    view.angle.value = 120.0
    assert view.lesson.angle == 120.0
    assert view._image.value != before
    view.step.value = 4
    assert (view.lesson.step, view.lesson.fraction) == (4, 1.0)
    view.method.value = "frame"
    assert view.step.max == 5 and view.lesson.method == "frame"
    assert r"S_{4} \cdot S_{3} \cdot S_{2} \cdot S_{1}" in view.matrices.value


def test_a_bad_entry_is_reported_and_the_lesson_stays(view):
    view.direction.value = "0, 0, 0"
    assert view.lesson.direction == (0.0, 1.0, 1.0)
    assert "direction: expected a nonzero vector" in view.message.value
    view.point.value = "one, two"
    assert "u: expected three numbers X,Y,Z, got &#x27;one, two&#x27;" in view.message.value
    # Both fields are read together: the direction waits for a point that parses.
    view.direction.value = "1, 0, 0"
    assert view.lesson.direction == (0.0, 1.0, 1.0)
    view.point.value = "0.5, 0, 0"
    assert view.lesson.point == (0.5, 0.0, 0.0)
    assert view.lesson.direction == (1.0, 0.0, 0.0) and view.message.value == ""


def test_the_matrices_display_is_freerots_r_and_m():
    lesson = Lesson(point=(1.0, 0.0, 0.0), direction=(1.0, 2.0, 3.0), angle=60.0)
    shown = Matrices(lesson, digits=6)
    np.testing.assert_array_equal(
        shown.rotation, fr.matrix_from_axis_angle((1, 2, 3), 60.0, degrees=True)
    )
    np.testing.assert_array_equal(
        shown.matrix, fr.transform_about_axis(lesson.axis, 60.0, degrees=True)
    )
    latex = shown._repr_latex_()
    assert latex.startswith("$$R = \\begin{pmatrix}") and f"{shown.rotation[0, 0]:.6f}" in latex
    assert (
        "<table" in shown._repr_html_()
        and "Rotation by θ = 60° about the axis" in shown._repr_html_()
    )


def test_the_backend_is_chosen_by_name_or_environment(monkeypatch):
    monkeypatch.setenv("FREEROT_NOTEBOOK_BACKEND", "static")
    assert choose_backend() == "static"
    assert choose_backend("trame") == "trame"
    with pytest.raises(ValueError, match="backend: expected one of"):
        NotebookView(Lesson(), backend="vtk.js")


def test_the_scene_can_be_drawn_in_the_classic_colours():
    from app.core.palette import CLASSIC

    shown = show(model="letter F", backend="static", size=(160, 100), colours=CLASSIC)
    try:
        actor = shown.scene.actors["world_x"]
        assert pv.Color(actor.prop.color).hex_rgb == CLASSIC.world[0]
    finally:
        shown.close()


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"angle": 1e308}, "angle: expected -360 to 360 degrees, got 1e+308"),
        ({"angle": float("nan")}, "angle: expected -360 to 360 degrees, got nan"),
        ({"method": "bogus"}, "method: expected one of composite, frame, got 'bogus'"),
        ({"step": 9}, "step: expected 0 to 7, got 9"),
        ({"direction": (2e6, 1.0, 0.0)}, "axis.direction[0]: expected a number from -1e+06"),
        ({"model": "two\nlines"}, "model: expected one line"),
    ],
)
def test_show_refuses_what_set_refuses_naming_it(changes, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        show(backend="static", **changes)
    with pytest.raises(ValueError, match=re.escape(message)):
        NotebookView(Lesson().replace(**changes), backend="static")


def test_set_refuses_a_bogus_method_with_a_message_and_keeps_the_lesson(view):
    before = view.lesson
    assert view.set(method="bogus") is False
    assert "method: expected one of composite, frame, got &#x27;bogus&#x27;" in view.message.value
    assert view.set(angle=1e308) is False and view.lesson is before
