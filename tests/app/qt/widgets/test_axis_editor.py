"""The axis editor on a bare RotationState: edits, refusals, presets and exact fields."""

import freerot as fr
from app.qt.widgets.axis_editor import AxisEditor


def test_axis_editor_sends_edits_to_the_state(qtbot, state):
    editor = AxisEditor(state)
    qtbot.addWidget(editor)
    editor.direction.boxes[0].setValue(2.0)
    assert state.lesson.direction == (2.0, 1.0, 1.0)
    editor.point.boxes[2].setValue(-1.5)
    assert state.lesson.point == (0.0, 0.0, -1.5)


def test_axis_editor_refuses_a_zero_direction_inline(qtbot, state):
    editor = AxisEditor(state)
    qtbot.addWidget(editor)
    editor.show()
    state.set_axis((0, 0, 0), (0, 0, 1))
    before = state.lesson
    editor.direction.boxes[2].setValue(0.0)
    assert state.lesson == before
    assert editor.message.isVisible()
    assert "Direction c: expected a nonzero vector" in editor.message.text()
    assert "last valid axis is kept" in editor.message.text()
    editor.direction.boxes[0].setValue(1.0)
    assert not editor.message.isVisible()
    assert state.lesson.direction == (1.0, 0.0, 0.0)


def test_axis_editor_follows_the_state_and_shows_the_unit_direction(qtbot, state):
    editor = AxisEditor(state)
    qtbot.addWidget(editor)
    state.set_axis((1, 2, 3), (0, 3, 4))
    assert editor.point.value() == (1.0, 2.0, 3.0)
    assert editor.direction.value() == (0.0, 3.0, 4.0)
    assert editor.unit.text() == "unit c = (0.0000, 0.6000, 0.8000)"


def test_axis_presets_and_two_points(qtbot, state):
    editor = AxisEditor(state)
    qtbot.addWidget(editor)
    editor.preset_buttons["Y"].click()
    assert state.lesson.direction == (0.0, 1.0, 0.0)
    assert editor.apply_two_points((1, 0, 0), (1, 0, 2))
    assert state.lesson.point == (1.0, 0.0, 0.0)
    assert not editor.apply_two_points((1, 0, 0), (1, 0, 0))
    assert "Point q: expected a point different from p" in editor.message.text()


def test_a_typed_direction_of_1e_minus_9_reaches_the_library_exactly(qtbot, state, monkeypatch):
    editor = AxisEditor(state)
    qtbot.addWidget(editor)
    editor.show()
    reached = []
    original = fr.Axis.__init__

    def spy(self, point, direction):
        reached.append(tuple(direction))
        original(self, point, direction)

    monkeypatch.setattr(fr.Axis, "__init__", spy)
    for box, text in zip(editor.direction.boxes, ("1e-9", "0", "1"), strict=True):
        box.setFocus()
        box.selectAll()
        qtbot.keyClicks(box, text)
        qtbot.keyClick(box, "\r")
    assert state.lesson.direction == (1e-9, 0.0, 1.0)
    assert (1e-9, 0.0, 1.0) in reached
    assert editor.direction.boxes[0].text() == "1e−9"
    assert state.axis.direction[0] == 1e-9, "not rounded to 0 on the way"


def test_exact_fields_keep_seventeen_digits_and_step_cleanly(qtbot, state):
    editor = AxisEditor(state)
    qtbot.addWidget(editor)
    box = editor.point.boxes[0]
    box.setValue(0.30000000000000004)
    assert box.value() == 0.30000000000000004 and box.text() == "0.30000000000000004"
    assert state.lesson.point[0] == 0.30000000000000004
    box.setValue(0.2)
    box.stepBy(1)
    assert box.text() == "0.3" and state.lesson.point[0] == 0.3
    box.setValue(-2.0)
    assert box.text() == "−2"
