"""A lesson as one self-contained web page: three.js, the model and the steps inlined. No Qt.

The page needs no network and no server: a student opens the file in any
browser, on a phone or a Chromebook. It inlines three.js (bundled from its
npm release, MIT licence, see ``web/vendor``), the model's triangles, and the
numbers freerot computes for the lesson's axis. What depends on the angle the
page recomputes from the same formulas as freerot: formula (3) for R, and for
each step of the derivation the same elementary matrix part-way that
:meth:`freerot.Step.at` gives, with the angles α, β and the frame A taken from
freerot. ``tests/app/io/test_web_export.py`` checks in a browser that both
agree within 1e-12.

Models above :data:`WEB_TRIANGLE_LIMIT` triangles are decimated, so that the
page stays a few megabytes and turns smoothly on a phone; the page says so.
"""

from __future__ import annotations

import base64
import html
import json
import math
import os
from dataclasses import dataclass, replace
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import pyvista as pv

import freerot as fr
from app.core import answers, backwards, formatting, mistakes, palette, practice
from app.core.atomic import resolve_target, write_atomically
from app.core.formatting import formula_3_entry
from app.core.lesson import Lesson
from app.core.placement import GUIDES, placement
from app.core.safe_read import QUOTE_LIMIT
from app.core.step_order import SwappedOrder, swapped_order
from app.io import models
from app.io.quiz import MARK_RADIUS, STEP_DECIMALS, figure_lesson
from app.scene.screw_display import screw_colours

#: An exercise of any kind the page can pose.
Question = practice.Exercise | backwards.BackwardsExercise

#: Above this many triangles the page holds a decimated copy of the model, of about this many.
WEB_TRIANGLE_LIMIT = 50_000
#: The smallest limit that still leaves a model recognisable.
MIN_TRIANGLE_LIMIT = 100

HTML_SUFFIXES = (".html", ".htm")

PAPER = (
    "Legend Chen, “A Derivation of Free-rotation in the Three-dimensional Space”, "
    "University of Shanghai for Science and Technology"
)

CONVENTIONS = (
    "Right-handed frame, column vectors, active rotation: M moves the points. A positive θ "
    "turns counter-clockwise when seen from the tip of c looking back at u (right-hand rule). "
    "Angles are in degrees. x′ = R(x − u) + u, with R from formula (3)."
)

_TEMPLATE = "page.html"
_VENDOR = ("vendor", "three.bundle.min.js")


class WebExportError(ValueError):
    """A web page that cannot be written, with the reason."""


@dataclass(frozen=True)
class WebPage:
    """What :func:`export_html` wrote.

    Attributes
    ----------
    path : Path
    size : int
        The file's size in bytes.
    triangles : int
        The triangles the page shows.
    model_triangles : int
        The model's own, before any decimation.
    """

    path: Path
    size: int
    triangles: int
    model_triangles: int

    @property
    def decimated(self) -> bool:
        """Whether the page shows fewer triangles than the model has."""
        return self.triangles < self.model_triangles


def _resource(*parts: str) -> str:
    return resources.files("app.io").joinpath("web", *parts).read_text(encoding="utf-8")


def _triangles(mesh: pv.PolyData) -> pv.PolyData:
    surface = mesh if isinstance(mesh, pv.PolyData) else mesh.extract_surface(algorithm=None)
    if not surface.is_all_triangles:
        surface = surface.triangulate()
    return surface


def _b64(array: np.ndarray) -> str:
    # Little-endian, as typed arrays are on every browser's hardware.
    little = np.ascontiguousarray(array, dtype=array.dtype.newbyteorder("<"))
    return base64.b64encode(little.tobytes()).decode("ascii")


