import json
import os
import re
import subprocess
import sys

import numpy as np
import pytest

import freerot as fr
from app.cli import main
from tests.app.cli_run import run

AXIS_ARGS = ["--point", "1,2,3", "--direction", "0,1,1", "--angle", "30"]


def test_matrix_json_has_the_documented_keys(capsys):
    status, out, _ = run(capsys, "matrix", *AXIS_ARGS, "--format", "json")
    assert status == 0
    document = json.loads(out)
    assert set(document) >= {
        "rotation",
        "matrix",
        "translation",
        "point",
        "direction",
        "angle_degrees",
    }
    expected = fr.transform_about_axis(fr.Axis((1, 2, 3), (0, 1, 1)), 30, degrees=True)
    np.testing.assert_array_equal(document["matrix"], expected)
    np.testing.assert_array_equal(document["rotation"], expected[:3, :3])
    np.testing.assert_array_equal(document["translation"], expected[:3, 3])
    assert document["angle_degrees"] == 30.0
    assert document["direction"] == pytest.approx([0, 2**-0.5, 2**-0.5])


def test_matrix_text_reads_back_exactly(capsys):
    status, out, _ = run(capsys, "matrix", *AXIS_ARGS)
    assert status == 0
    lines = out.splitlines()
    start = lines.index("M (4x4):") + 1
    printed = np.array([[float(v) for v in line.split()] for line in lines[start : start + 4]])
    expected = fr.transform_about_axis(fr.Axis((1, 2, 3), (0, 1, 1)), 30, degrees=True)
    np.testing.assert_array_equal(printed, expected + 0.0)


def test_matrix_latex_is_a_pmatrix(capsys):
    status, out, _ = run(capsys, "matrix", *AXIS_ARGS, "--format", "latex")
    assert status == 0
    assert out.count("\\begin{pmatrix}") == 3
    assert "0.866025 & -0.353553 & 0.353553" in out


def test_matrix_numpy_evaluates_to_the_matrix(capsys):
    status, out, _ = run(capsys, "matrix", *AXIS_ARGS, "--format", "numpy")
    assert status == 0
    namespace = {"np": np}
    exec(out, namespace)
    expected = fr.transform_about_axis(fr.Axis((1, 2, 3), (0, 1, 1)), 30, degrees=True)
    np.testing.assert_array_equal(namespace["M"], expected)


@pytest.mark.parametrize("method", fr.METHODS)
def test_every_method_agrees(capsys, method):
    status, out, _ = run(capsys, "matrix", *AXIS_ARGS, "--format", "json", "--method", method)
    assert status == 0
    expected = fr.transform_about_axis(fr.Axis((1, 2, 3), (0, 1, 1)), 30, degrees=True)
    np.testing.assert_allclose(json.loads(out)["matrix"], expected, atol=1e-14)


def test_negative_values_need_no_equals_sign(capsys):
    status, out, _ = run(
        capsys,
        "matrix",
        "--point",
        "-1,-2,-3",
        "--direction",
        "-1,0,0",
        "--angle",
        "-90",
        "--format",
        "json",
    )
    assert status == 0
    document = json.loads(out)
    assert document["point"] == [-1.0, -2.0, -3.0] and document["angle_degrees"] == -90.0


def test_axis_through_two_points(capsys):
    status, out, _ = run(
        capsys,
        "matrix",
        "--axis-from",
        "1,1,1",
        "--axis-to",
        "1,1,5",
        "--angle",
        "90",
        "--format",
        "json",
    )
    assert status == 0
    assert json.loads(out)["direction"] == [0.0, 0.0, 1.0]


