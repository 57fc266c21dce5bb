"""The main window: the one place that builds the state, the views and the scene and wires them.

Its parts each get what they need when built: the docks (:mod:`app.qt.docks`), the
menus (:mod:`app.qt.menus`, from tables of actions), the scene's input
(:mod:`app.qt.scene_input`), the scene kept showing the lesson (:mod:`app.qt.scene_view`),
the status line, the first frame, dropped files, the far model's question, the Beyond
dialogs and the keyboard's access.
"""

from __future__ import annotations

import functools
import signal
import socket
import sys
from types import FrameType

from PySide6.QtCore import QByteArray, QObject, QSettings, QSocketNotifier, QTimer
from PySide6.QtGui import QCloseEvent, QDragEnterEvent, QDropEvent
from PySide6.QtWidgets import QApplication, QMainWindow, QMessageBox, QWidget
from pyvistaqt import QtInteractor

from app.core.lesson import Lesson, load_lesson
from app.core.start_collector import collect_after_start
from app.qt import colours, i18n, theme
from app.qt.about import formula_folder, set_up_application
from app.qt.animation import Animator, StepPlayer
from app.qt.beyond import BeyondDialogs
from app.qt.commands import LessonCommands
from app.qt.context import AppContext
from app.qt.detail import MotionDetail
from app.qt.docks import build_docks, controls_box
from app.qt.documents import LessonDocument
from app.qt.drops import FileDrops
from app.qt.far_model import FarModelQuestion
from app.qt.first_frame import FirstFrame
from app.qt.i18n import tr_args
from app.qt.keyboard_access import KeyboardAccess, Parts
from app.qt.keys import KeyboardFocus
from app.qt.layout import LayoutPolicy
from app.qt.menus import MenuParts, WindowMenus
from app.qt.model_library import ModelLibrary
from app.qt.practice_hookup import practice_panel
from app.qt.presentation import Presentation, Stage
from app.qt.probe import ProbePoint
from app.qt.scene_input import SceneInput
from app.qt.scene_view import SceneView
from app.qt.state import RotationState
from app.qt.status import StatusLine
from app.qt.texts import caption_text
from app.qt.two_turns import MatrixToAxisDialog, TwoTurnsPanel
from app.qt.undo import LessonHistory
from app.qt.widgets.angle_control import AngleControl
from app.qt.widgets.axis_editor import AxisEditor
from app.qt.widgets.compare_panel import ComparePanel
from app.qt.widgets.errata_panel import ErrataPanel
from app.qt.widgets.frame_panel import FramePanel
from app.qt.widgets.matrix_panel import MatrixPanel
from app.qt.widgets.plane_panel import PlanePanel
from app.qt.widgets.steps_panel import StepsPanel
from app.scene.scene import CAPTION_FONT, Scene


def window_context(
    window: QMainWindow, context: AppContext | None, settings: QSettings
) -> AppContext:
    """``context``, or a new one, as the window's child, in the choices saved in ``settings``.

    The saved choices are the theme, the palette and the language.
    """
    context = context if context is not None else AppContext()
    context.setParent(window)
    context.theme.apply(theme.saved_theme(settings))
    context.colours.use(colours.saved_palette(settings))
    context.translations.install(i18n.saved_language(settings))
    return context


