"""The interface in Simplified Chinese: every visible menu entry, button and label translated."""

import re

import pytest
from PySide6.QtCore import QSettings
from PySide6.QtWidgets import QAbstractButton, QApplication, QLabel, QMenu, QMessageBox, QTabBar

from app.core.lesson import Lesson
from app.qt import i18n
from app.qt.controls.formula import FormulaLabel
from app.qt.state import RotationState

#: Ideographs and the full-width punctuation that goes with them.
CHINESE = re.compile(r"[\u3000-\u303f\u4e00-\u9fff\uff00-\uffef]")
#: Words that stay as they are in any language: names, units, and the functions of formulas.
ALLOWED = {
    "NumPy", "LaTeX", "freerot", "PNG", "GIF", "MP4", "Esc", "Shift", "Space", "Page", "Up",
    "Down", "cos", "sin", "det", "atan", "atan2", "sgn", "sqrt", "rad", "Rx", "Ry", "Rz", "XYZ",
    "XZ", "XY", "json", "gif", "mp4", "png", "ε", "English", "max",
}  # fmt: skip
#: A word: two or more Latin letters in a row, not part of a symbol such as v2 or Rz.
WORD = re.compile(r"[A-Za-z]{2,}[0-9]*")


def untranslated(text: str) -> bool:
    """Whether ``text`` is English a reader of Chinese would have to read."""
    plain = re.sub(r"<[^>]+>", " ", text).replace("&nbsp;", " ").replace("&", "")
    if CHINESE.search(plain):
        return False
    return any(word not in ALLOWED for word in WORD.findall(plain))


def _menu_texts(menu: QMenu):
    for action in menu.actions():
        if action.isSeparator() or not action.isVisible():
            continue
        yield f"menu {menu.title()!r}", action.text()
        if action.menu() is not None:
            yield from _menu_texts(action.menu())


def _visible_texts(window):
    for action in window.menuBar().actions():
        yield "menu bar", action.text()
        yield from _menu_texts(action.menu())
    for widget in window.findChildren(QLabel) + window.findChildren(QAbstractButton):
        # A formula not yet painted shows its LaTeX source: mathematics in any language.
        if isinstance(widget, FormulaLabel):
            continue
        if widget.isVisible() and widget.text():
            yield type(widget).__name__, widget.text()
    for bar in window.findChildren(QTabBar):
        for index in range(bar.count()):
            yield "tab", bar.tabText(index)
    for dock in window.docks.values():
        yield "dock", dock.windowTitle()


@pytest.fixture
def chinese_window(qtbot, tmp_path):
    from app.qt.window import MainWindow

    settings = QSettings(str(tmp_path / "settings.ini"), QSettings.Format.IniFormat)
    settings.setValue(i18n.SETTING, "zh_CN")
    window = MainWindow(
        RotationState(Lesson(point=(0.2, 0.0, 0.0), direction=(1, 1, 1), angle=60)), settings
    )
    window.resize(1600, 1000)
    window.show()
    qtbot.waitExposed(window)
    yield window
    window.document.ask_to_save = lambda: QMessageBox.StandardButton.Discard
    window.close()


def test_every_visible_string_is_chinese(chinese_window, qtbot):
    window = chinese_window
    assert window.context.translations.language == "zh_CN"
    found = []
    for step in (0, 3):
        window.state.set_step(step)
        for name in ("steps", "frame", "plane", "errata", "practice"):
            window.docks[name].raise_()
            for bottom in ("matrix", "compare"):
                window.docks[bottom].raise_()
                QApplication.processEvents()
                found += [
                    (where, text)
                    for where, text in _visible_texts(window)
                    # The status bar names the OpenGL driver in the driver's own words.
                    if untranslated(text.split("OpenGL:")[0])
                ]
    assert sorted(set(found)) == [], "\n".join(f"{w}: {t!r}" for w, t in sorted(set(found)))
    assert window.scene.caption_text(window.state.lesson.replace(step=3)).startswith("第 3 步")
    assert window.scene.caption_font.endswith((".ttc", ".ttf", ".otf"))
    assert "wqy" in window.scene.caption_font or "CJK" in window.scene.caption_font


def test_the_language_menu_remembers_the_choice(chinese_window):
    menu = chinese_window.language_menu
    assert menu.language_actions["zh_CN"].isChecked()
    said = []
    menu.choose("en", ask=said.append)
    assert menu.settings.value(i18n.SETTING) == "en"
    assert said == ["The interface will be in English the next time freerot starts."]


def test_library_text_keeps_the_numbers():
    template, numbers = i18n.template("Turn back about Y by −β = 35.26°; Ry(−β) = Ry(β)ᵀ.")
    assert template == "Turn back about Y by −β = %1°; Ry(−β) = Ry(β)ᵀ."
    assert numbers == ["35.26"]
    assert i18n.tr_args("%1 of %2, %1", "a", "b") == "a of b, a"


def test_library_text_writes_a_true_minus_but_leaves_exponents_and_words():
    shown = i18n.library_text("Turn about the Y axis by β = -35.26°, from -1e+06 to 1e-06 (x-1)")
    assert shown == "Turn about the Y axis by β = −35.26°, from −1e+06 to 1e-06 (x-1)"


def test_an_unknown_language_is_refused():
    with pytest.raises(ValueError, match="expected one of en, zh_CN, got 'fr'"):
        i18n.Translations().install("fr")


def _dialog_texts(dialog):
    yield "title", dialog.windowTitle()
    for widget in dialog.findChildren(QLabel) + dialog.findChildren(QAbstractButton):
        if isinstance(widget, FormulaLabel):
            continue
        if widget.isVisible() and widget.text():
            yield type(widget).__name__, widget.text()


def test_the_screw_dialogs_about_and_undo_are_chinese(chinese_window, qtbot):
    window = chinese_window
    found = []
    window.two_turns.show()
    qtbot.waitExposed(window.two_turns)
    found += [(w, t) for w, t in _dialog_texts(window.two_turns) if untranslated(t)]
    window.two_turns.close()
    dialog = window.matrix_to_axis
    dialog.show()
    qtbot.waitExposed(dialog)
    for text in ("1 0 0 0\n0 0 -1 0\n0 1 0 2\n0 0 0 1", "1 0 0 1\n0 1 0 0\n0 0 1 0\n0 0 0 1"):
        dialog.matrix.setPlainText(text)
        dialog.read()
        found += [(w, t) for w, t in _dialog_texts(dialog) if untranslated(t)]
    dialog.take_lesson()
    found += [(w, t) for w, t in _dialog_texts(dialog) if untranslated(t)]
    dialog.close()
    about = window.show_about()
    qtbot.waitExposed(about)
    found += [(w, t) for w, t in _dialog_texts(about) if untranslated(t.split("OpenGL")[0])]
    about.close()
    window.state.set_angle(30.0)
    found += [("undo", window.history.stack.undoText())]
    found = [(w, t) for w, t in found if untranslated(t)]
    assert sorted(set(found)) == [], "\n".join(f"{w}: {t!r}" for w, t in sorted(set(found)))


def test_the_scenes_own_words_are_chinese(chinese_window):
    window = chinese_window
    window.state.set_step(2)
    QApplication.processEvents()
    words = {key: window.scene.labels.actor(key).GetInput() for key in ("fixed_0", "ghost_0")}
    words["guide_0"] = window.scene.labels.actor("guide_0").GetInput()
    assert words == {"fixed_0": "不动点", "ghost_0": "起始", "guide_0": "XZ 平面"}
