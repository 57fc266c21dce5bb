"""The command line with hostile arguments: exit 0, or exit 2 with one short line on stderr.

Across modules: ``app.cli``'s arguments down to ``app.core.lesson`` and the
library's refusals.
"""

import os
import random
import stat

import pytest

from app.cli import build_parser, lesson_from_arguments, main
from app.core.lesson import Lesson, save_lesson
from tests.app.cli_run import run


def one_line(err: str) -> str:
    assert err.endswith("\n") and err.count("\n") == 1, repr(err[:300])
    return err[:-1]


def test_a_5000_character_model_name_is_one_line_and_status_2(capsys, tmp_path):
    status, _, err = run(
        capsys, "render", "--model", "m" * 5000 + ".stl", "-o", str(tmp_path / "a.png")
    )
    line = one_line(err)
    assert status == 2 and "the name is too long" in line and len(line) < 250, line


def test_a_5000_character_output_name_is_one_line_and_status_2(capsys, tmp_path):
    status, _, err = run(
        capsys, "render", "--model", "die", "-o", str(tmp_path / ("o" * 5000 + ".png"))
    )
    line = one_line(err)
    assert status == 2 and len(line) < 250 and "o" * 81 not in line, line


def test_values_are_echoed_escaped_and_cut(capsys):
    status, _, err = run(capsys, "matrix", "--direction", "1,2,\n" + "9" * 100_000, "--angle", "3")
    line = one_line(err)
    assert status == 2 and "'1,2,\\n999" in line and len(line) < 250, line
    status, _, err = run(
        capsys, "matrix", "--direction", "1,1,1", "--angle", "1", "a\nb", "x" * 10**5
    )
    line = one_line(err)
    assert status == 2 and "unrecognized arguments: 'a\\nb' 'xxx" in line and len(line) < 250
    status, _, err = run(
        capsys, "steps", "--direction", "1,1,1", "--angle", "1", "--format", "\x1b[2J"
    )
    line = one_line(err)
    assert status == 2 and "\x1b" not in line and "\\x1b[2J" in line, line


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="this system cannot make a FIFO")
def test_a_fifo_or_a_device_as_the_lesson_is_refused_at_once(capsys, tmp_path):
    fifo = tmp_path / "lesson.json"
    os.mkfifo(fifo)
    status, _, err = run(capsys, str(fifo))
    assert status == 2 and one_line(err).endswith(
        "lesson.json: expected a regular file, got a FIFO (named pipe)"
    )
    status, _, err = run(capsys, "render", "--lesson", "/dev/zero", "-o", str(tmp_path / "a.png"))
    assert status == 2 and one_line(err).endswith(
        "zero: expected a regular file, got a character device"
    )


def test_a_lesson_with_a_bad_field_names_it_on_the_command_line(capsys, tmp_path):
    path = tmp_path / "l.json"
    save_lesson(Lesson(orbit_point=(1.0, 2.0, 3.0)), path)
    path.write_text(path.read_text(encoding="utf-8").replace("3.0", "1e308"), encoding="utf-8")
    status, _, err = run(capsys, "render", "--lesson", str(path), "-o", str(tmp_path / "a.png"))
    assert status == 2 and "--lesson: orbit_point[2]: expected a number from" in one_line(err)


_TOKENS = [
    "--point", "--direction", "--angle", "--axis-from", "--axis-to", "--method", "--format",
    "--precision", "1,2,3", "0,0,0", "-1,0,2", "1,1", "1,1,1,1", "nan,0,1", "inf,1,1",
    "1e308,1e308,1",
    "30", "-30", "1e400", "nan", "-inf", "360", "1e18", "9" * 400, "", " ", "\n", "a\nb", "\x00",
    "\udcff", "\x1b[31m", "°", "１,２,３", "closed_form", "composite", "frame", "cylindrical",
    "text", "json", "latex", "numpy", "17", "18", "-1", "x" * 5000, "--", "-", "--unknown", "=",
    "--point=", "--angle=5", "--direction=1,0,0", "ω" * 100,
]  # fmt: skip
_FIRST = ["matrix", "steps", "render", "animate", "/dev/zero", "/nonexistent.json", "n" * 5000]


def test_fuzz_arguments_give_status_0_or_2_with_one_line(capsys):
    rng = random.Random(14)
    statuses = {0: 0, 2: 0}
    for _ in range(2000):
        argv = [rng.choice(_FIRST)]
        if argv[0] in ("matrix", "steps") and rng.random() < 0.5:
            argv += ["--direction", "1,2,2", "--angle", "30"]
        argv += [rng.choice(_TOKENS) for _ in range(rng.randint(0, 6))]
        status = main(argv)
        captured = capsys.readouterr()
        assert status in (0, 2), argv
        statuses[status] += 1
        if status == 2:
            line = one_line(captured.err)
            assert len(line) <= 400 and line.startswith("freerot"), (argv, line)
        else:
            assert captured.out and not captured.err, argv
    assert statuses[0] > 20 and statuses[2] > 800, statuses


