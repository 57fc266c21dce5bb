"""Presentation mode from the parts the window hands it, and its memory over many toggles."""

import gc
import resource
import sys

import pytest
from PySide6.QtGui import QColor, QPalette

from app.qt.presentation import DOCK_TYPE, INK_AND_PAPER
from app.qt.theme import is_dark


def _rss_mib():
    with open("/proc/self/statm") as handle:
        pages = int(handle.read().split()[1])
    return pages * resource.getpagesize() / 2**20


@pytest.fixture
def releases(monkeypatch):
    """The times the freed heap went back to the system, a while after each leave."""
    from app.qt import presentation

    released = []
    release = presentation._release_memory

    def counted():
        release()
        released.append(True)

    monkeypatch.setattr(presentation, "_release_memory", counted)
    return released


def _toggle(window, qtbot, times, releases):
    presentation = window.presentation
    leaves = len(releases)
    for _ in range(times):
        leaves += presentation.active
        presentation.toggle()
        # As a teacher's toggles come: each once the window has settled, been drawn and,
        # on entering, had its type fitted to the screen.
        qtbot.waitUntil(
            lambda: (
                not presentation.hold.holding
                and (bool(presentation.type_sizes) or not presentation.active)
            ),
            timeout=5000,
        )
    qtbot.waitUntil(lambda: len(releases) == leaves, timeout=5000)


def test_forty_presentation_toggles_keep_the_memory_within_10_mib(window, qtbot, releases):
    _toggle(
        window, qtbot, 4, releases
    )  # the type, the formulas and the buffers of both sizes, once
    gc.collect()
    start, blocks = _rss_mib(), sys.getallocatedblocks()
    _toggle(window, qtbot, 40, releases)
    gc.collect()
    growth, kept = _rss_mib() - start, sys.getallocatedblocks() - blocks
    assert not window.presentation.active and window.menuBar().isVisible()
    # What the app's own code keeps (its widgets' wrappers, caches, closures) counts here.
    assert kept < 5000, f"Python kept {kept} more memory blocks over 40 toggles"
    if growth > 10.0:
        # Memory kept per toggle grows in every round; a one-off block the allocator takes
        # in passing (11 MiB, seen once) does not: a second round must grow as much.
        start = _rss_mib()
        _toggle(window, qtbot, 40, releases)
        gc.collect()
        growth = min(growth, _rss_mib() - start)
    assert growth <= 10.0, f"the resident size grew {growth:.1f} MiB in 40 toggles, twice"


def test_a_toggle_draws_the_scene_at_its_settled_size_only(window, qtbot):
    render_window = window.plotter.render_window
    drawn = []
    tag = render_window.AddObserver(
        "StartEvent", lambda *_: drawn.append(tuple(render_window.GetSize()))
    )
    try:
        for _ in range(2):
            drawn.clear()
            window.presentation.toggle()
            assert window.presentation.hold.holding
            qtbot.waitUntil(lambda: not window.presentation.hold.holding, timeout=5000)
            settled = tuple(render_window.GetSize())
            # Without the hold the scene was drawn at three or four sizes on the way.
            assert drawn and set(drawn) == {settled}, drawn
            qtbot.waitUntil(
                lambda: bool(window.presentation.type_sizes) or not window.presentation.active
            )
    finally:
        render_window.RemoveObserver(tag)
    assert not window.presentation.active


def test_presentation_panels_are_ink_on_paper_and_the_theme_s_again_after(window):
    dock = window.presentation.stage.docks["steps"]
    window.presentation.enter()
    palette = dock.palette()
    assert palette.color(QPalette.ColorRole.WindowText) == QColor(INK_AND_PAPER[is_dark()][0])
    assert palette.color(QPalette.ColorRole.Window) == QColor(INK_AND_PAPER[is_dark()][1])
    assert f"font-size: {window.presentation.type_sizes.get('steps', DOCK_TYPE)}pt" in (
        window.steps_panel.styleSheet()
    )
    window.presentation.leave()
    assert dock.palette() == window.palette()
    assert window.steps_panel.styleSheet() == ""


def test_the_presentation_changes_only_the_parts_it_is_given(window, drawn):
    stage = window.presentation.stage
    assert set(stage.docks) == set(window.docks)
    window.presentation.enter()
    assert all(
        dock.isVisible() == (name in ("steps", "matrix")) for name, dock in stage.docks.items()
    )
    assert window.matrix_panel.symbols_column.isHidden(), "the matrix panel shows only R and M"
    # While the scene shows a step, R and M beneath it say they are the whole turn.
    panel = window.matrix_panel
    window.state.set_step(3)
    drawn(panel.updates)
    assert "whole turn" in panel.rotation_heading.text()
    assert "whole turn" in panel.matrix_heading.text()
    window.state.set_step(0)
    drawn(panel.updates)
    assert panel.rotation_heading.text() == "<b>R = rotation (3×3)</b>"
    window.presentation.leave()
    assert not window.matrix_panel.symbols_column.isHidden()
    window.state.set_step(3)
    drawn(panel.updates)
    assert panel.rotation_heading.text() == "<b>R = rotation (3×3)</b>"
    assert panel.step_note.isVisible(), "outside presentation the note says so"
    assert window.statusBar().isVisible() and window.styleSheet() == ""