def model_data(mesh: pv.PolyData, limit: int = WEB_TRIANGLE_LIMIT) -> dict[str, Any]:
    """The model's triangles as the page reads them, decimated above ``limit``.

    Parameters
    ----------
    mesh : pyvista.PolyData
    limit : int

    Returns
    -------
    data : dict
        ``positions`` (float32, shape (V, 3)) and ``indices`` (uint32, shape (T, 3)),
        base64; ``parts``, the number of triangles of each colour in order
        (the die's numbers are the second); and the counts.
    """
    surface = _triangles(mesh)
    original = int(surface.n_cells)
    if original == 0:
        raise WebExportError("model: expected triangles, got an empty mesh")
    shown = _triangles(models.display_copy(surface, limit))
    faces = np.asarray(shown.regular_faces, dtype=np.int64)
    parts = [len(faces)]
    if "part" in shown.cell_data:
        part = np.asarray(shown.cell_data["part"]) > 0.5
        order = np.argsort(part, kind="stable")
        faces = faces[order]
        detail = int(part.sum())
        parts = [len(faces) - detail, detail]
    return {
        "positions": _b64(np.asarray(shown.points, dtype=np.float32)),
        "indices": _b64(faces.astype(np.uint32)),
        "vertices": int(shown.n_points),
        "triangles": len(faces),
        "model_triangles": original,
        "parts": parts,
        "limit": limit,
    }


def _matrix(matrix: np.ndarray) -> list[list[float]]:
    return [[float(v) + 0.0 for v in row] for row in np.asarray(matrix)]


#: How the page runs each step part-way, as freerot's Step.at does, by method and in order.
_STEP_KINDS = {
    "composite": (
        "translate",
        "rotate_x",
        "rotate_y",
        "rotate_theta",
        "rotate_y",
        "rotate_x",
        "translate",
    ),
    "frame": ("translate", "turn", "rotate_theta", "turn", "translate"),
}


def steps_data(lesson: Lesson, method: str) -> list[dict[str, Any]]:
    """The steps of ``method`` about the lesson's axis, with what the page needs to run them.

    Each step has its ``name``, ``explanation``, ``formula``, its ``matrix`` at the
    lesson's angle, and a ``kind`` that says how it runs part-way: ``translate``
    by t·``offset``; ``rotate_x``/``rotate_y`` by t·``angle``; ``rotate_theta``,
    Rz(t·θ) at whatever θ the page's slider gives; ``turn`` by t·``angle`` about
    ``turn_axis`` (the frame method's Aᵀ and A).
    """
    decomposition = fr.decompose(lesson.axis, lesson.angle, method, degrees=True)
    frame_turn: tuple[np.ndarray, float] | None = None
    if method == "frame":
        frame = decomposition.steps[3].matrix[:3, :3]
        frame_turn = fr.axis_angle_from_matrix(frame.T)
    result = []
    for index, step in enumerate(decomposition.steps):
        kind = _STEP_KINDS[method][index]
        entry: dict[str, Any] = {
            "name": step.name,
            "explanation": step.explanation,
            "formula": step.formula,
            "degenerate": step.degenerate,
            "kind": kind,
            "matrix": _matrix(step.matrix),
            "angle": step.angle,
        }
        if kind == "translate":
            entry["offset"] = [float(v) for v in step.matrix[:3, 3]]
        elif kind == "turn":
            assert frame_turn is not None
            turn_axis, turn_angle = frame_turn
            entry["turn_axis"] = [float(v) for v in turn_axis]
            entry["turn_angle"] = float(turn_angle) if index == 1 else -float(turn_angle) + 0.0
        result.append(entry)
    return result


def mistake_data(lesson: Lesson, second: mistakes.Turn | None = None) -> dict[str, Any] | None:
    """The lesson's common mistake as the page draws it, or None for none.

    The page rebuilds the wrong matrix at whatever θ its slider gives, as
    :mod:`app.core.mistakes` does, from u, the typed c and the composite's α
    and β given here. A mistake of two turns is drawn only with its second turn.
    """
    if lesson.mistake is None or (mistakes.mistake(lesson.mistake).second_turn and not second):
        return None
    chosen = mistakes.mistake(lesson.mistake)
    angles = fr.composite_angles(lesson.axis.direction)
    return {
        "name": chosen.name,
        "title": chosen.title,
        "formula": chosen.formula,
        "explanation": chosen.explanation,
        "same_when": chosen.same_when,
        "alpha": angles.alpha,
        "beta": angles.beta,
        "tolerance": mistakes.RELATIVE_TOLERANCE,
    }


