"""Exercise sets a teacher hands out: Moodle XML, or a printable sheet and its answer key. No Qt.

The exercises come from :func:`app.core.practice.exercise_set`, so a seed
gives the same questions on every machine; each one's figure is drawn
off-screen by the window's own scene, as ``freerot render`` draws. The
writers ask an exercise only for its statement and its blanks
(:meth:`~app.core.practice.Exercise.blanks`), so a new kind of exercise needs
no new writer. Of the paper run backwards (:mod:`app.core.backwards`) the
sheet takes "where does it land" (the figure marks p) and "which step is
wrong" (the question prints the seven step matrices); "find the turn" is
answered with the window's own controls and is not written.

Moodle XML follows Moodle's documented import format: a ``category``
question before each exercise's questions, then one ``numerical`` question
per blank, with the figure in the question text as a base64 ``<file>`` that
``@@PLUGINFILE@@`` names.
"""

from __future__ import annotations

import base64
import html
import io
import os
import xml.etree.ElementTree as ET
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from app.core import formatting
from app.core.answers import Blank
from app.core.atomic import check_writable, write_atomically
from app.core.backwards import STEP_NAMES, TYPED_KINDS, BackwardsExercise, step_changes
from app.core.lesson import Lesson, ViewOptions
from app.core.practice import FORWARDS_KINDS, Exercise, exercise_set
from app.core.safe_read import printable

if TYPE_CHECKING:
    import pyvista as pv

    from app.scene.offscreen import OffscreenScene

#: An exercise of any kind the writers take.
Question = Exercise | BackwardsExercise

#: The formats ``freerot quiz`` writes, and the suffix each file must end in.
FORMAT_SUFFIXES = {"moodle": (".xml",), "html": (".html", ".htm")}
FORMATS = tuple(FORMAT_SUFFIXES)
#: A figure's size in pixels: small enough that nine copies per exercise stay a light import.
FIGURE_SIZE = (480, 360)
#: The colours a figure keeps: a palette PNG is a quarter of a full-colour one.
FIGURE_COLOURS = 64
#: What comes between a sheet's name and its suffix in the answer key's.
KEY_MARK = "-answers"
#: The kinds a set can be written of: those whose answers are typed.
KINDS = (*FORWARDS_KINDS, *TYPED_KINDS)
#: The marked point's ball, as a fraction of the model's bounding radius.
MARK_RADIUS = 0.07
#: The decimals a step's matrix entries are printed to: enough to tell the changed one.
STEP_DECIMALS = 3

#: Called before each figure and after the last with (figures done, figures in all);
#: return False to cancel.
Progress = Callable[[int, int], bool]


class QuizError(ValueError):
    """An exercise set that cannot be written, with the reason."""


class QuizCancelled(Exception):
    """The figures were cancelled; no file was written."""


@dataclass(frozen=True)
class QuizFiles:
    """What :func:`write_quiz` wrote.

    Attributes
    ----------
    paths : tuple of Path
        The Moodle file, or the sheet and then its answer key.
    exercises : int
    questions : int
        The blanks in all, one Moodle question each.
    size : int
        Bytes written in all.
    """

    paths: tuple[Path, ...]
    exercises: int
    questions: int
    size: int


def key_path(path: str | os.PathLike[str]) -> Path:
    """The answer key beside a sheet: ``sheet.html`` has ``sheet-answers.html``."""
    sheet = Path(path)
    return sheet.with_name(f"{sheet.stem}{KEY_MARK}{sheet.suffix}")


def output_paths(format_name: str, path: str | os.PathLike[str]) -> tuple[Path, ...]:
    """The files a set in ``format_name`` writes to ``path``, each checked to be writable.

    Raises
    ------
    QuizError
        For an unknown format, a suffix that is not the format's, a folder
        that does not exist or takes no file, or a target that is a folder, a
        FIFO, a device or a read-only file.
    """
    if format_name not in FORMAT_SUFFIXES:
        raise QuizError(f"format: expected one of {', '.join(FORMATS)}, got {format_name!r}")
    target = Path(path)
    suffixes = FORMAT_SUFFIXES[format_name]
    if target.suffix.lower() not in suffixes:
        raise QuizError(
            f"{target.name}: expected a file ending in {' or '.join(suffixes)} for "
            f"{format_name}, got {target.suffix or 'no suffix'}"
        )
    paths = (target,) if format_name == "moodle" else (target, key_path(target))
    for each in paths:
        if not each.parent.is_dir():
            raise QuizError(f"{each.name}: the folder {each.parent} does not exist")
        try:
            check_writable(each)
        except OSError as error:
            raise QuizError(f"{each.name}: cannot be written ({error.strerror})") from None
    return paths


