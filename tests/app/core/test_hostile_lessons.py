"""Lessons from strangers: each hostile file is refused at once naming the field, or opens whole.

Across modules: ``app.core.lesson`` reading through ``app.core.safe_read`` and
saving through ``app.core.atomic``.
"""

import copy
import json
import os
import random
import re
import threading
import time
from pathlib import Path

import pytest

from app.core import atomic
from app.core.lesson import (
    ANGLE_LIMIT,
    Lesson,
    LessonError,
    ViewOptions,
    load_lesson,
    save_lesson,
)

FULL = Lesson(
    point=(1.5, -2.0, 0.25),
    direction=(0.0, 3.0, 4.0),
    angle=-135.5,
    model="die",
    method="frame",
    step=4,
    orbit_point=(0.5, 0.5, 0.5),
    view=ViewOptions(ghost=False, frame=False),
    title="Lesson 3",
    camera=((4.0, -5.0, 3.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
)


def refusal(tmp_path: Path, text: str) -> str:
    path = tmp_path / "hostile.json"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(LessonError) as caught:
        load_lesson(path)
    return str(caught.value)


def full_text(**replace: str) -> str:
    text = json.dumps(FULL.to_dict())
    for old, new in replace.items():
        assert old in text
        text = text.replace(old, new, 1)
    return text


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="this system cannot make a FIFO")
def test_a_fifo_is_refused_at_once_without_waiting_for_a_writer(tmp_path):
    fifo = tmp_path / "lesson.json"
    os.mkfifo(fifo)
    outcome: list[BaseException] = []
    reader = threading.Thread(target=lambda: outcome.append(_error(lambda: load_lesson(fifo))))
    reader.start()
    reader.join(timeout=5)
    if reader.is_alive():  # unblock the reader so the test run can end
        with open(fifo, "wb"):
            pass
        reader.join()
        pytest.fail("load_lesson blocked on a FIFO")
    assert isinstance(outcome[0], LessonError)
    assert str(outcome[0]) == "lesson.json: expected a regular file, got a FIFO (named pipe)"


def _error(call) -> BaseException | None:
    try:
        call()
    except BaseException as error:  # handed to the test to inspect
        return error
    return None


@pytest.mark.skipif(not os.path.exists("/dev/zero"), reason="no /dev/zero on this system")
def test_dev_zero_and_a_folder_are_refused_naming_their_kind(tmp_path):
    with pytest.raises(LessonError, match="zero: expected a regular file, got a character device"):
        load_lesson("/dev/zero")
    with pytest.raises(LessonError, match="expected a regular file, got a folder"):
        load_lesson(tmp_path)


def test_a_400_digit_integer_is_refused_naming_the_field_and_quoting_little(tmp_path):
    for digits in (400, 5000, 400_000):
        message = refusal(tmp_path, full_text(**{"-135.5": "9" * digits}))
        assert message.startswith("angle_degrees: expected a number from -360 to 360, got 999")
        assert f"a number of {digits} characters" in message and len(message) < 160


@pytest.mark.parametrize(
    ("replace", "message"),
    [
        ({"-135.5": "1e18"}, "angle_degrees: expected a number from -360 to 360, got 1e+18"),
        ({"-135.5": "1e400"}, "angle_degrees: expected a number from -360 to 360, got 1e400"),
        ({"[4.0, -5.0, 3.0]": "[4.0, -5.0, 1e308]"}, "camera.position[2]: expected a number"),
        ({"[0.5, 0.5, 0.5]": "[0.5, 1e308, 0.5]"}, "orbit_point[1]: expected a number from"),
        ({"[1.5, -2.0, 0.25]": "[1.5, -2.0, NaN]"}, "axis.point[2]: expected a finite number"),
        ({'"version": 1': '"version": 1.0'}, "version: expected the whole number 1, got 1.0"),
        ({'"title"': '"colour": 1, "title"'}, "colour: expected only the keys format, version"),
        ({'"ghost"': '"ghsot"'}, "view.ghsot: expected only the keys ghost"),
        ({'"step": 4': '"step": 4, "step": 0'}, "derivation.step: expected each key once"),
        ({'"title"': '"title": "a", "title"'}, "title: expected each key once"),
        ({'"Lesson 3"': '"\\ud800 lone"'}, "title: expected text that can be saved, got a lone"),
        ({'"die"': '"die\\nsecond line"'}, "model: expected one line without control characters"),
        ({'"step": 4': '"step": 4.0'}, "derivation.step: expected a whole number, got 4.0"),
        ({'"step": 4': '"step": 99'}, "derivation.step: expected 0 to 5, got 99"),
        ({'"axis": {': '"axis": {"u": 1, '}, "axis.u: expected only the keys point, direction"),
    ],
)
def test_each_bad_field_is_refused_by_its_path(tmp_path, replace, message):
    assert refusal(tmp_path, full_text(**replace)).startswith(message)


def test_a_refusal_quotes_at_most_80_characters_of_the_value(tmp_path):
    message = refusal(tmp_path, full_text(**{'"die"': json.dumps(["x" * 400_000])}))
    assert message.startswith("model: expected a non-empty text, got a list") and len(message) < 200
    message = refusal(tmp_path, full_text(**{'"frame"': json.dumps("y" * 400_000)}))
    assert message.startswith("derivation.method: expected one of") and len(message) < 200
    assert "\n" not in message


def test_the_limits_are_the_apps_own(tmp_path):
    edge = FULL.replace(angle=ANGLE_LIMIT, point=(1e6, -1e6, 0.0))
    path = tmp_path / "edge.json"
    save_lesson(edge, path)
    assert load_lesson(path) == edge
    text = path.read_text(encoding="utf-8").replace("1000000.0", "1000000.1", 1)
    assert refusal(tmp_path, text).startswith(
        "axis.point[0]: expected a number from -1e+06 to 1e+06"
    )


def test_a_lesson_larger_than_the_cap_is_refused_without_reading_it_all(tmp_path):
    path = tmp_path / "big.json"
    with open(path, "wb") as handle:
        handle.truncate(50 << 30)  # sparse: 50 GiB claimed, nothing on disk
    with pytest.raises(LessonError, match=r"big.json: too large, expected at most"):
        load_lesson(path)


def test_a_name_that_is_too_long_is_one_line(tmp_path):
    name = tmp_path / ("n" * 5000 + ".json")
    with pytest.raises(LessonError) as caught:
        load_lesson(name)
    message = str(caught.value)
    assert "the name is too long" in message and "\n" not in message and len(message) < 200


def test_a_lesson_with_a_lone_surrogate_cannot_reach_save(tmp_path):
    with pytest.raises(LessonError, match="cannot be saved"):
        save_lesson(FULL.replace(title="bad \udcff title"), tmp_path / "x.json")
    assert list(tmp_path.iterdir()) == []


def test_stale_temporaries_of_an_interrupted_save_are_removed_by_the_next_save(tmp_path):
    target = tmp_path / "lesson.json"
    old = time.time() - 3600
    stale = [tmp_path / ".lesson.abcd1234.freerot-tmp.json", tmp_path / ".lesson.k2j3h4g5.json"]
    fresh = tmp_path / ".lesson.zzzz9999.freerot-tmp.json"
    mine = [tmp_path / ".notes.abcd1234.txt", tmp_path / "lesson.abcd1234.freerot-tmp.json"]
    for path in [*stale, fresh, *mine]:
        path.write_text("partial", encoding="utf-8")
    for path in [*stale, *mine]:
        os.utime(path, (old, old))
    os.symlink(tmp_path / "elsewhere", tmp_path / ".link.abcd1234.freerot-tmp.json")
    save_lesson(FULL, target)
    left = sorted(p.name for p in tmp_path.iterdir())
    assert left == sorted(
        [target.name, fresh.name, ".link.abcd1234.freerot-tmp.json", *(p.name for p in mine)]
    )
    assert atomic.remove_stale_temporaries(target, now=time.time() + 120) == [fresh]


# The fuzz: mutations of valid lessons, each either a lesson that saves and reads back equal,
# or a LessonError that names a field.

_FIELD = re.compile(
    r"^(hostile\.json|lesson|format|version|title|model|angle_degrees|orbit_point(\[\d\])?|"
    r"camera_view|mistake|probe_point(\[\d\])?|"
    r"axis(\.\w+(\[\d\])?)?|derivation(\.\w+)?|view(\.\w+)?|camera(\.\w+(\[\d\])?)?|(\w+\.)?(extra|Title|\w+_)):"
)
_VALUES = [
    None, True, False, 0, -1, 1, 2, 7, 1.0, 0.5, -0.0, 359.9, 360.0, 360.0001, 1e6, 1e6 + 1,
    -1e308, 1e308, "", "x", "\udcff", "a\nb", "composite", "frame", [], [1, 2], [0, 0, 0],
    [1, 2, 3], [1, "2", 3], [1e308, 0, 0], {}, {"a": 1}, [[[[[[[[[[1]]]]]]]]]],
]  # fmt: skip
_RAW = ["NaN", "Infinity", "-Infinity", "1e400", "9" * 400, "1" * 5000, "1.0", "-0", "1E2"]


def _paths(data, prefix=()):
    yield prefix
    if isinstance(data, dict):
        for key, value in data.items():
            yield from _paths(value, (*prefix, key))
    elif isinstance(data, list):
        for index, value in enumerate(data):
            yield from _paths(value, (*prefix, index))


def _mutated(rng: random.Random) -> str:
    base = rng.choice([FULL, Lesson(), Lesson(camera=None, orbit_point=(1.0, 2.0, 3.0))])
    data = base.to_dict()
    for _ in range(rng.randint(1, 3)):
        path = rng.choice([p for p in _paths(data) if p])
        parent = data
        for part in path[:-1]:
            parent = parent[part]
        action = rng.random()
        if action < 0.15 and isinstance(parent, dict):
            del parent[path[-1]]
        elif action < 0.25 and isinstance(parent, dict):
            parent[rng.choice(["extra", "Title", path[-1] + "_"])] = 1
        else:
            parent[path[-1]] = copy.deepcopy(
                rng.choice([*_VALUES, f"@RAW{rng.randrange(len(_RAW))}@"])
            )
    text = json.dumps(data)
    text = re.sub(r'"@RAW(\d+)@"', lambda m: _RAW[int(m.group(1))], text)
    if rng.random() < 0.1:  # a key given twice
        text = text.replace('"model"', '"model": "die", "model"', 1)
    if rng.random() < 0.05:  # a cut file
        text = text[: rng.randrange(len(text))]
    return text


def test_fuzz_mutated_lessons_load_and_round_trip_or_are_refused_naming_a_field(tmp_path):
    rng = random.Random(14)
    path = tmp_path / "hostile.json"
    again = tmp_path / "again.json"
    outcomes = {"loaded": 0, "refused": 0}
    for _ in range(2000):
        path.write_text(_mutated(rng), encoding="utf-8", errors="surrogatepass")
        try:
            lesson = load_lesson(path)
        except LessonError as error:
            message = str(error)
            assert _FIELD.match(message), message
            assert "\n" not in message and len(message) < 400, message
            outcomes["refused"] += 1
            continue
        save_lesson(lesson, again)
        assert load_lesson(again) == lesson
        outcomes["loaded"] += 1
    assert outcomes["loaded"] > 100 and outcomes["refused"] > 1000, outcomes
