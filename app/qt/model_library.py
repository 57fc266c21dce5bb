"""The window's models: the built-ins, files opened or dropped, the recent list and the gallery."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pyvista as pv
from numpy.typing import NDArray
from PySide6.QtCore import QSettings, QSize, Qt, Signal
from PySide6.QtGui import QIcon, QImage, QPixmap
from PySide6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QListWidget,
    QListWidgetItem,
    QMessageBox,
    QProgressDialog,
    QVBoxLayout,
    QWidget,
)

from app.core.placement import Vertices, vertices_of
from app.io import models
from app.io.models import ModelLoadError
from app.qt import file_dialogs
from app.qt.controls.messages import plain_message
from app.qt.i18n import tr_args
from app.qt.loader import ModelLoader, ReaderProcesses
from app.qt.state import RotationState
from app.qt.texts import model_title

MODEL_PATTERNS = " ".join(f"*{s}" for s in models.SUPPORTED_SUFFIXES)
MODEL_FILTER = f"Meshes ({MODEL_PATTERNS})"
RECENT_KEY = "models/recent"
RECENT_COUNT = 8


class ModelLibrary(ModelLoader):
    """The window's meshes, and the one way a model file comes in.

    A built-in model is built here; a file is read only by :meth:`read`,
    through the safe loader while a progress dialog offers Cancel. The
    library holds the file last read (its full mesh, and the copy the scene
    draws), so that the scene, the comparison and the exports take the mesh
    from here and nothing reads a file twice.

    Signals
    -------
    recent_changed()
    opened(path)
        A file the user chose is read and is the lesson's model now.

    Parameters
    ----------
    window : QWidget
    state : RotationState
    settings : QSettings
    processes : ReaderProcesses, optional
        The window's waiting readers and checking thread; by default the library's own.
    """

    recent_changed = Signal()
    opened = Signal(object)

    def __init__(
        self,
        window: QWidget,
        state: RotationState,
        settings: QSettings,
        processes: ReaderProcesses | None = None,
    ) -> None:
        super().__init__(window, processes)
        self.window = window
        self.state = state
        self.settings = settings
        #: The gallery's pictures of the built-in models, drawn at its first opening.
        self.pictures: dict[str, QPixmap] = {}
        self.axis_source = lambda: self.state.lesson.axis
        # One file at a time: a million-triangle model is held once, with its display copy.
        self._file: tuple[str, pv.PolyData, pv.PolyData] | None = None
        self._points: tuple[pv.PolyData, NDArray[np.float64]] | None = None
        self._faint: tuple[pv.PolyData, pv.PolyData | None] | None = None
        self._vertices: tuple[pv.PolyData, Vertices | None] | None = None
        self._on_read: Callable[[pv.PolyData], None] | None = None
        self._on_fail: Callable[[str], None] | None = None
        self.progress: QProgressDialog | None = None
        self.show_error = self._show_error
        self.choose_path = self._choose_path
        self.loaded.connect(self._on_loaded)
        self.failed.connect(self._on_failed)
        self.finished.connect(self._on_finished)

    # Meshes

    def holds(self, name: str) -> bool:
        """Whether the mesh of model ``name`` is at hand, without reading a file."""
        return name in models.BUILTIN_MODELS or (self._file is not None and self._file[0] == name)

    def original(self, name: str) -> pv.PolyData:
        """The full mesh of a model: for the exports and the comparison.

        Raises
        ------
        ModelLoadError
            For a file that has not been read, or a name that is no model.
        """
        if self._file is not None and self._file[0] == name:
            return self._file[1]
        if models.is_file_model(name):
            raise ModelLoadError(f"{Path(name).name}: expected a file read by the window, got none")
        return models.builtin_model(name)

    def mesh_for(self, name: str) -> pv.PolyData:
        """What the scene draws for a model at rest: a built-in, or the file's full mesh.

        Raises
        ------
        ModelLoadError
            As :meth:`original`; no file is read here.
        """
        if self._file is not None and self._file[0] == name:
            return self._file[1]
        return self.original(name)

    def points(self, name: str) -> NDArray[np.float64] | None:
        """Every vertex of a model's full mesh, shape (N, 3), or None for a file not read.

        The same array is returned until the model's mesh changes, so that a
        view can tell that there is nothing new to compute.
        """
        if not self.holds(name):
            return None
        mesh = self.original(name)
        if self._points is None or self._points[0] is not mesh:
            self._points = (mesh, np.asarray(mesh.points, dtype=np.float64))
        return self._points[1]

    def vertices_for(self, mesh: pv.PolyData) -> Vertices | None:
        """The :class:`Vertices` of ``mesh``, made once per mesh; None for a mesh without any.

        The reader's thread makes them for a file, so that the window's need not.
        """
        if self._vertices is None or self._vertices[0] is not mesh:
            self._vertices = (mesh, vertices_of(mesh.points))
        return self._vertices[1]

    def light_for(self, mesh: pv.PolyData) -> pv.PolyData | None:
        """The lighter copy the scene draws while ``mesh`` moves, or None if it is light enough."""
        if self._file is None or self._file[1] is not mesh:
            return None
        _, original, light = self._file
        return None if light is original else light

    def faint_for(self, light: pv.PolyData) -> pv.PolyData | None:
        """The ghosts' copy while the scene moves, from a model's lighter ``light``, or None.

        The reader's, or else made once per file from the lighter copy: a tenth of its time.
        """
        if self._faint is None or self._faint[0] is not light:
            faint = models.display_copy(light, models.FAINT_TRIANGLES)
            self._faint = (light, None if faint is light else faint)
        return self._faint[1]

    def description(self, name: str) -> str:
        """The model for the status bar, saying when a lighter copy is drawn while moving."""
        if name in models.BUILTIN_TITLES:
            return model_title(name)
        if self._file is None or self._file[0] != name:
            return Path(name).name
        _, original, light = self._file
        if light is original:
            return tr_args(self.tr("%1 (%2 triangles)"), Path(name).name, f"{original.n_cells:,}")
        return tr_args(
            self.tr("%1 (%2 triangles; %3 while it moves)"),
            Path(name).name,
            f"{original.n_cells:,}",
            f"{light.n_cells:,}",
        )

    def adopt(
        self,
        path: str,
        mesh: pv.PolyData,
        light: pv.PolyData | None = None,
        faint: pv.PolyData | None = None,
        vertices: Vertices | None = None,
    ) -> None:
        """Hold ``mesh`` as the model file ``path``, in place of the file held before.

        ``light`` is its lighter copy, ``faint`` the ghosts' copy of that and
        ``vertices`` its vertices when the reader made them; otherwise they are made
        here, the ghosts' copy and the vertices when first asked for.
        """
        light = light if light is not None else models.display_copy(mesh)
        self._file = (path, mesh, light)
        if faint is not None:
            self._faint = (light, faint)
        if vertices is not None:
            self._vertices = (mesh, vertices)

    # Reading

    def read(
        self,
        path: str,
        on_read: Callable[[pv.PolyData], None],
        on_fail: Callable[[str], None] | None = None,
        title: str | None = None,
    ) -> None:
        """Read a model file without blocking, then hold it and call ``on_read(mesh)``.

        Parameters
        ----------
        path : str
        on_read : callable
            Called with the checked mesh once it is held.
        on_fail : callable, optional
            Called with the one-line reason; by default a dialog shows it.
        title : str, optional
            The progress dialog's title, in the user's language; "Open model" by default.

        Notes
        -----
        A cancel calls neither; a new read cancels the one before.
        """
        self.cancel()
        self._on_read = on_read
        self._on_fail = on_fail
        self.progress = QProgressDialog(
            tr_args(self.tr("Reading %1…"), Path(path).name), self.tr("Cancel"), 0, 0, self.window
        )
        self.progress.setWindowTitle(title if title is not None else self.tr("Open model"))
        self.progress.setWindowModality(Qt.WindowModality.WindowModal)
        self.progress.setMinimumDuration(400)
        self.progress.canceled.connect(self.cancel)
        self.load(path)

    def open_model(self, path: str | None = None) -> None:
        """Read a model file and show it; ask for one when no path is given."""
        chosen = path if path is not None else self.choose_path()
        if chosen:
            self.read(chosen, lambda _: self._show_file(chosen))

    def _show_file(self, path: str) -> None:
        # A new model: its own orbit point, and the camera fits it (the scene does that).
        try:
            self.state.set_model(path)
        except ValueError as error:  # a name that a lesson file cannot hold
            self._show_error(str(error))
            return
        self.remember(path)
        self.opened.emit(path)

    def _on_loaded(self, path: str, mesh: pv.PolyData) -> None:
        self.adopt(path, mesh, self.display, self.faint, self.vertices)
        if self._on_read is not None:
            self._on_read(mesh)

    def _on_failed(self, path: str, message: str) -> None:
        (self._on_fail or self.show_error)(message)

    def _on_finished(self) -> None:
        self._on_read = self._on_fail = None
        if self.progress is not None:
            self.progress.canceled.disconnect(self.cancel)
            self.progress.close()
            self.progress = None

    # Recent files

    def recent(self) -> list[str]:
        """The recently opened files that still exist, newest first."""
        value = self.settings.value(RECENT_KEY, [])
        paths = (
            [value] if isinstance(value, str) else list(value) if isinstance(value, list) else []
        )
        return [p for p in paths if isinstance(p, str) and Path(p).is_file()]

    def remember(self, path: str) -> None:
        """Put ``path`` first in the recent list."""
        paths = [str(Path(path).resolve())] + [
            p for p in self.recent() if p != str(Path(path).resolve())
        ]
        self.settings.setValue(RECENT_KEY, paths[:RECENT_COUNT])
        self.recent_changed.emit()

    # Dialogs

    def _choose_path(self) -> str | None:
        return file_dialogs.open_file(
            self.window,
            self.tr("Open a model"),
            "model",
            tr_args(self.tr("Meshes (%1)"), MODEL_PATTERNS),
            self.settings,
        )

    def _show_error(self, message: str) -> None:
        plain_message(
            self.window, QMessageBox.Icon.Warning, self.tr("The model cannot be opened"), message
        )


def thumbnail(name: str, size: tuple[int, int] = (220, 165)) -> QPixmap:
    """A picture of a built-in model, drawn off-screen."""
    from app.core.lesson import Lesson, ViewOptions
    from app.scene.offscreen import OffscreenScene

    with OffscreenScene(size) as offscreen:
        offscreen.scene.captions = False
        quiet = ViewOptions(ghost=False, orbit=False, frame=False, world_axes=False)
        image = offscreen.draw(
            Lesson(model=name, angle=0.0, view=quiet), models.builtin_model(name)
        )
    image = np.ascontiguousarray(image)
    height, width, _ = image.shape
    picture = QImage(image.data, width, height, 3 * width, QImage.Format.Format_RGB888)
    return QPixmap.fromImage(picture.copy())


class Gallery(QDialog):
    """The built-in models as pictures; choosing one sets the lesson's model.

    Parameters
    ----------
    state : RotationState
    parent : QWidget, optional
    pictures : dict, optional
        The pictures drawn so far, by model name, which the gallery adds to: the
        window's library keeps them for its next gallery. By default none.
    """

    def __init__(
        self,
        state: RotationState,
        parent: QWidget | None = None,
        pictures: dict[str, QPixmap] | None = None,
    ) -> None:
        super().__init__(parent)
        self.state = state
        pictures = pictures if pictures is not None else {}
        self.setWindowTitle(self.tr("Model gallery"))
        layout = QVBoxLayout(self)
        self.list = QListWidget()
        self.list.setViewMode(QListWidget.ViewMode.IconMode)
        self.list.setIconSize(QSize(220, 165))
        self.list.setResizeMode(QListWidget.ResizeMode.Adjust)
        self.list.setMovement(QListWidget.Movement.Static)
        self.list.setSpacing(10)
        self.list.setMinimumSize(760, 420)
        for name in models.BUILTIN_TITLES:
            if name not in pictures:
                pictures[name] = thumbnail(name)
            item = QListWidgetItem(QIcon(pictures[name]), model_title(name))
            item.setData(Qt.ItemDataRole.UserRole, name)
            self.list.addItem(item)
            if name == state.lesson.model:
                self.list.setCurrentItem(item)
        self.list.itemActivated.connect(lambda _: self.accept())
        layout.addWidget(self.list)
        buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel
        )
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        layout.addWidget(buttons)

    def accept(self) -> None:
        """Show the chosen model."""
        item = self.list.currentItem()
        if item is not None:
            self.state.set_model(item.data(Qt.ItemDataRole.UserRole))
        super().accept()
