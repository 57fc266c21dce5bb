"""The main window: the one place that builds the state, the views and the scene and wires them."""

from __future__ import annotations

import functools
import signal
import socket
import sys
from types import FrameType

from PySide6.QtCore import (
    QT_TRANSLATE_NOOP,
    QByteArray,
    QCoreApplication,
    QEvent,
    QMimeData,
    QObject,
    QSettings,
    QSocketNotifier,
    Qt,
    QTimer,
)
from PySide6.QtGui import (
    QAction,
    QActionGroup,
    QCloseEvent,
    QDragEnterEvent,
    QDropEvent,
    QKeySequence,
)
from PySide6.QtWidgets import (
    QApplication,
    QDockWidget,
    QMainWindow,
    QMenu,
    QMessageBox,
    QScrollArea,
    QVBoxLayout,
    QWidget,
)
from pyvistaqt import QtInteractor

from app.core.camera_views import VIEWS
from app.core.lesson import ANGLE_LIMIT, Lesson, load_lesson
from app.core.safe_read import display_name
from app.core.start_collector import collect_after_start
from app.io import models
from app.qt import colours, i18n, keyboard_access, theme
from app.qt.about import add_about_action, formula_folder, set_up_application
from app.qt.animation import Animator, StepPlayer
from app.qt.context import AppContext
from app.qt.controls.labels import ElidedLabel
from app.qt.controls.numbers import number, vector
from app.qt.controls.probe_row import PICK_KEY
from app.qt.controls.updates import ShownUpdates
from app.qt.controls.wheel import scroll_past_fields
from app.qt.detail import MotionDetail
from app.qt.documents import FALLBACK_MODEL, LessonDocument
from app.qt.i18n import tr_args
from app.qt.keys import KeyboardFocus
from app.qt.layout import LayoutPolicy
from app.qt.model_library import Gallery, ModelLibrary
from app.qt.picking import SurfacePicker
from app.qt.presentation import LARGE_PANELS, Presentation, Stage
from app.qt.probe import ProbePoint
from app.qt.settle import QUIET_MS, DrawSoon
from app.qt.state import RotationState
from app.qt.texts import caption_text, model_title
from app.qt.two_turns import MatrixToAxisDialog, TwoTurnsPanel
from app.qt.undo import LessonHistory
from app.qt.web_page import export_web_page
from app.qt.widgets.angle_control import AngleControl
from app.qt.widgets.axis_editor import AxisEditor
from app.qt.widgets.compare_panel import ComparePanel
from app.qt.widgets.errata_panel import ErrataPanel
from app.qt.widgets.frame_panel import FramePanel
from app.qt.widgets.matrix_panel import MatrixPanel
from app.qt.widgets.plane_panel import PlanePanel
from app.qt.widgets.practice_panel import PracticePanel
from app.qt.widgets.steps_panel import StepsPanel
from app.scene.handles import AxisHandles
from app.scene.renderer import is_software_renderer, renderer_description
from app.scene.scene import Scene
from app.scene.screw_display import ScrewDisplay

CONVENTIONS_HTML = QT_TRANSLATE_NOOP(
    "Conventions",
    """
<h3>Conventions</h3>
<ul>
<li><b>Right-handed frame.</b> X × Y = Z: with the right hand, X along the thumb, Y along
the index finger, Z along the middle finger.</li>
<li><b>Column vectors.</b> A point p moves to R·p; with the axis through u it moves to
R·(p − u) + u, which is M·(p, 1) with M = (R t; 0 1) and t = u − R·u.</li>
<li><b>Active rotation.</b> The object turns; the world frame stays.</li>
<li><b>Positive sense.</b> A positive θ turns counter-clockwise when seen from the tip of the
direction c looking back towards u: the right-hand rule, with the thumb along c and the
fingers curling the way the object turns.</li>
<li><b>Units.</b> The app speaks degrees; the freerot library takes radians unless
<code>degrees=True</code>.</li>
</ul>
""",
)

ANGLE_STEP = 1.0
ANGLE_BIG_STEP = 10.0


#: How long after a big model is set up its first frame is drawn: time for the turn in
#: which the panels show the new model (about 20 ms with llvmpipe), which would
#: otherwise run in the same turn as the frame, since Qt fires every due timer at once.
FIRST_FRAME_DELAY_MS = 30

