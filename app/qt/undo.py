"""Undo and redo of every change to the lesson, on a QUndoStack.

The history watches the state rather than wrapping each request: whatever
asked for a change (a field, a slider, a handle, a menu, a pick), the lesson
before and after it become one command. Changes of one kind that follow one
another quickly (a slider drag, a handle drag, a held arrow key) merge into
one command, and a running animation is recorded once, when it stops.
"""

from __future__ import annotations

import time
from collections.abc import Callable

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QObject
from PySide6.QtGui import QUndoCommand, QUndoStack

from app.core.lesson import Lesson
from app.qt.state import RotationState

#: Changes of one kind closer together than this, in seconds, are one command.
MERGE_SECONDS = 0.6

#: The lesson's fields by kind of change, each with the words the Edit menu uses.
KINDS: tuple[tuple[str, tuple[str, ...], object], ...] = (
    ("axis", ("point", "direction"), QT_TRANSLATE_NOOP("LessonHistory", "change of the axis")),
    ("angle", ("angle",), QT_TRANSLATE_NOOP("LessonHistory", "change of the angle")),
    ("model", ("model",), QT_TRANSLATE_NOOP("LessonHistory", "change of the model")),
    ("method", ("method",), QT_TRANSLATE_NOOP("LessonHistory", "change of the derivation")),
    ("step", ("step", "fraction"), QT_TRANSLATE_NOOP("LessonHistory", "change of the step")),
    (
        "order",
        ("swapped",),
        QT_TRANSLATE_NOOP("LessonHistory", "change of the order of the steps"),
    ),
    ("orbit", ("orbit_point",), QT_TRANSLATE_NOOP("LessonHistory", "change of the orbit point")),
    ("probe", ("probe_point",), QT_TRANSLATE_NOOP("LessonHistory", "change of the point p")),
    ("view", ("view",), QT_TRANSLATE_NOOP("LessonHistory", "change of what the scene shows")),
    ("mistake", ("mistake",), QT_TRANSLATE_NOOP("LessonHistory", "change of the mistake")),
    ("title", ("title",), QT_TRANSLATE_NOOP("LessonHistory", "change of the title")),
)
#: The words for a change of several kinds at once.
LESSON_TEXT = QT_TRANSLATE_NOOP("LessonHistory", "change of the lesson")


def change_kind(before: Lesson, after: Lesson) -> str | None:
    """The kind of change from ``before`` to ``after``: one name of :data:`KINDS`, or "lesson".

    Returns None when only the camera differs: moving the camera is not a change
    of the lesson that undo should step through.
    """
    kinds = [
        name
        for name, fields, _ in KINDS
        if any(getattr(before, f) != getattr(after, f) for f in fields)
    ]
    if not kinds:
        return None
    # Choosing a model forgets its orbit point and p; a derivation restarts at step 0,
    # in the paper's order.
    implications = (("model", "orbit"), ("model", "probe"), ("method", "step"), ("method", "order"))
    for main, implied in implications:
        if main in kinds and implied in kinds:
            kinds.remove(implied)
    return kinds[0] if len(kinds) == 1 else "lesson"


class LessonChange(QUndoCommand):
    """One change of the lesson, from ``before`` to ``after``.

    Parameters
    ----------
    history : LessonHistory
        Applies the lessons when undone and redone.
    before, after : Lesson
    kind : str
        From :func:`change_kind`; commands of one kind may merge.
    when : float or None
        The time of the change, in seconds on the history's clock; None for a
        change that never merges (one recorded after a hold).
    """

    def __init__(
        self,
        history: LessonHistory,
        before: Lesson,
        after: Lesson,
        kind: str,
        when: float | None,
    ) -> None:
        super().__init__(_text(kind))
        self.history = history
        self.before = before
        self.after = after
        self.kind = kind
        self.when = when
        self._done = True  # already applied when pushed

    def can_take(self, kind: str, when: float | None) -> bool:
        """Whether a change of ``kind`` at ``when`` continues this one (a drag)."""
        return (
            kind == self.kind
            and self.when is not None
            and when is not None
            and when - self.when <= MERGE_SECONDS
        )

    def take(self, after: Lesson, when: float | None) -> None:
        """Continue this change to ``after``."""
        self.after = after
        self.when = when

    def redo(self) -> None:
        """Apply ``after``; the first time it already is."""
        if self._done:
            self._done = False
            return
        self.history.apply(self.after)

    def undo(self) -> None:
        """Go back to ``before``."""
        self.history.apply(self.before)


def _text(kind: str) -> str:
    text = {name: text for name, _, text in KINDS}.get(kind, LESSON_TEXT)
    return QCoreApplication.translate("LessonHistory", str(text))


class LessonHistory(QObject):
    """The undo stack of a state's lesson.

    Parameters
    ----------
    state : RotationState
    clock : callable, optional
        Seconds as a float, for merging; :func:`time.monotonic` by default.

    Attributes
    ----------
    stack : QUndoStack
    """

    def __init__(
        self,
        state: RotationState,
        parent: QObject | None = None,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        super().__init__(parent)
        self.state = state
        self.stack = QUndoStack(self)
        self._clock = clock
        self._last = state.lesson
        self._applying = False
        self._holds = 0
        self._top: LessonChange | None = None
        self._top_index = -1
        state.changed.connect(self._on_lesson_change)

    def apply(self, lesson: Lesson) -> None:
        """Show ``lesson`` without recording it, as undo and redo do."""
        self._applying = True
        try:
            current = self.state.lesson
            self.state.set_lesson(
                lesson.replace(camera=current.camera, camera_view=current.camera_view)
            )
        finally:
            self._applying = False
            self._last = self.state.lesson

    def hold(self) -> None:
        """Stop recording until :meth:`release`: what changes meanwhile becomes one command."""
        self._holds += 1

    def release(self) -> None:
        """Record what changed since :meth:`hold` as one command."""
        self._holds = max(0, self._holds - 1)
        if self._holds == 0:
            self._record(self.state.lesson, merge=False)

    def set_held(self, held: bool) -> None:
        """Hold or release, for a player's ``playing_changed`` signal."""
        if held:
            self.hold()
        else:
            self.release()

    def forget(self) -> None:
        """Start a fresh history from the current lesson, as after opening a lesson file."""
        self.stack.clear()
        self._top, self._top_index = None, -1
        self._last = self.state.lesson

    def _on_lesson_change(self, lesson: Lesson) -> None:
        if self._applying or self._holds:
            return
        self._record(lesson, merge=True)

    def _record(self, lesson: Lesson, merge: bool) -> None:
        before, self._last = self._last, lesson
        kind = change_kind(before, lesson)
        if kind is None:
            return
        when = self._clock() if merge else None
        top = self._top
        # Merged here rather than by QUndoStack's mergeWith: a command Qt merges is
        # deleted on the C++ side while its Python half lives on, one per frame of a drag.
        if (
            top is not None
            and self.stack.index() == self.stack.count() == self._top_index
            and top.can_take(kind, when)
        ):
            top.take(lesson, when)
            return
        command = LessonChange(self, before, lesson, kind, when)
        self.stack.push(command)
        self._top, self._top_index = command, self.stack.index()
