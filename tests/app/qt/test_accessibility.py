"""A screen reader's names, the Tab order, F6 between panes, the menu keys and the announcements."""

import itertools
import time

import numpy as np
import pytest
import shiboken6
from PySide6.QtCore import QEvent, QObject, Qt
from PySide6.QtGui import QAccessible, QKeySequence
from PySide6.QtWidgets import (
    QAbstractButton,
    QAbstractItemView,
    QAbstractSlider,
    QAbstractSpinBox,
    QApplication,
    QComboBox,
    QLabel,
    QLineEdit,
    QMessageBox,
    QPlainTextEdit,
    QScrollBar,
    QTabBar,
    QWidget,
)

from app.qt.announcer import Announcer
from app.qt.controls.matrix_view import MatrixView
from app.qt.controls.updates import on_screen
from app.qt.focus_cycle import enclosing_dock

INTERACTIVE = (
    QAbstractButton,
    QLineEdit,
    QPlainTextEdit,
    QAbstractSpinBox,
    QAbstractSlider,
    QComboBox,
    QTabBar,
    QAbstractItemView,
)


@pytest.fixture(autouse=True)
def active(request, activate):
    # Keys and shortcuts reach only the active window.
    if "window" in request.fixturenames:
        window = request.getfixturevalue("window")
        activate(window)
        window.plotter.setFocus()


def spoken_name(widget):
    """The name a screen reader gets for ``widget``, from its accessible interface."""
    return QAccessible.queryAccessibleInterface(widget).text(QAccessible.Text.Name)


def spoken_entry(cell):
    """The name a screen reader gets for one entry of a matrix, from the matrix's table."""
    from app.qt.controls import matrix_access

    table = QAccessible.queryAccessibleInterface(cell.view)
    index = cell.row * cell.view.columns + cell.column
    assert table is matrix_access.interface(cell.view) and table.child(index).parent() is table
    return table.child(index).text(QAccessible.Text.Name)


def shown(widget, top):
    """Whether ``widget`` can be seen in ``top``: visible, and not in a dock behind a tab."""
    if not widget.isVisible() or widget.window() is not top:
        return False
    dock = enclosing_dock(widget)
    return dock is None or on_screen(dock)


def controls_of(top):
    """The interactive widgets of a window that can be seen, and its matrix entries."""
    found = []
    for widget in top.findChildren(QWidget):
        if isinstance(widget, QLineEdit) and isinstance(widget.parentWidget(), QAbstractSpinBox):
            continue  # the spin box's own field; the spin box is the control
        # A scroll bar takes no focus and is read by its role; the scroll area is the stop.
        interactive = isinstance(widget, INTERACTIVE) and not isinstance(widget, QScrollBar)
        interactive = interactive or bool(widget.property("matrixEntry"))
        if interactive and shown(widget, top):
            found.append(widget)
    return found


def groups(window):
    """The docks that share a place as tabs, each group in its tabs' order."""
    right = [window.docks[n] for n in ("steps", "frame", "plane", "errata", "practice")]
    bottom = [window.docks["matrix"], window.docks["compare"]]
    return right, bottom


def show_tabs(window, qtbot, index):
    """Bring the ``index``-th tab of each group to the front."""
    for group in groups(window):
        group[index % len(group)].raise_()
    qtbot.waitUntil(lambda: all(on_screen(g[index % len(g)]) for g in groups(window)))


def unnamed(top):
    return [
        f"{type(w).__name__} {w.objectName()!r} in {type(w.parentWidget()).__name__}"
        for w in controls_of(top)
        if not spoken_name(w).strip()
    ]