def gallery_data(lesson: Lesson, second: mistakes.Turn | None = None) -> dict[str, Any]:
    """Every common mistake the page can draw, so that it can show any of them for its axis.

    The page rebuilds each wrong matrix as :func:`mistake_data` says, from the
    composite's α and β given here; ``entries`` holds each one's words, by name,
    in the gallery's order. The mistakes of two turns are there only with ``second``.
    """
    angles = fr.composite_angles(lesson.axis.direction)
    offered = [m for m in mistakes.MISTAKES if second is not None or not m.second_turn]
    return {
        "alpha": angles.alpha,
        "beta": angles.beta,
        "tolerance": mistakes.RELATIVE_TOLERANCE,
        "names": [m.name for m in offered],
        "entries": {
            m.name: {
                "name": m.name,
                "title": m.title,
                "formula": m.formula,
                "explanation": m.explanation,
                "same_when": m.same_when,
            }
            for m in offered
        },
    }


#: The two-turns view's words where the turns commute, with the reason after the colon.
TURN_ORDER_SAME = "For these two turns this mistake gives the right matrix: "


def second_turn_data(lesson: Lesson, second: mistakes.Turn | None) -> dict[str, Any] | None:
    """The second turn M₂ as the page composes it with the lesson's M₁(θ), or None for none.

    M₂ is fixed, so it comes as its 4×4 matrix. Whether the two turns commute
    depends on the slider's θ only through M₁ being the identity (θ = 0): the
    page tells the cases of :func:`mistakes.turn_order_case` apart with
    ``same_line``, which does not depend on θ, and has each case's sentence.
    """
    if second is None:
        return None
    axis = second.axis
    # At 90° each, neither turn is the identity nor a half turn: they commute only on one line.
    quarter = (mistakes.Turn(lesson.point, lesson.direction, 90.0), replace(second, degrees=90.0))
    return {
        "point": [float(v) for v in axis.point],
        "direction": [float(v) for v in axis.direction],
        "direction_given": [float(v) for v in second.direction],
        "angle": float(second.degrees),
        "matrix": _matrix(second.matrix),
        "same_line": mistakes.turn_order_case(*quarter) == "same axis",
        "cases": dict(mistakes.TURN_ORDER_CASES),
        "same_words": TURN_ORDER_SAME,
    }


#: The Steps panel's words for two swapped steps, as ``app/qt/controls/step_swap.py`` has
#: them in English; a test holds the two to the same words.
SWAP_CASES = {
    "identity": "one of them is the identity for this axis, and commutes with any step",
    "translations": "both are translations, which commute",
    "along the axis": (
        "the translation runs along the turn's own axis (u lies on it), so the turn leaves it be"
    ),
    "same axis": "both turn about the same line through O",
    "half turns": "both are half turns about perpendicular lines through O, which commute",
}
SWAP_NOTE = (
    "Swapped steps give the same rotation only in special cases: a step that is "
    "the identity for this axis, two translations, a translation along a turn's "
    "own axis, turns about one line, or half turns about perpendicular lines."
)


def _panel_number(value: float, decimals: int = 4) -> str:
    return formatting.number(value, decimals, minus=formatting.TRUE_MINUS)


def _panel_vector(values: Any) -> str:
    return formatting.vector(values, 4, minus=formatting.TRUE_MINUS)