_OUTPUTS = [
    ["render", "--model", "die", "-o"],
    ["export-html", "--model", "die", "--direction", "1,1,1", "--angle", "30", "-o"],
    ["animate", "--model", "die", "--direction", "1,1,1", "--to", "30", "-o"],
]


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="this system cannot make a FIFO")
@pytest.mark.parametrize("command", _OUTPUTS, ids=lambda command: command[0])
def test_a_fifo_as_the_output_is_refused_and_stays_a_fifo(capsys, tmp_path, command):
    suffix = {"render": ".png", "export-html": ".html", "animate": ".gif"}[command[0]]
    fifo = tmp_path / f"out{suffix}"
    os.mkfifo(fifo)
    status, _, err = run(capsys, *command, str(fifo))
    assert status == 2 and one_line(err).endswith(
        f"-o: {fifo.name}: cannot be written (it is a FIFO, expected a regular file or a new name)"
    )
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert [p.name for p in tmp_path.iterdir()] == [fifo.name]


@pytest.mark.skipif(not hasattr(os, "geteuid") or os.geteuid() != 0, reason="mknod needs root")
def test_a_device_node_as_the_output_is_refused_and_stays_a_device(capsys, tmp_path):
    device = tmp_path / "out.png"
    os.mknod(device, stat.S_IFCHR | 0o600, os.makedev(1, 3))
    status, _, err = run(capsys, "render", "--model", "die", "-o", str(device))
    assert status == 2 and "it is a character device, expected a regular file" in one_line(err)
    assert stat.S_ISCHR(os.lstat(device).st_mode)


def test_an_output_through_a_symlink_writes_the_file_it_leads_to(capsys, tmp_path):
    real = tmp_path / "pages" / "lesson.html"
    real.parent.mkdir()
    real.write_text("old", encoding="utf-8")
    link = tmp_path / "lesson.html"
    os.symlink(real, link)
    status, _, _ = run(capsys, *_OUTPUTS[1], str(link))
    assert status == 0 and link.is_symlink()
    assert real.read_text(encoding="utf-8").startswith("<!DOCTYPE html>")


@pytest.mark.parametrize(("option", "value"), [("--to", "1e308"), ("--from", "-1e308")])
def test_an_animation_angle_beyond_360_is_one_line_naming_the_option(
    capsys, tmp_path, option, value
):
    out = tmp_path / "turn.gif"
    status, _, err = run(
        capsys, "animate", "--model", "die", "--direction", "1,1,1", option, value, "-o", str(out)
    )
    assert status == 2 and one_line(err).endswith(
        f"{option}: expected -360 to 360 degrees, got {float(value):g}"
    )
    assert not out.exists()


def test_export_html_with_a_lesson_and_only_a_point_keeps_the_lessons_direction(capsys, tmp_path):
    path = tmp_path / "lesson.json"
    save_lesson(Lesson(point=(1.0, 2.0, 3.0), direction=(0.0, 1.0, 1.0), model="die"), path)
    out = tmp_path / "lesson.html"
    status, _, err = run(capsys, "export-html", str(path), "--point", "0,0,0", "-o", str(out))
    assert status == 0 and err == "" and out.is_file()
    args = build_parser().parse_args(["export-html", str(path), "--point", "4,5,6", "-o", "x"])
    lesson = lesson_from_arguments(args)
    assert lesson.point == (4.0, 5.0, 6.0) and lesson.direction == (0.0, 1.0, 1.0)
    args = build_parser().parse_args(["export-html", str(path), "--direction", "1,0,0", "-o", "x"])
    lesson = lesson_from_arguments(args)
    assert lesson.point == (1.0, 2.0, 3.0) and lesson.direction == (1.0, 0.0, 0.0)


@pytest.mark.parametrize(
    ("command", "option", "value", "output"),
    [
        ("render", "--point", "1e7,0,0", "a.png"),
        ("animate", "--direction", "1e7,1,1", "a.gif"),
        ("export-html", "--point", "-2e6,0,0", "a.html"),
    ],
)
def test_an_axis_beyond_a_lessons_limits_is_refused_naming_the_option(
    capsys, tmp_path, command, option, value, output
):
    # freerot accepts coordinates up to 1e300, a lesson up to 1e6: what is drawn is a lesson.
    lesson = tmp_path / "lesson.json"
    save_lesson(Lesson(model="die"), lesson)
    arguments = [str(lesson)] if command == "export-html" else ["--lesson", str(lesson)]
    target = tmp_path / output
    status, _, err = run(capsys, command, *arguments, option, value, "-o", str(target))
    line = one_line(err)
    assert status == 2, line
    assert line.startswith(f"freerot {command}: error: {option}: "), line
    assert "expected a number from -1e+06 to 1e+06" in line, line
    assert not target.exists()


@pytest.mark.parametrize("step", ["²", "1²", "⁵"])
def test_a_swap_of_a_digit_int_cannot_read_names_what_swap_expects(capsys, tmp_path, step):
    # "²" passes str.isdigit() but not int(): the refusal must still say what --swap takes.
    status, _, err = run(
        capsys, "export-html", "--angle", "30", "--swap", step, "-o", str(tmp_path / "a.html")
    )
    line = one_line(err)
    assert status == 2 and "expected a whole step number K" in line, line
    assert not (tmp_path / "a.html").exists()


@pytest.mark.skipif(not os.path.isdir("/proc/self"), reason="no /proc on this system")
def test_a_quiz_into_a_folder_that_takes_no_file_is_one_line_and_status_2(capsys):
    status, _, err = run(
        capsys, "quiz", "--kind", "land", "--count", "3", "-o", "/proc/freerot-quiz.xml"
    )
    line = one_line(err)
    assert status == 2 and line.startswith("freerot quiz: error: -o: freerot-quiz.xml: cannot be")