class MainWindow(QMainWindow):
    """The freerot window: the scene in the centre, the panels as docks.

    Parameters
    ----------
    state : RotationState
        The lesson the window shows and edits.
    settings : QSettings, optional
        Where the geometry and the dock layout are remembered; by default the
        user's freerot settings.
    context : AppContext, optional
        The window's palette, theme, language, readers and formula images, kept as its
        child; by default a new one, with no formula folder.
    """

    def __init__(
        self,
        state: RotationState,
        settings: QSettings | None = None,
        context: AppContext | None = None,
    ) -> None:
        super().__init__()
        self.state = state
        self.settings = settings if settings is not None else QSettings("freerot", "freerot")
        self.context = window_context(self, context, self.settings)
        self.animator = Animator(state, self)
        self.step_player = StepPlayer(state, self)
        self.history = LessonHistory(state, self)
        # A play is one change: undo goes back to before it, not one frame back.
        self.animator.playing_changed.connect(self.history.set_held)
        self.step_player.playing_changed.connect(self.history.set_held)
        self.library = ModelLibrary(self, state, self.settings, self.context.readers)
        self._build_scene()
        self.probe_point = ProbePoint(
            lambda name: self.library.vertices_for(self.library.mesh_for(name))
        )
        self.scene_view = SceneView(
            state, self.scene, self.plotter, self.library, self.handles, self.detail, self._playing
        )
        self.scene_view.model_arrived.connect(self._on_model_arrived)
        self.render_soon = self.scene_view.render_soon
        self._build_panels()
        controls = controls_box(self.axis_editor, self.angle_control)
        self.docks = build_docks(self, {"controls": controls.widget, **self._panels()})
        self.layout_policy = LayoutPolicy(self, self.docks, controls.layout, self.axis_editor)
        self.far_model = FarModelQuestion(self.scene, self.commands.put_u_at_model, self)
        self.library.opened.connect(self.far_model.offer)
        self.document = LessonDocument(
            self, state, self.scene, self.library, self.settings, colours=self.context.colours
        )
        self.document.modified_changed.connect(lambda _: self._update_title())
        self.drops = FileDrops(self.document, self.library)
        self.presentation = Presentation(
            Stage(
                window=self,
                docks=self.docks,
                compact=(self.steps_panel, self.matrix_panel),
                scene=self.scene,
                view=self.plotter,
                lesson=lambda: self.state.lesson,
                settings=self.settings,
            )
        )
        self.status_line = StatusLine(self.statusBar(), state, self.library)
        self.status, self.status_updates = self.status_line.label, self.status_line.updates
        self._build_access()
        self._build_menus()
        self._restore_settings()
        state.changed.connect(self._on_lesson_change)
        self._on_lesson_change(state.lesson)
        # The scene takes the keys at start, so Space and the arrows act at once
        # instead of editing the first spin box.
        self.plotter.setFocus()
        # The docks take their sizes at the first turn after the show, before anything is
        # drawn at the size they would leave.
        QTimer.singleShot(0, self.layout_policy.settle)
        self.first_frame = FirstFrame(
            self, self.plotter, self.presentation, self.handles, self.status_line, self.library
        )

    def _build_scene(self) -> None:
        """The 3D view, its scene, and what the pointer and the keys do on it."""
        # MSAA is off: on software OpenGL (llvmpipe, common on classroom VMs and CI)
        # it costs most of the frame; FXAA is switched on instead where the GPU is real.
        self.plotter = QtInteractor(self, multi_samples=0, auto_update=False)
        self.setCentralWidget(self.plotter)
        # Files are dropped on the window, which tells models from lessons.
        self.plotter.setAcceptDrops(False)
        self.setAcceptDrops(True)
        # VTK's one-letter keys (w, s, 3, e, q) would change the scene behind the lesson's back.
        self.plotter.iren.interactor.RemoveObservers("CharEvent")
        self.scene = Scene(
            self.plotter,
            light_source=self.library.light_for,
            faint_source=self.library.faint_for,
            vertices_source=self.library.vertices_for,
            caption_text=caption_text,
            fixed_text=self.tr("fixed"),
            ghost_text=self.tr("start"),
            printed_ghost_text=self.tr("as printed"),
            mistake_ghost_text=self.tr("mistake"),
            swapped_ghost_text=self.tr("steps swapped"),
            plane_text=self.tr("XZ plane"),
            caption_font=i18n.scene_font(CAPTION_FONT, self.context.translations.language),
        )
        self.scene.set_colours(*theme.scene_colours())
        self.scene.set_palette(self.context.colours.current, render=False)
        self.scene.set_text_scale(theme.text_scale())
        self.commands = LessonCommands(self.state, self.scene, self.plotter, self)
        self.keyboard = KeyboardFocus(self, self.plotter, self.commands.blank)
        self.detail = MotionDetail(self.scene, self.state, self, self._playing)
        self.scene_input = SceneInput(self.state, self.scene, self.plotter, self.statusBar())
        self.handles, self.picker = self.scene_input.handles, self.scene_input.picker

    def _build_panels(self) -> None:
        """The panels, built inside the window, not as windows of their own."""
        # A panel on its own is drawn at once, and one in a window being built only once it
        # can be seen, so that the tabs behind others (Compare's timings, the errata's
        # formulas) cost nothing at start.
        state = self.state
        self.axis_editor = AxisEditor(state, self, orbit_of=self.probe_point.orbit)
        self.angle_control = AngleControl(state, self.animator, self)
        self.matrix_panel = MatrixPanel(state, self)
        point, palette = self.probe_point, self.context.colours
        self.frame_panel = FramePanel(state, point_of=point, parent=self, colours=palette)
        self.steps_panel = StepsPanel(state, self.step_player, self)
        self.errata_panel = ErrataPanel(state, self, colours=palette)
        self.compare_panel = ComparePanel(state, self.library.points, self)
        self.practice_panel = practice_panel(self, state, palette, self.scene_view)
        self.plane_panel = PlanePanel(state, point_of=point, parent=self, colours=palette)
        for row in (self.frame_panel.probe_row, self.plane_panel.probe_row):
            row.pick_requested.connect(functools.partial(self.picker.start, "probe"))
        self.frame_panel.refresh_point()
        self.plane_panel.refresh()

    def _panels(self) -> dict[str, QWidget]:
        return {
            "steps": self.steps_panel,
            "frame": self.frame_panel,
            "plane": self.plane_panel,
            "errata": self.errata_panel,
            "practice": self.practice_panel,
            "matrix": self.matrix_panel,
            "compare": self.compare_panel,
        }

    def _build_access(self) -> None:
        self.access = KeyboardAccess(
            Parts(
                window=self,
                scene=self.plotter,
                status=self.status,
                docks=list(self.docks.values()),
                state=self.state,
                players=(self.animator.playing_changed, self.step_player.playing_changed),
                ask_orbit_point=self.axis_editor.ask_orbit_point,
            )
        )

    def _build_menus(self) -> None:
        self.beyond = BeyondDialogs(
            self.state, self.scene, self, self.docks["steps"], self.layout_policy
        )
        self.menu_bar = WindowMenus(
            MenuParts(
                window=self,
                state=self.state,
                history=self.history,
                document=self.document,
                library=self.library,
                scene=self.scene,
                picker=self.picker,
                animator=self.animator,
                step_player=self.step_player,
                steps_panel=self.steps_panel,
                presentation=self.presentation,
                layout_policy=self.layout_policy,
                docks=self.docks,
                commands=self.commands,
                settings=self.settings,
                context=self.context,
                show_two_turns=self.beyond.show_two_turns,
                show_matrix_to_axis=self.beyond.show_matrix_to_axis,
                renderer=lambda: self.renderer,
                panes=(self.access.cycle.next_action, self.access.cycle.previous_action),
                type_orbit=self.access.type_orbit_action,
            )
        )
        menus = self.menu_bar
        menus.theme_changed.connect(self._on_theme_change)
        menus.handles_toggled.connect(self.scene_input.show_handles)
        # Read by tests and scripts as the window's own.
        self.menus, self.view_actions = menus.menus, menus.view_actions
        self.model_actions, self.large_actions = menus.model_actions, menus.large_actions
        self.play_action, self.leave_action = menus.play_action, menus.leave_action
        self.handles_action, self.classic_colours = menus.handles_action, menus.classic_colours
        self.theme_menu, self.language_menu = menus.theme_menu, menus.language_menu
        self.recent_menu, self.show_about = menus.recent_menu, menus.show_about

    @property
    def two_turns(self) -> TwoTurnsPanel:
        """The "Two turns make one" panel, tabbed with the steps beside the scene."""
        return self.beyond.two_turns

    @property
    def matrix_to_axis(self) -> MatrixToAxisDialog:
        """The "From matrix to axis" dialog."""
        return self.beyond.matrix_to_axis

    @property
    def far_model_question(self) -> QMessageBox | None:
        """The question asked when an opened model lies far from the axis, while it waits."""
        return self.far_model.question

    @property
    def renderer(self) -> str:
        """The OpenGL renderer's description, "unknown" until the first frame."""
        return self.status_line.renderer

    @property
    def started(self) -> bool:
        """Whether the window has put its first frame on the screen and done what waited for it."""
        return self.first_frame.done

    def _playing(self) -> bool:
        return self.animator.playing or self.step_player.playing

    def look(self, name: str) -> None:
        """Turn the camera to a named view; along the axis, also in parallel projection."""
        self.commands.look(name)

    def apply_pending_axis(self) -> None:
        """Apply the last axis a handle asked for."""
        self.scene_input.apply_pending_axis()

    def _on_theme_change(self) -> None:
        self.scene.set_colours(*theme.scene_colours())
        self.scene.caption_text = caption_text
        self.scene.caption_font = i18n.scene_font(
            self.scene.caption_font, self.context.translations.language
        )
        self.presentation.restyle()
        self.plotter.render()

    def dragEnterEvent(self, event: QDragEnterEvent) -> None:  # noqa: N802 - Qt's name
        """Accept one dropped file: a lesson or a mesh."""
        self.drops.enter(event)

    def dropEvent(self, event: QDropEvent) -> None:  # noqa: N802 - Qt's name
        """Open a dropped lesson, or read a dropped mesh as the model."""
        self.drops.drop(event)

    def _on_model_arrived(self) -> None:
        self._on_lesson_change(self.state.lesson)
        self.status_updates.request(self.state.lesson)

    def _on_lesson_change(self, lesson: Lesson) -> None:
        if not self.scene_view.show(lesson):
            return
        self.menu_bar.follow(lesson)
        self._update_title()

    def _update_title(self) -> None:
        # Called on every lesson change, so on every frame of a play: a window manager is
        # told only of a title that changed.
        title = tr_args(self.tr("%1[*] — freerot"), self.document.name)
        if title != self.windowTitle():
            self.setWindowTitle(title)
        if self.isWindowModified() != self.document.modified:
            self.setWindowModified(self.document.modified)

    def _restore_settings(self) -> None:
        geometry = self.settings.value("window/geometry")
        layout = self.settings.value("window/state")
        compact = str(self.settings.value("window/compact", "false")).lower() == "true"
        if isinstance(geometry, QByteArray):
            self.setProperty("savedCompact", compact)
            self.layout_policy.restore(
                geometry, layout if isinstance(layout, QByteArray) else QByteArray()
            )
        else:
            self.layout_policy.first_launch()

    def closeEvent(self, event: QCloseEvent) -> None:  # noqa: N802 - Qt's name
        if not self.document.maybe_save():
            event.ignore()
            return
        self.presentation.leave()
        self.keyboard.detach()
        self.access.detach()
        self.animator.stop()
        self.step_player.stop()
        self.settings.setValue("window/geometry", self.saveGeometry())
        self.settings.setValue("window/state", self.saveState())
        self.settings.setValue("window/compact", self.layout_policy.compact)
        self.settings.sync()
        self.plotter.close()
        self.library.stop_waiting()
        self.context.close()
        super().closeEvent(event)


