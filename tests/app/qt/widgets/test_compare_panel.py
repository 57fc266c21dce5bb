"""The compare panel on a bare RotationState: four methods a row folding to two, then one."""

import numpy as np
from PySide6.QtWidgets import QApplication


def test_compare_panel_folds_four_methods_a_row_to_two_then_one(qtbot, state):
    from PySide6.QtWidgets import QScrollArea

    from app.qt.widgets.compare_panel import ComparePanel

    panel = ComparePanel(state, lambda _: np.zeros((4, 3)))
    scroll = QScrollArea()
    qtbot.addWidget(scroll)
    scroll.setWidget(panel)
    scroll.setWidgetResizable(True)
    scroll.resize(2400, 600)
    scroll.show()
    qtbot.waitExposed(scroll)
    qtbot.waitUntil(lambda: panel.methods_per_row == 4)
    four = panel.minimumSizeHint().width()
    bar = scroll.horizontalScrollBar()
    for width, across in ((round(0.7 * four), 2), (round(0.3 * four), 1), (four + 40, 4)):
        scroll.resize(width, 600)
        qtbot.waitUntil(lambda across=across: panel.methods_per_row == across)
        QApplication.processEvents()
        # One method a row is the last fold: a view narrower than one matrix still scrolls.
        assert bar.maximum() == 0 or across == 1, (width, panel.minimumSizeHint().width())
        columns = {
            panel.grid.getItemPosition(panel.grid.indexOf(view))[1]
            for view in panel.matrices.values()
        }
        assert len(columns) == min(across, len(panel.matrices))