def swap_motion_words(swapped: SwappedOrder, theta_degrees: float) -> str:
    """What the swapped steps make instead, in the Steps panel's words."""
    reading = swapped.reading
    line = reading.screw.axis
    if swapped.fixes_axis:
        return (
            f"a turn about the axis, but by {_panel_number(math.degrees(swapped.turn), 2)}° "
            f"instead of θ = {_panel_number(theta_degrees, 2)}°"
        )
    if reading.kind == "rotation":
        return (
            f"a turn by {_panel_number(reading.angle_degrees, 2)}° about another line, through "
            f"{_panel_vector(line.point)} along {_panel_vector(line.direction)}"
        )
    if reading.kind == "screw":
        return (
            f"a screw: a turn by {_panel_number(reading.angle_degrees, 2)}° about the line "
            f"through {_panel_vector(line.point)} along {_panel_vector(line.direction)} and a "
            f"slide of {_panel_number(reading.screw.slide)}"
        )
    if reading.kind == "translation":
        return f"a translation by {_panel_vector(swapped.matrix[:3, 3])}, with no turn"
    return "no motion at all"


def swap_verdict(swapped: SwappedOrder, theta_degrees: float) -> str:
    """The Steps panel's sentence on the swapped steps, with its ``<b>`` and ``<sub>`` only."""
    first, second = swapped.first, swapped.first + 1
    if swapped.is_the_rotation:
        return (
            f"<b>Still the rotation</b> by θ about the axis: steps {first} and {second} commute "
            f"here, because {SWAP_CASES.get(swapped.case, '')}."
        )
    return (
        f"<b>Not the rotation by θ about the axis</b>: with step {second} acting before step "
        f"{first}, the steps make {swap_motion_words(swapped, theta_degrees)}. "
        f"S<sub>{first}</sub>·S<sub>{second}</sub> ≠ S<sub>{second}</sub>·S<sub>{first}</sub>: "
        "order matters."
    )


#: The whole degrees the page has the swapped steps' sentence for, as its slider runs.
SWAP_DEGREES = range(-360, 361)


def swap_data(lesson: Lesson) -> dict[str, Any] | None:
    """The lesson's two swapped steps as the page shows them, or None for the paper's order.

    The page multiplies the steps in the swapped order itself, at whatever θ
    its slider gives; the sentence on what that product is comes from here,
    for each whole degree, and the page shows the nearest one's.
    """
    if not lesson.swapped:
        return None
    sentences: list[str] = []
    by_degree = []
    for degrees in SWAP_DEGREES:
        decomposition = fr.decompose(lesson.axis, float(degrees), lesson.method, degrees=True)
        sentence = swap_verdict(swapped_order(decomposition, lesson.swapped), float(degrees))
        if sentence not in sentences:
            sentences.append(sentence)
        by_degree.append(sentences.index(sentence))
    order = fr.decompose(lesson.axis, lesson.angle, lesson.method, degrees=True)
    swapped = swapped_order(order, lesson.swapped)
    return {
        "first": lesson.swapped,
        "method": lesson.method,
        "order": list(swapped.order),
        "note": SWAP_NOTE,
        "sentences": sentences,
        "first_degree": SWAP_DEGREES.start,
        "by_degree": by_degree,
    }


