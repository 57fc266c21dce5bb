import json

import numpy as np

from app.qt.web_page import export_web_page
from tests.app.core.paper_factors import right


def page_data(path):
    text = path.read_text(encoding="utf-8")
    start = text.index('type="application/json">') + len('type="application/json">')
    return json.loads(text[start : text.index("</script>", start)])


def test_file_export_web_page_writes_the_lesson_as_the_window_shows_it(window, tmp_path):
    action = next(a for a in window.menus["File"].actions() if a.text() == "Export &web page…")
    target = tmp_path / "lesson.html"
    window.document.choose_save_path = lambda suggested, file_filter: str(target)
    window.state.set_angle(75.0)
    action.trigger()
    data = page_data(target)
    assert data["angle"] == 75.0
    assert data["point"] == [0.2, 0.0, 0.0]
    # The camera the user left the scene at goes with the page.
    position = data["camera"][0]
    assert position == list(window.scene.camera()[0])


def test_a_failed_web_export_says_why(window, tmp_path):
    errors = []
    window.document.show_error = lambda title, message: errors.append((title, message))
    (tmp_path / "folder.html").mkdir()
    assert not export_web_page(window.document, str(tmp_path / "folder.html"))
    assert errors == [
        ("The web page cannot be exported", "folder.html: expected a file, got a folder")
    ]
    assert not export_web_page(window.document, str(tmp_path / "page.txt"))
    assert "expected a .html file, got .txt" in errors[-1][1]
    assert not (tmp_path / "page.txt").exists()


def test_cancelling_the_dialog_writes_nothing(window, tmp_path):
    window.document.choose_save_path = lambda suggested, file_filter: None
    assert not export_web_page(window.document)
    assert list(tmp_path.iterdir()) == []


def test_the_page_carries_the_second_turn_the_scene_draws_and_its_wrong_order(window, tmp_path):
    action = next(a for a in window.menus["File"].actions() if a.text() == "Export &web page…")
    target = tmp_path / "two.html"
    window.document.choose_save_path = lambda suggested, file_filter: str(target)
    window.state.set_axis((1.0, -2.0, 0.5), (1.0, 2.0, 3.0))
    panel = window.two_turns
    panel.show()
    panel.angle.setValue(70.0)
    window.menu_bar.mistakes.actions["turn-order"].trigger()
    assert window.state.lesson.mistake == "turn-order"
    action.trigger()
    data = page_data(target)
    assert data["mistake"]["name"] == "turn-order"
    second = panel.second_axis()
    expected = right(second.point, second.direction, 70.0)
    np.testing.assert_allclose(data["second"]["matrix"], expected, atol=1e-12)
    # Closed, the panel's turn no longer goes with a page, nor the mistake that needs it.
    panel.keep.setChecked(False)
    panel.close()
    action.trigger()
    data = page_data(target)
    assert data["second"] is None and data["mistake"] is None