def test_every_control_and_matrix_entry_has_a_spoken_name(window, qtbot):
    missing = []
    for index in range(5):
        show_tabs(window, qtbot, index)
        missing += unnamed(window)
    assert missing == []
    # The two-turns panel is one of the window's docks, the other a dialog of its own.
    panel = window.two_turns
    panel.show()
    qtbot.waitUntil(lambda: on_screen(panel))
    assert unnamed(window) == []
    assert len([w for w in controls_of(window) if panel.isAncestorOf(w)]) >= 4
    panel.close()
    dialog = window.matrix_to_axis
    dialog.show()
    qtbot.waitExposed(dialog)
    assert unnamed(dialog) == [], dialog.windowTitle()
    assert len(controls_of(dialog)) >= 4
    dialog.close()

    box = window.axis_editor.direction.boxes[0]
    assert box.accessibleName() == "Direction c, x component"
    assert QAccessible.queryAccessibleInterface(box).text(QAccessible.Text.Value) == "1"
    assert window.axis_editor.point.boxes[2].accessibleName() == "Point u, z component"

    window.docks["matrix"].raise_()
    window.state.set_axis((0, 0, 0), (1, 0, 0))
    window.state.set_angle(-21.47)
    entry = window.matrix_panel.rotation.cells[1][2]
    # r23 = −sin θ for a turn about X: the name follows the shown value.
    qtbot.waitUntil(lambda: entry.text() == "0.3660")
    assert entry.accessibleName() == "R, row 2, column 3, 0.3660"
    assert spoken_entry(entry) == "R, row 2, column 3, 0.3660"
    window.state.set_angle(30.0)
    qtbot.waitUntil(lambda: entry.text() == "−0.5000")
    assert entry.accessibleName() == "R, row 2, column 3, −0.5000"
    corner = window.matrix_panel.matrix.cells[3][3]
    assert corner.accessibleName() == "M, row 4, column 4, 1.0000"
    # The step's matrices are read by the names of their headings, S3 and P3.
    window.docks["steps"].raise_()
    window.state.set_step(3)
    steps = window.steps_panel
    qtbot.waitUntil(lambda: steps.product_matrix.name == "P3")
    assert steps.step_matrix.cells[3][3].accessibleName() == "S3, row 4, column 4, 1.0000"


def walk(window, qtbot, key, modifier=Qt.KeyboardModifier.NoModifier, limit=400):
    """Press ``key`` from the scene until the focus comes back to it; the widgets on the way."""
    window.plotter.setFocus()
    qtbot.waitUntil(window.plotter.hasFocus)
    visited = []
    for _ in range(limit):
        qtbot.keyClick(QApplication.focusWidget(), key, modifier)
        focus = QApplication.focusWidget()
        if focus is window.plotter:
            return visited
        assert focus is not None and focus.window() is window, "Tab left the window"
        visited.append(focus)
    raise AssertionError(f"Tab did not come back to the scene: a trap at {visited[-3:]}")


def test_tab_goes_round_every_control_of_every_panel_in_a_stable_order(window, qtbot):
    for index in range(5):
        show_tabs(window, qtbot, index)
        forward = walk(window, qtbot, Qt.Key.Key_Tab)
        assert all(shown(w, window) for w in forward), "Tab went into a hidden tab"
        assert len(set(forward)) == len(forward), "a control was reached twice in one round"
        expected = {
            w
            for w in controls_of(window)
            if w.isEnabled()
            and not (isinstance(w, QTabBar) and w.parentWidget() is window)
            and (w.focusPolicy() & Qt.FocusPolicy.TabFocus)
        }
        # Of a matrix only the current entry is a stop; the arrow keys reach the others.
        expected = {w for w in expected if not w.property("matrixEntry")}
        entries = [w for w in forward if w.property("matrixEntry")]
        assert expected - set(forward) == set(), f"not reached with tabs at {index}"
        assert entries, "no matrix is reachable"
        # Pane by pane: the scene, then the docks in the order F6 visits them.
        docks = [enclosing_dock(w) for w in forward]
        order = [d for i, d in enumerate(docks) if d is not None and d not in docks[:i]]
        assert order == [d for d in window.docks.values() if d in order]
        assert walk(window, qtbot, Qt.Key.Key_Tab) == forward, "the order changed"
        backward = walk(window, qtbot, Qt.Key.Key_Backtab, Qt.KeyboardModifier.ShiftModifier)
        assert backward == forward[::-1]


def check_menu_keys(window):
    """No two actions share a key, and every menu action has one but the menu-only choices."""
    keys = {}
    for action in window.findChildren(type(window.play_action)):
        for sequence in action.shortcuts():
            text = sequence.toString(QKeySequence.SequenceFormat.PortableText)
            assert keys.setdefault(text, action.text()) == action.text(), f"{text} twice"
    assert {"F6", "Shift+F6", "G", "C", "H", "Alt+1", "Ctrl+Shift+H", "Shift+O"} <= set(keys)
    found = []
    for top in window.menuBar().actions():
        menu_actions(top.menu(), found)
    # One choice among many (a theme, a language, a built-in model) is made in its menu,
    # opened with its Alt key; so are the About box and the second way to open a model file.
    keyless = [
        (title, action.text())
        for title, action in found
        if action.shortcut().isEmpty()
        and not (action.actionGroup() is not None and action.actionGroup().isExclusive())
    ]
    assert sorted(keyless) == [("&Help", "&About freerot"), ("&Model", "Open a model file…")]