def test_point_defaults_to_the_origin(capsys):
    status, out, _ = run(
        capsys, "matrix", "--direction", "0,0,1", "--angle", "90", "--format", "json"
    )
    assert status == 0
    assert json.loads(out)["rotation"] == [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            ["matrix", "--point", "1,2", "--direction", "0,0,1", "--angle", "3"],
            "--point: expected three numbers X,Y,Z, got '1,2'",
        ),
        (
            ["matrix", "--direction", "0,0,0", "--angle", "3"],
            "--direction: expected a nonzero vector",
        ),
        (
            ["matrix", "--direction", "0,0,1", "--angle", "abc"],
            "--angle: expected an angle in degrees, got 'abc'",
        ),
        (
            ["matrix", "--direction", "0,0,1", "--angle", "3", "--format", "xml"],
            "invalid choice: 'xml'",
        ),
        (["matrix", "--direction", "0,0,1"], "the following arguments are required: --angle"),
        (["matrix", "--angle", "3"], "expected --direction X,Y,Z"),
        (["matrix", "--direction", "nan,0,1", "--angle", "3"], "expected finite numbers"),
        (["matrix", "--direction", "0,0,1", "--angle", "inf"], "expected a finite angle"),
        (
            ["matrix", "--axis-from", "1,1,1", "--axis-to", "1,1,1", "--angle", "3"],
            "--axis-to: expected a point different from p",
        ),
        (
            ["matrix", "--axis-from", "1,1,1", "--angle", "3"],
            "--axis-from and --axis-to go together",
        ),
        (
            [
                "matrix",
                "--point",
                "0,0,0",
                "--axis-from",
                "1,1,1",
                "--axis-to",
                "1,1,2",
                "--angle",
                "3",
            ],
            "not both",
        ),
        (
            ["matrix", "--point", "2e300,0,0", "--direction", "0,0,1", "--angle", "3"],
            "--point: expected coordinates of magnitude at most",
        ),
        (
            ["matrix", "--direction", "0,0,1", "--angle", "3", "--precision", "40"],
            "expected a whole number 0 to 17",
        ),
        (
            ["steps", "--direction", "0,0,1", "--angle", "3", "--method", "closed_form"],
            "invalid choice: 'closed_form'",
        ),
        (
            ["matrix", "--direction", "0,0,1", "--angle", "3", "--bogus"],
            "unrecognized arguments: --bogus",
        ),
    ],
)
def test_bad_arguments_are_one_line_and_status_2(capsys, args, message):
    status, out, err = run(capsys, *args)
    assert status == 2
    assert out == ""
    assert err.count("\n") == 1 and "Traceback" not in err
    assert message in err
    assert re.match(rf"freerot( {args[0]})?: error: ", err)


def test_steps_text_lists_seven_steps_and_the_product(capsys):
    status, out, _ = run(capsys, "steps", *AXIS_ARGS)
    assert status == 0
    assert [line.split(".")[0] for line in out.splitlines() if line.startswith("Step ")] == [
        f"Step {k}" for k in range(1, 8)
    ]
    assert "Rotate about X by α  (45.0000°)" in out
    assert "Product M = S7 · S6 · S5 · S4 · S3 · S2 · S1:" in out


def test_steps_json_product_is_the_transform(capsys):
    status, out, _ = run(capsys, "steps", *AXIS_ARGS, "--format", "json", "--method", "frame")
    assert status == 0
    document = json.loads(out)
    assert len(document["steps"]) == 5
    product = np.eye(4)
    for step in document["steps"]:
        product = np.array(step["matrix"]) @ product
    expected = fr.transform_about_axis(fr.Axis((1, 2, 3), (0, 1, 1)), 30, degrees=True)
    np.testing.assert_allclose(product, expected, atol=1e-14)
    np.testing.assert_allclose(document["matrix"], expected, atol=1e-14)


def test_steps_latex(capsys):
    status, out, _ = run(capsys, "steps", *AXIS_ARGS, "--format", "latex")
    assert status == 0
    assert out.count("\\begin{pmatrix}") == 8
    assert "S_{3} = " in out


def test_the_installed_command_and_python_dash_m_app(tmp_path):
    for command in ([sys.executable, "-m", "app"],):
        result = subprocess.run(
            [*command, "matrix", *AXIS_ARGS, "--format", "json"],
            capture_output=True,
            text=True,
            check=False,
        )
        assert result.returncode == 0, result.stderr
        assert "matrix" in json.loads(result.stdout)
        bad = subprocess.run(
            [*command, "matrix", "--direction", "0,0,0", "--angle", "1"],
            capture_output=True,
            text=True,
            check=False,
        )
        assert bad.returncode == 2 and bad.stderr.count("\n") == 1


def test_help_mentions_the_conventions(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["matrix", "--help"])
    assert exit_info.value.code == 0
    assert "right-hand rule" in capsys.readouterr().out.replace("\n", " ")


