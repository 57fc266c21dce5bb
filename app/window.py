"""The main window: the one place that builds the state, the views and the scene and wires them."""

from __future__ import annotations

import sys

from PySide6.QtCore import QByteArray, QSettings, Qt, QTimer
from PySide6.QtGui import QAction, QActionGroup, QCloseEvent, QKeySequence
from PySide6.QtWidgets import (
    QApplication,
    QDockWidget,
    QLabel,
    QMainWindow,
    QMessageBox,
    QScrollArea,
    QVBoxLayout,
    QWidget,
)
from pyvistaqt import QtInteractor

from app import models
from app.animation import Animator, StepPlayer
from app.documents import LessonDocument
from app.lesson import Lesson, load_lesson
from app.presentation import Presentation
from app.scene import Scene, is_software_renderer, renderer_description
from app.state import ANGLE_LIMIT, RotationState
from app.widgets.angle_control import AngleControl
from app.widgets.axis_editor import AxisEditor
from app.widgets.common import vector
from app.widgets.compare_panel import ComparePanel
from app.widgets.errata_panel import ErrataPanel
from app.widgets.frame_panel import FramePanel
from app.widgets.matrix_panel import MatrixPanel
from app.widgets.practice_panel import PracticePanel
from app.widgets.steps_panel import StepsPanel

CONVENTIONS_HTML = """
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
"""

ANGLE_STEP = 1.0
ANGLE_BIG_STEP = 10.0