def page_data(
    lesson: Lesson,
    mesh: pv.PolyData,
    limit: int = WEB_TRIANGLE_LIMIT,
    colours: palette.Palette = palette.DEFAULT,
    second_turn: mistakes.Turn | None = None,
) -> dict[str, Any]:
    """Everything the page shows, as JSON-ready data.

    Parameters
    ----------
    lesson : Lesson
    mesh : pyvista.PolyData
        The model's mesh.
    limit : int
        The page's triangle limit.
    colours : Palette
        The scene's colours.
    """
    surface = _triangles(mesh)
    return {
        "title": lesson.title,
        "paper": PAPER,
        "conventions": CONVENTIONS,
        "freerot_version": fr.__version__,
        **axis_data(lesson, surface, second_turn),
        "model_name": Path(lesson.model).name if Path(lesson.model).suffix else lesson.model,
        "model": model_data(surface, limit),
        "guides": {
            method: {str(k): list(v) for k, v in guides.items()}
            for method, guides in GUIDES.items()
        },
        "formula": [
            [_short(formula_3_entry(row, column)) for column in range(3)] for row in range(3)
        ],
        "parsing": parsing_data(),
        "palette": {
            "model": colours.model,
            "detail": colours.model_detail,
            "ghost": colours.ghost,
            "mistake": colours.wrong_ghost,
            "axis": colours.axis,
            "point": colours.point,
            "orbit": colours.orbit,
            "frame": list(colours.frame),
            "world": list(colours.world),
            "guide": colours.guide,
            "mark": colours.mark,
            # The two-turns view's: M's pose after both turns, and M₂'s axis.
            "product": screw_colours("#ffffff"),
            "dark_product": screw_colours(palette.DARK_BACKGROUND),
            "background": "#ffffff",
            "dark_background": palette.DARK_BACKGROUND,
            # The labels' colours on the dark scene, lifted as the app lifts them.
            "dark_labels": {
                colour: palette.readable(colour, palette.DARK_BACKGROUND)
                for colour in (
                    colours.point,
                    colours.guide,
                    colours.mark,
                    *colours.frame,
                    *colours.world,
                )
            },
        },
        "three_version": _resource("vendor", "VERSION").strip(),
    }


def axis_data(
    lesson: Lesson, surface: pv.PolyData, second: mistakes.Turn | None = None
) -> dict[str, Any]:
    """What the page shows that depends on the lesson's axis and angle: one exercise's worth.

    Parameters
    ----------
    lesson : Lesson
    surface : pyvista.PolyData
        The model's triangles, as :func:`model_data` reads them.
    second : Turn, optional
        The two-turns view's M₂, after the lesson's turn.
    """
    axis = lesson.axis
    place = placement(np.asarray(surface.points, dtype=np.float64), lesson)
    return {
        "point": [float(v) for v in axis.point],
        "direction": [float(v) for v in axis.direction],
        "direction_given": [float(v) for v in lesson.direction],
        "angle": lesson.angle,
        "method": lesson.method,
        "step": lesson.step,
        "fraction": lesson.fraction,
        "view": {
            "ghost": lesson.view.ghost,
            "orbit": lesson.view.orbit,
            "frame": lesson.view.frame,
            "world_axes": lesson.view.world_axes,
        },
        "camera": None if lesson.camera is None else [list(v) for v in lesson.camera],
        "placement": {
            "centre": [float(v) for v in place.centre],
            "radius": place.radius,
            "arrow_start": [float(v) for v in place.arrow_start],
            "arrow_end": [float(v) for v in place.arrow_end],
            "orbit_point": [float(v) for v in place.orbit_point],
            "orbit_foot": [float(v) for v in place.orbit_foot],
            "orbit_radius": place.orbit_radius,
            "frame": _matrix(place.frame),
        },
        "methods": {method: steps_data(lesson, method) for method in fr.DECOMPOSITIONS},
        "mistake": mistake_data(lesson, second),
        "gallery": gallery_data(lesson, second),
        "swap": swap_data(lesson),
        "second": second_turn_data(lesson, second),
    }


def parsing_data() -> dict[str, Any]:
    """The tables :func:`app.core.answers.normalised` reads answers with, for the page's port.

    Taken from the app itself, so that the page cannot read a symbol, a power or
    a vulgar fraction otherwise than the app does.
    """
    return {
        **answers.reading_tables(),
        "answer_limit": answers.ANSWER_LIMIT,
        "quote_limit": QUOTE_LIMIT,
    }


#: How each kind's typed answers are read and judged, as ``check_matrix`` and ``check_angles``
#: read and judge them: the examples a message gives, whether a final ° is the unit, whether
#: two answers a whole turn apart are the same, and whether ``cos(30)`` gets "did you mean 30°?".
CHECKS: dict[str, dict[str, Any]] = {
    "matrix": {
        "examples": "0.5, 1/2 or sqrt(3)/2",
        "degrees": False,
        "modulo": None,
        "degrees_hint": True,
    },
    "angles": {
        "examples": "45, −30 or 35.26 (degrees)",
        "degrees": True,
        "modulo": 360.0,
        "degrees_hint": False,
    },
    # The paper run backwards: one judgement for the whole answer, as check_landing and
    # check_step give it, not one per blank.
    "land": {
        "examples": backwards.LAND_EXAMPLES,
        "degrees": False,
        "modulo": None,
        "degrees_hint": False,
        "judge": "land",
    },
    "step": {
        "examples": "",
        "degrees": False,
        "modulo": None,
        "degrees_hint": False,
        "judge": "step",
    },
}