def check_focus_ring(window, qtbot, activate):
    """The ring follows the focus, and outlives a message box that held it."""
    ring = window.access.ring
    field = window.axis_editor.direction.boxes[1]
    field.setFocus()
    qtbot.waitUntil(lambda: ring.target is field)
    assert ring.ring.isVisible() and ring.ring.geometry().contains(field.geometry())
    box = QMessageBox(QMessageBox.Icon.Information, "freerot", "—", parent=window)
    box.show()
    qtbot.waitExposed(box)
    box.activateWindow()
    button = box.buttons()[0]
    button.setFocus()
    qtbot.waitUntil(lambda: ring.target is button)
    box.done(0)
    box.deleteLater()
    qtbot.waitUntil(lambda: not shiboken6.isValid(box))
    activate(window)
    field.setFocus()
    qtbot.waitUntil(lambda: ring.target is field)
    assert ring.ring.isVisible() and ring.ring.parentWidget() is field.parentWidget()


def test_f6_goes_scene_each_dock_scene_the_menus_have_keys_and_matrix_arrows_stay(
    window, qtbot, activate
):
    check_menu_keys(window)
    check_focus_ring(window, qtbot, activate)
    window.plotter.setFocus()
    # The VTK widget itself lets Tab go: QWidget.event moves the focus before VTK sees the key.
    cycle = window.access.cycle
    QApplication.instance().removeEventFilter(cycle)
    qtbot.keyClick(window.plotter, Qt.Key.Key_Tab)
    assert QApplication.focusWidget() is not window.plotter
    QApplication.instance().installEventFilter(cycle)
    window.plotter.setFocus()
    window.docks["plane"].close()
    expected = [d for d in window.docks.values() if d is not window.docks["plane"]]
    for dock in expected:
        qtbot.keyClick(QApplication.focusWidget(), Qt.Key.Key_F6)
        qtbot.waitUntil(lambda d=dock: QApplication.focusWidget() is d.widget())
        assert on_screen(dock), f"{dock.windowTitle()} was not brought to the front"
    qtbot.keyClick(QApplication.focusWidget(), Qt.Key.Key_F6)
    assert QApplication.focusWidget() is window.plotter
    qtbot.keyClick(window.plotter, Qt.Key.Key_F6, Qt.KeyboardModifier.ShiftModifier)
    assert QApplication.focusWidget() is expected[-1].widget()
    assert window.access.cycle.next_action in window.menus["Panels"].actions()

    window.docks["matrix"].raise_()
    rotation = window.matrix_panel.rotation
    qtbot.waitUntil(lambda: on_screen(rotation))
    rotation.current_cell().setFocus()
    angle = window.state.lesson.angle
    for key in (Qt.Key.Key_Right, Qt.Key.Key_Down, Qt.Key.Key_Right):
        qtbot.keyClick(QApplication.focusWidget(), key)
    assert QApplication.focusWidget() is rotation and rotation.cells[1][2].hasFocus()
    qtbot.keyClick(QApplication.focusWidget(), Qt.Key.Key_Home)
    assert QApplication.focusWidget() is rotation and rotation.cells[0][0].hasFocus()
    qtbot.keyClick(QApplication.focusWidget(), Qt.Key.Key_End)
    assert QApplication.focusWidget() is rotation and rotation.cells[2][2].hasFocus()
    assert window.state.lesson.angle == angle, "the arrows in a matrix turned the model"
    # The Tab stop is now the last entry visited, so Tab comes back where the reader was.
    assert rotation.focusPolicy() & Qt.FocusPolicy.TabFocus
    assert rotation.current_cell() is rotation.cells[2][2]
    assert spoken_entry(rotation.cells[2][2]) == rotation.cells[2][2].accessibleName()


def menu_actions(menu, found):
    for action in menu.actions():
        if action.menu() is not None:
            menu_actions(action.menu(), found)
        elif not action.isSeparator():
            found.append((menu.title(), action))
    return found


