"""Panels update only while shown, once per turn of the event loop, and catch up when shown."""

import itertools
import time
from contextlib import contextmanager

import pytest
from PySide6.QtCore import QEvent, QObject, Qt
from PySide6.QtGui import QKeyEvent
from PySide6.QtWidgets import QApplication

import freerot as fr
from app.qt.controls import updates as updates_module
from app.qt.controls.labels import FixedLabel, WrappedLabel
from app.qt.controls.numbers import number
from app.qt.controls.updates import READABLE_INTERVAL, on_screen


class ManualClock:
    """The pacer's clock, moved on by the test: its timings no longer hang on the machine's speed.

    The pacer's QTimer still fires on the real clock, but only what is due on this one is
    drawn; a test that moves the clock on and then calls :func:`_turn` runs the tick the
    timer would have run, at once.
    """

    def __init__(self, now):
        self.now = now

    def monotonic(self):
        return self.now

    def advance(self, seconds):
        self.now += seconds


@pytest.fixture
def clock(monkeypatch):
    manual = ManualClock(time.monotonic())
    monkeypatch.setattr(updates_module, "time", manual)
    return manual


def _turn(clock, window):
    """The window's pacer's tick, if a redraw is due by ``clock``: the turn its timer fires in."""
    pacer = updates_module.pacer_of(window)
    if pacer._due and min(pacer._due.values()) <= clock.now:
        pacer._tick()


def _drawn(window, qtbot):
    """Wait for the turn in which the status line, always on screen, drew the latest lesson."""
    qtbot.waitUntil(lambda: not window.status_updates.pending, timeout=2000)


def _wait_until_quiet(window, qtbot):
    # The docks are sized for the screen a few tenths of a second after the show, and the
    # tab titles are fitted a while after the last resize: only then is the window quiet.
    policy = window.layout_policy
    qtbot.waitUntil(
        lambda: (
            window.started
            and not policy._arranged_unshown
            and not policy.settling
            and not policy._resized._timer.isActive()
        ),
        timeout=5000,
    )
    # What those laid out may ask for a layout of its own, at a later turn.
    with _layout_requests() as requests:

        def no_request_in_a_turn():
            requests.clear()
            QApplication.processEvents()
            return not requests

        qtbot.waitUntil(no_request_in_a_turn, timeout=5000)


@contextmanager
def _layout_requests(besides=None):
    """The class names of the widgets sent a layout request meanwhile, ``besides`` aside."""
    requests = []

    class Watch(QObject):
        def eventFilter(self, watched, event):  # noqa: N802 - Qt's name
            if event.type() == QEvent.Type.LayoutRequest and watched is not besides:
                requests.append(type(watched).__name__)
            return False

    watch = Watch()
    QApplication.instance().installEventFilter(watch)
    try:
        yield requests
    finally:
        QApplication.instance().removeEventFilter(watch)


def test_a_tab_behind_another_does_not_update_and_catches_up_when_chosen(window, qtbot):
    window.docks["steps"].raise_()
    errata = window.errata_panel
    # Qt reports a dock behind another's tab as visible; it is not on screen.
    qtbot.waitUntil(lambda: errata.isVisible() and not on_screen(errata), timeout=2000)
    before = errata.updates.count
    shown_before = errata.printed.text_at(0, 0)
    for angle in (10.0, 20.0, 30.0):
        window.state.set_angle(angle)
        _drawn(window, qtbot)
    assert errata.updates.count == before and errata.updates.pending
    assert errata.printed.text_at(0, 0) == shown_before
    window.docks["errata"].raise_()
    qtbot.waitUntil(lambda: not errata.updates.pending, timeout=2000)
    assert errata.updates.count == before + 1
    assert errata.printed.text_at(0, 0) != shown_before


def test_a_closed_dock_does_not_update_and_catches_up_when_opened(window, qtbot):
    matrix = window.matrix_panel
    window.docks["matrix"].close()
    qtbot.waitUntil(lambda: not on_screen(matrix), timeout=2000)
    before = matrix.updates.count
    window.state.set_angle(45.0)
    _drawn(window, qtbot)
    assert matrix.updates.count == before and matrix.updates.pending
    window.docks["matrix"].show()
    window.docks["matrix"].raise_()
    qtbot.waitUntil(lambda: not matrix.updates.pending, timeout=2000)
    assert matrix.rotation.text_at(0, 0) != "" and matrix.updates.count == before + 1