#: What the page says under a step exercise's field, in place of the help on formulas.
STEP_HELP = f"Type the step's number, 1 to {backwards.STEP_COUNT}, or press a step's name below."


def blank_data(blank: answers.Blank) -> dict[str, Any]:
    """One blank of an exercise as the page checks it: its value, tolerance, source and slips."""
    return {
        "name": blank.name,
        "value": blank.value,
        "tolerance": blank.tolerance,
        "decimals": blank.decimals,
        "unit": blank.unit,
        "source": blank.source,
        "slips": [[float(value), words] for value, words in blank.slips],
    }


def exercise_data(exercise: Question, surface: pv.PolyData) -> dict[str, Any]:
    """One exercise of a practice page: its words, its blanks, and the axis its scene shows."""
    lesson = figure_lesson(exercise)
    axis = axis_data(lesson, surface)
    # Where the turn takes the model's centre: the view holds it, so that the turned model
    # (and p, once it lands) stays in sight, where a lesson's view holds the orbit instead.
    turn = fr.transform_about_axis(lesson.axis, exercise.angle, degrees=True)
    centre = np.append(np.asarray(axis["placement"]["centre"], dtype=np.float64), 1.0)
    axis["turned_centre"] = [float(v) for v in (turn @ centre)[:3]]
    land = step = None
    if isinstance(exercise, backwards.BackwardsExercise) and exercise.kind == "land":
        land = landing_data(exercise)
        axis["marked"] = land["marked"]
    elif isinstance(exercise, backwards.BackwardsExercise):
        step = step_data(exercise)
    return {
        "statement": exercise.statement(),
        "kind": exercise.kind,
        "direction": list(exercise.direction),
        "angle": exercise.angle,
        "check": CHECKS[exercise.kind],
        "help": STEP_HELP if step else practice.INPUT_HELP,
        "blanks": [[blank_data(blank) for blank in row] for row in exercise.blanks()],
        "axis": {"marked": None, **axis},
        "land": land,
        "step": step,
    }


def landing_data(exercise: backwards.BackwardsExercise) -> dict[str, Any]:
    """What the page judges a landing by, as :func:`backwards.check_landing_point` does.

    M·p, the tolerance, and each gallery mistake's landing with its name and its
    sentence, from :func:`backwards.mistake_landings` and :func:`backwards.landing_slips`.
    """
    named = backwards.mistake_landings(exercise)
    slips = backwards.landing_slips(exercise)
    return {
        "marked": [float(v) for v in exercise.marked],
        "landing": [float(v) for v in exercise.landing()],
        "tolerance": backwards.LAND_TOLERANCE,
        "tolerance_text": f"{backwards.LAND_TOLERANCE:g}",
        "mistakes": [
            {"name": name, "where": [float(v) for v in where], "words": words}
            for (name, where), (_, words) in zip(named, slips, strict=True)
        ],
    }


def step_data(exercise: backwards.BackwardsExercise) -> dict[str, Any]:
    """The seven step matrices as the sheet prints them, and what the app says of each answer.

    ``verdicts[k - 1]`` is :func:`backwards.check_step`'s message for step k
    (empty for the changed one), so that the page names a step as the app does.
    """
    entries = [
        [
            [formatting.number(v, STEP_DECIMALS, minus=formatting.TRUE_MINUS) for v in row]
            for row in matrix
        ]
        for matrix in exercise.factors()
    ]
    return {
        "names": list(backwards.STEP_NAMES),
        "matrices": entries,
        "verdicts": [
            backwards.check_step(exercise, number).message
            for number in range(1, backwards.STEP_COUNT + 1)
        ],
    }