def test_presentation_entered_as_the_window_first_shows_is_laid_out_as_one_entered_later(
    qtbot, settings
):
    from PySide6.QtWidgets import QMessageBox

    from app.core.lesson import Lesson
    from app.qt.state import RotationState
    from app.qt.window import MainWindow

    laid_out = []
    for at_once in (True, False):
        window = MainWindow(RotationState(Lesson(step=3)), settings)
        window.resize(1600, 1000)
        window.show()
        try:
            if not at_once:
                qtbot.waitUntil(lambda w=window: w.started, timeout=5000)
            window.presentation.enter()
            qtbot.waitUntil(lambda w=window: bool(w.presentation.type_sizes), timeout=5000)
            qtbot.waitUntil(lambda w=window: w.started, timeout=5000)
            qtbot.waitUntil(
                lambda w=window: not w.presentation.hold.holding and not w.layout_policy.settling,
                timeout=5000,
            )
            docks = window.presentation.stage.docks
            laid_out.append(
                (window.presentation.type_sizes, docks["matrix"].height(), docks["steps"].width())
            )
            window.presentation.leave()
        finally:
            window.document.ask_to_save = lambda: QMessageBox.StandardButton.Discard
            window.close()
    assert laid_out[0] == laid_out[1]


def test_the_presented_panel_menu_chooses_the_large_panel_and_the_type_is_remembered(
    qtbot, settings
):
    from PySide6.QtWidgets import QMessageBox

    from app.core.lesson import Lesson
    from app.qt.state import RotationState
    from app.qt.window import MainWindow

    offsets = []
    for _ in range(2):
        window = MainWindow(RotationState(Lesson()), settings)
        try:
            offsets.append(window.presentation.type_offset)
            window.large_actions["errata"].trigger()
            assert window.presentation.shown() == ("errata",)
            window.large_actions[None].trigger()
            assert window.presentation.shown() == ("steps", "matrix")
            window.presentation.change_type(1)
        finally:
            window.document.ask_to_save = lambda: QMessageBox.StandardButton.Discard
            window.close()
    assert offsets == [0, 2]


def _on_screen(dock):
    # A dock behind another's tab is visible to Qt but moved off the window.
    return dock.isVisible() and dock.window().rect().intersects(dock.geometry())


def _docks_as_laid_out(window):
    """Each dock's shown or hidden, area, geometry on the screen and tab companions, by name."""
    from PySide6.QtWidgets import QDockWidget

    return {
        dock.objectName(): (
            dock.isHidden(),
            window.dockWidgetArea(dock),
            dock.geometry().getRect() if _on_screen(dock) else None,
            sorted(other.objectName() for other in window.tabifiedDockWidgets(dock)),
        )
        for dock in window.findChildren(QDockWidget)
    }


def _settled(window):
    presentation = window.presentation
    entered = bool(presentation.type_sizes) or not presentation.active
    return entered and not (presentation.hold.holding or presentation.fitting)


def test_the_panels_made_on_first_use_leave_the_projector_and_come_back_as_they_were(window, qtbot):
    from PySide6.QtWidgets import QDockWidget

    from app.qt.layout import DOCK_MINIMUM_WIDTH

    window.state.set_mistake("inverse")
    window.beyond.show_two_turns()
    window.menu_bar.mistakes.show_panel()
    mistakes_dock = window.menu_bar.mistakes.dock
    qtbot.waitUntil(lambda: mistakes_dock.isVisible() and not window.layout_policy.resizing)
    before = _docks_as_laid_out(window)
    for large in (None, "frame"):
        window.presentation.show_large(large)
        window.presentation.enter()
        qtbot.waitUntil(lambda: _settled(window), timeout=10000)
        # Beside the presented panels, Mistakes stood as a strip too narrow (or, above the
        # steps, too low) to read.
        shown = {
            dock.objectName(): dock.size().toTuple()
            for dock in window.findChildren(QDockWidget)
            if _on_screen(dock)
        }
        presented = {window.docks[name].objectName() for name in window.presentation.shown()}
        assert set(shown) == presented, (large, shown)
        assert min(width for width, _ in shown.values()) >= DOCK_MINIMUM_WIDTH, shown
        window.presentation.leave()
        qtbot.waitUntil(lambda: _settled(window), timeout=10000)
        assert _docks_as_laid_out(window) == before, large
    window.presentation.show_large(None)


def test_a_panel_opened_while_presenting_waits_off_the_projector_until_it_is_left(window, qtbot):
    window.presentation.enter()
    qtbot.waitUntil(lambda: _settled(window), timeout=10000)
    # Ctrl+2, whose action keeps its key while the menus are hidden.
    window.beyond.show_two_turns()
    window.menu_bar.mistakes.show_panel()
    made = (window.two_turns, window.menu_bar.mistakes.dock)
    qtbot.waitUntil(lambda: all(dock.isHidden() for dock in made), timeout=5000)
    assert all(window.docks[name].isVisible() for name in window.presentation.shown())
    window.presentation.leave()
    qtbot.waitUntil(lambda: _settled(window), timeout=10000)
    assert not any(dock.isHidden() for dock in made), "given back, as asked for"


def test_two_turns_put_away_for_a_presentation_keeps_its_screw_in_the_scene(window, qtbot):
    screw = window.beyond.screw_display
    window.beyond.show_two_turns()
    qtbot.waitUntil(lambda: screw.shown)
    window.presentation.enter()
    qtbot.waitUntil(lambda: _settled(window), timeout=10000)
    assert window.two_turns.isHidden()
    # The screw axis is what the teacher presents; it left the scene with its panel.
    assert screw.shown
    window.presentation.leave()
    qtbot.waitUntil(lambda: _settled(window), timeout=10000)
    assert screw.shown and window.two_turns.isVisible()
    window.two_turns.close()
    assert not screw.shown, "closed for good, it takes the screw away again"