def prepare_application() -> QApplication:
    """The application as the window starts in it: named, and with its type."""
    application = QApplication.instance() or QApplication(sys.argv[:1])
    assert isinstance(application, QApplication)
    set_up_application(application)
    font = application.font()
    font.setPointSizeF(max(font.pointSizeF(), 11.0))
    application.setFont(font)
    return application


class InterruptCloses:
    """Make SIGINT, Ctrl-C in the terminal, close the window at once and end the event loop.

    Python runs a signal's handler only between bytecodes, never while Qt's loop
    waits in C++, and a KeyboardInterrupt raised in a slot or a VTK callback
    left the app running, or ended it with a traceback. Here the signal's
    wakeup byte goes to a socket that Qt watches, which wakes the loop; the
    handler closes every window without asking to save, as SIGTERM would end
    the app, and :func:`run_app` then says so in one line.
    """

    def __init__(self, parent: QObject) -> None:
        self.interrupted = False
        self._reader, self._writer = socket.socketpair()
        self._writer.setblocking(False)
        signal.set_wakeup_fd(self._writer.fileno())
        self._notifier = QSocketNotifier(self._reader.fileno(), QSocketNotifier.Type.Read, parent)
        self._notifier.activated.connect(lambda: self._reader.recv(64))
        signal.signal(signal.SIGINT, self._on_interrupt)

    def _on_interrupt(self, signum: int, frame: FrameType | None) -> None:
        # It may come while the window is half built: only a flag, and the rest posted,
        # since the loop may not run yet and a quit before it starts would be lost.
        self.interrupted = True
        QTimer.singleShot(0, self._close_all)

    def close(self) -> None:
        """Give SIGINT back to Python's handler and close the sockets."""
        signal.signal(signal.SIGINT, signal.default_int_handler)
        signal.set_wakeup_fd(-1)
        self._notifier.setEnabled(False)
        self._reader.close()
        self._writer.close()

    @staticmethod
    def _close_all() -> None:
        for widget in QApplication.topLevelWidgets():
            if isinstance(widget, MainWindow) and hasattr(widget, "document"):
                widget.document.discard_changes()
        QApplication.closeAllWindows()
        QApplication.quit()


def run_app(lesson_path: str | None = None) -> int:
    """Open the window, with a saved lesson if given, and run until it closes.

    Raises
    ------
    KeyboardInterrupt
        After SIGINT closed the window (:class:`InterruptCloses`).
    """
    lesson = load_lesson(lesson_path) if lesson_path else None
    application = prepare_application()
    # Before the window is built: a KeyboardInterrupt inside its build left pyvista's
    # half-made plotter to fail again as the interpreter ended.
    interrupt = InterruptCloses(application)
    try:
        window = MainWindow(RotationState(), context=AppContext(formula_folder()))
        window.show()
        QTimer.singleShot(0, collect_after_start)
        if lesson is not None and lesson_path is not None:
            # Its model file is read as any other, while the window already answers.
            window.document.show_lesson(lesson, lesson_path)
        status = application.exec()
    finally:
        interrupt.close()
    if interrupt.interrupted:
        raise KeyboardInterrupt
    return status