def check_kind(kind: str) -> str:
    """``kind`` if a set can be written of it.

    Raises
    ------
    QuizError
        For "find the turn", whose answer is set with the window's controls, or an unknown kind.
    """
    if kind not in KINDS:
        why = ": a turn is found with the window's own axis and angle controls"
        raise QuizError(
            f"kind: expected one that can be typed ({', '.join(KINDS)}), got "
            f"{printable(repr(kind))}{why if kind == 'turn' else ''}"
        )
    return kind


def figure_lesson(exercise: Question) -> Lesson:
    """The lesson an exercise's figure shows: the axis and the turn.

    The angles do not depend on θ, so their figure shows the model unturned;
    nor does "where does it land", whose figure would otherwise show the answer.
    """
    x, y, z = (float(v) for v in exercise.direction)
    point = (0.0, 0.0, 0.0)
    if isinstance(exercise, BackwardsExercise):
        point = (float(exercise.point[0]), float(exercise.point[1]), float(exercise.point[2]))
    angle = 0.0 if exercise.kind in ("angles", "land") else exercise.angle
    return Lesson(
        point=point,
        direction=(x, y, z),
        angle=angle,
        view=ViewOptions(orbit=False, frame=False, ghost=angle != 0.0),
    )


def png_bytes(image: NDArray[np.uint8]) -> bytes:
    """A figure as a small PNG: a palette of :data:`FIGURE_COLOURS`, no dithering, no date."""
    from PIL import Image as PILImage

    picture = PILImage.fromarray(np.ascontiguousarray(image[..., :3]), "RGB")
    indexed = picture.quantize(
        colors=FIGURE_COLOURS, method=PILImage.Quantize.FASTOCTREE, dither=PILImage.Dither.NONE
    )
    buffer = io.BytesIO()
    indexed.save(buffer, format="PNG", optimize=True)
    return buffer.getvalue()


def _mark_point(offscreen: OffscreenScene, mesh: pv.PolyData, point: Sequence[float]) -> None:
    """Mark p: a ball on the model with its name beside it, in the scene's colour for a mark."""
    import pyvista as pv

    centre = np.asarray(point, dtype=np.float64)
    radius = MARK_RADIUS * float(mesh.length) / 2
    colour = offscreen.scene.colours.mark
    offscreen.plotter.add_mesh(
        pv.Sphere(radius=radius, center=centre),
        color=colour,
        name="marked-point",
        reset_camera=False,
    )
    # The label's priority is the highest, so that it stays nearest the ball.
    offscreen.scene.labels.set("marked_p", centre, "p", offscreen.scene.text_colour, priority=0)


def draw_figures(
    exercises: Sequence[Question],
    size: tuple[int, int] = FIGURE_SIZE,
    progress: Progress | None = None,
) -> tuple[bytes, ...]:
    """Each exercise's figure as PNG bytes, drawn on one off-screen scene.

    Raises
    ------
    QuizCancelled
        When ``progress`` returned False.
    """
    from app.io import models
    from app.scene.offscreen import OffscreenScene

    figures = []
    with OffscreenScene(size) as offscreen:
        # The statement beside the figure says what a caption would, and the model is larger.
        offscreen.scene.captions = False
        mesh = None
        # Reported once before the first figure too: making the scene and its first drawing
        # are the two longest waits, and the window answers between them.
        for index, exercise in enumerate(exercises):
            if progress is not None and progress(index, len(exercises)) is False:
                raise QuizCancelled(f"cancelled after {index} of {len(exercises)} figures")
            lesson = figure_lesson(exercise)
            if mesh is None:
                mesh = models.model_mesh(lesson.model)
            if isinstance(exercise, BackwardsExercise) and exercise.kind == "land":
                _mark_point(offscreen, mesh, exercise.marked)
            figures.append(png_bytes(offscreen.draw(lesson, mesh, alone=True)))
    if progress is not None and progress(len(exercises), len(exercises)) is False:
        raise QuizCancelled(f"cancelled after {len(exercises)} of {len(exercises)} figures")
    return tuple(figures)


