"""The lesson value and its JSON form."""

import json
import os
import re
import signal
import subprocess
import sys
import time

import pytest

from app.core.lesson import Lesson, LessonError, ViewOptions, load_lesson, save_lesson


def test_the_step_fraction_and_the_wrong_ghost_round_trip():
    lesson = Lesson(step=3, fraction=0.25, view=ViewOptions(wrong_ghost=True, orbit=False))
    assert Lesson.from_dict(lesson.to_dict()) == lesson


def test_older_lessons_without_the_new_fields_get_their_defaults():
    data = Lesson().to_dict()
    del data["derivation"]["fraction"]
    del data["view"]["wrong_ghost"]
    lesson = Lesson.from_dict(data)
    assert lesson.fraction == 1.0 and lesson.view.wrong_ghost is False


def test_a_fraction_outside_0_to_1_is_refused():
    data = Lesson().to_dict()
    data["derivation"]["fraction"] = 1.5
    with pytest.raises(
        LessonError, match=r"derivation.fraction: expected a number from 0 to 1, got 1.5"
    ):
        Lesson.from_dict(data)


FULL = Lesson(
    point=(1.5, -2.0, 0.25),
    direction=(0.0, 3.0, 4.0),
    angle=-135.5,
    model="die",
    method="frame",
    step=4,
    orbit_point=(0.5, 0.5, 0.5),
    view=ViewOptions(ghost=False, frame=False),
    title="Lesson 3: the frame method",
    camera=((4.0, -5.0, 3.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
    camera_view="iso",
    probe_point=(0.25, -1.0, 2.0),
)


def test_save_then_open_gives_an_equal_lesson(tmp_path):
    path = tmp_path / "lesson.json"
    save_lesson(FULL, path)
    assert load_lesson(path) == FULL
    data = json.loads(path.read_text(encoding="utf-8"))
    assert (data["format"], data["version"]) == ("freerot-lesson", 1)
    assert data["camera"]["view_up"] == [0.0, 0.0, 1.0]


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda d: d.update(version=2), "version: expected 1, got 2"),
        (lambda d: d.update(version=True), "version: expected the whole number 1, got True"),
        (lambda d: d.update(format="other"), "format: expected 'freerot-lesson', got 'other'"),
        (
            lambda d: d["axis"].update(point=[1, "2", 3]),
            "axis.point\\[1\\]: expected a number, got '2'",
        ),
        (lambda d: d["axis"].update(direction=[0, 0, 0]), "axis.direction: expected a nonzero"),
        (lambda d: d.update(angle_degrees=None), "angle_degrees: expected a number, got None"),
        (lambda d: d["view"].update(ghost="yes"), "view.ghost: expected true or false, got 'yes'"),
        (lambda d: d.update(camera=[1, 2]), "camera: expected an object or null, got a list"),
        (
            lambda d: d.update(
                camera={"position": [0, 0, 0], "focal_point": [0, 0, 0], "view_up": [0, 0, 1]}
            ),
            "camera: expected a position apart from the focal point",
        ),
        (lambda d: d["derivation"].update(step=2.5), "derivation.step: expected a whole number"),
        (
            lambda d: d.update(camera_view="top"),
            "camera_view: expected one of axis, x, y, z, iso or null, got 'top'",
        ),
        (
            lambda d: d.update(camera_view=["axis"]),
            "camera_view: expected one of axis, x, y, z, iso or null, got a list",
        ),
        (
            lambda d: d.update(probe_point=[0, 0, 1e7]),
            "probe_point\\[2\\]: expected a number from -1e\\+06 to 1e\\+06, got 10000000",
        ),
        (lambda d: d.update(probe_point=[0, 0]), "probe_point: expected a list of 3 numbers"),
        (
            lambda d: d.update(title={"a": {"b": {"c": {"d": {"e": {"f": {"g": {"h": 1}}}}}}}}),
            "nesting",
        ),
    ],
)
def test_a_bad_lesson_is_refused_naming_the_field(tmp_path, change, message):
    data = FULL.to_dict()
    change(data)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    with pytest.raises(LessonError, match=message.replace("(", r"\(").replace(")", r"\)")):
        load_lesson(path)


def test_nan_and_garbage_files_are_refused(tmp_path):
    path = tmp_path / "nan.json"
    path.write_text(json.dumps(FULL.to_dict()).replace("-135.5", "NaN"), encoding="utf-8")
    with pytest.raises(LessonError, match=r"angle_degrees: expected a finite number, got NaN"):
        load_lesson(path)
    path.write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(LessonError, match="expected UTF-8 JSON text"):
        load_lesson(path)
    path.write_text("[" * 100000, encoding="utf-8")
    with pytest.raises(LessonError, match=r"levels of nesting|not JSON"):
        load_lesson(path)


SAVER = """
import sys
from app.core.lesson import Lesson, save_lesson
path = sys.argv[1]
index = 0
print("ready", flush=True)
while True:
    index += 1
    save_lesson(Lesson(title="version " + str(index) + " " + "x" * 20000), path)
"""