def test_a_window_that_cannot_open_leaves_the_collector_on(monkeypatch, capsys):
    import gc

    import app.qt.window
    from app.core.lesson import LessonError

    # The lesson was read when checked, and is refused when the window reads it again
    # (changed on disk in between): the start stops before the window has a frame.
    def refuse(path):
        raise LessonError(f"{path}: not JSON")

    monkeypatch.setattr(app.qt.window, "run_app", refuse)
    assert main([]) == 2
    assert "not JSON" in capsys.readouterr().err
    assert gc.isenabled()


def _printed_numbers(text):
    return [float(token) for token in re.findall(r"-?\d+\.\d+(?:e-?\d+)?|-?\d+e-?\d+", text)]


@pytest.mark.parametrize("format", ["text", "latex", "numpy"])
def test_rounding_residue_is_printed_as_zero(capsys, format):
    # R for (1, 1, 1) and 120° permutes the axes: its entries are 0 and 1, and
    # the arithmetic leaves 2.2e-16 where a 0 belongs.
    computed = fr.matrix_from_axis_angle((1, 1, 1), 120, degrees=True)
    assert 0 < np.min(np.abs(computed[computed != 0])) < 1e-12, "the case has residue"
    status, out, _ = run(
        capsys, "matrix", "--direction", "1,1,1", "--angle", "120", "--format", format
    )
    assert status == 0
    values = _printed_numbers(out.split("\n", 1)[1])
    assert values and all(v == 0 or abs(v) >= 1e-12 for v in values)
    assert "-0.0" not in out and "e-1" not in out


def test_rounding_residue_of_t_is_measured_against_u(capsys):
    # u on the axis through the origin: t = u − R·u is zero, left as about 1e-10 by
    # arithmetic at u's size.
    status, out, _ = run(
        capsys, "matrix", "--point", "1e6,1e6,1e6", "--direction", "1,1,1", "--angle", "40"
    )
    assert status == 0
    assert out.rstrip().endswith("(0.0, 0.0, 0.0)")


def test_steps_text_shows_no_negative_zero_and_no_residue(capsys):
    status, out, _ = run(
        capsys, "steps", "--direction", "1,1,1", "--angle", "120", "--precision", "17"
    )
    assert status == 0
    values = _printed_numbers(out)
    assert all(v == 0 or abs(v) >= 1e-12 for v in values)
    assert not re.search(r"-0\.0+(?!\d*[1-9])", out)


def _latex_entries(out, name="R"):
    body = out.split(f"{name} = \\begin{{pmatrix}}\n", 1)[1].split("\n\\end{pmatrix}", 1)[0]
    return [cell.strip() for row in body.split("\\\\") for cell in row.split("&")]


def test_exact_latex_entries_for_a_permutation_and_for_30_degrees(capsys):
    status, out, _ = run(
        capsys, "matrix", "--direction", "1,1,1", "--angle", "120", "--format", "latex", "--exact"
    )
    assert status == 0
    assert _latex_entries(out) == ["0", "0", "1", "1", "0", "0", "0", "1", "0"]
    assert "exact entries" in out.splitlines()[0]
    status, out, _ = run(
        capsys, "matrix", "--direction", "0,0,1", "--angle", "30", "--format", "latex", "--exact"
    )
    assert status == 0
    assert _latex_entries(out)[:2] == ["\\frac{\\sqrt{3}}{2}", "-\\frac{1}{2}"]
    status, out, _ = run(capsys, "matrix", "--direction", "1,1,0", "--angle", "45", "--exact")
    assert status == 0 and "(2 + √2)/4  (2 - √2)/4   1/2" in out


def test_a_rotation_with_no_exact_form_falls_back_to_decimals_with_a_note(capsys):
    status, out, _ = run(
        capsys,
        "matrix",
        *("--direction", "0.3,0.1,2", "--angle", "30", "--format", "latex", "--exact"),
    )
    assert status == 0
    note = out.splitlines()[1]
    assert note == (
        "% Not exact: the direction (0.3, 0.1, 2) is not made of whole numbers from −12 to 12; "
        "the entries are decimals."
    )
    assert all(re.fullmatch(r"-?\d\.\d{6}", cell) for cell in _latex_entries(out))
    status, out, _ = run(capsys, "matrix", "--direction", "0,0,1", "--angle", "37", "--exact")
    assert status == 0 and "Not exact: θ = 37° is not a multiple of 15°" in out
    status, _, err = run(
        capsys, "matrix", "--direction", "0,0,1", "--angle", "30", "--format", "json", "--exact"
    )
    assert status == 2 and "--exact: expected --format text or latex, got json" in err