def test_a_play_is_announced_at_most_once_a_interval_and_where_it_stops(state, qtbot):
    label = QLabel()
    qtbot.addWidget(label)
    announcer = Announcer(state, label, interval=0.3, settle=0.05)
    for tenth in range(200):
        state.set_angle(tenth / 10)
    qtbot.waitUntil(lambda: bool(announcer.announced), timeout=2000)
    assert announcer.announced == ["The whole rotation, θ = 19.9°"]
    assert label.accessibleName() == announcer.announced[-1]

    from app.qt.animation import Animator

    animator = Animator(state)
    announcer.watch_player(animator.playing_changed)
    said_at = []
    say = announcer.announce
    announcer.announce = lambda text: (said_at.append(time.monotonic()), say(text))
    animator.mode = "spin"
    animator.speed = 90.0
    animator.start()
    qtbot.waitUntil(lambda: len(said_at) >= 3, timeout=5000)
    animator.stop()
    during = announcer.announced[1:]
    # The last may come sooner: a play's stop is announced at once.
    gaps = [later - earlier for earlier, later in itertools.pairwise(said_at[:-1])]
    # A busy machine only spaces them further; a coarse timer may fire 5 % early.
    assert len(during) >= 3 and all(gap >= 0.95 * 0.3 for gap in gaps), gaps
    assert during[-1] == f"The whole rotation, θ = {state.lesson.angle:.1f}°".replace("-", "−")

    state.set_step(3)
    qtbot.waitUntil(lambda: announcer.announced[-1].startswith("Step 3 of 7: "), timeout=2000)
    assert announcer.announced[-1].endswith(f"θ = {state.lesson.angle:.1f}°".replace("-", "−"))


def test_a_matrix_is_one_tab_stop_whose_arrows_move_between_named_entries(qtbot):
    view = MatrixView(2, 3, name="S")
    qtbot.addWidget(view)
    view.set_matrix(np.arange(6.0).reshape(2, 3) / 4)
    # One widget, one stop, at the first entry.
    assert view.focusPolicy() & Qt.FocusPolicy.TabFocus and not view.findChildren(QWidget)
    assert view.current_cell() is view.cells[0][0]
    assert view.cells[1][2].accessibleName() == "S, row 2, column 3, 1.2500"
    assert spoken_entry(view.cells[1][2]) == "S, row 2, column 3, 1.2500"
    assert view.accessibleName() == "S, 2 by 3 matrix"


def test_the_axis_point_and_the_orbit_point_are_set_by_keys_alone(state, qtbot):
    from PySide6.QtCore import QTimer

    from app.qt.widgets.axis_editor import AxisEditor, OrbitPointDialog

    editor = AxisEditor(state)
    qtbot.addWidget(editor)
    editor.show()
    qtbot.waitExposed(editor)
    editor.activateWindow()
    box = editor.point.boxes[0]
    box.setFocus()
    qtbot.keyClick(box, Qt.Key.Key_Up)
    qtbot.keyClick(box, Qt.Key.Key_Up)
    assert state.lesson.point[0] == 0.2, "Up moves u by 0.1"

    def type_into_dialog(keys):
        dialog = QApplication.activeModalWidget()
        assert isinstance(dialog, OrbitPointDialog)
        assert unnamed(dialog) == []
        keys(dialog)

    def type_y(dialog):
        z = dialog.point.boxes[2]
        z.setFocus()
        qtbot.keyClick(z, Qt.Key.Key_Down)  # a key moves p by 0.1
        field = dialog.point.boxes[1]
        field.setFocus()
        field.selectAll()
        qtbot.keyClicks(field, "1e-9")
        qtbot.keyClick(field, Qt.Key.Key_Return)  # the value, then the dialog's OK

    editor.orbit_of = lambda lesson: np.array([0.5, 0.0, 0.0])
    QTimer.singleShot(0, lambda: type_into_dialog(type_y))
    assert editor.ask_orbit_point()
    assert state.lesson.orbit_point == (0.5, 1e-9, -0.1)

    QTimer.singleShot(0, lambda: type_into_dialog(lambda d: d.farthest_button.click()))
    assert editor.ask_orbit_point()
    assert state.lesson.orbit_point is None

    QTimer.singleShot(0, lambda: type_into_dialog(lambda d: d.reject()))
    assert not editor.ask_orbit_point()
    assert state.lesson.orbit_point is None