def test_a_burst_of_changes_is_one_update_of_the_shown_panel(window, qtbot, clock):
    matrix = window.matrix_panel
    qtbot.waitUntil(lambda: not matrix.updates.pending, timeout=2000)
    before = matrix.updates.count
    for index in range(5):
        window.state.set_angle(5.0 * index)
    clock.advance(READABLE_INTERVAL)
    qtbot.waitUntil(lambda: not matrix.updates.pending, timeout=2000)
    assert matrix.updates.count == before + 1
    lesson = window.state.lesson
    expected = fr.transform_about_axis(lesson.axis, 20.0, degrees=True)[0, 0]
    assert matrix.rotation.text_at(0, 0) == number(expected), "the last of the burst is shown"


def test_a_number_that_fits_changes_the_text_and_not_the_size(qtbot):
    label = FixedLabel("−0.0000")
    qtbot.addWidget(label)
    size = label.size()
    label.setText("0.5000")
    assert label.size() == size and label.minimumSize() == label.maximumSize()
    label.setText("−1234.5678")
    assert label.width() > size.width(), "a longer value widens the field"


def test_formulas_behind_a_tab_are_drawn_when_it_is_chosen(window, qtbot):
    from app.qt.controls.formula import FormulaLabel

    window.docks["steps"].raise_()
    qtbot.waitUntil(lambda: not on_screen(window.errata_panel), timeout=2000)
    labels = window.errata_panel.findChildren(FormulaLabel)
    assert len(labels) >= 6 and not any(label.drawn for label in labels)
    window.docks["errata"].raise_()
    qtbot.waitUntil(lambda: all(label.drawn for label in labels if on_screen(label)), timeout=5000)
    assert labels[0].drawn and not labels[0].pixmap().isNull()


def _play(window, clock, seconds, step=0.01):
    """Change the angle every ``step`` seconds for ``seconds``, as a play does.

    Returns the last angle and, for each of ``views``' redraws, the time it came.
    """
    views = (window.matrix_panel.updates, window.angle_control.updates, window.status_updates)
    drawn_at = {view: [] for view in views}
    angle, end = 0.0, clock.now + seconds
    while clock.now < end:
        clock.advance(step)
        angle += 1.0
        counts = [view.count for view in views]
        window.state.set_angle(angle)
        _turn(clock, window)
        for view, count in zip(views, counts, strict=True):
            drawn_at[view] += [clock.now] * (view.count - count)
    return angle, drawn_at


def test_while_the_angle_keeps_changing_panels_are_redrawn_at_a_readable_rate(window, qtbot, clock):
    matrix, angle_control, status = window.matrix_panel, window.angle_control, window.status
    qtbot.waitUntil(lambda: not matrix.updates.pending and not window.status_updates.pending)
    clock.advance(2 * READABLE_INTERVAL)
    last, drawn_at = _play(window, clock, 0.6)
    for times in drawn_at.values():
        gaps = [later - earlier for earlier, later in itertools.pairwise(times)]
        # Once every interval, not sooner, and not later than the change after it.
        assert len(times) >= 5 and times == next(iter(drawn_at.values())), drawn_at
        assert all(
            READABLE_INTERVAL - 1e-9 <= gap <= READABLE_INTERVAL + 0.01 + 1e-9 for gap in gaps
        )
    # The last angle of the run is drawn once the interval has passed.
    clock.advance(READABLE_INTERVAL)
    # The status line is asked again after the scene's frame: it is judged by its text.
    qtbot.waitUntil(lambda: not matrix.updates.pending and f"θ = {last:.1f}°" in status.full_text())
    lesson = window.state.lesson
    expected = fr.transform_about_axis(lesson.axis, last, degrees=True)[0, 0]
    assert matrix.rotation.text_at(0, 0) == number(expected)
    assert angle_control.spin.value() == last


def test_a_change_after_a_quiet_moment_is_drawn_at_the_next_turn(window, qtbot, clock):
    matrix = window.matrix_panel
    qtbot.waitUntil(lambda: not matrix.updates.pending, timeout=2000)
    clock.advance(2 * READABLE_INTERVAL)
    before = matrix.updates.count
    window.state.set_angle(33.0)
    QApplication.processEvents()
    assert matrix.updates.count == before + 1 and not matrix.updates.pending
    assert "θ = 33.0°" in window.status.full_text()