def test_a_reader_that_closes_the_pipe_early_gets_no_error_line():
    # `freerot matrix --format json | head -c 10`: head leaves, and the rest of the
    # output meets a closed pipe.
    read_end, write_end = os.pipe()
    os.close(read_end)
    try:
        finished = subprocess.run(
            [
                sys.executable,
                "-m",
                "app",
                "matrix",
                "--direction",
                "1,1,1",
                "--angle",
                "30",
                "--format",
                "json",
            ],
            stdout=write_end,
            stderr=subprocess.PIPE,
            text=True,
            timeout=60,
            check=False,
        )
    finally:
        os.close(write_end)
    assert finished.stderr == ""
    assert finished.returncode == 0


def test_quiz_writes_a_moodle_file_whose_answers_are_freerots(capsys, tmp_path):
    import xml.etree.ElementTree as ET

    out = tmp_path / "week3.xml"
    status, printed, err = run(
        capsys, "quiz", "--count", "2", "--seed", "7", "--kind", "matrix", "--format", "moodle",
        "-o", str(out),
    )  # fmt: skip
    assert status == 0 and re.fullmatch(
        rf"{re.escape(str(out))}: 2 exercises, 18 answers, 0\.\d\d MB\n", printed
    )
    assert err == f"{out}: 2/2 figures\n"
    questions = ET.parse(out).getroot().findall("question[@type='numerical']")
    first = questions[0].findtext("questiontext/text")
    assert "along (0, -1, 1)" in first and "θ = -90°" in first
    expected = fr.matrix_from_axis_angle((0, -1, 1), -90, degrees=True)
    for question, value in zip(questions[:9], expected.ravel(), strict=True):
        assert abs(float(question.findtext("answer/text")) - value) <= float(
            question.findtext("answer/tolerance")
        )


def test_quiz_takes_its_format_from_the_suffix_and_writes_the_key_beside_the_sheet(
    capsys, tmp_path
):
    status, printed, _ = run(
        capsys, "quiz", "--count", "1", "--kind", "angles", "-o", str(tmp_path / "s.html")
    )
    assert status == 0 and printed.startswith(
        f"{tmp_path / 's.html'} and {tmp_path / 's-answers.html'}: "
    )
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s-answers.html", "s.html"]
    assert "β =" in (tmp_path / "s-answers.html").read_text(encoding="utf-8")


@pytest.mark.parametrize(
    ("arguments", "expected"),
    [
        (
            ["--kind", "steps"],
            "argument --kind: invalid choice: steps (choose from matrix, angles, land, turn, step)",
        ),
        (
            ["--format", "pdf"],
            "argument --format: invalid choice: pdf (choose from moodle, html, web)",
        ),
        (["--count", "0"], "argument --count: expected a whole number 1 to 200, got '0'"),
        (["--count", "201"], "argument --count: expected a whole number 1 to 200, got '201'"),
        (["--count", "-3"], "argument --count: expected a whole number 1 to 200, got '-3'"),
        (["--count", "9" * 5000], "argument --count: expected a whole number 1 to 200, got '9999"),
        (["--seed", "1.5"], "argument --seed: expected a whole number 0 to 2147483647, got '1.5'"),
        (
            ["--seed", "seven"],
            "argument --seed: expected a whole number 0 to 2147483647, got 'seven'",
        ),
        (["--seed", "-1"], "argument --seed: expected a whole number 0 to 2147483647, got '-1'"),
    ],
)
def test_quiz_refuses_bad_options_in_one_line_naming_the_option(
    capsys, tmp_path, arguments, expected
):
    out = tmp_path / "q.xml"
    status, printed, err = run(capsys, "quiz", *arguments, "-o", str(out))
    assert status == 2 and not printed and err.count("\n") == 1
    # Python 3.12.8 and later list the choices without quotes; compare without them.
    assert expected.replace("'", "") in err.replace("'", ""), err
    assert len(err) < 400 and not out.exists()