def _figure_name(index: int) -> str:
    return f"exercise-{index:03d}.png"


def _answer_text(value: float) -> str:
    # Six decimals: far inside every tolerance, and the same digits on every machine.
    return formatting.number(value, 6)


def _text_element(parent: ET.Element, tag: str, text: str, **attributes: str) -> ET.Element:
    element = ET.SubElement(parent, tag, attributes)
    ET.SubElement(element, "text").text = text
    return element


def _category(quiz: ET.Element, seed: int, index: int, exercise: Question) -> None:
    question = ET.SubElement(quiz, "question", {"type": "category"})
    _text_element(question, "category", f"$course$/top/freerot seed {seed}/Exercise {index:03d}")
    _text_element(question, "info", html.escape(exercise.statement()), format="html")


#: Inline styles, not a style sheet: a learning system keeps the attributes of a question's
#: text but not a <style> of its own.
_STEP_STYLE = "display: inline-block; vertical-align: top; margin: 0 1.2em 0.8em 0"
_MATRIX_STYLE = (
    "border-collapse: collapse; border-left: 2px solid #000; border-right: 2px solid #000; "
    "font-variant-numeric: tabular-nums"
)
_ENTRY_STYLE = "text-align: right; padding: 0.1em 0.4em"


def _matrix_html(matrix: NDArray[np.float64]) -> str:
    rows = "".join(
        "<tr>"
        + "".join(
            f'<td style="{_ENTRY_STYLE}">'
            f"{formatting.number(v, STEP_DECIMALS, minus=formatting.TRUE_MINUS)}</td>"
            for v in row
        )
        + "</tr>"
        for row in matrix
    )
    return f'<table class="matrix" style="{_MATRIX_STYLE}">{rows}</table>'


def steps_html(exercise: Question) -> str:
    """For "which step is wrong": the seven step matrices as shown, one changed; else empty."""
    if not isinstance(exercise, BackwardsExercise) or exercise.kind != "step":
        return ""
    blocks = "".join(
        f'<div class="step" style="{_STEP_STYLE}"><p><b>Step {number}: {html.escape(name)}'
        f"</b></p>{_matrix_html(matrix)}</div>"
        for number, (name, matrix) in enumerate(
            zip(STEP_NAMES, exercise.factors(), strict=True), start=1
        )
    )
    return f'<div class="steps">{blocks}</div>'


def _asked(blank: Blank) -> str:
    if blank.tolerance == 0:
        return f"Type {blank.name} as a whole number."
    unit = " in degrees" if blank.unit == "°" else ""
    return f"Type {blank.name}{unit} as a decimal number: it is right within ±{blank.tolerance:g}."


def _question_html(index: int, exercise: Question, blank: Blank) -> str:
    return (
        f"<p><b>Exercise {index}</b></p><p>{html.escape(exercise.statement())}</p>"
        f'<p><img src="@@PLUGINFILE@@/{_figure_name(index)}" alt="The axis and the model of '
        f'exercise {index}" width="{FIGURE_SIZE[0]}" height="{FIGURE_SIZE[1]}"></p>'
        f"{steps_html(exercise)}<p>{_asked(blank)}</p>"
    )


def wrong_answers(blank: Blank) -> list[tuple[float, str]]:
    """The blank's common slips that a learning system can tell from the answer, and each other.

    Moodle takes the first answer an entry is within the tolerance of, so a
    slip nearer than twice the tolerance to the answer, or to a slip before it,
    is left out: it would take answers that are right, or say the wrong slip.
    """
    kept: list[tuple[float, str]] = []
    for value, words in blank.slips:
        taken = [blank.value, *(other for other, _ in kept)]
        if all(abs(value - other) > 2 * blank.tolerance for other in taken):
            kept.append((value, words))
    return kept