def _shown_panel(qtbot):
    from PySide6.QtWidgets import QWidget

    panel = QWidget()
    qtbot.addWidget(panel)
    panel.show()
    qtbot.waitExposed(panel)
    return panel


def test_a_slow_panel_takes_at_most_a_fifth_of_the_time_while_lessons_keep_coming(qtbot, clock):
    from app.core.lesson import Lesson
    from app.qt.controls.updates import BUSY_SHARE, ShownUpdates
    from app.qt.state import RotationState

    state = RotationState(Lesson())
    drawn = []

    def slow_redraw(lesson):
        clock.advance(0.05)
        drawn.append((clock.now, lesson.angle))

    updates = ShownUpdates(_shown_panel(qtbot), state, slow_redraw)
    qtbot.waitUntil(lambda: not updates.pending, timeout=2000)
    clock.advance(1.0)
    start, angle = clock.now, 0.0
    while clock.now - start < 1.0:
        clock.advance(0.01)
        angle += 1.0
        state.set_angle(angle)
        _turn(clock, updates.parent())
    ends = [at for at, _ in drawn[1:]]
    # Each redraw of 50 ms is followed by 200 ms without one: a redraw every 0.25 s.
    gaps = [later - earlier for earlier, later in itertools.pairwise(ends)]
    assert len(ends) >= 4 and all(0.05 / BUSY_SHARE - 1e-9 <= gap <= 0.27 for gap in gaps), gaps
    clock.advance(0.05 / BUSY_SHARE)
    qtbot.waitUntil(lambda: not updates.pending, timeout=2000)
    assert drawn[-1][1] == angle, "the last lesson is drawn"


def test_a_new_status_line_repaints_it_and_lays_out_nothing(window, qtbot):
    _wait_until_quiet(window, qtbot)
    with _layout_requests() as requests:
        for angle in (10.0, 20.5, 33.25):
            window.status.set_full_text(f"θ = {angle}° and a long line after it " * 20)
            QApplication.processEvents()
    # A QLabel's new text made the status bar, then the window, lay out again, and the
    # window's layout then moved every dock again and repainted its tab bars.
    assert requests == []
    assert window.status.full_text().startswith("θ = 33.25°")
    shown = window.status.text()
    assert shown.endswith("…") and len(shown) < len(window.status.full_text())
    assert window.status.toolTip() == window.status.full_text()


def test_panels_are_redrawn_in_the_same_turns_though_one_takes_a_while(qtbot, clock):
    """Each widget that changes beside the scene costs its frame a composing of the window.

    On clocks of their own, the panels after a slow one in a turn started later,
    and came due again in other turns.
    """
    from PySide6.QtWidgets import QVBoxLayout, QWidget

    from app.core.lesson import Lesson
    from app.qt.controls.updates import ShownUpdates
    from app.qt.state import RotationState

    state = RotationState(Lesson())
    window = QWidget()
    layout = QVBoxLayout(window)
    panels = [QWidget() for _ in range(3)]
    for panel in panels:
        panel.setMinimumSize(40, 40)
        layout.addWidget(panel)
    qtbot.addWidget(window)
    window.show()
    qtbot.waitExposed(window)
    views = [
        ShownUpdates(panels[0], state, lambda lesson: clock.advance(0.015)),
        *(ShownUpdates(panel, state, lambda lesson: None) for panel in panels[1:]),
    ]
    qtbot.waitUntil(lambda: not any(view.pending for view in views), timeout=2000)
    turns = []
    start, angle = clock.now, 0.0
    while clock.now - start < 1.0:
        angle += 1.0
        before = [view.count for view in views]
        state.set_angle(angle)
        _turn(clock, window)
        drawn = [view.count > count for view, count in zip(views, before, strict=True)]
        if any(drawn):
            turns.append(drawn)
        clock.advance(0.005)
    assert len(turns) >= 4
    assert all(all(drawn) for drawn in turns), turns