def test_quiz_refuses_an_output_it_cannot_write_in_one_line(capsys, tmp_path):
    folder = tmp_path / "folder.xml"
    folder.mkdir()
    missing = tmp_path / "missing"
    cases = [
        (folder, "-o: folder.xml: cannot be written (it is a folder, expected a regular file"),
        (missing / "q.xml", f"-o: q.xml: the folder {missing} does not exist"),
        (tmp_path / "q.pdf", "--format: expected moodle or html, or -o ending in .xml or .html"),
    ]
    if hasattr(os, "mkfifo"):
        os.mkfifo(tmp_path / "fifo.html")
        cases.append((tmp_path / "fifo.html", "-o: fifo.html: cannot be written (it is a FIFO"))
    before = sorted(tmp_path.iterdir())
    for output, expected in cases:
        status, printed, err = run(capsys, "quiz", "--count", "1", "-o", str(output))
        assert status == 2 and not printed and err.count("\n") == 1, output
        assert err.startswith("freerot quiz: error: ") and expected in err, err
    assert sorted(tmp_path.iterdir()) == before, "nothing written, the FIFO still a FIFO"
    assert all(not path.is_file() for path in before)


def test_help_lists_the_quiz_command(capsys):
    with pytest.raises(SystemExit):
        main(["--help"])
    assert "quiz" in capsys.readouterr().out


def test_quiz_names_what_it_wrote_with_control_characters_escaped(capsys, tmp_path):
    out = tmp_path / "week\x1b[31m3.xml"
    status, printed, err = run(capsys, "quiz", "--count", "1", "-o", str(out))
    assert status == 0 and out.is_file()
    assert "\x1b" not in printed + err and "week\\x1b[31m3.xml: 1 exercise, 9 answers, " in printed


@pytest.mark.parametrize("command", ["render", "animate", "export-html"])
def test_an_unknown_mistake_is_one_line_naming_the_mistakes_and_status_2(
    capsys, tmp_path, monkeypatch, command
):
    monkeypatch.chdir(tmp_path)
    status, _, err = run(capsys, command, "--mistake", "bogus", "-o", "x.png")
    assert status == 2
    assert err.count("\n") == 1
    assert (
        "--mistake: expected one of origin, swapped-translations, inverse, ry-sign, "
        "degrees-as-radians, not-unit, undo-order, turn-order or none, got 'bogus'"
    ) in err
    assert not list(tmp_path.iterdir()), "nothing is written"


