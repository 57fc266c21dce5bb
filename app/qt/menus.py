"""The window's menu bar, built from tables of :class:`~app.qt.actions.ActionSpec`.

:class:`WindowMenus` is handed every part whose commands the menus run, as
:class:`MenuParts`, and keeps the actions that follow the lesson (the view's toggles, the
built-in models, the presented panel) checked as it changes, through :meth:`follow`.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

from PySide6.QtCore import QT_TRANSLATE_NOOP, QObject, QSettings, Signal
from PySide6.QtGui import QAction, QActionGroup, QKeySequence
from PySide6.QtWidgets import QDockWidget, QMainWindow, QMenu

from app.core.camera_views import VIEWS
from app.core.lesson import Lesson
from app.io import models
from app.qt import colours, i18n, keys, theme
from app.qt.about import add_about_action
from app.qt.actions import SEPARATOR, ActionSpec, add_actions, translated
from app.qt.animation import Animator, StepPlayer
from app.qt.commands import ANGLE_BIG_STEP, ANGLE_STEP, LessonCommands
from app.qt.context import AppContext
from app.qt.controls.probe_row import PICK_KEY
from app.qt.documents import LessonDocument
from app.qt.layout import LayoutPolicy
from app.qt.mistakes_menu import MistakesMenu
from app.qt.model_library import Gallery, ModelLibrary
from app.qt.picking import SurfacePicker
from app.qt.presentation import LARGE_PANELS, Presentation
from app.qt.quiz_dialog import export_exercises
from app.qt.state import RotationState
from app.qt.texts import model_title
from app.qt.undo import LessonHistory
from app.qt.web_page import export_web_page
from app.qt.widgets.steps_panel import StepsPanel
from app.scene.scene import Scene

#: The menus of the bar, by the name the window knows them by.
TITLES = {
    "File": QT_TRANSLATE_NOOP("MainWindow", "&File"),
    "Edit": QT_TRANSLATE_NOOP("MainWindow", "&Edit"),
    "View": QT_TRANSLATE_NOOP("MainWindow", "&View"),
    "Model": QT_TRANSLATE_NOOP("MainWindow", "&Model"),
    "Animation": QT_TRANSLATE_NOOP("MainWindow", "&Animation"),
    "Beyond": QT_TRANSLATE_NOOP("MainWindow", "&Beyond the paper"),
    "Help": QT_TRANSLATE_NOOP("MainWindow", "&Help"),
}

#: View's toggles of the lesson's view options, by the option's name.
VIEW_TOGGLES = {
    "ghost": QT_TRANSLATE_NOOP("MainWindow", "Ghost of the start pose"),
    "orbit": QT_TRANSLATE_NOOP("MainWindow", "Orbit circle"),
    "frame": QT_TRANSLATE_NOOP("MainWindow", "Frame A triad"),
    "world_axes": QT_TRANSLATE_NOOP("MainWindow", "World axes"),
    "wrong_ghost": QT_TRANSLATE_NOOP("MainWindow", "Formula (3) as printed: the wrong ghost"),
}

#: View ▸ Camera's named views, where the window words them better than the table of views.
VIEW_TITLES = {
    "axis": QT_TRANSLATE_NOOP("MainWindow", "Look along the axis (down c, from its tip)"),
    "x": QT_TRANSLATE_NOOP("MainWindow", "Look along X (X towards you)"),
    "y": QT_TRANSLATE_NOOP("MainWindow", "Look along Y (Y towards you)"),
    "z": QT_TRANSLATE_NOOP("MainWindow", "Look along Z, from above"),
    "iso": QT_TRANSLATE_NOOP("MainWindow", "Isometric"),
}

#: Model's ways of picking a point on the model, by the picker's mode.
PICKS = (
    ("point", QT_TRANSLATE_NOOP("MainWindow", "Pick the axis point u on the model"), "U"),
    ("orbit", QT_TRANSLATE_NOOP("MainWindow", "Pick the orbit point on the model"), "O"),
    ("two", QT_TRANSLATE_NOOP("MainWindow", "Pick two points for the axis"), "T"),
    (
        "probe",
        QT_TRANSLATE_NOOP("MainWindow", "Pick the point p of §1 and §4 on the model"),
        PICK_KEY,
    ),
)


@dataclass(frozen=True)
class MenuParts:
    """The parts of the window whose commands its menus run.

    Attributes
    ----------
    window : QMainWindow
        Holds the menu bar, the actions and their keys.
    state, history, document, library : the lesson, its undo, its file and its models
    scene, picker : the 3D scene and the picking on it
    animator, step_player, steps_panel : the angle's and the steps' players
    presentation, layout_policy : presentation mode and the docks' layout
    docks : mapping of str to QDockWidget
        Every dock by name, listed in View ▸ Panels in this order.
    commands : LessonCommands
    settings : QSettings
        Where the theme, the colours and the language are remembered.
    context : AppContext
        The window's theme, palette and language, which their menus switch.
    show_two_turns, show_matrix_to_axis : callable
        Open the Beyond dialogs.
    renderer : callable
        The OpenGL renderer's description, for Help ▸ About.
    panes : sequence of QAction
        F6 and Shift+F6, listed at the end of View ▸ Panels.
    type_orbit : QAction
        Model ▸ Type the orbit point, listed after the picks.
    """

    window: QMainWindow
    state: RotationState
    history: LessonHistory
    document: LessonDocument
    library: ModelLibrary
    scene: Scene
    picker: SurfacePicker
    animator: Animator
    step_player: StepPlayer
    steps_panel: StepsPanel
    presentation: Presentation
    layout_policy: LayoutPolicy
    docks: Mapping[str, QDockWidget]
    commands: LessonCommands
    settings: QSettings
    context: AppContext
    show_two_turns: Callable[[], None]
    show_matrix_to_axis: Callable[[], None]
    renderer: Callable[[], str]
    panes: Sequence[QAction]
    type_orbit: QAction


class WindowMenus(QObject):
    """The menu bar of the window in ``parts``, and the actions that follow the lesson.

    Attributes
    ----------
    menus : dict of str to QMenu
        By name: the bar's (:data:`TITLES`) and ``Panels``, ``Camera``, ``Presented``.
    view_actions : dict of str to QAction
        The toggles of the lesson's view options, ``parallel`` among them.
    model_actions : dict of str to QAction
    mistakes : MistakesMenu
        Beyond ▸ Common mistakes and the panel it opens.
        The built-in models.
    large_actions : dict of str or None to QAction
        Which panel a presentation shows large; None for the steps and the matrix.
    play_action, leave_action, handles_action : QAction
    classic_colours : QAction
    theme_menu, language_menu, recent_menu : QMenu
    show_about : callable
        Opens Help ▸ About and returns the dialog.

    Signals
    -------
    theme_changed()
        The theme was chosen again.
    handles_toggled(bool)
        View ▸ Axis handles was switched.
    """

    theme_changed = Signal()
    handles_toggled = Signal(bool)

    def __init__(self, parts: MenuParts) -> None:
        super().__init__(parts.window)
        self.parts = parts
        bar = parts.window.menuBar()
        self.menus: dict[str, QMenu] = {
            key: bar.addMenu(translated(title)) for key, title in TITLES.items()
        }
        self._add("File", self._file_specs())
        self._build_edit_menu()
        self.view_actions: dict[str, QAction] = {}
        self._build_view_menu()
        self._build_model_menu()
        self.play_action = self._add("Animation", self._animation_specs())["play"]
        self._add("Beyond", self._beyond_specs())
        self.mistakes = MistakesMenu(
            parts.window,
            self.menus["Beyond"],
            parts.state,
            parts.context.colours,
            parts.docks["steps"],
            parts.layout_policy,
        )
        self._add(
            "Help",
            [
                ActionSpec(
                    QT_TRANSLATE_NOOP("MainWindow", "&Conventions"),
                    parts.commands.show_conventions,
                    ("F1",),
                )
            ],
        )
        self.show_about = add_about_action(parts.window, self.menus["Help"], parts.renderer)

    def _add(self, menu: str, specs: list[ActionSpec | None]) -> dict[str, QAction]:
        return add_actions(self.parts.window, self.menus[menu], specs)

    def _file_specs(self) -> list[ActionSpec | None]:
        document, window = self.parts.document, self.parts.window
        return [
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "&Open lesson…"),
                lambda: document.open(),
                ("Ctrl+O",),
            ),
            ActionSpec(QT_TRANSLATE_NOOP("MainWindow", "&Save lesson"), document.save, ("Ctrl+S",)),
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Save lesson &as…"),
                lambda: document.save_as(),
                ("Ctrl+Shift+S",),
            ),
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Export &web page…"),
                lambda: export_web_page(document, second_turn=self.mistakes.shown_second_turn()),
                ("Ctrl+Shift+H",),
            ),
            SEPARATOR,
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Open &model…"),
                lambda: self.parts.library.open_model(),
                ("Ctrl+M",),
            ),
            SEPARATOR,
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Export &image…"),
                lambda: document.export_image(),
                ("Ctrl+E",),
            ),
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Export a&nimation…"),
                lambda: document.export_animation(),
                ("Ctrl+Shift+E",),
            ),
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Export e&xercises…"),
                lambda: export_exercises(window, document.settings),
                ("Ctrl+Shift+X",),
            ),
            SEPARATOR,
            ActionSpec(QT_TRANSLATE_NOOP("MainWindow", "&Quit"), window.close, ("Ctrl+Q",)),
        ]

    def _build_edit_menu(self) -> None:
        window, stack = self.parts.window, self.parts.history.stack
        undo = stack.createUndoAction(window, translated(QT_TRANSLATE_NOOP("MainWindow", "&Undo")))
        undo.setShortcuts([QKeySequence("Ctrl+Z")])
        redo = stack.createRedoAction(window, translated(QT_TRANSLATE_NOOP("MainWindow", "&Redo")))
        redo.setShortcuts([QKeySequence("Ctrl+Shift+Z"), QKeySequence("Ctrl+Y")])
        for action in (undo, redo):
            self.menus["Edit"].addAction(action)
            window.addAction(action)

    def _animation_specs(self) -> list[ActionSpec | None]:
        parts, nudge = self.parts, self.parts.commands.nudge_angle
        return [
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Play / pause"),
                parts.animator.toggle,
                ("Space",),
                name="play",
            ),
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Step back 1°"),
                lambda: nudge(-ANGLE_STEP),
                ("Left",),
            ),
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Step forward 1°"),
                lambda: nudge(ANGLE_STEP),
                ("Right",),
            ),
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Step back 10°"),
                lambda: nudge(-ANGLE_BIG_STEP),
                ("Shift+Left",),
            ),
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Step forward 10°"),
                lambda: nudge(ANGLE_BIG_STEP),
                ("Shift+Right",),
            ),
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Reset the angle to 0°"),
                lambda: parts.state.set_angle(0.0),
                ("Home",),
            ),
            SEPARATOR,
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Next step"), parts.step_player.next, ("PgDown",)
            ),
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Previous step"),
                parts.step_player.previous,
                ("PgUp",),
            ),
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Play through the steps"),
                parts.steps_panel.play_or_stop,
                ("P",),
            ),
        ]

    def _beyond_specs(self) -> list[ActionSpec | None]:
        return [
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "&Two turns make one…"),
                self.parts.show_two_turns,
                ("Ctrl+2",),
            ),
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "From &matrix to axis…"),
                self.parts.show_matrix_to_axis,
                ("Ctrl+Shift+M",),
            ),
        ]

    def _build_model_menu(self) -> None:
        parts, menu = self.parts, self.menus["Model"]
        picks: list[ActionSpec | None] = [
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "&Gallery…"),
                self._show_gallery,
                ("Ctrl+G",),
            ),
            SEPARATOR,
        ]
        picks += [
            ActionSpec(text, functools.partial(parts.picker.start, mode), (key,))
            for mode, text, key in PICKS
        ]
        picks.append(
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Put u at the model's centre"),
                parts.commands.put_u_at_model,
                ("Shift+U",),
            )
        )
        self._add("Model", picks)
        # Typed, beside picked, for the keyboard and small screens.
        menu.addAction(parts.type_orbit)
        menu.addSeparator()
        menu.addAction(
            translated(QT_TRANSLATE_NOOP("MainWindow", "Open a model file…")),
            lambda: parts.library.open_model(),
        )
        self.recent_menu = menu.addMenu(
            translated(QT_TRANSLATE_NOOP("MainWindow", "Recent model files"))
        )
        parts.library.recent_changed.connect(self._fill_recent)
        self._fill_recent()
        menu.addSeparator()
        group = QActionGroup(parts.window)
        self.model_actions: dict[str, QAction] = {}
        for name in models.BUILTIN_MODELS:
            action = QAction(model_title(name), parts.window, checkable=True)
            action.triggered.connect(lambda _=False, n=name: parts.state.set_model(n))
            group.addAction(action)
            menu.addAction(action)
            self.model_actions[name] = action

    def _show_gallery(self) -> None:
        # The library keeps the pictures, so that only the first opening draws them.
        parts = self.parts
        Gallery(parts.state, parts.window, parts.library.pictures).exec()

    def _fill_recent(self) -> None:
        self.recent_menu.clear()
        paths = self.parts.library.recent()
        for path in paths:
            action = self.recent_menu.addAction(path)
            action.setData(path)
            action.triggered.connect(self._open_recent)
        self.recent_menu.setEnabled(bool(paths))

    def _open_recent(self) -> None:
        action = self.sender()
        if isinstance(action, QAction):
            self.parts.library.open_model(str(action.data()))

    def _build_view_menu(self) -> None:
        """View: the panels and the camera in submenus, so that it fits a 768-pixel screen."""
        parts, view = self.parts, self.menus["View"]
        # Thirty-odd entries stood taller than 768 pixels, and Qt put the last in a second
        # column: the docks and the camera's views are a submenu each.
        panels = view.addMenu(translated(QT_TRANSLATE_NOOP("MainWindow", "&Panels")))
        self.menus["Panels"] = panels
        for name, dock in parts.docks.items():
            panels.addAction(self._with_key(dock.toggleViewAction(), keys.DOCK_KEYS[name]))
        restore = QT_TRANSLATE_NOOP("MainWindow", "Restore the default layout")
        self._add(
            "Panels", [SEPARATOR, ActionSpec(restore, parts.layout_policy.fit, ("Ctrl+Shift+R",))]
        )
        panels.addSeparator()
        panels.addActions(list(parts.panes))
        view.addSeparator()
        context = parts.context
        self.theme_menu = theme.ThemeMenu(
            parts.settings, context.theme, self.theme_changed.emit, parts.window
        )
        view.addMenu(self.theme_menu)
        self.classic_colours = colours.ClassicColoursAction(
            parts.settings, context.colours, parts.scene.set_palette, parts.window
        )
        view.addAction(self._with_key(self.classic_colours, keys.CLASSIC_COLOURS_KEY))
        self.language_menu = i18n.LanguageMenu(parts.settings, context.translations, parts.window)
        view.addMenu(self.language_menu)
        view.addSeparator()
        toggles: list[ActionSpec | None] = [
            ActionSpec(
                text,
                functools.partial(self._set_view, name),
                (keys.VIEW_KEYS[name],),
                name=name,
                checkable=True,
                follows="toggled",
            )
            for name, text in VIEW_TOGGLES.items()
        ]
        self.view_actions.update(self._add("View", toggles))
        handles = QT_TRANSLATE_NOOP("MainWindow", "Axis handles (drag u and the tip; Shift snaps)")
        self.handles_action = self._add(
            "View",
            [
                ActionSpec(
                    handles,
                    self.handles_toggled.emit,
                    (keys.HANDLES_KEY,),
                    name="handles",
                    checkable=True,
                    follows="toggled",
                ),
                SEPARATOR,
            ],
        )["handles"]
        self.handles_action.setChecked(True)
        self._build_camera_menu(
            view.addMenu(translated(QT_TRANSLATE_NOOP("MainWindow", "&Camera")))
        )
        self.leave_action = self._add("View", self._presentation_specs())["leave"]
        self._build_presented_menu(
            view.addMenu(translated(QT_TRANSLATE_NOOP("MainWindow", "Presented &panel")))
        )

    def _with_key(self, action: QAction, key: str) -> QAction:
        """``action`` with ``key``, held by the window so that the key works with menus closed."""
        action.setShortcut(QKeySequence(key))
        self.parts.window.addAction(action)
        return action

    def _set_view(self, name: str, checked: bool) -> None:
        self.parts.state.set_view(**{name: checked})

    def _presentation_specs(self) -> list[ActionSpec | None]:
        presentation = self.parts.presentation
        return [
            SEPARATOR,
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Presentation"), presentation.toggle, ("F11",)
            ),
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Start the presentation"),
                presentation.enter,
                ("F5",),
            ),
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Leave the presentation or the picking"),
                self.escape,
                ("Esc",),
                name="leave",
            ),
        ]

    def escape(self) -> None:
        """Leave the picking, and the presentation."""
        self.parts.picker.cancel()
        self.parts.presentation.leave()

    def _build_camera_menu(self, camera: QMenu) -> None:
        self.menus["Camera"] = camera
        commands = self.parts.commands
        specs: list[ActionSpec | None] = [
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Fit the camera"),
                self.parts.scene.fit_camera,
                ("F",),
            ),
        ]
        specs += [
            ActionSpec(VIEW_TITLES.get(name, text), functools.partial(commands.look, name), (key,))
            for name, (text, key) in VIEWS.items()
        ]
        specs.append(
            ActionSpec(
                QT_TRANSLATE_NOOP("MainWindow", "Parallel projection"),
                lambda on: self.parts.state.set_view(parallel=on),
                ("5",),
                name="parallel",
                checkable=True,
            )
        )
        self.view_actions.update(self._add("Camera", specs))

    def _build_presented_menu(self, menu: QMenu) -> None:
        """View ▸ Presented panel: which panel a presentation shows large, and its type."""
        parts = self.parts
        self.menus["Presented"] = menu
        group = QActionGroup(parts.window)
        self.large_actions: dict[str | None, QAction] = {}
        choices: list[tuple[str | None, str]] = [
            (None, translated(QT_TRANSLATE_NOOP("MainWindow", "Steps and matrix")))
        ]
        choices += [(name, parts.docks[name].windowTitle()) for name in LARGE_PANELS]
        for name, title in choices:
            action = QAction(title, parts.window, checkable=True)
            action.triggered.connect(functools.partial(parts.presentation.show_large, name))
            group.addAction(action)
            menu.addAction(action)
            self.large_actions[name] = action
        self.large_actions[None].setChecked(True)
        change_type = parts.presentation.change_type
        self._add(
            "Presented",
            [
                SEPARATOR,
                ActionSpec(
                    QT_TRANSLATE_NOOP("MainWindow", "Next panel large"),
                    functools.partial(self._cycle_large, 1),
                    ("L",),
                ),
                ActionSpec(
                    QT_TRANSLATE_NOOP("MainWindow", "Previous panel large"),
                    functools.partial(self._cycle_large, -1),
                    ("Shift+L",),
                ),
                SEPARATOR,
                ActionSpec(
                    QT_TRANSLATE_NOOP("MainWindow", "Larger type"),
                    lambda: change_type(1),
                    ("Ctrl++", "Ctrl+="),
                ),
                ActionSpec(
                    QT_TRANSLATE_NOOP("MainWindow", "Smaller type"),
                    lambda: change_type(-1),
                    ("Ctrl+-",),
                ),
            ],
        )

    def _cycle_large(self, step: int) -> None:
        self.large_actions[self.parts.presentation.cycle_large(step)].setChecked(True)

    def follow(self, lesson: Lesson) -> None:
        """Check the view's toggles and the model as ``lesson`` has them, telling no one."""
        for name, action in self.view_actions.items():
            action.blockSignals(True)
            action.setChecked(getattr(lesson.view, name))
            action.blockSignals(False)
        if lesson.model in self.model_actions:
            self.model_actions[lesson.model].setChecked(True)
        self.mistakes.follow(lesson.mistake)