def practice_page_data(
    exercises: tuple[Question, ...], seed: int, mesh: pv.PolyData
) -> dict[str, Any]:
    """The page in its practice state: the first exercise's view, and every exercise's data."""
    surface = _triangles(mesh)
    first = figure_lesson(exercises[0]).replace(
        title=f"Rotation about an axis: exercises (set {seed})"
    )
    data = page_data(first, surface)
    data["practice"] = {
        "seed": seed,
        # The marked point's ball, as large as the printed figure's.
        "mark_radius": MARK_RADIUS * float(surface.length) / 2,
        "help": practice.INPUT_HELP,
        "exercises": [exercise_data(exercise, surface) for exercise in exercises],
    }
    return data


def _short(entry: str) -> str:
    """A formula (3) entry in C = cos θ and S = sin θ, narrow enough for a phone."""
    return entry.replace("cos θ", "C").replace("sin θ", "S").replace("·", "")


def _script_json(data: dict[str, Any]) -> str:
    # Inside <script>, "</script" would end the element: JSON may write "<" as \u003c.
    text = json.dumps(data, ensure_ascii=False, allow_nan=False, separators=(",", ":"))
    return text.replace("<", "\\u003c").replace("\u2028", "\\u2028").replace("\u2029", "\\u2029")


def build_page(
    lesson: Lesson,
    mesh: pv.PolyData | None = None,
    limit: int = WEB_TRIANGLE_LIMIT,
    colours: palette.Palette = palette.DEFAULT,
    second_turn: mistakes.Turn | None = None,
) -> str:
    """The lesson's web page as HTML text.

    Parameters
    ----------
    lesson : Lesson
    mesh : pyvista.PolyData, optional
        The model's mesh, as the window holds it; read from ``lesson.model`` if not given.
    limit : int
        The page's triangle limit, :data:`WEB_TRIANGLE_LIMIT` unless given.
    colours : Palette
        The scene's colours, as the window shows them.
    second_turn : Turn, optional
        A second turn M₂ after the lesson's, as the window's Two turns panel has it.
    """
    return _render(_data(lesson, mesh, limit, colours, second_turn))


def _data(
    lesson: Lesson,
    mesh: pv.PolyData | None,
    limit: int,
    colours: palette.Palette = palette.DEFAULT,
    second_turn: mistakes.Turn | None = None,
) -> dict[str, Any]:
    if isinstance(limit, bool) or not isinstance(limit, int) or limit < MIN_TRIANGLE_LIMIT:
        raise WebExportError(
            f"limit: expected a whole number of at least {MIN_TRIANGLE_LIMIT}, got {limit!r}"
        )
    if mesh is None:
        mesh = models.model_mesh(lesson.model)
    return page_data(lesson, mesh, limit, colours, second_turn)


def _render(data: dict[str, Any]) -> str:
    three = _resource(*_VENDOR)
    if "</script" in three.lower():
        raise WebExportError("three.js: expected a bundle that can be inlined, got '</script'")
    template = _resource(_TEMPLATE)
    parts = {
        "@@TITLE@@": html.escape(data["title"]),
        "@@THREE_VERSION@@": _resource("vendor", "VERSION").strip(),
        "@@THREE@@": three,
        "@@DATA@@": _script_json(data),
    }
    page = template
    for marker, text in parts.items():
        # One pass per marker, each at its one place, so that no inserted text is scanned again.
        before, found, after = page.partition(marker)
        if not found:
            raise WebExportError(f"template: expected the marker {marker}, got none")
        page = before + text + after
    return page


def _write_bytes(path: Path, data: bytes) -> None:
    path.write_bytes(data)


