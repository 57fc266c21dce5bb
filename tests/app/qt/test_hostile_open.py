"""File > Open with a hostile lesson: a dialog says why, the open lesson stays, nothing blocks.

Across modules: ``app.core.lesson``'s refusals shown by ``app.qt.documents`` in
the window, with ``app.qt.state`` left as it was.
"""

import json
import os

from app.core.lesson import Lesson, save_lesson


def test_hostile_lessons_open_a_dialog_and_keep_the_lesson(window, tmp_path, errors):
    before = window.state.lesson
    digits = tmp_path / "digits.json"
    data = Lesson().to_dict()
    digits.write_text(json.dumps(data).replace("30.0", "9" * 400), encoding="utf-8")
    surrogate = tmp_path / "surrogate.json"
    surrogate.write_text(json.dumps(data).replace("Untitled lesson", "\\ud800"), encoding="utf-8")
    paths = [digits, surrogate, tmp_path, tmp_path / ("n" * 5000 + ".json")]
    if hasattr(os, "mkfifo"):
        os.mkfifo(tmp_path / "pipe.json")
        paths.append(tmp_path / "pipe.json")
    for path in paths:
        assert not window.document.open(str(path))
    assert window.state.lesson == before
    assert [title for title, _ in errors] == ["The lesson cannot be opened"] * len(paths)
    messages = [message for _, message in errors]
    assert messages[0].startswith("angle_degrees: expected a number from -360 to 360")
    assert messages[1].startswith("title: expected text that can be saved")
    assert "expected a regular file, got a folder" in messages[2]
    assert "the name is too long" in messages[3]
    assert all(len(message) < 250 and "\n" not in message for message in messages)


def test_a_lesson_that_opens_can_be_saved(window, tmp_path, errors):
    path = tmp_path / "l.json"
    save_lesson(Lesson(title="标题 ✓", angle=-360.0), path)
    assert window.document.open(str(path))
    assert window.document.save()
    assert not errors
