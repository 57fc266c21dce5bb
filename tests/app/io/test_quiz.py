"""Exercise sets for a class: Moodle XML and a printable sheet with its key, checked from outside.

Each answer is computed again here from the statement's own words, the direction
and θ it names, with freerot's public functions, not with the exercise's.
"""

import base64
import os
import re
import stat
import xml.etree.ElementTree as ET
from html.parser import HTMLParser

import numpy as np
import pytest

import freerot as fr
from app.core.practice import ANGLE_TOLERANCE, ENTRY_TOLERANCE, exercise_set
from app.io import quiz

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
STATED = re.compile(r"along \((-?\d+), (-?\d+), (-?\d+)\)")
ANGLE = re.compile(r"θ = (-?[\d.]+)°")


def stated_axis(statement):
    """The direction and θ a statement names, as a student reads them."""
    direction = tuple(int(v) for v in STATED.search(statement).groups())
    angle = ANGLE.search(statement)
    return direction, None if angle is None else float(angle.group(1))


def expected_value(statement, name):
    """The answer for entry ``name`` of R, such as ``"r12"``, from the statement alone."""
    direction, angle = stated_axis(statement)
    rotation = fr.matrix_from_axis_angle(direction, angle, degrees=True)
    return rotation[int(name[1]) - 1, int(name[2]) - 1]


def brings_onto_z(direction, alpha, beta, atol=1e-5):
    """Whether Rx(α) then Ry(β) turn the direction onto +Z: what α and β are for (§2)."""
    c = np.asarray(direction, dtype=float) / np.linalg.norm(direction)
    turned = fr.matrix_from_axis_angle((0, 1, 0), beta, degrees=True) @ (
        fr.matrix_from_axis_angle((1, 0, 0), alpha, degrees=True) @ c
    )
    return np.allclose(turned, (0, 0, 1), atol=atol)


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    """A matrix set and an angles set for Moodle, and a matrix sheet with its key."""
    folder = tmp_path_factory.mktemp("quiz")
    files = {
        "matrix": quiz.write_quiz("matrix", 3, 7, "moodle", folder / "matrix.xml"),
        "angles": quiz.write_quiz("angles", 3, 7, "moodle", folder / "angles.xml"),
        "html": quiz.write_quiz("matrix", 3, 7, "html", folder / "sheet.html"),
    }
    return folder, files


def numerical_questions(path):
    root = ET.parse(path).getroot()
    assert root.tag == "quiz"
    return root, root.findall("question[@type='numerical']")


def test_moodle_xml_parses_and_every_matrix_answer_is_freerots_value_within_its_tolerance(
    written,
):
    folder, files = written
    _, questions = numerical_questions(folder / "matrix.xml")
    assert len(questions) == 27 and files["matrix"].questions == 27
    for question in questions:
        name = question.findtext("name/text")
        entry = name.rpartition(": ")[2]
        text = question.findtext("questiontext/text")
        assert question.find("questiontext").get("format") == "html"
        (answer,) = question.findall("answer[@fraction='100']")
        tolerance = float(answer.findtext("tolerance"))
        assert tolerance == ENTRY_TOLERANCE
        value = float(answer.findtext("text"))
        assert abs(value - expected_value(text, entry)) <= tolerance, (name, value)
        # A slip's answer, worth nothing, never takes a right answer: Moodle takes the first
        # answer within its tolerance, and the slips are kept more than two tolerances away.
        for wrong in question.findall("answer[@fraction='0']"):
            assert abs(float(wrong.findtext("text")) - value) > 2 * tolerance
            assert wrong.findtext("feedback/text").startswith("<p>")
        assert f"{entry} comes from (1−cos θ)" in question.findtext("generalfeedback/text")


def test_a_flipped_sine_in_moodle_is_told_so_and_is_the_transposes_entry(written):
    folder, _ = written
    _, questions = numerical_questions(folder / "matrix.xml")
    told = 0
    for question in questions:
        entry = question.findtext("name/text").rpartition(": ")[2]
        row, column = int(entry[1]), int(entry[2])
        for wrong in question.findall("answer[@fraction='0']"):
            if "sin θ term is flipped" in wrong.findtext("feedback/text"):
                assert row != column
                transposed = expected_value(
                    question.findtext("questiontext/text"), f"r{column}{row}"
                )
                assert abs(float(wrong.findtext("text")) - transposed) <= 1e-6
                told += 1
    assert told >= 6, "most off-diagonal entries of three exercises can be told apart"