def export_html(
    lesson: Lesson,
    path: str | os.PathLike[str],
    *,
    mesh: pv.PolyData | None = None,
    limit: int = WEB_TRIANGLE_LIMIT,
    colours: palette.Palette = palette.DEFAULT,
    second_turn: mistakes.Turn | None = None,
) -> WebPage:
    """Write the lesson as one self-contained web page, atomically.

    Parameters
    ----------
    lesson : Lesson
    path : path-like
        An ``.html`` file; the old file, if any, stays whole until the new one is complete.
    mesh : pyvista.PolyData, optional
        The model's mesh; read from ``lesson.model`` if not given.
    limit : int
        Above this many triangles the page holds a decimated copy.
    colours : Palette
        The scene's colours, as the window shows them.
    second_turn : Turn, optional
        A second turn M₂ after the lesson's: the page draws M₂·M₁(θ)'s pose, and
        offers the turn-order mistake, M₁(θ)·M₂.

    Returns
    -------
    page : WebPage

    Raises
    ------
    WebExportError
        For a target that is not ``.html`` or cannot be written.
    """
    target = _checked_target(path)
    data = _data(lesson, mesh, limit, colours, second_turn)
    encoded = _write_page(target, data)
    return WebPage(
        path=target,
        size=len(encoded),
        triangles=data["model"]["triangles"],
        model_triangles=data["model"]["model_triangles"],
    )


def _checked_target(path: str | os.PathLike[str]) -> Path:
    """``path`` if a page can be written there; a FIFO or a device is refused before any work."""
    target = Path(path)
    if target.suffix.lower() not in HTML_SUFFIXES:
        raise WebExportError(f"{target.name}: expected a .html file, got {target.suffix or 'none'}")
    if target.is_dir():
        raise WebExportError(f"{target.name}: expected a file, got a folder")
    if not target.parent.is_dir():
        raise WebExportError(f"{target.name}: the folder {target.parent} does not exist")
    try:
        resolve_target(target)
    except OSError as error:
        raise WebExportError(f"{target.name}: cannot be written ({error.strerror})") from None
    return target


def _write_page(target: Path, data: dict[str, Any]) -> bytes:
    encoded = _render(data).encode("utf-8")
    try:
        write_atomically(target, lambda temporary: _write_bytes(temporary, encoded))
    except OSError as error:
        raise WebExportError(f"{target.name}: cannot be written ({error.strerror})") from None
    return encoded


def export_practice(
    kind: str,
    count: int,
    seed: int,
    path: str | os.PathLike[str],
    *,
    mesh: pv.PolyData | None = None,
) -> WebPage:
    """Write ``count`` exercises of ``kind`` from ``seed`` as one page that checks the answers.

    The page is the lesson's page in its practice state: one exercise at a time,
    with Previous and Next, each answer read and judged in the browser as
    :mod:`app.core.practice` reads and judges it, from the blanks written into
    the page (values, tolerances, slips and their words); a landing and a step
    as :mod:`app.core.backwards` judges them, from its landings and its words.
    The same seed gives the same bytes.

    Parameters
    ----------
    kind : str
        One of :data:`CHECKS`: matrix, angles, land or step.
    count : int
    seed : int
    path : path-like
        An ``.html`` file, written atomically.
    mesh : pyvista.PolyData, optional
        The model's mesh; the built-in model's if not given.

    Raises
    ------
    WebExportError
        For a bad kind, count or seed, or a target that cannot be written.
    """
    if kind not in CHECKS:
        raise WebExportError(
            f"kind: expected one the page checks ({', '.join(CHECKS)}), got {kind!r}"
        )
    target = _checked_target(path)
    try:
        drawn = practice.exercise_set(kind, count, seed)
    except ValueError as error:
        raise WebExportError(str(error)) from None
    exercises = tuple(drawn)
    if mesh is None:
        mesh = models.model_mesh(figure_lesson(exercises[0]).model)
    data = practice_page_data(exercises, seed, mesh)
    encoded = _write_page(target, data)
    return WebPage(
        path=target,
        size=len(encoded),
        triangles=data["model"]["triangles"],
        model_triangles=data["model"]["model_triangles"],
    )
