"""Each window's own palette, theme, language, clock and formula images: none seen by another."""

from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import QVBoxLayout, QWidget

from app.core.palette import CLASSIC, DEFAULT
from app.qt.context import AppContext
from app.qt.controls.formula import FormulaLabel
from app.qt.controls.updates import pacer_of
from app.qt.widgets.errata_panel import ErrataPanel, ErratumView


def test_two_contexts_keep_their_own_palette_theme_and_language(qapp):
    first, second = AppContext(), AppContext()
    told = []
    second.colours.changed.connect(told.append)
    try:
        first.colours.use(CLASSIC)
        first.theme.apply("dark")
        assert first.translations.install("zh_CN")
        assert (first.colours.current, first.theme.name, first.translations.language) == (
            CLASSIC,
            "dark",
            "zh_CN",
        )
        assert second.colours.current is DEFAULT and told == []
        assert second.theme.name == "system"
        assert second.translations.language == "en"
    finally:
        first.theme.apply("system")
        first.close()


def test_a_panel_follows_only_the_palette_it_was_given(qtbot, state):
    mine, other = AppContext(), AppContext()
    panel = ErrataPanel(state, colours=mine.colours)
    qtbot.addWidget(panel)
    views = panel.findChildren(ErratumView)
    other.colours.use(CLASSIC)
    assert all(DEFAULT.wrong_ink in view.printed_word.text() for view in views)
    assert CLASSIC.wrong_ink not in panel.wrong_ghost.styleSheet()
    mine.colours.use(CLASSIC)
    assert all(CLASSIC.wrong_ink in view.printed_word.text() for view in views)
    assert CLASSIC.wrong_ink in panel.wrong_ghost.styleSheet()


def test_a_closed_context_takes_its_translation_out_of_the_application(qapp):
    context = AppContext()
    context.translations.install("zh_CN")
    chinese = QCoreApplication.translate("ThemeMenu", "Dark")
    assert chinese != "Dark"
    context.close()
    assert QCoreApplication.translate("ThemeMenu", "Dark") == "Dark"
    assert context.translations.language == "en"


def _window_with_panel(qtbot):
    window = QWidget()
    panel = QWidget()
    QVBoxLayout(window).addWidget(panel)
    qtbot.addWidget(window)
    return window, panel


def test_each_window_keeps_its_own_redraw_clock(qtbot):
    (first, first_panel), (second, second_panel) = (_window_with_panel(qtbot) for _ in range(2))
    clock = pacer_of(first_panel)
    assert pacer_of(first) is clock and pacer_of(first_panel) is clock
    assert pacer_of(second_panel) is not clock
    assert clock.parent() is first and pacer_of(second_panel).parent() is second


def test_a_formula_is_kept_in_its_own_windows_folder(qtbot, tmp_path):
    folders = [tmp_path / "first", tmp_path / "second"]
    windows = []
    for folder in folders:
        window, _ = _window_with_panel(qtbot)
        AppContext(folder, parent=window)
        windows.append(window)
    label = FormulaLabel(r"$\theta$", parent=windows[0].layout().itemAt(0).widget())
    assert AppContext.of(label) is windows[0].findChild(AppContext)
    label.ensure_drawn()
    assert label.drawn and len(list(folders[0].glob("*.png"))) == 1
    assert not folders[1].exists()
    # A label in no window keeps its formula in memory only.
    assert AppContext.of(FormulaLabel()) is None


def test_two_windows_draw_in_their_own_palettes(qtbot, window, tmp_path):
    from PySide6.QtCore import QSettings
    from PySide6.QtWidgets import QMessageBox

    from app.core.lesson import Lesson
    from app.qt import colours
    from app.qt.state import RotationState
    from app.qt.window import MainWindow

    settings = QSettings(str(tmp_path / "other.ini"), QSettings.Format.IniFormat)
    settings.setValue(colours.SETTING, True)
    other = MainWindow(RotationState(Lesson()), settings)
    try:

        def printed_inks(main_window):
            views = main_window.errata_panel.findChildren(ErratumView)
            return {
                palette.name
                for view in views
                for palette in (DEFAULT, CLASSIC)
                if palette.wrong_ink in view.printed_word.text()
            }

        assert other.context.colours.current is CLASSIC and printed_inks(other) == {"classic"}
        assert window.context.colours.current is DEFAULT and printed_inks(window) == {"default"}
        window.classic_colours.trigger()
        other.classic_colours.trigger()
        assert printed_inks(window) == {"classic"} and printed_inks(other) == {"default"}
    finally:
        other.document.ask_to_save = lambda: QMessageBox.StandardButton.Discard
        other.close()


def test_a_closed_context_stops_its_own_waiting_reader_and_not_anothers(qtbot):
    import psutil

    from app.qt.loader import ModelLoader
    from tests.app.qt.test_loader import _gone

    contexts = [AppContext(), AppContext()]
    loaders = [ModelLoader(processes=context.readers) for context in contexts]
    for loader in loaders:
        loader.warm_delay_ms = 0
        loader.warm_up()
    qtbot.waitUntil(
        lambda: all(loader.waiting_pid is not None for loader in loaders), timeout=10000
    )
    mine, other = (loader.waiting_pid for loader in loaders)
    try:
        contexts[0].close()
        assert _gone(mine), "the closed context's reader ends"
        # Stopping a reader kills and waits for it: had it stopped, it would be gone by now.
        assert psutil.pid_exists(other), "the other context's reader waits on"
        assert psutil.Process(other).status() != psutil.STATUS_ZOMBIE
    finally:
        for loader in loaders:
            loader.stop_waiting()
        contexts[1].close()