def test_moodle_angles_turn_the_stated_axis_onto_z_within_the_stated_tolerance(written):
    folder, _ = written
    _, questions = numerical_questions(folder / "angles.xml")
    assert len(questions) == 6
    answers = {}
    for question in questions:
        exercise, _, name = question.findtext("name/text").partition(": ")
        answer = question.find("answer[@fraction='100']")
        assert float(answer.findtext("tolerance")) == ANGLE_TOLERANCE
        answers.setdefault(exercise, {})[name] = float(answer.findtext("text"))
        answers[exercise]["statement"] = question.findtext("questiontext/text")
    assert len(answers) == 3
    for found in answers.values():
        direction, _ = stated_axis(found["statement"])
        assert brings_onto_z(direction, found["α"], found["β"])
        # Half a tolerance off either way still brings it near, a whole degree does not.
        assert not brings_onto_z(direction, found["α"] + 2 * ANGLE_TOLERANCE, found["β"])


def test_each_exercise_is_a_category_and_its_figure_an_embedded_png(written):
    folder, _ = written
    root = ET.parse(folder / "matrix.xml").getroot()
    category = None
    seen = {}
    for question in root.findall("question"):
        if question.get("type") == "category":
            category = question.findtext("category/text")
            assert category.startswith("$course$/top/")
            continue
        exercise = question.findtext("name/text").partition(":")[0]
        assert category.endswith(exercise), "each exercise's questions follow its category"
        text = question.find("questiontext")
        (file,) = text.findall("file")
        assert file.get("encoding") == "base64" and file.get("path") == "/"
        assert f'src="@@PLUGINFILE@@/{file.get("name")}"' in text.findtext("text")
        picture = base64.b64decode(file.text)
        assert picture.startswith(PNG_SIGNATURE)
        width, height = int.from_bytes(picture[16:20], "big"), int.from_bytes(picture[20:24], "big")
        assert (width, height) == quiz.FIGURE_SIZE
        seen[exercise] = picture
    assert len(seen) == 3 and len(set(seen.values())) == 3, "a figure of its own per exercise"


def test_the_same_seed_writes_byte_identical_files_and_another_seed_another(written, tmp_path):
    folder, _ = written
    again = quiz.write_quiz("matrix", 3, 7, "moodle", tmp_path / "again.xml")
    assert again.paths[0].read_bytes() == (folder / "matrix.xml").read_bytes()
    quiz.write_quiz("matrix", 3, 7, "html", tmp_path / "sheet.html")
    for name in ("sheet.html", "sheet-answers.html"):
        assert (tmp_path / name).read_bytes() == (folder / name).read_bytes()
    other = quiz.write_quiz("matrix", 3, 8, "moodle", tmp_path / "other.xml")
    assert other.paths[0].read_bytes() != (folder / "matrix.xml").read_bytes()


class Page(HTMLParser):
    """The parts of a sheet or a key that the tests read: sections, images, cells, style."""

    def __init__(self):
        super().__init__()
        self.sections = []
        self.style = ""
        self._in = []

    def handle_starttag(self, tag, attrs):
        attributes = dict(attrs)
        self._in.append(tag)
        if tag == "section":
            self.sections.append({"text": "", "images": [], "cells": [], "values": []})
        elif self.sections and tag == "img":
            self.sections[-1]["images"].append(attributes["src"])
        elif self.sections and tag == "td":
            self.sections[-1]["cells"].append("")
        elif self.sections and tag == "span" and "data-value" in attributes:
            self.sections[-1]["values"].append(float(attributes["data-value"]))

    def handle_endtag(self, tag):
        while self._in and self._in.pop() != tag:
            pass

    def handle_data(self, data):
        if "style" in self._in:
            self.style += data
        elif self.sections:
            self.sections[-1]["text"] += data
            if "td" in self._in:
                self.sections[-1]["cells"][-1] += data


def parsed(path):
    page = Page()
    page.feed(path.read_text(encoding="utf-8"))
    page.close()
    return page


def test_the_sheet_has_each_exercise_with_its_picture_and_empty_blanks(written):
    folder, files = written
    assert files["html"].paths == (folder / "sheet.html", folder / "sheet-answers.html")
    sheet = parsed(folder / "sheet.html")
    assert len(sheet.sections) == 3
    for section in sheet.sections:
        (image,) = section["images"]
        assert image.startswith("data:image/png;base64,")
        assert base64.b64decode(image.partition(",")[2]).startswith(PNG_SIGNATURE)
        assert section["cells"] == [""] * 9 and not section["values"]
    assert "@media print" in sheet.style
    assert re.search(r"\.exercise \+ \.exercise \{[^}]*break-before: page", sheet.style)