def _answer(question: ET.Element, value: float, tolerance: float, grade: int, words: str) -> None:
    answer = _text_element(
        question, "answer", _answer_text(value), fraction=str(grade), format="moodle_auto_format"
    )
    _text_element(
        answer, "feedback", f"<p>{html.escape(words)}</p>" if words else "", format="html"
    )
    ET.SubElement(answer, "tolerance").text = f"{tolerance:g}"


def _numerical(
    quiz: ET.Element, index: int, exercise: Question, blank: Blank, figure: bytes
) -> None:
    question = ET.SubElement(quiz, "question", {"type": "numerical"})
    _text_element(question, "name", f"Exercise {index:03d}: {blank.name}")
    text = _text_element(
        question, "questiontext", _question_html(index, exercise, blank), format="html"
    )
    file = ET.SubElement(
        text, "file", {"name": _figure_name(index), "path": "/", "encoding": "base64"}
    )
    file.text = base64.b64encode(figure).decode("ascii")
    source = f"<p>{html.escape(blank.name)} comes from {html.escape(blank.source)}.</p>"
    _text_element(question, "generalfeedback", source if blank.source else "", format="html")
    ET.SubElement(question, "defaultgrade").text = "1"
    ET.SubElement(question, "penalty").text = "0.3333333"
    ET.SubElement(question, "hidden").text = "0"
    _answer(question, blank.value, blank.tolerance, 100, "")
    for value, words in wrong_answers(blank):
        _answer(question, value, blank.tolerance, 0, words)
    ET.SubElement(question, "unitgradingtype").text = "0"
    ET.SubElement(question, "unitpenalty").text = "0.1000000"
    ET.SubElement(question, "showunits").text = "3"
    ET.SubElement(question, "unitsleft").text = "0"


def moodle_xml(exercises: Sequence[Question], figures: Sequence[bytes], seed: int) -> bytes:
    """The set as Moodle XML: per exercise a category, then a numerical question per blank.

    Parameters
    ----------
    exercises : sequence of Exercise
    figures : sequence of bytes
        One PNG per exercise.
    seed : int
        Named in the categories, so that two sets import side by side.
    """
    quiz = ET.Element("quiz")
    for index, (exercise, figure) in enumerate(zip(exercises, figures, strict=True), start=1):
        _category(quiz, seed, index, exercise)
        for row in exercise.blanks():
            for blank in row:
                _numerical(quiz, index, exercise, blank, figure)
    ET.indent(quiz)
    # The declaration written out, not ElementTree's, whose quotes differ between versions.
    body = ET.tostring(quiz, encoding="unicode")
    return f'<?xml version="1.0" encoding="UTF-8"?>\n{body}\n'.encode()


_PAGE_STYLE = """
body { font-family: "Helvetica Neue", Arial, sans-serif; color: #000; background: #fff;
       max-width: 52em; margin: 1.5em auto; padding: 0 1em; line-height: 1.4; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; }
.name { margin: 0.5em 0 1.5em; }
.exercise { border-top: 1px solid #777; padding-top: 0.5em; margin-top: 1em; }
.exercise img { display: block; max-width: 100%; height: auto; border: 1px solid #ccc; }
table.blanks { border-collapse: collapse; margin-top: 0.8em; }
table.blanks th { font-weight: normal; text-align: right; padding: 0 0.4em 0 1em; }
table.blanks td { border: 1px solid #000; min-width: 7em; height: 2.4em; padding: 0 0.4em;
                  font-variant-numeric: tabular-nums; }
@media print {
  body { max-width: none; margin: 0; font-size: 12pt; }
  .exercise { border-top: none; break-inside: avoid; page-break-inside: avoid; }
  .exercise + .exercise { break-before: page; page-break-before: always; }
  /* A key is read beside the sheets: its short blocks follow one another. */
  .key .exercise + .exercise { break-before: auto; page-break-before: auto; }
}
"""


def _page(title: str, body: str, kind: str) -> bytes:
    return (
        '<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n'
        f"<title>{html.escape(title)}</title>\n<style>{_PAGE_STYLE}</style>\n</head>\n"
        f'<body class="{kind}">\n<h1>{html.escape(title)}</h1>\n{body}</body>\n</html>\n'
    ).encode()


