"""The open lesson as a document: its file, its unsaved changes, and open, save and export.

Every dialog goes through an attribute (``choose_open_path``, ``ask_to_save``
…) so that tests can answer it. A failed open, save or export leaves the
lesson as it was and says why in one line.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from PySide6.QtCore import QT_TRANSLATE_NOOP, QObject, QSettings, Qt, Signal
from PySide6.QtWidgets import (
    QApplication,
    QInputDialog,
    QMessageBox,
    QProgressDialog,
    QWidget,
)

from app.core.lesson import Lesson, LessonError, load_lesson, save_lesson
from app.io import export, models
from app.qt import file_dialogs
from app.qt.colours import Colours
from app.qt.controls.messages import plain_message
from app.qt.i18n import tr_args
from app.qt.model_library import ModelLibrary
from app.qt.state import RotationState
from app.scene.scene import Scene

LESSON_FILTER = str(QT_TRANSLATE_NOOP("LessonDocument", "freerot lessons (*.json)"))
IMAGE_FILTER = str(QT_TRANSLATE_NOOP("LessonDocument", "PNG images (*.png)"))
ANIMATION_FILTER = str(QT_TRANSLATE_NOOP("LessonDocument", "Animations (*.gif *.mp4)"))
ANIMATION_KINDS: dict[str, str] = {
    "steps": str(
        QT_TRANSLATE_NOOP("LessonDocument", "The derivation, step by step (the play-through)")
    ),
    "turn": str(QT_TRANSLATE_NOOP("LessonDocument", "The turn from 0° to θ")),
}
#: What a lesson shows when its model cannot be.
FALLBACK_MODEL = "airplane"


def comparable(lesson: Lesson) -> Lesson:
    """The lesson without what is not a change of the lesson: the camera and a running step."""
    return lesson.replace(camera=None, camera_view=None, fraction=1.0)


class LessonDocument(QObject):
    """The lesson shown in a window, as a file.

    Parameters
    ----------
    parent : QWidget
        The window, over which dialogs open.
    state : RotationState
    scene : Scene
        Where the camera is read from when saving and exporting.
    library : ModelLibrary
        Where the model's mesh comes from, and through which a lesson's model file is read.
    settings : QSettings
        Where the dialogs remember the folders they were last in.
    colours : Colours, optional
        The window's palette, in which images, animations and web pages are exported;
        by default the default palette.

    Signals
    -------
    modified_changed(bool)
    opened(str)
        After a lesson is read from a file and shown, with the file's path.
    """

    modified_changed = Signal(bool)
    opened = Signal(str)

    def __init__(
        self,
        parent: QWidget,
        state: RotationState,
        scene: Scene,
        library: ModelLibrary,
        settings: QSettings,
        *,
        colours: Colours | None = None,
    ) -> None:
        super().__init__(parent)
        self.colours = colours if colours is not None else Colours(parent=self)
        self.window = parent
        self.settings = settings
        self.state = state
        self.scene = scene
        self.library = library
        self.path: Path | None = None
        self._saved = comparable(state.lesson)
        self._modified = False
        self.choose_open_path: Callable[[], str | None] = self._choose_open_path
        self.choose_save_path: Callable[[str, str], str | None] = self._choose_save_path
        self.choose_animation_kind: Callable[[], str | None] = self._choose_animation_kind
        self.ask_to_save: Callable[[], QMessageBox.StandardButton] = self._ask_to_save
        self.show_error: Callable[[str, str], None] = self._show_error
        self._discarding = False
        state.changed.connect(self._on_lesson_change)

    @property
    def modified(self) -> bool:
        """Whether the lesson differs from the file (or from the start, if never saved)."""
        return self._modified

    @property
    def name(self) -> str:
        """The file's name, or the lesson's title before the first save."""
        return self.path.name if self.path is not None else self.state.lesson.title

    def _on_lesson_change(self, lesson: Lesson) -> None:
        self._set_modified(comparable(lesson) != self._saved)

    def _set_modified(self, modified: bool) -> None:
        if modified != self._modified:
            self._modified = modified
            self.modified_changed.emit(modified)

    def _mark_saved(self, lesson: Lesson, path: Path) -> None:
        self.path = path
        self._saved = comparable(lesson)
        self._modified = False
        self.modified_changed.emit(False)  # also when it was not modified: the name changed

    def current_lesson(self) -> Lesson:
        """The lesson with the camera, and the named view it keeps, as the scene has them now."""
        return self.state.lesson.replace(
            camera=self.scene.camera(), camera_view=self.scene.active_view(), fraction=1.0
        )

    # Opening and saving

    def open(self, path: str | None = None) -> bool:
        """Open a lesson file; on failure the open lesson stays and the reason is shown.

        Returns
        -------
        opened : bool
            Whether the lesson is open, or its model file is being read (the
            lesson opens when it is read; a cancel keeps the lesson before).
        """
        if not self.maybe_save():
            return False
        chosen = path if path is not None else self.choose_open_path()
        if not chosen:
            return False
        try:
            lesson = load_lesson(chosen)
        except (LessonError, OSError) as error:
            self.show_error(self.tr("The lesson cannot be opened"), str(error))
            return False
        self.show_lesson(lesson, chosen)
        return True

    def show_lesson(self, lesson: Lesson, path: str) -> None:
        """Show ``lesson``, read from ``path``, once its model is at hand.

        A model file is read through the library without blocking; a model
        that cannot be shown is replaced by the airplane, with a message.
        """
        if self.library.holds(lesson.model) or not models.is_file_model(lesson.model):
            try:
                self.library.original(lesson.model)
            except models.ModelLoadError as error:
                self._show_without_model(lesson, path, str(error))
            else:
                self._show(lesson, path)
            return
        self.library.read(
            lesson.model,
            lambda _: self._show(lesson, path),
            lambda reason: self._show_without_model(lesson, path, reason),
            title=self.tr("Open lesson"),
        )

    def _show(self, lesson: Lesson, path: str) -> None:
        self.state.set_lesson(lesson)
        self._mark_saved(lesson, Path(path))
        self.opened.emit(path)

    def _show_without_model(self, lesson: Lesson, path: str, reason: str) -> None:
        self.show_error(
            self.tr("The lesson's model is missing"),
            tr_args(
                self.tr("%1. The airplane is shown instead; the rest of the lesson is as saved."),
                reason,
            ),
        )
        self._show(lesson.replace(model=FALLBACK_MODEL, orbit_point=None, probe_point=None), path)

    def save(self) -> bool:
        """Save to the lesson's file, asking for one the first time."""
        if self.path is None:
            return self.save_as()
        return self._save_to(self.path)

    def save_as(self, path: str | None = None) -> bool:
        """Save to a new file."""
        suggested = str(self.path) if self.path else f"{self.state.lesson.title}.json"
        chosen = path if path is not None else self.choose_save_path(suggested, LESSON_FILTER)
        if not chosen:
            return False
        target = Path(chosen)
        if not target.suffix:
            target = target.with_suffix(".json")
        return self._save_to(target)

    def _save_to(self, target: Path) -> bool:
        lesson = self.current_lesson()
        try:
            save_lesson(lesson, target)
        except LessonError as error:
            self.show_error(self.tr("The lesson cannot be saved"), str(error))
            return False
        self._mark_saved(lesson, target)
        return True

    def maybe_save(self) -> bool:
        """Before the lesson is replaced or the window closes: save, discard or cancel."""
        if not self.modified or self._discarding:
            return True
        answer = self.ask_to_save()
        if answer == QMessageBox.StandardButton.Save:
            return self.save()
        return answer == QMessageBox.StandardButton.Discard

    def discard_changes(self) -> None:
        """From now on let the lesson go without asking to save it: the app is being ended."""
        self._discarding = True

    # Exporting

    def export_image(self, path: str | None = None, size: tuple[int, int] | None = None) -> bool:
        """Draw the scene as it is now into a PNG, at the scene's size on screen."""
        chosen = path if path is not None else self.choose_save_path("scene.png", IMAGE_FILTER)
        if not chosen:
            return False
        if size is None:
            widget = self.scene.plotter
            ratio = widget.devicePixelRatioF()
            size = (round(widget.width() * ratio), round(widget.height() * ratio))
        try:
            lesson = self.current_lesson()
            export.render_image(
                lesson,
                chosen,
                size,
                mesh=self.library.original(lesson.model),
                colours=self.colours.current,
            )
        except (export.ExportError, models.ModelLoadError) as error:
            self.show_error(self.tr("The image cannot be exported"), str(error))
            return False
        return True

    def export_animation(
        self, path: str | None = None, kind: str | None = None, fps: float = 20.0
    ) -> bool:
        """Write the play-through or the turn as a GIF or an MP4, with a progress dialog."""
        chosen = path if path is not None else self.choose_save_path("lesson.gif", ANIMATION_FILTER)
        if not chosen:
            return False
        kind = kind if kind is not None else self.choose_animation_kind()
        if kind is None:
            return False
        lesson = self.current_lesson()
        if kind == "steps":
            frames = list(export.step_frames(lesson, fps))
        else:
            frames = list(export.angle_frames(lesson, 0.0, lesson.angle, round(3 * fps) + 1))
        dialog = QProgressDialog(
            self.tr("Drawing the frames…"), self.tr("Cancel"), 0, len(frames), self.window
        )
        dialog.setWindowTitle(self.tr("Export animation"))
        dialog.setWindowModality(Qt.WindowModality.WindowModal)
        dialog.setMinimumDuration(0)

        def progress(done: int, total: int) -> bool:
            dialog.setValue(done)
            QApplication.processEvents()
            return not dialog.wasCanceled()

        self.progress_dialog = dialog
        try:
            export.export_animation(
                frames,
                chosen,
                frames=len(frames),
                fps=fps,
                size=(960, 600),
                progress=progress,
                mesh=self.library.original(lesson.model),
                colours=self.colours.current,
            )
        except export.ExportCancelled:
            return False
        except (export.ExportError, models.ModelLoadError) as error:
            self.show_error(self.tr("The animation cannot be exported"), str(error))
            return False
        finally:
            dialog.close()
        return True

    # The dialogs

    def _choose_open_path(self) -> str | None:
        return file_dialogs.open_file(
            self.window, self.tr("Open a lesson"), "lesson", self.tr(LESSON_FILTER), self.settings
        )

    def _choose_save_path(self, suggested: str, file_filter: str) -> str | None:
        kind = "lesson" if file_filter == LESSON_FILTER else "export"
        return file_dialogs.save_file(
            self.window, self.tr("Save as"), kind, suggested, self.tr(file_filter), self.settings
        )

    def _choose_animation_kind(self) -> str | None:
        titles = [self.tr(text) for text in ANIMATION_KINDS.values()]
        title, accepted = QInputDialog.getItem(
            self.window, self.tr("Export animation"), self.tr("Animate:"), titles, 0, False
        )
        if not accepted:
            return None
        return next(kind for kind, text in ANIMATION_KINDS.items() if self.tr(text) == title)

    def _ask_to_save(self) -> QMessageBox.StandardButton:
        buttons = (
            QMessageBox.StandardButton.Save
            | QMessageBox.StandardButton.Discard
            | QMessageBox.StandardButton.Cancel
        )
        return plain_message(
            self.window,
            QMessageBox.Icon.Question,
            self.tr("Unsaved changes"),
            tr_args(self.tr("Save the changes to %1?"), self.name),
            buttons,
            QMessageBox.StandardButton.Save,
        )

    def _show_error(self, title: str, message: str) -> None:
        plain_message(self.window, QMessageBox.Icon.Warning, title, message)