def test_a_mistake_of_40000_characters_is_echoed_short(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    status, _, err = run(capsys, "render", "--mistake", "é" * 40_000, "-o", "x.png")
    assert status == 2 and err.count("\n") == 1 and len(err) < 400


def test_the_turn_order_mistake_needs_a_second_turn(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    status, _, err = run(capsys, "animate", "--mistake", "turn-order", "-o", "x.gif")
    assert status == 2 and err.count("\n") == 1
    assert "--mistake turn-order: expected a second turn, got none: give --second-direction" in err
    assert not list(tmp_path.iterdir())


def test_the_mistake_comes_from_the_option_or_the_lesson_and_none_clears_it(tmp_path):
    from app.cli import build_parser, lesson_from_arguments
    from app.core.lesson import Lesson, save_lesson

    saved = tmp_path / "lesson.json"
    save_lesson(Lesson(mistake="inverse"), saved)
    parser = build_parser()

    def mistake_of(*words):
        args = parser.parse_args(["render", "--lesson", str(saved), *words, "-o", "x.png"])
        return lesson_from_arguments(args).mistake

    assert mistake_of() == "inverse"
    assert mistake_of("--mistake", "ry-sign") == "ry-sign"
    assert mistake_of("--mistake", "none") is None


def test_help_names_the_mistake_option_and_every_mistake(capsys):
    with pytest.raises(SystemExit):
        main(["render", "--help"])
    out = " ".join(capsys.readouterr().out.split())
    assert "--mistake NAME" in out
    for name in ("origin", "swapped-translations", "not-unit", "undo-order", "turn-order"):
        assert name in out


def test_a_render_whose_mistake_is_right_for_this_axis_says_so_in_one_line(capsys, tmp_path):
    out = tmp_path / "same.png"
    status, _, err = run(
        capsys, "render", "--point", "2,4,6", "--direction", "1,2,3", "--angle", "40",
        "--mistake", "origin", "--size", "64x48", "-o", str(out),
    )  # fmt: skip
    assert status == 0 and out.exists()
    assert err.count("\n") == 1
    assert "--mistake origin: no ghost drawn, for this axis this mistake gives the right" in err


@pytest.mark.parametrize("format_name", ["moodle", "html"])
def test_quiz_refuses_find_the_turn_in_one_line_naming_the_kinds_that_can_be_typed(
    capsys, tmp_path, format_name
):
    out = tmp_path / ("turn.xml" if format_name == "moodle" else "turn.html")
    status, printed, err = run(
        capsys, "quiz", "--kind", "turn", "--format", format_name, "-o", str(out)
    )
    assert status == 2 and not printed and err.count("\n") == 1
    assert err.startswith(
        "freerot quiz: error: --kind: expected one that can be typed "
        "(matrix, angles, land, step), got 'turn'"
    )
    assert list(tmp_path.iterdir()) == []


def test_quiz_writes_landings_three_answers_each(capsys, tmp_path):
    out = tmp_path / "land.xml"
    status, printed, _ = run(capsys, "quiz", "--count", "2", "--kind", "land", "-o", str(out))
    assert status == 0 and f"{out}: 2 exercises, 6 answers, " in printed


SECOND_TURN = ["--second-point", "0,1,1", "--second-direction", "0,0,1", "--second-angle", "70"]
FIRST_TURN = ["--point", "1,-2,0.5", "--direction", "1,2,3", "--angle", "50"]
PICTURE = (320, 240)


def _picture(capsys, tmp_path, name, *words):
    import imageio.v3 as iio

    out = tmp_path / name
    size = f"{PICTURE[0]}x{PICTURE[1]}"
    status, _, err = run(capsys, "render", *FIRST_TURN, *words, "--size", size, "-o", str(out))
    assert status == 0, err
    return np.asarray(iio.imread(out), dtype=np.int16)[..., :3]


def _where_the_model_is(lesson, matrix, second=None):
    """The image's pixels where ``matrix`` puts the model, as a mask, from the scene's camera."""
    return _drawn_and_without(lesson, second, (matrix,), ())[2][0]


def _differing(first, second, mask):
    return int(((first != second).any(axis=-1) & mask).sum())


def test_render_swap_draws_where_the_model_ends_with_the_steps_swapped(capsys, tmp_path):
    from app.core.lesson import Lesson, save_lesson
    from app.core.step_order import swapped_matrix

    plain = _picture(capsys, tmp_path, "plain.png")
    swapped = _picture(capsys, tmp_path, "swapped.png", "--swap", "2")
    lesson = Lesson(point=(1.0, -2.0, 0.5), direction=(1.0, 2.0, 3.0), angle=50.0, swapped=2)
    ghost = _where_the_model_is(lesson, swapped_matrix(lesson))
    elsewhere = _where_the_model_is(lesson, np.eye(4)) & ~ghost  # the start pose, which stays
    assert ghost.sum() > 100
    assert _differing(plain, swapped, ghost) > 0.3 * ghost.sum(), "the ghost is drawn"
    assert _differing(plain, swapped, elsewhere) < 0.05 * elsewhere.sum()
    saved = tmp_path / "swapped.json"
    save_lesson(lesson, saved)
    from_lesson = _picture(capsys, tmp_path, "saved.png", "--lesson", str(saved))
    np.testing.assert_array_equal(from_lesson, swapped)
    # --swap 0 gives the paper's order back, as --mistake none clears a saved mistake.
    cleared = _picture(capsys, tmp_path, "cleared.png", "--lesson", str(saved), "--swap", "0")
    np.testing.assert_array_equal(cleared, plain)


def test_a_swapped_render_says_so_in_its_caption():
    from app.core.lesson import Lesson
    from app.core.placement import caption

    assert caption(Lesson(swapped=2)).endswith(" · steps 2 and 3 swapped, see the ghost")
    assert "swapped" not in caption(Lesson())


@pytest.mark.parametrize(
    ("swap", "expected"),
    [
        (
            "7",
            "--swap: expected 0 (the paper's order) or a step from 1 to 6, swapped with the next, "
            "got 7",
        ),
        ("x", "--swap: expected a whole step number K, swapped with step K + 1, got 'x'"),
        (
            "-1",
            "--swap: expected 0 (the paper's order) or a step from 1 to 6, swapped with the next, "
            "got -1",
        ),
    ],
)
def test_a_swap_with_no_next_step_is_one_line_and_status_2(
    capsys, tmp_path, monkeypatch, swap, expected
):
    monkeypatch.chdir(tmp_path)
    status, _, err = run(capsys, "render", "--swap", swap, "-o", "x.png")
    assert status == 2 and err.count("\n") == 1
    assert expected in err
    assert not list(tmp_path.iterdir())


def _drawn_and_without(lesson, second, matrices, hidden):
    """The picture, the same with the ``hidden`` actors taken out, and the masks of ``matrices``."""
    from app.io import models
    from app.scene.offscreen import OffscreenScene

    mesh = models.model_mesh(lesson.model)
    with OffscreenScene(PICTURE) as offscreen:
        image = offscreen.draw(lesson, mesh, alone=True, second_turn=second)[..., :3]
        masks = []
        for matrix in matrices:
            points = np.asarray(mesh.points) @ matrix[:3, :3].T + matrix[:3, 3]
            x, y = offscreen.scene.labels.project(points).T
            columns, rows = np.round(x).astype(int), PICTURE[1] - 1 - np.round(y).astype(int)
            inside = (columns >= 0) & (columns < PICTURE[0]) & (rows >= 0) & (rows < PICTURE[1])
            mask = np.zeros((PICTURE[1], PICTURE[0]), dtype=bool)
            mask[rows[inside], columns[inside]] = True
            masks.append(mask)
        for role in hidden:
            offscreen.scene.actors[role].SetVisibility(False)
        offscreen.plotter.render()
        without = offscreen.plotter.screenshot(return_img=True)[..., :3]
    return np.asarray(image, np.int16), np.asarray(without, np.int16), masks


def test_render_turn_order_draws_the_two_turns_and_the_wrong_order_as_the_mistake_ghost(
    capsys, tmp_path
):
    from app.core import mistakes
    from app.core.lesson import Lesson
    from tests.app.core.paper_factors import right

    written = _picture(capsys, tmp_path, "wrong.png", *SECOND_TURN, "--mistake", "turn-order")
    lesson = Lesson(point=(1.0, -2.0, 0.5), direction=(1.0, 2.0, 3.0), angle=50.0)
    lesson = lesson.replace(mistake="turn-order")
    second = mistakes.Turn((0.0, 1.0, 1.0), (0.0, 0.0, 1.0), 70.0)
    # M₁ and M₂ from the paper's factors: the ghost is M₁·M₂'s pose, the green model M₂·M₁'s.
    m1, m2 = right(lesson.point, lesson.direction, 50.0), right((0, 1, 1), (0, 0, 1), 70.0)
    image, without, (ghost, product) = _drawn_and_without(
        lesson, second, (m1 @ m2, m2 @ m1), ("turn_order_ghost", "label_turn_order_0")
    )
    np.testing.assert_array_equal(written, image)
    product &= ~ghost
    assert ghost.sum() > 100 and product.sum() > 100
    assert _differing(image, without, ghost) > 0.3 * ghost.sum(), "M₁·M₂'s ghost is drawn"
    assert _differing(image, without, product) < 0.05 * product.sum(), "nothing of it elsewhere"
    _, without_product, _ = _drawn_and_without(lesson, second, (), ("product_model",))
    assert _differing(image, without_product, product) > 0.3 * product.sum(), "M₂·M₁ is drawn"


def test_turn_order_without_a_second_turn_names_the_options_it_needs(capsys, tmp_path):
    status, _, err = run(capsys, "render", "--mistake", "turn-order", "-o", str(tmp_path / "x.png"))
    assert status == 2 and err.count("\n") == 1
    assert "--mistake turn-order: expected a second turn, got none: give --second-direction" in err
    assert "--second-angle DEGREES" in err and "--second-point" in err
    status, _, err = run(capsys, "render", "--second-angle", "30", "-o", str(tmp_path / "x.png"))
    assert status == 2 and err.count("\n") == 1 and "got only part of it" in err
    assert not list(tmp_path.iterdir())


def test_help_documents_the_second_turn_and_the_swap(capsys):
    with pytest.raises(SystemExit):
        main(["render", "--help"])
    out = " ".join(capsys.readouterr().out.split())
    for option in ("--second-point X,Y,Z", "--second-direction X,Y,Z", "--second-angle DEGREES"):
        assert option in out
    assert "--swap K" in out and "swap steps K and K + 1" in out


def test_turn_order_for_two_turns_about_one_line_says_why_no_ghost_is_drawn(capsys, tmp_path):
    out = tmp_path / "same.png"
    status, _, err = run(
        capsys, "render", "--point", "1,2,0", "--direction", "0,0,1", "--angle", "40",
        "--second-point", "1,2,5", "--second-direction", "0,0,2", "--second-angle", "70",
        "--mistake", "turn-order", "--size", "64x48", "-o", str(out),
    )  # fmt: skip
    assert status == 0 and out.exists()
    assert err.count("\n") == 1
    assert "--mistake turn-order: no ghost drawn" in err
    assert "the two turns commute: they are about the same line" in err


def test_render_says_so_where_the_swapped_steps_commute_and_draws_no_ghost(capsys, tmp_path):
    from app.core.lesson import Lesson
    from app.core.placement import caption

    out = tmp_path / "commute.png"
    status, _, err = run(
        capsys, "render", "--point", "1,2,3", "--direction", "0,1,1", "--angle", "60",
        "--swap", "2", "--size", "64x48", "-o", str(out),
    )  # fmt: skip
    assert status == 0 and out.exists()
    assert err == (
        "freerot: --swap 2: no ghost drawn, steps 2 and 3 commute for this axis: the swapped "
        "order is still the rotation\n"
    )
    lesson = Lesson(point=(1.0, 2.0, 3.0), direction=(0.0, 1.0, 1.0), angle=60.0, swapped=2)
    assert caption(lesson).endswith(" · steps 2 and 3 swapped, still the rotation")


def test_animate_draws_the_turn_order_ghost_in_each_frame_where_the_turns_differ(capsys, tmp_path):
    import imageio.v3 as iio

    from app.core import mistakes
    from app.core.lesson import Lesson
    from app.io import models
    from app.scene.offscreen import OffscreenScene
    from tests.app.core.paper_factors import right

    size = f"{PICTURE[0]}x{PICTURE[1]}"
    film = [*FIRST_TURN, *SECOND_TURN, "--from", "0", "--fps", "4", "--seconds", "1"]
    films = {}
    for name, words in (("plain", ()), ("wrong", ("--mistake", "turn-order"))):
        out = tmp_path / f"{name}.gif"
        status, _, err = run(capsys, "animate", *film, *words, "--size", size, "-o", str(out))
        assert status == 0, err
        films[name] = np.asarray(iio.imread(out, index=None), dtype=np.int16)[..., :3]
    # 1 s at 4 frames a second, both ends included: θ = 0, 12.5, …, 50.
    assert films["plain"].shape[0] == films["wrong"].shape[0] == 5
    lesson = Lesson(point=(1.0, -2.0, 0.5), direction=(1.0, 2.0, 3.0), angle=50.0)
    second = mistakes.Turn((0.0, 1.0, 1.0), (0.0, 0.0, 1.0), 70.0)
    m1, m2 = right(lesson.point, lesson.direction, 50.0), right((0, 1, 1), (0, 0, 1), 70.0)
    mesh = models.model_mesh(lesson.model)
    with OffscreenScene(PICTURE) as offscreen:
        offscreen.draw(lesson, mesh, second_turn=second)
        points = np.asarray(mesh.points) @ (m1 @ m2)[:3, :3].T + (m1 @ m2)[:3, 3]
        x, y = offscreen.scene.labels.project(points).T
    columns, rows = np.round(x).astype(int), PICTURE[1] - 1 - np.round(y).astype(int)
    inside = (columns >= 0) & (columns < PICTURE[0]) & (rows >= 0) & (rows < PICTURE[1])
    ghost = np.zeros((PICTURE[1], PICTURE[0]), dtype=bool)
    ghost[rows[inside], columns[inside]] = True
    assert ghost.sum() > 100
    last = (films["wrong"][-1] != films["plain"][-1]).any(axis=-1)
    assert (last & ghost).sum() > 0.3 * ghost.sum(), "M₁·M₂'s ghost is in the last frame"
    # At θ = 0, M₁ is the identity and the turns commute: no ghost (the caption still names it).
    first = (films["wrong"][0] != films["plain"][0]).any(axis=-1)
    assert (first & ghost).sum() < 0.02 * ghost.sum()
