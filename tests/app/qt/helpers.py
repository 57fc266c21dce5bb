"""Helpers shared by the panels' tests: numbers read back from a matrix, a 1024×768 side dock."""

import numpy as np
from PySide6.QtWidgets import QScrollArea

#: The width of a side dock's view on a 1024×768 projector, less a little for the
#: platform's type: what the Steps and Matrix panels have there.
SIDE_DOCK_1024 = 380


def shown_values(view, rows, columns):
    """The numbers a matrix view shows, read back from its text, true minus and all."""
    return np.array(
        [[float(view.text_at(i, j).replace("−", "-")) for j in range(columns)] for i in range(rows)]
    )


def last_columns_outside(scroll, views):
    """The matrices whose last column, bracket margin included, lies outside the dock's view."""
    port = scroll.viewport()
    outside = []
    for view in views:
        if not view.isVisible():
            continue
        right = view.mapTo(port, view.rect().topRight()).x()
        last = view.cells[0][-1]
        cell_right = view.mapTo(port, last.geometry().topRight()).x()
        if right > port.width() or cell_right > port.width():
            outside.append((view.name, right, port.width()))
    return outside


def in_side_dock(qtbot, panel):
    """``panel`` shown in a scroll area as wide as a side dock on a 1024×768 projector."""
    scroll = QScrollArea()
    scroll.setWidgetResizable(True)
    scroll.setWidget(panel)
    qtbot.addWidget(scroll)
    scroll.resize(SIDE_DOCK_1024 + scroll.verticalScrollBar().sizeHint().width(), 700)
    scroll.show()
    qtbot.waitExposed(scroll)
    return scroll