def test_a_save_killed_at_any_moment_leaves_a_whole_lesson(tmp_path):
    path = tmp_path / "lesson.json"
    save_lesson(FULL, path)
    for attempt in range(12):
        saver = subprocess.Popen(
            [sys.executable, "-c", SAVER, str(path)], stdout=subprocess.PIPE, text=True
        )
        assert saver.stdout.readline().strip() == "ready"
        # Not a wait for anything: the kill is meant to land at a different moment of the
        # save each time, and the saver says nothing between its writes.
        time.sleep(0.01 + 0.013 * attempt)
        saver.send_signal(signal.SIGKILL)
        saver.wait(timeout=30)
        saver.stdout.close()
        lesson = load_lesson(path)
        assert lesson == FULL or lesson.title.startswith("version "), attempt
    leftovers = [p.name for p in tmp_path.iterdir() if p.name != "lesson.json"]
    assert all(name.startswith(".lesson.") for name in leftovers)
    assert os.path.getsize(path) > 0


def test_the_parallel_projection_and_coordinates_toggles_are_kept_and_old_files_load():
    lesson = Lesson(view=ViewOptions(parallel=True, coordinates=True))
    assert Lesson.from_dict(lesson.to_dict()) == lesson
    old = Lesson().to_dict()
    del old["view"]["parallel"], old["view"]["coordinates"]
    loaded = Lesson.from_dict(old)
    assert not loaded.view.parallel and not loaded.view.coordinates


def test_lessons_from_before_the_named_view_and_the_probe_point_load_with_none():
    old = FULL.to_dict()
    del old["camera_view"], old["probe_point"]
    loaded = Lesson.from_dict(old)
    assert loaded.camera_view is None and loaded.probe_point is None
    assert loaded == FULL.replace(camera_view=None, probe_point=None)


def test_save_refuses_what_open_would_refuse_and_writes_nothing(tmp_path):
    target = tmp_path / "far.json"
    for lesson, field in [
        (Lesson(direction=(2e6, 1e6, 0.0)), "axis.direction[0]: expected a number from -1e+06"),
        (Lesson(angle=1e308), "angle_degrees: expected a number from -360 to 360"),
        (Lesson(model="two\nlines"), "model: expected one line"),
        (Lesson(camera=((1e10, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0))), "camera.position"),
    ]:
        with pytest.raises(LessonError, match=re.escape(f"far.json: cannot be saved ({field}")):
            save_lesson(lesson, target)
        assert list(tmp_path.iterdir()) == []


def test_a_model_file_whose_name_is_not_utf8_is_saved_and_opened_again(tmp_path):
    # os.fsdecode gives the byte 0xe9 of a Latin-1 name as the lone surrogate U+DCE9.
    lesson = Lesson(model=os.fsdecode(os.fsencode(tmp_path) + b"/caf\xe9.obj"), title="Café")
    save_lesson(lesson, tmp_path / "lesson.json")
    assert load_lesson(tmp_path / "lesson.json") == lesson
    with pytest.raises(LessonError, match="title: expected text that can be saved"):
        save_lesson(lesson.replace(title="bad \udce9 title"), tmp_path / "lesson.json")


def test_the_mistake_shown_is_saved_and_opened_again(tmp_path):
    lesson = Lesson(mistake="ry-sign")
    path = tmp_path / "mistake.json"
    save_lesson(lesson, path)
    assert json.loads(path.read_text(encoding="utf-8"))["mistake"] == "ry-sign"
    assert load_lesson(path) == lesson


def test_a_lesson_file_from_before_the_mistakes_opens_with_none(tmp_path):
    data = Lesson().to_dict()
    del data["mistake"]
    path = tmp_path / "old.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    assert load_lesson(path).mistake is None


@pytest.mark.parametrize("bad", ["bogus", "", 3, ["origin"], "x" * 40_000])
def test_an_unknown_mistake_is_refused_naming_the_names_expected(tmp_path, bad):
    data = Lesson().to_dict()
    data["mistake"] = bad
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    with pytest.raises(LessonError) as raised:
        load_lesson(path)
    message = str(raised.value)
    assert message.startswith("mistake: expected one of origin, swapped-translations, inverse")
    assert "turn-order or null, got " in message
    assert len(message) < 400


def test_a_lesson_with_an_unknown_mistake_cannot_be_saved(tmp_path):
    path = tmp_path / "never.json"
    with pytest.raises(LessonError, match="cannot be saved \\(mistake: expected one of"):
        save_lesson(Lesson(mistake="bogus"), path)
    assert not path.exists()


def test_swapped_steps_round_trip_and_a_lesson_in_order_is_written_as_before(tmp_path):
    path = tmp_path / "swapped.freerot"
    save_lesson(Lesson(swapped=3), path)
    assert load_lesson(path) == Lesson(swapped=3)
    assert json.loads(path.read_text())["derivation"]["swapped"] == 3
    assert "swapped" not in Lesson().to_dict()["derivation"]
    assert Lesson.from_dict(Lesson().to_dict()).swapped == 0


@pytest.mark.parametrize(
    ("method", "swapped", "expected"),
    [
        ("composite", 7, "1 to 6, got 7"),
        ("frame", 5, "1 to 4, got 5"),
        ("composite", -1, "got -1"),
        ("composite", 2.0, "got 2.0"),
        ("composite", True, "got True"),
        ("composite", "2", "got '2'"),
    ],
)
def test_a_swap_with_no_next_step_is_refused_naming_the_field(method, swapped, expected):
    data = Lesson(method=method).to_dict()
    data["derivation"]["swapped"] = swapped
    with pytest.raises(LessonError, match=r"derivation\.swapped: expected 0 or a step from") as e:
        Lesson.from_dict(data)
    assert expected in str(e.value)
