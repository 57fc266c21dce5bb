"""A painted matrix as a screen reader sees it: a table of named cells, one of them focused."""

import numpy as np
from PySide6.QtCore import Qt
from PySide6.QtGui import QAccessible

from app.qt.controls.matrix_view import MatrixView


def test_the_table_has_a_named_cell_per_entry_and_the_current_one_is_focused(qtbot):
    view = MatrixView(3, 4, name="M")
    qtbot.addWidget(view)
    view.set_matrix(np.arange(12.0).reshape(3, 4) - 5.0)
    view.show()
    view.activateWindow()
    qtbot.waitActive(view)
    table = QAccessible.queryAccessibleInterface(view)
    assert table.role() == QAccessible.Role.Table and table.childCount() == 12
    assert table.text(QAccessible.Text.Name) == "M, 3 by 4 matrix"
    entry = table.child(6)  # row 2, column 3
    assert entry.role() == QAccessible.Role.Cell and entry.parent() is table
    assert entry.text(QAccessible.Text.Name) == "M, row 2, column 3, 1.0000"
    assert entry.text(QAccessible.Text.Value) == "1.0000"
    assert table.indexOfChild(entry) == 6
    view.set_matrix(np.zeros((3, 4)) - 0.5)
    assert entry.text(QAccessible.Text.Name) == "M, row 2, column 3, −0.5000", "the name follows"
    # The entry's box on the screen holds the point a screen reader would click.
    centre = entry.rect().center()
    assert table.childAt(centre.x(), centre.y()) is entry
    assert table.focusChild() is None, "no entry has the focus before the matrix has"
    # A click on the entry, as a pointer brings the window forward on a desktop without a
    # window manager.
    box = view.cells[1][2].geometry()
    qtbot.mouseMove(view, box.center())
    qtbot.mouseClick(view, Qt.MouseButton.LeftButton, pos=box.center())
    qtbot.waitUntil(view.hasFocus)
    assert table.focusChild() is entry and entry.state().focused
    assert not table.child(0).state().focused
