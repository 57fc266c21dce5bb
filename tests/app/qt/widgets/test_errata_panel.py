"""The errata panel on a bare RotationState: the printed matrix and a narrow dock."""

import numpy as np

import freerot as fr
from app.qt.controls.numbers import number
from tests.app.qt.helpers import shown_values


def test_errata_panel_shows_the_printed_matrix_and_toggles_the_wrong_ghost(qtbot, state):
    from app.qt.widgets.errata_panel import ErrataPanel

    panel = ErrataPanel(state)
    qtbot.addWidget(panel)
    state.set_axis((0.5, 0, 0), (1, 2, 3))
    state.set_angle(70.0)
    printed = fr.paper_formula_as_printed(state.axis.direction, 70.0, degrees=True)
    np.testing.assert_allclose(shown_values(panel.printed, 3, 3), printed, atol=5e-5)
    np.testing.assert_allclose(shown_values(panel.gram, 3, 3), printed.T @ printed, atol=5e-5)
    wrong = {(i, j) for i in range(3) for j in range(3) if panel.printed.cells[i][j].shading()}
    assert wrong == {(1, 2), (2, 1)}
    assert "P is not a rotation" in panel.printed_checks.text()
    assert f"det P = {number(np.linalg.det(printed))}" in panel.printed_checks.text()
    np.testing.assert_allclose(shown_values(panel.cancelled, 3, 3), np.eye(3), atol=5e-5)
    assert "rotates nothing" in panel.cancelled_check.text()
    assert "it should be 0" in panel.gram_schmidt.text()
    panel.wrong_ghost.setChecked(True)
    assert state.lesson.view.wrong_ghost
    state.set_view(wrong_ghost=False)
    assert not panel.wrong_ghost.isChecked()


def test_the_errata_fit_a_narrow_dock_with_their_formulas_drawn_smaller(qtbot, state):
    from PySide6.QtCore import Qt
    from PySide6.QtWidgets import QScrollArea

    from app.qt.controls.formula import FormulaLabel
    from app.qt.widgets.errata_panel import ErrataPanel

    scroll = QScrollArea()
    scroll.setWidgetResizable(True)
    panel = ErrataPanel(state)
    scroll.setWidget(panel)
    qtbot.addWidget(scroll)
    scroll.resize(360, 500)
    scroll.show()
    qtbot.waitExposed(scroll)
    formulas = panel.findChildren(FormulaLabel)
    # Formulas below the fold stay undrawn, and their stand-in text must not widen the panel.
    qtbot.waitUntil(lambda: any(f.drawn for f in formulas))
    assert not all(f.drawn for f in formulas)
    assert scroll.horizontalScrollBar().maximum() == 0, "every wrapped line fits the dock"
    scroll.ensureWidgetVisible(formulas[-1])
    qtbot.waitUntil(lambda: formulas[-1].drawn)
    assert scroll.horizontalScrollBar().maximum() == 0, "and so do the formulas once drawn"
    drawn = [f for f in formulas if f.drawn and f.isVisible()]
    shrunk = [f for f in drawn if f.pixmap().deviceIndependentSize().width() < f.sizeHint().width()]
    assert shrunk, "the widest formulas are drawn smaller, not cut"
    for label in shrunk:
        assert label.pixmap().deviceIndependentSize().width() <= label.contentsRect().width() + 1
    assert scroll.horizontalScrollBarPolicy() == Qt.ScrollBarPolicy.ScrollBarAsNeeded