#: How long after it is built a window that has not yet put a frame on the screen (one
#: never shown, or shown on a platform that does not say) does what waits for that frame.
FIRST_FRAME_WAIT_MS = 2000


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
        The window's palette, theme, language, readers and formula images; the
        window keeps it as its child. By default a new one, with no formula folder.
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
        self.context = context if context is not None else AppContext()
        self.context.setParent(self)
        self.context.theme.apply(theme.saved_theme(self.settings))
        self.context.colours.use(colours.saved_palette(self.settings))
        self.context.translations.install(i18n.saved_language(self.settings))
        self.animator = Animator(state, self)
        self.step_player = StepPlayer(state, self)
        self.history = LessonHistory(state, self)
        # A play is one change: undo goes back to before it, not one frame back.
        self.animator.playing_changed.connect(self.history.set_held)
        self.step_player.playing_changed.connect(self.history.set_held)
        # MSAA is off: on software OpenGL (llvmpipe, common on classroom VMs and CI)
        # it costs most of the frame; FXAA is switched on instead where the GPU is real.
        self.plotter = QtInteractor(self, multi_samples=0, auto_update=False)
        # Files are dropped on the window, which tells models from lessons.
        self.plotter.setAcceptDrops(False)
        self.setAcceptDrops(True)
        # VTK's one-letter keys (w: wireframe, s: surface, 3: stereo, e/q: quit) would
        # change the scene behind the lesson's back; the window's own keys stay.
        self.plotter.iren.interactor.RemoveObservers("CharEvent")
        self.scene = Scene(self.plotter)
        # The lessons of one turn of the event loop (a drag, held keys) make one frame;
        # a play's, one a tick, are drawn at once.
        self.render_soon = DrawSoon(
            self, self._render_scene, lambda: self.animator.playing or self.step_player.playing
        )
        self.scene.set_colours(*theme.scene_colours())
        self.scene.set_palette(self.context.colours.current, render=False)
        self.scene.set_text_scale(theme.text_scale())
        self.scene.caption_text = caption_text
        self.scene.fixed_text = self.tr("fixed")
        self.scene.ghost_text = self.tr("start")
        self.scene.printed_ghost_text = self.tr("as printed")
        self.scene.caption_font = i18n.scene_font(
            self.scene.caption_font, self.context.translations.language
        )
        self.keyboard = KeyboardFocus(self, self.plotter, self.blank)
        self.detail = MotionDetail(
            self.scene, state, self, lambda: self.animator.playing or self.step_player.playing
        )
        self.handles = AxisHandles(self.plotter, self._request_axis, self._shift_pressed)
        self.scene.labels.grips = self.handles.footprint
        self.picker = SurfacePicker(self.scene, self.plotter, self._on_pick, self._on_prompt)
        # Drags come faster than frames: keep the last one and apply it once per frame.
        self._pending_axis: tuple[tuple[float, ...], tuple[float, ...]] | None = None
        self._axis_timer = QTimer(self)
        self._axis_timer.setSingleShot(True)
        self._axis_timer.setInterval(16)
        self._axis_timer.timeout.connect(self.apply_pending_axis)
        self.setCentralWidget(self.plotter)
        self.renderer = "unknown"
        self.library = ModelLibrary(self, state, self.settings, self.context.readers)
        self._shown_mesh: object = None
        self._frame_due = False
        #: The question asked when an opened model lies far from the axis, while it waits.
        self.far_model_question: QMessageBox | None = None

        # Built inside the window, not as windows of their own: a panel on its own is drawn
        # at once, and one in a window being built only once it can be seen, so that the
        # tabs behind others (Compare's timings, the errata's formulas) cost nothing at start.
        self.axis_editor = AxisEditor(state, self)
        self.angle_control = AngleControl(state, self.animator, self)
        self.matrix_panel = MatrixPanel(state, self)
        self.frame_panel = FramePanel(state, parent=self, colours=self.context.colours)
        self.steps_panel = StepsPanel(state, self.step_player, self)
        self.errata_panel = ErrataPanel(state, self, colours=self.context.colours)
        self.compare_panel = ComparePanel(state, self.library.points, self)
        self.practice_panel = PracticePanel(state, parent=self, colours=self.context.colours)
        self.plane_panel = PlanePanel(state, parent=self, colours=self.context.colours)
        controls = QWidget()
        controls_layout = QVBoxLayout(controls)
        controls_layout.setSpacing(2 * controls.fontMetrics().height())
        # Thin above and below: on a 1280×720 screen these pixels are what lets the side
        # docks' tabs show their whole titles.
        margin = controls_layout.contentsMargins()
        controls_layout.setContentsMargins(margin.left(), 4, margin.right(), 4)
        controls_layout.addWidget(self.axis_editor)
        controls_layout.addWidget(self.angle_control)
        controls_layout.addStretch(1)
        self.controls_layout = controls_layout
        left = Qt.DockWidgetArea.LeftDockWidgetArea
        right = Qt.DockWidgetArea.RightDockWidgetArea
        bottom = Qt.DockWidgetArea.BottomDockWidgetArea
        self.docks = {
            # The lesson's own fields, which the wheel turns wherever the pointer is: the
            # bar scrolls only while a refusal's line shows, and then the same wheel that
            # made the refusal must be able to undo it.
            "controls": self._dock(self.tr("Axis and angle"), controls, left, wheel_scrolls=False),
            "steps": self._dock(self.tr("Steps"), self.steps_panel, right),
            "frame": self._dock(self.tr("Frame A"), self.frame_panel, right),
            "plane": self._dock(self.tr("§1 Plane"), self.plane_panel, right),
            "errata": self._dock(self.tr("Errata"), self.errata_panel, right),
            "practice": self._dock(self.tr("Practice"), self.practice_panel, right),
            "matrix": self._dock(self.tr("Matrix"), self.matrix_panel, bottom),
            "compare": self._dock(self.tr("Compare"), self.compare_panel, bottom),
        }
        # Stable names for saveState, whatever the titles' language.
        for name, dock in self.docks.items():
            dock.setObjectName(f"dock_{name}")
        for name in ("frame", "plane", "errata", "practice"):
            self.tabifyDockWidget(self.docks["steps"], self.docks[name])
        self.tabifyDockWidget(self.docks["matrix"], self.docks["compare"])
        self.docks["steps"].raise_()
        self.docks["matrix"].raise_()
        self.resizeDocks(
            [self.docks["controls"], self.docks["steps"]], [400, 480], Qt.Orientation.Horizontal
        )
        self.resizeDocks([self.docks["matrix"]], [300], Qt.Orientation.Vertical)
        self.layout_policy = LayoutPolicy(self)

        self.library.loaded.connect(self._on_file_read)
        self.library.opened.connect(self._offer_axis_through_model)
        self.scene.light_source = self.library.light_for
        self.scene.faint_source = self.library.faint_for
        self.scene.vertices_source = self.library.vertices_for
        self.probe_point = ProbePoint(
            lambda name: self.library.vertices_for(self.library.mesh_for(name))
        )
        self.frame_panel.point_of = self.plane_panel.point_of = self.probe_point
        for row in (self.frame_panel.probe_row, self.plane_panel.probe_row):
            row.pick_requested.connect(functools.partial(self.picker.start, "probe"))
        self.frame_panel.refresh_point()
        self.plane_panel.refresh()
        self.document = LessonDocument(
            self, state, self.scene, self.library, colours=self.context.colours
        )
        self.document.modified_changed.connect(lambda _: self._update_title())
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
        self.status = ElidedLabel()
        self.statusBar().addPermanentWidget(self.status, 1)
        self.status_updates = ShownUpdates(self.status, state, self._show_status)
        self._build_menus()
        self.access = keyboard_access.install(
            keyboard_access.Parts(
                window=self,
                scene=self.plotter,
                status=self.status,
                docks=self.docks,
                panels_menu=self.menus["Panels"],
                model_menu=self.menus["Model"],
                view_actions=self.view_actions,
                handles_action=self.handles_action,
                classic_colours=self.classic_colours,
                state=self.state,
                players=(self.animator.playing_changed, self.step_player.playing_changed),
                ask_orbit_point=self.axis_editor.ask_orbit_point,
            )
        )
        self.axis_editor.orbit_of = self.probe_point.orbit
        self._restore_settings()

        state.changed.connect(self._on_lesson_change)
        self._on_lesson_change(state.lesson)
        # The scene takes the keys at start, so Space and the arrows act at once
        # instead of editing the first spin box.
        self.plotter.setFocus()
        # The docks take their sizes at the first turn after the show, before anything is
        # drawn at the size they would leave. What can wait comes once the window has put
        # its first frame on the screen (its first update request), not before it; a window
        # that never shows one gets it later.
        QTimer.singleShot(0, self.layout_policy.settle)
        self._first_frame_done = False
        self._first_frame_timer = QTimer(self)
        self._first_frame_timer.setSingleShot(True)
        self._first_frame_timer.timeout.connect(self._after_first_frame)
        self._first_frame_timer.start(FIRST_FRAME_WAIT_MS)

    def _dock(
        self,
        title: str,
        widget: QWidget,
        area: Qt.DockWidgetArea,
        wheel_scrolls: bool = True,
    ) -> QDockWidget:
        dock = QDockWidget(title, self)
        dock.setObjectName(f"dock_{title}")
        scroll = QScrollArea()
        scroll.setWidget(widget)
        scroll.setWidgetResizable(True)
        scroll.setFrameShape(QScrollArea.Shape.NoFrame)
        # Wide enough for the content, so that no panel opens with a sideways scroll bar.
        scroll.setMinimumWidth(
            min(
                widget.sizeHint().width() + scroll.verticalScrollBar().sizeHint().width(),
                520,
            )
        )
        if wheel_scrolls:
            scroll_past_fields(scroll)
        dock.setWidget(scroll)
        self.addDockWidget(area, dock)
        return dock

    def _action(
        self, menu_title: str, text: str, slot: object, shortcut: str | None = None
    ) -> QAction:
        action = QAction(text, self)
        if shortcut:
            action.setShortcut(QKeySequence(shortcut))
        action.triggered.connect(slot)
        self.menus[menu_title].addAction(action)
        self.addAction(action)
        return action

    def _build_menus(self) -> None:
        bar = self.menuBar()
        titles = {
            "File": self.tr("&File"),
            "Edit": self.tr("&Edit"),
            "View": self.tr("&View"),
            "Model": self.tr("&Model"),
            "Animation": self.tr("&Animation"),
            "Beyond": self.tr("&Beyond the paper"),
            "Help": self.tr("&Help"),
        }
        self.menus = {key: bar.addMenu(title) for key, title in titles.items()}
        self._action("File", self.tr("&Open lesson…"), lambda: self.document.open(), "Ctrl+O")
        self._action("File", self.tr("&Save lesson"), self.document.save, "Ctrl+S")
        self._action(
            "File", self.tr("Save lesson &as…"), lambda: self.document.save_as(), "Ctrl+Shift+S"
        )
        self._action(
            "File",
            self.tr("Export &web page…"),
            lambda: export_web_page(self.document),
            "Ctrl+Shift+H",
        )
        self.menus["File"].addSeparator()
        self._action("File", self.tr("Open &model…"), lambda: self.library.open_model(), "Ctrl+M")
        self.menus["File"].addSeparator()
        self._action(
            "File", self.tr("Export &image…"), lambda: self.document.export_image(), "Ctrl+E"
        )
        self._action(
            "File",
            self.tr("Export a&nimation…"),
            lambda: self.document.export_animation(),
            "Ctrl+Shift+E",
        )
        self.menus["File"].addSeparator()
        self._action("File", self.tr("&Quit"), self.close, "Ctrl+Q")

        undo = self.history.stack.createUndoAction(self, self.tr("&Undo"))
        undo.setShortcuts([QKeySequence("Ctrl+Z")])
        redo = self.history.stack.createRedoAction(self, self.tr("&Redo"))
        redo.setShortcuts([QKeySequence("Ctrl+Shift+Z"), QKeySequence("Ctrl+Y")])
        for action in (undo, redo):
            self.menus["Edit"].addAction(action)
            self.addAction(action)

        self._build_view_menu()

        self._action("Model", self.tr("&Gallery…"), self.show_gallery, "Ctrl+G")
        self.menus["Model"].addSeparator()
        for mode, text, key in (
            ("point", self.tr("Pick the axis point u on the model"), "U"),
            ("orbit", self.tr("Pick the orbit point on the model"), "O"),
            ("two", self.tr("Pick two points for the axis"), "T"),
            ("probe", self.tr("Pick the point p of §1 and §4 on the model"), PICK_KEY),
        ):
            self._action("Model", text, functools.partial(self.picker.start, mode), key)
        self._action(
            "Model", self.tr("Put u at the model's centre"), self.put_u_at_model, "Shift+U"
        )
        self.menus["Model"].addSeparator()
        self.menus["Model"].addAction(
            self.tr("Open a model file…"), lambda: self.library.open_model()
        )
        self.recent_menu = self.menus["Model"].addMenu(self.tr("Recent model files"))
        self.library.recent_changed.connect(self._fill_recent)
        self._fill_recent()
        self.menus["Model"].addSeparator()
        group = QActionGroup(self)
        self.model_actions: dict[str, QAction] = {}
        for name in models.BUILTIN_MODELS:
            action = QAction(model_title(name), self, checkable=True)
            action.triggered.connect(lambda _=False, n=name: self.state.set_model(n))
            group.addAction(action)
            self.menus["Model"].addAction(action)
            self.model_actions[name] = action

        self.play_action = self._action(
            "Animation", self.tr("Play / pause"), self.animator.toggle, "Space"
        )
        self._action(
            "Animation", self.tr("Step back 1°"), lambda: self.nudge_angle(-ANGLE_STEP), "Left"
        )
        self._action(
            "Animation", self.tr("Step forward 1°"), lambda: self.nudge_angle(ANGLE_STEP), "Right"
        )
        self._action(
            "Animation",
            self.tr("Step back 10°"),
            lambda: self.nudge_angle(-ANGLE_BIG_STEP),
            "Shift+Left",
        )
        self._action(
            "Animation",
            self.tr("Step forward 10°"),
            lambda: self.nudge_angle(ANGLE_BIG_STEP),
            "Shift+Right",
        )
        self._action(
            "Animation", self.tr("Reset the angle to 0°"), lambda: self.state.set_angle(0.0), "Home"
        )
        self.menus["Animation"].addSeparator()
        self._action("Animation", self.tr("Next step"), self.step_player.next, "PgDown")
        self._action("Animation", self.tr("Previous step"), self.step_player.previous, "PgUp")
        self._action(
            "Animation", self.tr("Play through the steps"), self.steps_panel.play_or_stop, "P"
        )

        self.screw_display = ScrewDisplay(self.scene)
        self._action("Beyond", self.tr("&Two turns make one…"), self.show_two_turns, "Ctrl+2")
        self._action(
            "Beyond", self.tr("From &matrix to axis…"), self.show_matrix_to_axis, "Ctrl+Shift+M"
        )

        self._action("Help", self.tr("&Conventions"), self.show_conventions, "F1")
        self.show_about = add_about_action(self, self.menus["Help"], lambda: self.renderer)

    def _build_view_menu(self) -> None:
        """View: the panels and the camera in submenus, so that it fits a 768-pixel screen."""
        view = self.menus["View"]
        # Thirty-odd entries stood taller than 768 pixels, and Qt put the last in a second
        # column: the docks and the camera's views are a submenu each.
        panels = self.menus["Panels"] = view.addMenu(self.tr("&Panels"))
        for dock in self.docks.values():
            panels.addAction(dock.toggleViewAction())
        panels.addSeparator()
        self._action(
            "Panels", self.tr("Restore the default layout"), self.layout_policy.fit, "Ctrl+Shift+R"
        )
        view.addSeparator()
        self.theme_menu = theme.ThemeMenu(
            self.settings, self.context.theme, self._on_theme_change, self
        )
        view.addMenu(self.theme_menu)
        self.classic_colours = colours.ClassicColoursAction(
            self.settings, self.context.colours, self.scene.set_palette, self
        )
        view.addAction(self.classic_colours)
        self.language_menu = i18n.LanguageMenu(self.settings, self.context.translations, self)
        view.addMenu(self.language_menu)
        view.addSeparator()
        self.view_actions: dict[str, QAction] = {}
        for name, text in (
            ("ghost", self.tr("Ghost of the start pose")),
            ("orbit", self.tr("Orbit circle")),
            ("frame", self.tr("Frame A triad")),
            ("world_axes", self.tr("World axes")),
            ("wrong_ghost", self.tr("Formula (3) as printed: the wrong ghost")),
        ):
            action = QAction(text, self, checkable=True)
            action.toggled.connect(lambda checked, n=name: self.state.set_view(**{n: checked}))
            view.addAction(action)
            self.view_actions[name] = action
        self.handles_action = QAction(
            self.tr("Axis handles (drag u and the tip; Shift snaps)"), self
        )
        self.handles_action.setCheckable(True)
        self.handles_action.setChecked(True)
        self.handles_action.toggled.connect(self._show_handles)
        view.addAction(self.handles_action)
        view.addSeparator()
        self._build_camera_menu(view.addMenu(self.tr("&Camera")))
        view.addSeparator()
        self._action("View", self.tr("Presentation"), self.presentation.toggle, "F11")
        self._action("View", self.tr("Start the presentation"), self.presentation.enter, "F5")
        self.leave_action = self._action(
            "View", self.tr("Leave the presentation or the picking"), self._escape, "Esc"
        )
        self._build_presented_menu(view.addMenu(self.tr("Presented &panel")))

    def _build_presented_menu(self, menu: QMenu) -> None:
        """View ▸ Presented panel: which panel a presentation shows large, and its type."""
        self.menus["Presented"] = menu
        group = QActionGroup(self)
        self.large_actions: dict[str | None, QAction] = {}
        choices: list[tuple[str | None, str]] = [(None, self.tr("Steps and matrix"))]
        choices += [(name, self.docks[name].windowTitle()) for name in LARGE_PANELS]
        for name, title in choices:
            action = QAction(title, self, checkable=True)
            action.triggered.connect(functools.partial(self.presentation.show_large, name))
            group.addAction(action)
            menu.addAction(action)
            self.large_actions[name] = action
        self.large_actions[None].setChecked(True)
        menu.addSeparator()
        for text, step, key in (
            (self.tr("Next panel large"), 1, "L"),
            (self.tr("Previous panel large"), -1, "Shift+L"),
        ):
            self._action("Presented", text, functools.partial(self._cycle_large, step), key)
        menu.addSeparator()
        larger = self._action(
            "Presented", self.tr("Larger type"), lambda: self.presentation.change_type(1)
        )
        larger.setShortcuts([QKeySequence("Ctrl++"), QKeySequence("Ctrl+=")])
        smaller = self._action(
            "Presented", self.tr("Smaller type"), lambda: self.presentation.change_type(-1)
        )
        smaller.setShortcuts([QKeySequence("Ctrl+-")])

    def _cycle_large(self, step: int) -> None:
        self.large_actions[self.presentation.cycle_large(step)].setChecked(True)

    def _build_camera_menu(self, camera: QMenu) -> None:
        self.menus["Camera"] = camera
        self._action("Camera", self.tr("Fit the camera"), self.scene.fit_camera, "F")
        view_titles = {
            "axis": self.tr("Look along the axis (down c, from its tip)"),
            "x": self.tr("Look along X (X towards you)"),
            "y": self.tr("Look along Y (Y towards you)"),
            "z": self.tr("Look along Z, from above"),
            "iso": self.tr("Isometric"),
        }
        for name, (text, key) in VIEWS.items():
            title = view_titles.get(name, text)
            self._action("Camera", title, functools.partial(self.look, name), key)
        self.view_actions["parallel"] = self._action(
            "Camera",
            self.tr("Parallel projection"),
            lambda on: self.state.set_view(parallel=on),
            "5",
        )
        self.view_actions["parallel"].setCheckable(True)

    # The Beyond dialogs are built when first asked for: at start they would cost 20 ms
    # of the window's build for what most lessons never open.
    @functools.cached_property
    def two_turns(self) -> TwoTurnsPanel:
        """The "Two turns make one" panel, tabbed with the steps beside the scene."""
        return TwoTurnsPanel(self.state, self.screw_display, self, beside=self.docks["steps"])

    @functools.cached_property
    def matrix_to_axis(self) -> MatrixToAxisDialog:
        """The "From matrix to axis" dialog."""
        return MatrixToAxisDialog(self.state, self.screw_display, self)

    def show_two_turns(self) -> None:
        self.two_turns.show()
        self.layout_policy.fit_tabs_later()

    def show_matrix_to_axis(self) -> None:
        self.matrix_to_axis.show()

    def _on_theme_change(self) -> None:
        self.scene.set_colours(*theme.scene_colours())
        self.scene.caption_text = caption_text
        self.scene.caption_font = i18n.scene_font(
            self.scene.caption_font, self.context.translations.language
        )
        self.presentation.restyle()
        self.plotter.render()

    def look(self, name: str) -> None:
        """Turn the camera to a named view; along the axis, also in parallel projection."""
        if name == "axis" and not self.state.lesson.view.parallel:
            self.state.set_view(parallel=True)
        self.scene.look(name)
        self.plotter.render()

    def blank(self, colour: str) -> None:
        """Blank the scene to ``colour``, or show it again if it is blanked."""
        self.scene.blank(None if self.scene.blanked else colour)

    def _show_handles(self, on: bool) -> None:
        self.handles.set_enabled(on, self.state.lesson)
        self.plotter.render()

    def _escape(self) -> None:
        self.picker.cancel()
        self.presentation.leave()

    def _shift_pressed(self) -> bool:
        interactor = self.plotter.iren.interactor if self.plotter.iren is not None else None
        return bool(interactor is not None and interactor.GetShiftKey())

    def _request_axis(self, point: tuple[float, ...], direction: tuple[float, ...]) -> None:
        self._pending_axis = (point, direction)
        if not self._axis_timer.isActive():
            self._axis_timer.start()

    def apply_pending_axis(self) -> None:
        """Apply the last axis a handle asked for."""
        if self._pending_axis is None:
            return
        point, direction = self._pending_axis
        self._pending_axis = None
        try:
            self.state.set_axis(point, direction)
        except ValueError as error:
            self.statusBar().showMessage(str(error), 4000)

    def _on_pick(self, mode: str, points: list[tuple[float, float, float]]) -> None:
        try:
            if mode == "point":
                self.state.set_axis(points[0], self.state.lesson.direction)
            elif mode == "orbit":
                self.state.set_orbit_point(points[0])
            elif mode == "probe":
                self.state.set_probe_point(points[0])
            else:
                self.state.set_axis_through(points[0], points[1])
        except ValueError as error:
            self.statusBar().showMessage(tr_args(self.tr("Not changed: %1"), error), 6000)

    def _on_prompt(self, text: str) -> None:
        if text:
            self.statusBar().showMessage(text)
        else:
            self.statusBar().clearMessage()

    def show_gallery(self) -> None:
        """Choose a built-in model by its picture."""
        Gallery(self.state, self, self.library.pictures).exec()

    def _fill_recent(self) -> None:
        self.recent_menu.clear()
        paths = self.library.recent()
        for path in paths:
            action = self.recent_menu.addAction(path)
            action.setData(path)
            action.triggered.connect(self._open_recent)
        self.recent_menu.setEnabled(bool(paths))

    def _open_recent(self) -> None:
        action = self.sender()
        if isinstance(action, QAction):
            self.library.open_model(str(action.data()))

    def dragEnterEvent(self, event: QDragEnterEvent) -> None:  # noqa: N802 - Qt's name
        """Accept one dropped file: a lesson or a mesh."""
        if self._dropped_path(event.mimeData()) is not None:
            event.acceptProposedAction()

    def dropEvent(self, event: QDropEvent) -> None:  # noqa: N802 - Qt's name
        """Open a dropped lesson, or read a dropped mesh as the model."""
        path = self._dropped_path(event.mimeData())
        if path is None:
            return
        event.acceptProposedAction()
        if path.lower().endswith(".json"):
            self.document.open(path)
        else:
            self.library.open_model(path)

    @staticmethod
    def _dropped_path(data: QMimeData) -> str | None:
        urls = [url for url in data.urls() if url.isLocalFile()]
        if len(urls) != 1:
            return None
        path = urls[0].toLocalFile()
        suffixes = (*models.SUPPORTED_SUFFIXES, ".json")
        return path if path.lower().endswith(suffixes) else None

    def nudge_angle(self, degrees: float) -> None:
        """Step the angle, staying within ±360°."""
        angle = self.state.lesson.angle + degrees
        self.state.set_angle(max(-ANGLE_LIMIT, min(ANGLE_LIMIT, angle)))

    def put_u_at_model(self) -> None:
        """Move the axis point u to the model's centre, keeping the direction c."""
        place = self.scene.placement
        if place is not None:
            self.state.set_axis(tuple(place.centre), self.state.lesson.direction)
            # The camera framed the orbit: now it frames the model, turning about itself.
            self.scene.fit_camera()

    def _offer_axis_through_model(self, path: object) -> None:
        # A part from a CAD file often sits far from the origin, and so from the axis: the
        # camera frames its orbit, and the part itself is a dot. Ask rather than move u.
        place = self.scene.placement
        if place is None or not place.far_from_axis:
            return
        box = QMessageBox(
            QMessageBox.Icon.Question,
            self.tr("The model is far from the axis"),
            tr_args(
                self.tr(
                    "%1 lies %2 from the axis and is %3 across: beside its orbit it is too "
                    "small to see. Put the axis point u at the model's centre, %4? "
                    "Model > Put u at the model's centre does it later too."
                ),
                display_name(str(path)),
                number(place.distance, significant=4),
                number(2 * place.radius, significant=3),
                vector(place.centre, 3),
            ),
            parent=self,
        )
        # A file's name is text, never markup to render.
        box.setTextFormat(Qt.TextFormat.PlainText)
        move = box.addButton(self.tr("Put u at its centre"), QMessageBox.ButtonRole.AcceptRole)
        box.addButton(self.tr("Keep u"), QMessageBox.ButtonRole.RejectRole)
        box.setDefaultButton(move)
        box.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
        move.clicked.connect(self.put_u_at_model)
        box.finished.connect(lambda _: setattr(self, "far_model_question", None))
        self.far_model_question = box
        # Not exec(): the window keeps answering while the question waits.
        box.open()

    def show_conventions(self) -> None:
        """Explain right-handedness, active rotation and the positive sense."""
        QMessageBox.information(
            self,
            self.tr("freerot conventions"),
            QCoreApplication.translate("Conventions", str(CONVENTIONS_HTML)),
        )

    def _show_model(self, lesson: Lesson) -> bool:
        """Hand the scene the lesson's mesh when it is not the one drawn; False if unread."""
        try:
            mesh = self.library.mesh_for(lesson.model)
        except models.ModelLoadError:
            # Only the library reads files: read this one, and show it once read.
            fallback = functools.partial(self.state.set_model, FALLBACK_MODEL)
            self.library.read(lesson.model, lambda _: None, lambda message: fallback())
            return False
        if mesh is not self._shown_mesh:
            self.scene.show(lesson, mesh, render=False)
            self._shown_mesh = mesh
        else:
            self.scene.show(lesson, render=False)
        return True

    def _on_file_read(self, _: str, mesh: object) -> None:
        # A file named by the lesson, read after the lesson came: shown now, light first.
        if mesh is not self._shown_mesh:
            self.detail.arrive()
            self._on_lesson_change(self.state.lesson)
            self.status_updates.request(self.state.lesson)

    def _on_lesson_change(self, lesson: Lesson) -> None:
        shown = self._shown_mesh
        if not self._show_model(lesson):
            return
        self.handles.show(lesson, self.scene.placement)
        if self._shown_mesh is not shown and self.scene.has_light_copy:
            # A big model's set-up and its first frame each hold the window for tens of
            # milliseconds: the frame comes in a later turn, so that input and timers
            # are served between the two.
            self._frame_due = True
            QTimer.singleShot(FIRST_FRAME_DELAY_MS, self._draw_due_frame)
        else:
            self._frame_due = False
            self.render_soon.request()
        for name, action in self.view_actions.items():
            action.blockSignals(True)
            action.setChecked(getattr(lesson.view, name))
            action.blockSignals(False)
        if lesson.model in self.model_actions:
            self.model_actions[lesson.model].setChecked(True)
        self._update_title()

    def _render_scene(self) -> None:
        if not getattr(self.plotter, "_closed", True):
            self.plotter.render()

    def _draw_due_frame(self) -> None:
        if self._frame_due and not getattr(self.plotter, "_closed", True):
            self._frame_due = False
            self.plotter.render()

    def _show_status(self, lesson: Lesson) -> None:
        axis = lesson.axis
        model = self.library.description(lesson.model)
        self.status.set_full_text(
            tr_args(
                self.tr("Axis through u = %1 along c = %2   ·   θ = %3°   ·   model: %4"),
                vector(axis.point, 3),
                vector(axis.direction, 3),
                number(lesson.angle, 1),
                model,
            )
            + f"   ·   OpenGL: {self.renderer}"
        )

    def _update_title(self) -> None:
        # Called on every lesson change, so on every frame of a play: a window manager is
        # told only of a title that changed.
        title = tr_args(self.tr("%1[*] — freerot"), self.document.name)
        if title != self.windowTitle():
            self.setWindowTitle(title)
        if self.isWindowModified() != self.document.modified:
            self.setWindowModified(self.document.modified)

    @property
    def started(self) -> bool:
        """Whether the window has put its first frame on the screen and done what waited for it."""
        return self._first_frame_done

    def event(self, event: QEvent) -> bool:
        """Qt's handling; the first update request on screen, the first frame, starts the rest."""
        handled = super().event(event)
        if event.type() == QEvent.Type.UpdateRequest and not self._first_frame_done:
            # Requests before the window is exposed paint nothing on the screen.
            handle = self.windowHandle()
            if handle is not None and handle.isExposed():
                self._first_frame_timer.start(0)
        return handled

    def _after_first_frame(self) -> None:
        if getattr(self.plotter, "_closed", True):
            return
        if self.presentation.hold.holding:
            # A presentation toggle under way would be held up, and its scene drawn at a
            # size on the way: this waits for the toggle to settle.
            self._first_frame_timer.start(QUIET_MS)
            return
        self._first_frame_done = True
        self.handles.realize()
        window = self.plotter.render_window
        # The show has drawn the first frame already; each frame more is a start's 25 ms.
        if window is not None and window.GetNeverRendered():
            self.plotter.render()
        self.renderer = renderer_description(self.plotter)
        if not is_software_renderer(self.renderer):
            self.plotter.enable_anti_aliasing("fxaa")
            self.plotter.render()
        self.status_updates.request(self.state.lesson)
        # From now on a reader waits, started at idle, so that an open need not start one.
        self.library.warm_up()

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
                widget.document.ask_to_save = lambda: QMessageBox.StandardButton.Discard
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