def test_a_panel_closed_while_its_redraw_waits_is_left_out_of_the_clock(qtbot, clock):
    from PySide6.QtWidgets import QWidget

    from app.core.lesson import Lesson
    from app.qt.controls.updates import ShownUpdates
    from app.qt.state import RotationState

    state = RotationState(Lesson())
    kept, closed = QWidget(), QWidget()
    for panel in (kept, closed):
        panel.show()
        qtbot.waitExposed(panel)
    qtbot.addWidget(kept)
    drawn = []
    keep = ShownUpdates(kept, state, lambda lesson: drawn.append(lesson.angle))
    ShownUpdates(closed, state, lambda lesson: drawn.append(-lesson.angle))
    qtbot.waitUntil(lambda: not keep.pending, timeout=2000)
    clock.advance(READABLE_INTERVAL)
    state.set_angle(10.0)
    qtbot.waitUntil(lambda: not keep.pending, timeout=2000)
    state.set_angle(20.0)  # within the readable interval, as the clock stands: both redraws wait
    closed.deleteLater()
    QApplication.processEvents()
    assert keep.pending and 10.0 in drawn and 20.0 not in drawn
    clock.advance(READABLE_INTERVAL)
    qtbot.waitUntil(lambda: not keep.pending, timeout=2000)
    assert drawn[-1] == 20.0 and -20.0 not in drawn


def test_a_new_angle_at_the_whole_rotation_lays_out_nothing(window, qtbot):
    """The steps panel's title says θ at step 0; as a wrapped QLabel it asked for a layout."""
    window.docks["steps"].raise_()
    _wait_until_quiet(window, qtbot)
    panel = window.steps_panel
    assert window.state.lesson.step == 0 and on_screen(panel)
    with _layout_requests(besides=panel.title) as requests:
        for angle in (10.0, 20.5, 133.4):
            window.state.set_angle(angle)
            qtbot.waitUntil(lambda: not panel.updates.pending, timeout=2000)
            QApplication.processEvents()
    assert requests == []
    assert "θ = 133.4°" in panel.title.text()


def _wrapped_label_in_box(qtbot, width):
    """A WrappedLabel at the top of a shown box ``width`` wide, with room below it."""
    from PySide6.QtWidgets import QVBoxLayout, QWidget

    box = QWidget()
    layout = QVBoxLayout(box)
    label = WrappedLabel()
    layout.addWidget(label)
    layout.addStretch(1)
    qtbot.addWidget(box)
    box.resize(width, 400)
    box.show()
    qtbot.waitExposed(box)
    return box, label


def test_a_wrapped_label_asks_for_a_layout_when_its_text_needs_another_height(qtbot):
    _, label = _wrapped_label_in_box(qtbot, 160)
    label.setText("one line")
    qtbot.waitUntil(lambda: label.height() == label.heightForWidth(label.width()))
    one_line = label.height()
    label.setText("many words that cannot all stand on one line of this narrow box " * 3)
    qtbot.waitUntil(lambda: label.height() > 3 * one_line, timeout=2000)
    assert label.label.geometry() == label.rect()
    label.setText("one line again")
    qtbot.waitUntil(lambda: label.height() == one_line, timeout=2000)
    assert label.text() == "one line again"


def test_a_wrapped_label_keeps_its_type_after_a_style_sheet_comes_and_goes(qtbot):
    """Presentation mode sets the panels' type by a style sheet, and takes it off again."""
    panel, label = _wrapped_label_in_box(qtbot, 400)
    font = label.font()
    font.setPointSizeF(font.pointSizeF() * 1.15)
    label.setFont(font)
    label.setText("<b>The whole rotation</b>: θ = 30.0° about the axis at once")
    panel.setStyleSheet("QWidget { font-size: 18pt; }")
    QApplication.processEvents()
    assert label.label.font().pointSizeF() == 18.0
    panel.setStyleSheet("")
    QApplication.processEvents()
    assert label.label.font().pointSizeF() == font.pointSizeF()


def test_a_wrapped_label_back_at_an_earlier_width_takes_its_new_texts_height(qtbot):
    """The layout keeps the heights it was given for a few widths; a new text may outdate them."""
    box, label = _wrapped_label_in_box(qtbot, 600)
    label.setText("<b>Step 1 of 7</b>: translate by −u")
    box.resize(200, 400)
    qtbot.waitUntil(lambda: label.width() < 200)
    box.resize(600, 400)
    qtbot.waitUntil(lambda: label.width() > 500)
    one_line = label.height()
    # One line still at this width, but more at the narrow one the layout has asked about.
    label.setText("<b>Step 2 of 7</b>: turn about X by α, until the axis lies in the XZ plane")
    QApplication.processEvents()
    assert label.height() == one_line
    box.resize(200, 400)
    qtbot.waitUntil(lambda: label.width() < 200)
    qtbot.waitUntil(lambda: label.height() == label.heightForWidth(label.width()), timeout=2000)
    assert label.height() > 2 * one_line