def test_the_answer_key_gives_freerots_values_to_its_decimals_with_the_tolerance(written):
    folder, _ = written
    key = parsed(folder / "sheet-answers.html")
    assert len(key.sections) == 3
    sheet = parsed(folder / "sheet.html")
    for section, asked in zip(key.sections, sheet.sections, strict=True):
        assert not section["images"]
        direction, angle = stated_axis(asked["text"])
        assert stated_axis(section["text"]) == (direction, angle)
        expected = fr.matrix_from_axis_angle(direction, angle, degrees=True).ravel()
        shown = [float(cell.replace("−", "-")) for cell in section["cells"]]
        assert len(shown) == 9 and all(re.fullmatch(r"−?\d\.\d{4}", c) for c in section["cells"])
        assert np.all(np.abs(np.subtract(shown, expected)) <= ENTRY_TOLERANCE / 5)
        assert np.all(np.abs(np.subtract(section["values"], expected)) <= 1e-6)
        assert f"±{ENTRY_TOLERANCE:g}" in section["text"]
    # On paper the key's short blocks follow one another, where the sheet turns the page.
    assert '<body class="key">' in (folder / "sheet-answers.html").read_text(encoding="utf-8")
    assert re.search(r"\.key \.exercise \+ \.exercise \{[^}]*break-before: auto", key.style)


def test_an_angles_key_shows_degrees_that_turn_the_axis_onto_z(tmp_path):
    exercises = exercise_set("angles", 4, 11)
    path = tmp_path / "key.html"
    path.write_bytes(quiz.html_key(exercises, 11))
    for section in parsed(path).sections:
        alpha, beta = (float(c.replace("−", "-").rstrip("°")) for c in section["cells"])
        # Two decimals of a degree: off by at most 0.005°, under 1e-4 of a radian each.
        assert brings_onto_z(stated_axis(section["text"])[0], alpha, beta, atol=1e-3)


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="this system cannot make a FIFO")
def test_a_fifo_as_the_target_is_refused_and_stays_a_fifo(tmp_path):
    fifo = tmp_path / "quiz.xml"
    os.mkfifo(fifo)
    with pytest.raises(quiz.QuizError, match=r"quiz\.xml: cannot be written \(it is a FIFO"):
        quiz.write_quiz("matrix", 2, 1, "moodle", fifo)
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)


def test_a_folder_where_the_key_goes_refuses_the_sheet_too(tmp_path):
    (tmp_path / "sheet-answers.html").mkdir()
    with pytest.raises(quiz.QuizError, match=r"sheet-answers\.html: cannot be written"):
        quiz.write_quiz("matrix", 2, 1, "html", tmp_path / "sheet.html")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sheet-answers.html"]


@pytest.mark.parametrize(
    ("format_name", "name", "expected"),
    [
        ("moodle", "missing/quiz.xml", r"quiz\.xml: the folder .*missing does not exist"),
        ("moodle", "quiz.html", r"quiz\.html: expected a file ending in \.xml for moodle"),
        ("html", "sheet.xml", r"sheet\.xml: expected a file ending in \.html or \.htm for html"),
        ("pdf", "quiz.pdf", r"format: expected one of moodle, html, got 'pdf'"),
    ],
)
def test_a_bad_target_is_refused_before_any_figure_is_drawn(
    tmp_path, monkeypatch, format_name, name, expected
):
    def no_figures(*args, **kwargs):
        raise AssertionError("drew figures for a target that cannot be written")

    monkeypatch.setattr(quiz, "draw_figures", no_figures)
    with pytest.raises(quiz.QuizError, match=expected):
        quiz.write_quiz("matrix", 2, 1, format_name, tmp_path / name)


def test_cancelling_the_figures_writes_nothing(tmp_path):
    calls = []

    def cancel_at_the_second(done, total):
        calls.append((done, total))
        return done < 2

    with pytest.raises(quiz.QuizCancelled):
        quiz.write_quiz("matrix", 4, 1, "moodle", tmp_path / "quiz.xml", cancel_at_the_second)
    assert calls == [(0, 4), (1, 4), (2, 4)]
    assert list(tmp_path.iterdir()) == []


