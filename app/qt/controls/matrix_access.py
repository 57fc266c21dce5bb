"""What a screen reader sees of a painted matrix: a table whose cells have names.

:class:`~app.qt.controls.matrix_view.MatrixView` paints its entries, so Qt
knows nothing of them; an accessibility factory, installed once per
application, gives each view an interface with one child per entry, named as
"R, row 2, column 3, 0.3660", and the view tells it when names or the focus
change.
"""

from __future__ import annotations

from typing import Protocol

from PySide6.QtCore import QObject, QPoint, QRect
from PySide6.QtGui import QAccessible, QAccessibleEvent, QAccessibleInterface, QWindow
from PySide6.QtWidgets import QAccessibleWidget, QApplication, QWidget


class MatrixView(Protocol):
    """What the table needs of a painted matrix (:class:`app.qt.controls.matrix_view.MatrixView`).

    A protocol, not the class, so that the view can import this module.
    """

    rows: int
    columns: int
    current: tuple[int, int]

    def cell_name(self, row: int, column: int) -> str: ...
    def text_at(self, row: int, column: int) -> str: ...
    def cell_rect(self, row: int, column: int) -> QRect: ...
    def hasFocus(self) -> bool: ...  # noqa: N802
    def isVisible(self) -> bool: ...  # noqa: N802
    def mapToGlobal(self, point: QPoint) -> QPoint: ...  # noqa: N802


#: The widget property that marks a painted matrix, for the factory.
MARK = "matrixTable"

# PySide6's stubs give child(), childAt(), focusChild(), object() and window() no None,
# though Qt's own return a null pointer for "none": the overrides below return None.

#: The application's property that marks the factory as installed: once per application.
_INSTALLED = "freerotMatrixAccessible"


class EntryInterface(QAccessibleInterface):
    """One entry of a matrix, a table cell with the entry's name."""

    def __init__(self, table: MatrixInterface, row: int, column: int) -> None:
        super().__init__()
        self.table, self.row, self.column = table, row, column

    def _view(self) -> MatrixView:
        return self.table.view

    def isValid(self) -> bool:  # noqa: N802 - Qt's name
        """Whether the matrix is still there."""
        return self.table.isValid()

    def object(self) -> QObject | None:  # type: ignore[override]
        """None: an entry is no object of its own."""
        return None

    def window(self) -> QWindow | None:  # type: ignore[override]
        """The matrix's window."""
        return self.table.window()

    def parent(self) -> QAccessibleInterface:
        """The matrix."""
        return self.table

    def child(self, index: int) -> QAccessibleInterface | None:  # type: ignore[override]
        """None: an entry has no parts."""
        return None

    def childCount(self) -> int:  # noqa: N802 - Qt's name
        """None: an entry has no parts."""
        return 0

    def indexOfChild(self, child: QAccessibleInterface) -> int:  # noqa: N802 - Qt's name
        """-1: an entry has no parts."""
        return -1

    def childAt(self, x: int, y: int) -> QAccessibleInterface | None:  # type: ignore[override]  # noqa: N802 - Qt's name
        """None: an entry has no parts."""
        return None

    def focusChild(self) -> QAccessibleInterface | None:  # type: ignore[override]  # noqa: N802 - Qt's name
        """None: an entry has no parts."""
        return None

    def text(self, kind: QAccessible.Text) -> str:
        """The entry's name, "R, row 2, column 3, 0.3660"; its value, the entry alone."""
        view = self._view()
        if kind == QAccessible.Text.Name:
            return view.cell_name(self.row, self.column)
        if kind == QAccessible.Text.Value:
            return view.text_at(self.row, self.column)
        return ""

    def setText(self, kind: QAccessible.Text, text: str) -> None:  # noqa: N802 - Qt's name
        """Entries are read only."""

    def rect(self) -> QRect:
        """The entry's box on the screen."""
        view = self._view()
        box = view.cell_rect(self.row, self.column)
        return QRect(view.mapToGlobal(box.topLeft()), box.size())

    def role(self) -> QAccessible.Role:
        """A table's cell."""
        return QAccessible.Role.Cell

    def state(self) -> QAccessible.State:
        """Focusable, read only, and focused when the matrix has the focus here."""
        view = self._view()
        state = QAccessible.State()
        state.focusable = True
        state.readOnly = True
        state.focused = view.hasFocus() and view.current == (self.row, self.column)
        state.invisible = not view.isVisible()
        return state


class MatrixInterface(QAccessibleWidget):
    """A matrix as a table, its entries row by row."""

    def __init__(self, widget: QWidget, view: MatrixView) -> None:
        super().__init__(widget, QAccessible.Role.Table)
        self.view = view
        self.entries = [
            EntryInterface(self, i, j) for i in range(view.rows) for j in range(view.columns)
        ]

    def childCount(self) -> int:  # noqa: N802 - Qt's name
        """One child per entry."""
        return len(self.entries)

    def child(self, index: int) -> QAccessibleInterface | None:  # type: ignore[override]
        """The entry at ``index``, row by row."""
        return self.entries[index] if 0 <= index < len(self.entries) else None

    def indexOfChild(self, child: QAccessibleInterface) -> int:  # noqa: N802 - Qt's name
        """Where ``child`` stands among the entries, or -1."""
        for index, entry in enumerate(self.entries):
            if entry is child:
                return index
        return -1

    def focusChild(self) -> QAccessibleInterface | None:  # type: ignore[override]  # noqa: N802 - Qt's name
        """The current entry while the matrix has the focus."""
        if not self.view.hasFocus():
            return None
        return self.entry(*self.view.current)

    def childAt(self, x: int, y: int) -> QAccessibleInterface | None:  # type: ignore[override]  # noqa: N802 - Qt's name
        """The entry under the screen point (x, y)."""
        for entry in self.entries:
            if entry.rect().contains(x, y):
                return entry
        return None

    def entry(self, row: int, column: int) -> EntryInterface:
        """The interface of one entry."""
        return self.entries[row * self.view.columns + column]


def _factory(key: str, target: QObject) -> QAccessibleInterface | None:
    if isinstance(target, QWidget) and target.property(MARK):
        view: MatrixView = target  # type: ignore[assignment]  # marked by the view itself
        return MatrixInterface(target, view)
    return None


def install() -> None:
    """Give every matrix of this application its table interface; once is enough."""
    application = QApplication.instance()
    if application is None or application.property(_INSTALLED):
        return
    application.setProperty(_INSTALLED, True)
    QAccessible.installFactory(_factory)


def interface(view: QWidget) -> MatrixInterface:
    """The view's accessible table."""
    found = QAccessible.queryAccessibleInterface(view)
    assert isinstance(found, MatrixInterface)
    return found


def names_changed(view: QWidget, cells: list[tuple[int, int]]) -> None:
    """Tell a listening screen reader the entries whose names changed."""
    if not QAccessible.isActive():
        return
    table = interface(view)
    for row, column in cells:
        QAccessible.updateAccessibility(
            QAccessibleEvent(table.entry(row, column), QAccessible.Event.NameChanged)
        )


def focus_moved(view: QWidget) -> None:
    """Tell a listening screen reader the entry that has the focus now."""
    if not QAccessible.isActive() or not view.hasFocus():
        return
    entry = interface(view).focusChild()
    if entry is not None:
        QAccessible.updateAccessibility(QAccessibleEvent(entry, QAccessible.Event.Focus))