@pytest.mark.parametrize(
    ("control", "key"),
    [("slider", Qt.Key.Key_Right), ("spin", Qt.Key.Key_Up)],
    ids=["slider", "spin"],
)
def test_angle_keys_queued_in_one_turn_make_one_frame_and_one_status_update(
    qtbot, window, control, key
):
    """Queued arrow-key repeats: the scene draws their last, once, and so does the status line."""
    _wait_until_quiet(window, qtbot)
    _drawn(window, qtbot)
    qtbot.waitUntil(lambda: not window.render_soon.pending, timeout=2000)
    widget = getattr(window.angle_control, control)
    start = window.state.lesson.angle
    frames = []
    render_window = window.plotter.render_window
    observer = render_window.AddObserver(
        "StartEvent", lambda *_: frames.append(window.state.lesson.angle)
    )
    shown_before = window.status_updates.count
    try:
        for _ in range(20):
            QApplication.postEvent(
                widget, QKeyEvent(QEvent.Type.KeyPress, key, Qt.KeyboardModifier.NoModifier)
            )
        # One turn's delivery of them all, as the event loop serves what is queued.
        QApplication.sendPostedEvents(widget, QEvent.Type.KeyPress)
        final = window.state.lesson.angle
        assert final > start, "the keys turned the angle"
        _drawn(window, qtbot)
        qtbot.waitUntil(lambda: not window.render_soon.pending, timeout=2000)
    finally:
        render_window.RemoveObserver(observer)
    assert frames == [final], "one frame, of the last angle"
    assert window.status_updates.count == shown_before + 1
    assert number(final, 1) in window.status.full_text()


def test_after_a_drag_of_the_angle_every_panel_shown_shows_its_last_angle(window, qtbot, clock):
    from app.qt.controls.updates import ShownUpdates
    from app.qt.widgets.angle_control import TICKS_PER_DEGREE

    _wait_until_quiet(window, qtbot)
    shown = [
        updates for updates in window.findChildren(ShownUpdates) if on_screen(updates.parent())
    ]
    assert window.status_updates in shown and window.matrix_panel.updates in shown
    clock.advance(2 * READABLE_INTERVAL)
    _turn(clock, window)
    qtbot.waitUntil(lambda: not any(updates.pending for updates in shown), timeout=2000)
    clock.advance(2 * READABLE_INTERVAL)
    counts = {updates: updates.count for updates in shown}
    slider = window.angle_control.slider
    slider.setSliderDown(True)
    start, frames, step = clock.now, 60, 0.01
    for frame in range(1, frames + 1):
        clock.advance(step)
        # Only the pacer's tick draws, on the test's clock (the turn the timer fires in).
        slider.setValue(round((20.0 + 1.5 * frame) * TICKS_PER_DEGREE))
        _turn(clock, window)
    slider.setSliderDown(False)
    last = 20.0 + 1.5 * frames
    assert window.state.lesson.angle == last
    # At the readable rate while the angle moved: once at its start, then each interval.
    most = 1 + int((clock.now - start) / READABLE_INTERVAL)
    for updates in shown:
        assert 1 <= updates.count - counts[updates] <= most, type(updates.parent()).__name__
    # Once the interval has passed, the pacer's tick draws the drag's last angle everywhere.
    clock.advance(READABLE_INTERVAL)
    _turn(clock, window)
    QApplication.processEvents()
    for updates in shown:
        name = type(updates.parent()).__name__
        assert not updates.pending, name
        assert updates.drawn is not None and updates.drawn.angle == last, name
    assert f"θ = {last:.1f}°" in window.status.full_text()
    assert window.angle_control.spin.value() == last
    lesson = window.state.lesson
    expected = fr.transform_about_axis(lesson.axis, last, degrees=True)[0, 0]
    assert window.matrix_panel.rotation.text_at(0, 0) == number(expected)