class MainWindow(QMainWindow):
    """The freerot window: the scene in the centre, the panels as docks.

    Parameters
    ----------
    state : RotationState
        The lesson the window shows and edits.
    settings : QSettings, optional
        Where the geometry and the dock layout are remembered; by default the
        user's freerot settings.
    """

    def __init__(self, state: RotationState, settings: QSettings | None = None) -> None:
        super().__init__()
        self.state = state
        self.settings = settings if settings is not None else QSettings("freerot", "freerot")
        self.animator = Animator(state, self)
        self.step_player = StepPlayer(state, self)
        # MSAA is off: on software OpenGL (llvmpipe, common on classroom VMs and CI)
        # it costs most of the frame; FXAA is switched on instead where the GPU is real.
        self.plotter = QtInteractor(self, multi_samples=0, auto_update=False)
        self.plotter.setAcceptDrops(False)
        # VTK's one-letter keys (w: wireframe, s: surface, 3: stereo, e/q: quit) would
        # change the scene behind the lesson's back; the window's own keys stay.
        self.plotter.iren.interactor.RemoveObservers("CharEvent")
        self.scene = Scene(self.plotter)
        self.setCentralWidget(self.plotter)
        self.renderer = "unknown"

        self.axis_editor = AxisEditor(state)
        self.angle_control = AngleControl(state, self.animator)
        self.matrix_panel = MatrixPanel(state)
        self.frame_panel = FramePanel(state)
        self.steps_panel = StepsPanel(state, self.step_player)
        self.errata_panel = ErrataPanel(state)
        self.compare_panel = ComparePanel(state)
        self.practice_panel = PracticePanel(state)
        controls = QWidget()
        controls_layout = QVBoxLayout(controls)
        controls_layout.addWidget(self.axis_editor)
        controls_layout.addWidget(self.angle_control)
        controls_layout.addStretch(1)
        left = Qt.DockWidgetArea.LeftDockWidgetArea
        right = Qt.DockWidgetArea.RightDockWidgetArea
        bottom = Qt.DockWidgetArea.BottomDockWidgetArea
        self.docks = {
            "controls": self._dock("Axis and angle", controls, left),
            "steps": self._dock("Steps", self.steps_panel, right),
            "frame": self._dock("Frame A", self.frame_panel, right),
            "errata": self._dock("Errata", self.errata_panel, right),
            "practice": self._dock("Practice", self.practice_panel, right),
            "matrix": self._dock("Matrix", self.matrix_panel, bottom),
            "compare": self._dock("Derivations side by side", self.compare_panel, bottom),
        }
        for name in ("frame", "errata", "practice"):
            self.tabifyDockWidget(self.docks["steps"], self.docks[name])
        self.tabifyDockWidget(self.docks["matrix"], self.docks["compare"])
        self.docks["steps"].raise_()
        self.docks["matrix"].raise_()
        self.resizeDocks(
            [self.docks["controls"], self.docks["steps"]], [400, 480], Qt.Orientation.Horizontal
        )
        self.resizeDocks([self.docks["matrix"]], [300], Qt.Orientation.Vertical)
        self._default_state = self.saveState()

        self.document = LessonDocument(self, state, self.scene)
        self.document.modified_changed.connect(lambda _: self._update_title())
        self.presentation = Presentation(self)
        self.status = QLabel()
        self.statusBar().addPermanentWidget(self.status, 1)
        self._build_menus()
        self.resize(1600, 1000)
        self._restore_settings()

        state.changed.connect(self._on_lesson_change)
        self.scene.show(state.lesson)
        self._on_lesson_change(state.lesson)
        # The scene takes the keys at start, so Space and the arrows act at once
        # instead of editing the first spin box.
        self.plotter.setFocus()
        QTimer.singleShot(0, self._after_first_frame)

    def _dock(self, title: str, widget: QWidget, area: Qt.DockWidgetArea) -> QDockWidget:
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
        self.menus = {
            title: bar.addMenu(f"&{title}")
            for title in ("File", "View", "Model", "Animation", "Help")
        }
        self._action("File", "&Open lesson…", lambda: self.document.open(), "Ctrl+O")
        self._action("File", "&Save lesson", self.document.save, "Ctrl+S")
        self._action("File", "Save lesson &as…", lambda: self.document.save_as(), "Ctrl+Shift+S")
        self.menus["File"].addSeparator()
        self._action("File", "Export &image…", lambda: self.document.export_image(), "Ctrl+E")
        self._action(
            "File", "Export a&nimation…", lambda: self.document.export_animation(), "Ctrl+Shift+E"
        )
        self.menus["File"].addSeparator()
        self._action("File", "&Quit", self.close, "Ctrl+Q")

        view = self.menus["View"]
        for dock in self.docks.values():
            view.addAction(dock.toggleViewAction())
        view.addAction("Restore the default layout", lambda: self.restoreState(self._default_state))
        view.addSeparator()
        self.view_actions: dict[str, QAction] = {}
        for name, text in (
            ("ghost", "Ghost of the start pose"),
            ("orbit", "Orbit circle"),
            ("frame", "Frame A triad"),
            ("world_axes", "World axes"),
            ("wrong_ghost", "Formula (3) as printed: the wrong ghost"),
        ):
            action = QAction(text, self, checkable=True)
            action.toggled.connect(lambda checked, n=name: self.state.set_view(**{n: checked}))
            view.addAction(action)
            self.view_actions[name] = action
        view.addSeparator()
        self._action("View", "Fit the camera", self.scene.fit_camera, "F")
        self._action("View", "Presentation", self.presentation.toggle, "F11")
        self.leave_action = self._action(
            "View", "Leave the presentation", self.presentation.leave, "Esc"
        )

        group = QActionGroup(self)
        self.model_actions: dict[str, QAction] = {}
        for name in models.BUILTIN_MODELS:
            action = QAction(models.BUILTIN_TITLES[name], self, checkable=True)
            action.triggered.connect(lambda _=False, n=name: self.state.set_model(n))
            group.addAction(action)
            self.menus["Model"].addAction(action)
            self.model_actions[name] = action

        self.play_action = self._action("Animation", "Play / pause", self.animator.toggle, "Space")
        self._action("Animation", "Step back 1°", lambda: self.nudge_angle(-ANGLE_STEP), "Left")
        self._action("Animation", "Step forward 1°", lambda: self.nudge_angle(ANGLE_STEP), "Right")
        self._action(
            "Animation", "Step back 10°", lambda: self.nudge_angle(-ANGLE_BIG_STEP), "Shift+Left"
        )
        self._action(
            "Animation", "Step forward 10°", lambda: self.nudge_angle(ANGLE_BIG_STEP), "Shift+Right"
        )
        self._action(
            "Animation", "Reset the angle to 0°", lambda: self.state.set_angle(0.0), "Home"
        )
        self.menus["Animation"].addSeparator()
        self._action("Animation", "Next step", self.step_player.next, "PgDown")
        self._action("Animation", "Previous step", self.step_player.previous, "PgUp")
        self._action("Animation", "Play through the steps", self.steps_panel.play_or_stop, "P")

        self._action("Help", "&Conventions", self.show_conventions, "F1")

    def nudge_angle(self, degrees: float) -> None:
        """Step the angle, staying within ±360°."""
        angle = self.state.lesson.angle + degrees
        self.state.set_angle(max(-ANGLE_LIMIT, min(ANGLE_LIMIT, angle)))

    def show_conventions(self) -> None:
        """Explain right-handedness, active rotation and the positive sense."""
        QMessageBox.information(self, "freerot conventions", CONVENTIONS_HTML)

    def _on_lesson_change(self, lesson: Lesson) -> None:
        self.scene.show(lesson)
        for name, action in self.view_actions.items():
            action.blockSignals(True)
            action.setChecked(getattr(lesson.view, name))
            action.blockSignals(False)
        if lesson.model in self.model_actions:
            self.model_actions[lesson.model].setChecked(True)
        self._update_title()
        axis = lesson.axis
        model = models.BUILTIN_TITLES.get(lesson.model, lesson.model)
        self.status.setText(
            f"Axis through u = {vector(axis.point, 3)} along c = {vector(axis.direction, 3)}"
            f"   ·   θ = {lesson.angle:.1f}°   ·   model: {model}"
            f"   ·   OpenGL: {self.renderer}"
        )

    def _update_title(self) -> None:
        self.setWindowTitle(f"{self.document.name}[*] — freerot")
        self.setWindowModified(self.document.modified)

    def _after_first_frame(self) -> None:
        if getattr(self.plotter, "_closed", True):
            return
        self.plotter.render()
        self.renderer = renderer_description(self.plotter)
        if not is_software_renderer(self.renderer):
            self.plotter.enable_anti_aliasing("fxaa")
        self._on_lesson_change(self.state.lesson)

    def _restore_settings(self) -> None:
        geometry = self.settings.value("window/geometry")
        layout = self.settings.value("window/state")
        if isinstance(geometry, QByteArray):
            self.restoreGeometry(geometry)
        if isinstance(layout, QByteArray):
            self.restoreState(layout)

    def closeEvent(self, event: QCloseEvent) -> None:  # noqa: N802 - Qt's name
        if not self.document.maybe_save():
            event.ignore()
            return
        self.presentation.leave()
        self.animator.stop()
        self.step_player.stop()
        self.settings.setValue("window/geometry", self.saveGeometry())
        self.settings.setValue("window/state", self.saveState())
        self.settings.sync()
        self.plotter.close()
        super().closeEvent(event)


def run_app(lesson_path: str | None = None) -> int:
    """Open the window, with a saved lesson if given, and run until it closes."""
    lesson = load_lesson(lesson_path) if lesson_path else Lesson()
    missing = ""
    try:
        models.model_mesh(lesson.model)
    except models.ModelLoadError as error:
        missing = f"{error}. The airplane is shown instead; the rest of the lesson is as saved."
        lesson = lesson.replace(model="airplane", orbit_point=None)
    application = QApplication.instance() or QApplication(sys.argv[:1])
    assert isinstance(application, QApplication)
    application.setApplicationName("freerot")
    application.setOrganizationName("freerot")
    font = application.font()
    font.setPointSizeF(max(font.pointSizeF(), 11.0))
    application.setFont(font)
    window = MainWindow(RotationState(lesson))
    if lesson_path:
        window.document.adopt(lesson_path)
    window.show()
    if missing:
        QTimer.singleShot(
            0, lambda: window.document.show_error("The lesson's model is missing", missing)
        )
    return application.exec()