def test_a_click_makes_an_entry_current_and_ctrl_c_copies_the_rows(qtbot):
    view = MatrixView(2, 2, name="S")
    qtbot.addWidget(view)
    view.set_matrix(np.array([[0.25, -1.0], [0.5, 2.0]]))
    view.show()
    view.activateWindow()
    qtbot.waitActive(view)
    cell = view.cells[1][0]
    qtbot.mouseMove(view, cell.geometry().center())
    qtbot.mouseClick(view, Qt.MouseButton.LeftButton, pos=cell.geometry().center())
    # The focus arrives once the window manager has made the window active, which a busy
    # machine may do after the click.
    qtbot.waitUntil(view.hasFocus)
    assert view.current_cell() is cell, "the entry clicked becomes the current one"
    assert spoken_entry(cell) == "S, row 2, column 1, 0.5000"
    qtbot.keyClick(view, Qt.Key.Key_C, Qt.KeyboardModifier.ControlModifier)
    assert QApplication.clipboard().text() == "0.2500\t−1.0000\n0.5000\t2.0000"
    # The click takes no Tab stop of its own: the matrix is still one, at its current entry.
    assert view.focusPolicy() == Qt.FocusPolicy.StrongFocus and not view.findChildren(QWidget)


def _shown_matrix(qtbot):
    view = MatrixView(2, 2, name="S")
    qtbot.addWidget(view)
    view.show()
    qtbot.waitExposed(view)
    return view


class _PaintCounter(QObject):
    """Adds the region of each paint of the widget it watches to ``paints``."""

    def __init__(self, paints):
        super().__init__()
        self.paints = paints

    def eventFilter(self, watched, event):  # noqa: N802 - Qt's name
        if event.type() == QEvent.Type.Paint:
            self.paints.append(event.region())
        return False


def test_a_new_value_paints_only_the_entries_that_changed_once(qtbot):
    """The matrix is one widget: a new value repaints its entry's box, not the matrix."""
    view = _shown_matrix(qtbot)
    view.set_matrix(np.zeros((2, 2)))
    for _ in range(5):
        QApplication.processEvents()
    paints = []
    counter = _PaintCounter(paints)
    view.installEventFilter(counter)
    for value in (0.25, 0.5):
        paints.clear()
        view.set_matrix(np.array([[0.0, 0.0], [0.0, value]]))
        for _ in range(5):
            QApplication.processEvents()
        assert len(paints) == 1, f"painted {len(paints)} times for one new value"
        painted = paints[0].boundingRect()
        assert painted.contains(view.cells[1][1].geometry())
        assert not painted.intersects(view.cells[0][0].geometry()), "an entry that kept its value"
    paints.clear()
    view.set_matrix(np.array([[0.0, 0.0], [0.0, 0.5]]))
    for _ in range(5):
        QApplication.processEvents()
    assert paints == [], "the same values again paint nothing"


def test_keyboard_access_is_built_from_the_parts_it_is_handed_and_touches_no_menu(qtbot):
    from PySide6.QtWidgets import QDockWidget, QLabel, QMainWindow

    from app.qt.keyboard_access import KeyboardAccess, Parts
    from app.qt.state import RotationState

    window = QMainWindow()
    qtbot.addWidget(window)
    scene, status = QWidget(), QLabel()
    window.setCentralWidget(scene)
    window.statusBar().addWidget(status)
    docks = [QDockWidget(title, window) for title in ("Steps", "Matrix")]
    for dock in docks:
        dock.setWidget(QWidget())
    asked = []
    access = KeyboardAccess(
        Parts(
            window=window,
            scene=scene,
            status=status,
            docks=docks,
            state=RotationState(),
            players=(),
            ask_orbit_point=lambda: asked.append(True),
        )
    )
    assert window.menuBar().actions() == [], "the menus list its actions, it adds none"
    assert scene.accessibleName() == "3D scene" and status.accessibleName() == "Status"
    held = {action.shortcut().toString(): action for action in window.actions()}
    assert (
        held["F6"] is access.cycle.next_action and held["Shift+F6"] is access.cycle.previous_action
    )
    assert held["Shift+O"] is access.type_orbit_action
    access.type_orbit_action.trigger()
    assert asked == [True]
    access.detach()