# The paper run backwards: where does it land, and which step is wrong.

BACKWARDS_STATED = {
    name: re.compile(rf"{name} = \((-?[\d.]+), (-?[\d.]+), (-?[\d.]+)\)") for name in "ucp"
}


def stated_turn(statement):
    """u, c, θ and (for a landing) p, as the statement gives them to a student."""
    found = {
        name: tuple(float(v) for v in pattern.search(statement).groups())
        for name, pattern in BACKWARDS_STATED.items()
        if pattern.search(statement)
    }
    return found["u"], found["c"], float(ANGLE.search(statement).group(1)), found.get("p")


def scipy_pose(u, c, degrees):
    """M from scipy: p goes to R·(p − u) + u."""
    from scipy.spatial.transform import Rotation

    unit = np.asarray(c, dtype=float) / np.linalg.norm(c)
    rotation = Rotation.from_rotvec(np.radians(degrees) * unit).as_matrix()
    matrix = np.eye(4)
    matrix[:3, :3] = rotation
    matrix[:3, 3] = np.asarray(u) - rotation @ np.asarray(u)
    return matrix


def paper_factors(u, c, degrees):
    """§2's seven steps, written out: T(−u), Rx(α), Ry(β), Rz(θ), Ry(−β), Rx(−α), T(u)."""

    def turn(axis, angle):
        matrix = np.eye(4)
        matrix[:3, :3] = fr.matrix_from_axis_angle(axis, angle)
        return matrix

    c1, c2, c3 = np.asarray(c, dtype=float) / np.linalg.norm(c)
    sign = -1.0 if c3 < 0 else 1.0
    alpha = np.arctan2(sign * c2, abs(c3)) if np.hypot(c2, c3) else 0.0
    beta = np.arctan2(-c1, sign * np.hypot(c2, c3))
    move = np.eye(4)
    move[:3, 3] = u
    back = np.eye(4)
    back[:3, 3] = np.negative(u)
    x, y, z = (1, 0, 0), (0, 1, 0), (0, 0, 1)
    return [
        back,
        turn(x, alpha),
        turn(y, beta),
        turn(z, np.radians(degrees)),
        turn(y, -beta),
        turn(x, -alpha),
        move,
    ]


def printed_matrices(text):
    """The seven step matrices as a question prints them."""
    tables = re.findall(r'<table class="matrix"[^>]*>(.*?)</table>', text)
    return [
        np.array(
            [float(v.replace("−", "-")) for v in re.findall(r"<td[^>]*>([^<]*)</td>", t)]
        ).reshape(4, 4)
        for t in tables
    ]


@pytest.fixture(scope="module")
def backwards_written(tmp_path_factory):
    """A landing set and a step set for Moodle, and a landing sheet with its key."""
    folder = tmp_path_factory.mktemp("backwards")
    for kind in ("land", "step"):
        quiz.write_quiz(kind, 4, 7, "moodle", folder / f"{kind}.xml")
    quiz.write_quiz("land", 3, 7, "html", folder / "land.html")
    return folder


def test_moodle_landings_are_three_questions_each_equal_to_m_p_within_the_tolerance(
    backwards_written,
):
    from app.core.backwards import LAND_TOLERANCE

    _, questions = numerical_questions(backwards_written / "land.xml")
    assert len(questions) == 12
    off_origin = 0
    for question in questions:
        exercise, _, coordinate = question.findtext("name/text").partition(": ")
        u, c, degrees, p = stated_turn(question.findtext("questiontext/text"))
        off_origin += bool(np.any(np.cross(u, c)))
        expected = (scipy_pose(u, c, degrees) @ np.append(p, 1.0))["xyz".index(coordinate)]
        (answer,) = question.findall("answer[@fraction='100']")
        tolerance = float(answer.findtext("tolerance"))
        assert tolerance == LAND_TOLERANCE
        assert abs(float(answer.findtext("text")) - expected) <= tolerance, exercise
        for wrong in question.findall("answer[@fraction='0']"):
            assert abs(float(wrong.findtext("text")) - expected) > 2 * tolerance
            assert "common mistake" in wrong.findtext("feedback/text")
    assert off_origin >= 6, "most of the axes miss the origin"


