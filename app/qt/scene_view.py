"""The scene kept showing the lesson: its model's mesh, the handles, and the frame."""

from __future__ import annotations

import functools
from collections.abc import Callable

from PySide6.QtCore import QObject, QTimer, Signal
from pyvistaqt import QtInteractor

from app.core.lesson import Lesson
from app.io import models
from app.qt.detail import MotionDetail
from app.qt.documents import FALLBACK_MODEL
from app.qt.model_library import ModelLibrary
from app.qt.settle import DrawSoon
from app.qt.state import RotationState
from app.scene.handles import AxisHandles
from app.scene.motion import moves_only
from app.scene.scene import Scene

#: How long after a big model is set up its first frame is drawn: time for the turn in
#: which the panels show the new model (about 20 ms with llvmpipe), which would
#: otherwise run in the same turn as the frame, since Qt fires every due timer at once.
FIRST_FRAME_DELAY_MS = 30
#: How long after a frame of α's sweep through a jump the next is asked for: about the
#: frame interval of a play, which the frame's own time on a slow renderer lengthens.
SWEEP_FRAME_MS = 16
#: How long after the last new angle of a drag or a play the labels are laid out afresh:
#: while the angle moves they are carried with their points, and at rest each takes the
#: best place again, off the arc that grew.
LABELS_AT_REST_MS = 300


class SceneView(QObject):
    """Shows each lesson in the scene, with the mesh of its model once it is read.

    Parameters
    ----------
    state : RotationState
    scene : Scene
    view : QtInteractor
        The scene's widget, which draws the frames.
    library : ModelLibrary
        Where the meshes come from.
    handles : AxisHandles
        Placed on the axis of each lesson shown.
    detail : MotionDetail
        Told when a model read later arrives, to show it light first.
    playing : callable
        Whether a play runs, whose frames, one a tick, are drawn at once.

    Attributes
    ----------
    render_soon : DrawSoon
        Draws the scene once for all the lessons of one turn of the event loop.

    Signals
    -------
    model_arrived()
        A model file named by the lesson was read after the lesson came: the lesson is to
        be shown again, now with it.
    """

    model_arrived = Signal()

    def __init__(
        self,
        state: RotationState,
        scene: Scene,
        view: QtInteractor,
        library: ModelLibrary,
        handles: AxisHandles,
        detail: MotionDetail,
        playing: Callable[[], bool],
    ) -> None:
        super().__init__(view)
        self.state = state
        self.scene = scene
        self.view = view
        self.library = library
        self.handles = handles
        self.detail = detail
        self._shown_mesh: object = None
        self._frame_due = False
        # The lessons of one turn of the event loop (a drag, held keys) make one frame;
        # a play's, one a tick, are drawn at once.
        self.render_soon = DrawSoon(self, self._render, playing)
        self._sweep_frame_due = False
        scene.alpha_sweep.words = {
            "undefined": self.tr("α undefined here\n(c on X: 0° taken)"),
            "near": self.tr("α = %1\n(c %2 from X, where α is undefined)"),
            "jumped": self.tr("α jumped %1\n(c near X)"),
        }
        self._labels_at_rest = QTimer(self)
        self._labels_at_rest.setSingleShot(True)
        self._labels_at_rest.setInterval(LABELS_AT_REST_MS)
        self._labels_at_rest.timeout.connect(self._lay_out_labels)
        library.loaded.connect(self._on_file_read)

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
            self.model_arrived.emit()

    def show(self, lesson: Lesson) -> bool:
        """Show ``lesson`` and draw it; False while its model is still to be read."""
        shown = self._shown_mesh
        moved = moves_only(self.scene.lesson, lesson)
        if not self._show_model(lesson):
            return False
        if moved:
            self._labels_at_rest.start()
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
        return True

    def _lay_out_labels(self) -> None:
        self.scene.labels.invalidate()
        self.render_soon.request()

    def _render(self) -> None:
        if getattr(self.view, "_closed", True):
            return
        # α sweeping through a jump: each frame shows it where the clock has it, and asks
        # for the next until it arrives, when the arc stands as the lesson's own α.
        if self.scene.alpha_sweep.advance() and not self._sweep_frame_due:
            self._sweep_frame_due = True
            QTimer.singleShot(SWEEP_FRAME_MS, self._next_sweep_frame)
        self.view.render()

    def _next_sweep_frame(self) -> None:
        self._sweep_frame_due = False
        self.render_soon.request()

    def _draw_due_frame(self) -> None:
        if self._frame_due and not getattr(self.view, "_closed", True):
            self._frame_due = False
            self.view.render()
