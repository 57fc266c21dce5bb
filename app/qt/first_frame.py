"""What the window does once its first frame is on the screen, and not before."""

from __future__ import annotations

from PySide6.QtCore import QEvent, QObject, QTimer
from PySide6.QtWidgets import QMainWindow
from pyvistaqt import QtInteractor

from app.qt.model_library import ModelLibrary
from app.qt.presentation import Presentation
from app.qt.settle import QUIET_MS
from app.qt.status import StatusLine
from app.scene.handles import AxisHandles
from app.scene.renderer import is_software_renderer, renderer_description

#: How long after it is built a window that has not yet put a frame on the screen (one
#: never shown, or shown on a platform that does not say) does what waits for that frame.
FIRST_FRAME_WAIT_MS = 2000


class FirstFrame(QObject):
    """Waits for the window's first frame on the screen, then does what could wait.

    What can wait comes once the window has put its first frame on the screen (its first
    update request while exposed), not before it; a window that never shows one gets it
    after :data:`FIRST_FRAME_WAIT_MS`. Then the handles are made, the renderer is named
    in the status line, anti-aliasing is switched on where the GPU is real, and the
    model reader is started to wait for the next open.

    Parameters
    ----------
    window : QMainWindow
        Whose update requests are watched.
    view : QtInteractor
    presentation : Presentation
        A toggle under way holds the rest up until it settles.
    handles : AxisHandles
    status : StatusLine
    library : ModelLibrary
    """

    def __init__(
        self,
        window: QMainWindow,
        view: QtInteractor,
        presentation: Presentation,
        handles: AxisHandles,
        status: StatusLine,
        library: ModelLibrary,
    ) -> None:
        super().__init__(window)
        self.window = window
        self.view = view
        self.presentation = presentation
        self.handles = handles
        self.status = status
        self.library = library
        self._done = False
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.timeout.connect(self._after_first_frame)
        self._timer.start(FIRST_FRAME_WAIT_MS)
        window.installEventFilter(self)

    @property
    def done(self) -> bool:
        """Whether the first frame is on the screen and what waited for it is done."""
        return self._done

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802 - Qt's name
        """The first update request on screen, the first frame, starts the rest."""
        if event.type() == QEvent.Type.UpdateRequest and not self._done:
            # Requests before the window is exposed paint nothing on the screen.
            handle = self.window.windowHandle()
            if handle is not None and handle.isExposed():
                self._timer.start(0)
        return False

    def _after_first_frame(self) -> None:
        if getattr(self.view, "_closed", True):
            return
        if self.presentation.hold.holding:
            # A presentation toggle under way would be held up, and its scene drawn at a
            # size on the way: this waits for the toggle to settle.
            self._timer.start(QUIET_MS)
            return
        self._done = True
        self.window.removeEventFilter(self)
        self.handles.realize()
        window = self.view.render_window
        # The show has drawn the first frame already; each frame more is a start's 25 ms.
        if window is not None and window.GetNeverRendered():
            self.view.render()
        self.status.set_renderer(renderer_description(self.view))
        if not is_software_renderer(self.status.renderer):
            self.view.enable_anti_aliasing("fxaa")
            self.view.render()
        # From now on a reader waits, started at idle, so that an open need not start one.
        self.library.warm_up()