def test_moodle_step_answer_is_the_one_printed_matrix_that_is_not_the_papers(
    backwards_written,
):
    _, questions = numerical_questions(backwards_written / "step.xml")
    assert len(questions) == 4
    for question in questions:
        text = question.findtext("questiontext/text")
        u, c, degrees, _ = stated_turn(text)
        printed = printed_matrices(text)
        right = paper_factors(u, c, degrees)
        assert len(printed) == 7
        differing = [
            number
            for number, (shown, factor) in enumerate(zip(printed, right, strict=True), start=1)
            if np.max(np.abs(shown - factor)) > 1e-3
        ]
        (answer,) = question.findall("answer[@fraction='100']")
        assert float(answer.findtext("tolerance")) == 0
        assert differing == [float(answer.findtext("text"))]
        # The printed product is not M: the changed step shows in the turn as a whole.
        product = np.eye(4)
        for shown in printed:
            product = shown @ product
        assert np.max(np.abs(product - scipy_pose(u, c, degrees))) > 1e-2
        assert "Type step as a whole number." in text


def test_the_landing_sheet_marks_p_in_each_figure_and_its_key_gives_m_p(backwards_written):
    from io import BytesIO

    from PIL import Image

    from app.core.palette import DEFAULT

    sheet = parsed(backwards_written / "land.html")
    key = parsed(backwards_written / "land-answers.html")
    mark = np.array([int(DEFAULT.mark[i : i + 2], 16) for i in (1, 3, 5)])
    for asked, answered in zip(sheet.sections, key.sections, strict=True):
        assert asked["cells"] == [""] * 3
        u, c, degrees, p = stated_turn(answered["text"])
        expected = (scipy_pose(u, c, degrees) @ np.append(p, 1.0))[:3]
        np.testing.assert_allclose(answered["values"], expected, atol=1e-6)
        (image,) = asked["images"]
        picture = Image.open(BytesIO(base64.b64decode(image.partition(",")[2]))).convert("RGB")
        near_mark = np.abs(np.asarray(picture, dtype=int) - mark).max(axis=2) < 40
        assert near_mark.sum() >= 12, "p is drawn as a ball in the mark's colour"


def test_a_backwards_set_is_byte_identical_for_the_same_seed(backwards_written, tmp_path):
    for kind in ("land", "step"):
        again = quiz.write_quiz(kind, 4, 7, "moodle", tmp_path / f"{kind}.xml")
        assert again.paths[0].read_bytes() == (backwards_written / f"{kind}.xml").read_bytes()
    quiz.write_quiz("land", 3, 7, "html", tmp_path / "land.html")
    for name in ("land.html", "land-answers.html"):
        assert (tmp_path / name).read_bytes() == (backwards_written / name).read_bytes()


def test_find_the_turn_cannot_be_written_and_draws_nothing(tmp_path, monkeypatch):
    def no_figures(*args, **kwargs):
        raise AssertionError("drew figures for a kind that cannot be written")

    monkeypatch.setattr(quiz, "draw_figures", no_figures)
    expected = "kind: expected one that can be typed (matrix, angles, land, step), got 'turn'"
    with pytest.raises(quiz.QuizError, match="^" + re.escape(expected)):
        quiz.write_quiz("turn", 2, 1, "moodle", tmp_path / "turn.xml")
    assert list(tmp_path.iterdir()) == []


def test_a_step_key_says_which_step_is_changed_and_how(tmp_path):
    from app.core.backwards import step_changes

    exercises = exercise_set("step", 3, 5)
    path = tmp_path / "key.html"
    path.write_bytes(quiz.html_key(exercises, 5))
    for exercise, section in zip(exercises, parsed(path).sections, strict=True):
        assert section["values"] == [exercise.wrong_step]
        told = f"Step {exercise.wrong_step} shows {step_changes()[exercise.wrong_change]}."
        assert told in section["text"] and "Right within" not in section["text"]


@pytest.mark.skipif(not os.path.isdir("/proc/self"), reason="no /proc on this system")
@pytest.mark.parametrize("format_name", ["moodle", "html"])
def test_a_folder_that_takes_no_file_is_refused_before_any_figure_is_drawn(
    monkeypatch, format_name
):
    # /proc is a folder that even root cannot make a file in.
    def no_figures(*args, **kwargs):
        raise AssertionError("drew figures for a folder that takes no file")

    monkeypatch.setattr(quiz, "draw_figures", no_figures)
    name = "freerot-quiz.xml" if format_name == "moodle" else "freerot-quiz.html"
    with pytest.raises(quiz.QuizError, match=rf"{name}: cannot be written \("):
        quiz.write_quiz("land", 3, 1, format_name, f"/proc/{name}")