def _blank_rows(exercise: Question, answers: bool) -> str:
    rows = []
    for row in exercise.blanks():
        cells = []
        for blank in row:
            cell = ""
            if answers:
                shown = formatting.number(blank.value, blank.decimals, minus=formatting.TRUE_MINUS)
                value = _answer_text(blank.value)
                cell = f'<span class="value" data-value="{value}">{shown}{blank.unit}</span>'
            cells.append(f"<th>{html.escape(blank.name)} =</th><td>{cell}</td>")
        rows.append(f"<tr>{''.join(cells)}</tr>")
    return "".join(rows)


def _exercise_block(index: int, exercise: Question, figure: bytes | None) -> str:
    picture = ""
    if figure is not None:
        data = base64.b64encode(figure).decode("ascii")
        picture = (
            f'<img src="data:image/png;base64,{data}" alt="The axis and the model of exercise '
            f'{index}" width="{FIGURE_SIZE[0]}" height="{FIGURE_SIZE[1]}">'
        )
    answers = figure is None
    blanks = [blank for row in exercise.blanks() for blank in row]
    tolerances = sorted({f"±{b.tolerance:g}{b.unit}" for b in blanks if b.tolerance > 0})
    within = f"<p>Right within {', '.join(tolerances)}.</p>" if answers and tolerances else ""
    if answers and isinstance(exercise, BackwardsExercise) and exercise.kind == "step":
        change = step_changes()[exercise.wrong_change]
        within = f"<p>Step {exercise.wrong_step} shows {html.escape(change)}.</p>"
    return (
        f'<section class="exercise" id="exercise-{index}">\n<h2>Exercise {index}</h2>\n'
        f"<p>{html.escape(exercise.statement())}</p>\n{picture}\n{steps_html(exercise)}"
        f'<table class="blanks">{_blank_rows(exercise, answers)}</table>\n{within}</section>\n'
    )


def html_sheet(exercises: Sequence[Question], figures: Sequence[bytes], seed: int) -> bytes:
    """A printable sheet: each exercise's statement, its figure inline and a table of blanks."""
    body = '<p class="name">Name: ________________________________</p>\n'
    body += "".join(
        _exercise_block(index, exercise, figure)
        for index, (exercise, figure) in enumerate(zip(exercises, figures, strict=True), start=1)
    )
    return _page(f"Rotation about an axis: exercises (set {seed})", body, "sheet")


def html_key(exercises: Sequence[Question], seed: int) -> bytes:
    """The sheet's answer key: each exercise's statement and its answers, with the tolerances."""
    body = "".join(
        _exercise_block(index, exercise, None) for index, exercise in enumerate(exercises, start=1)
    )
    return _page(f"Rotation about an axis: answers (set {seed})", body, "key")


def _writer_of(content: bytes) -> Callable[[Path], None]:
    def write(temporary: Path) -> None:
        temporary.write_bytes(content)

    return write


def write_quiz(
    kind: str,
    count: int,
    seed: int,
    format_name: str,
    path: str | os.PathLike[str],
    progress: Progress | None = None,
) -> QuizFiles:
    """Write ``count`` exercises of ``kind`` from ``seed`` as Moodle XML, or a sheet and its key.

    Every target is checked before any figure is drawn, and each file is
    written atomically (:func:`app.core.atomic.write_atomically`).

    Raises
    ------
    QuizError
        For a bad kind (or "turn", which cannot be typed), count, seed, format or target.
    QuizCancelled
        When ``progress`` returned False; nothing was written.
    """
    paths = output_paths(format_name, path)
    check_kind(kind)
    try:
        exercises = exercise_set(kind, count, seed)
    except ValueError as error:
        raise QuizError(str(error)) from None
    figures = draw_figures(exercises, progress=progress)
    if format_name == "moodle":
        contents = [moodle_xml(exercises, figures, seed)]
    else:
        contents = [html_sheet(exercises, figures, seed), html_key(exercises, seed)]
    for target, content in zip(paths, contents, strict=True):
        try:
            write_atomically(target, _writer_of(content))
        except OSError as error:
            raise QuizError(f"{target.name}: cannot be written ({error.strerror})") from None
    questions = sum(len(row) for exercise in exercises for row in exercise.blanks())
    return QuizFiles(paths, len(exercises), questions, sum(map(len, contents)))
