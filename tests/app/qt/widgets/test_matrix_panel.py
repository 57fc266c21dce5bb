"""The matrix panel on a bare RotationState: numbers, symbols, exact entries and folding."""

import numpy as np
import pytest
from PySide6.QtWidgets import QApplication

import freerot as fr
from app.qt.controls.numbers import number
from app.qt.widgets.matrix_panel import MatrixPanel, symbolic_entry
from tests.app.qt.helpers import in_side_dock, last_columns_outside


def test_matrix_panel_shows_freerots_numbers(qtbot, state):
    panel = MatrixPanel(state)
    qtbot.addWidget(panel)
    state.set_axis((1, 2, 3), (0, 1, 1))
    state.set_angle(30.0)
    expected = fr.transform_about_axis(state.axis, 30.0, degrees=True)
    for i in range(4):
        for j in range(4):
            assert panel.matrix.text_at(i, j) == number(expected[i, j])
    for i in range(3):
        for j in range(3):
            assert panel.rotation.text_at(i, j) == number(expected[i, j])


def test_matrix_panel_symbols_and_tooltips(qtbot, state):
    panel = MatrixPanel(state)
    qtbot.addWidget(panel)
    assert symbolic_entry(1, 2) == "(1−cos θ)c<sub>2</sub>c<sub>3</sub> − sin θ·c<sub>1</sub>"
    assert symbolic_entry(0, 0) == "(1−cos θ)c<sub>1</sub><sup>2</sup> + cos θ"
    tip = panel.symbolic_cells[1][2].toolTip()
    terms = fr.closed_form_terms(state.axis.direction, state.lesson.angle, degrees=True)
    rank_one, rest = terms[1, 2]
    assert tip == f"r23 = {number(rank_one)} + {number(rest)} = {number(rank_one + rest)}"


@pytest.mark.parametrize("stacked", [True, False])
def test_matrix_panel_folds_to_its_docks_width_and_unfolds(qtbot, state, stacked):
    from PySide6.QtWidgets import QScrollArea

    assert symbolic_entry(1, 2, two_lines=True) == (
        "(1−cos θ)c<sub>2</sub>c<sub>3</sub><br>− sin θ·c<sub>1</sub>"
    )
    assert symbolic_entry(0, 0, two_lines=True) == "(1−cos θ)c<sub>1</sub><sup>2</sup><br>+ cos θ"
    panel = MatrixPanel(state)
    scroll = QScrollArea()
    qtbot.addWidget(scroll)
    scroll.setWidget(panel)
    scroll.setWidgetResizable(True)
    panel.set_stacked(stacked)
    scroll.resize(2400, 900)
    scroll.show()
    qtbot.waitExposed(scroll)
    qtbot.waitUntil(lambda: panel.folds.level == 0)
    unfolded = panel.minimumSizeHint().width()
    bar = scroll.horizontalScrollBar()
    # Narrower than the panel unfolded, but wide enough for the folded one: no sideways scroll.
    scroll.resize(round(0.8 * unfolded), 900)
    qtbot.waitUntil(lambda: panel.folds.level > 0 and panel.two_line_symbols)
    QApplication.processEvents()
    assert bar.maximum() == 0, (panel.folds.level, panel.minimumSizeHint().width(), scroll.width())
    assert "<br>" in panel.symbolic_cells[1][2].text()
    scroll.resize(unfolded + 40, 900)
    qtbot.waitUntil(lambda: panel.folds.level == 0)
    assert not panel.two_line_symbols and "<br>" not in panel.symbolic_cells[1][2].text()


def test_matrix_panel_readouts_and_gimbal_lock(qtbot, state):
    panel = MatrixPanel(state)
    qtbot.addWidget(panel)
    state.set_axis((0, 0, 0), (0, 1, 0))
    state.set_angle(90.0)
    assert panel.gimbal_lock.isVisibleTo(panel) and "only Z ∓ X" in panel.gimbal_lock.text()
    assert panel.axis_angle.text() == "90.00° about (0.000, 1.000, 0.000)"
    assert panel.quaternion.text() == "(0.7071, 0.0000, 0.7071, 0.0000)"


def test_copy_formats(qtbot, state):
    panel = MatrixPanel(state)
    qtbot.addWidget(panel)
    namespace = {"np": np}
    exec(panel.copy_text("numpy"), namespace)
    np.testing.assert_array_equal(
        namespace["M"], fr.transform_about_axis(state.axis, state.lesson.angle, degrees=True)
    )
    assert "\\begin{pmatrix}" in panel.copy_text("latex")
    panel.copy("text")
    from PySide6.QtGui import QGuiApplication

    assert QGuiApplication.clipboard().text().startswith("Rotation by 30.0°")


def test_matrix_panel_shows_exact_entries_where_there_are_some(qtbot, state):
    panel = MatrixPanel(state)
    qtbot.addWidget(panel)
    panel.show()

    def row_of(view, i=0, columns=3):
        return [view.text_at(i, j) for j in range(columns)]

    state.set_axis((1, 0, 0), (0, 0, 1))
    state.set_angle(30.0)
    qtbot.waitUntil(lambda: row_of(panel.rotation) == ["0.8660", "−0.5000", "0.0000"])
    narrow = panel.matrix.cells[0][3].width()
    panel.exact.setChecked(True)
    qtbot.waitUntil(lambda: row_of(panel.rotation) == ["√3/2", "−1/2", "0"])
    assert panel.matrix.text_at(0, 3) == "(2 − √3)/2" and panel.matrix.text_at(1, 3) == "−1/2"
    assert panel.matrix.cells[0][3].width() > narrow, "the exact entry is wider"
    assert panel.exact_note.text() == "R and M are exact."
    state.set_axis((0, 0, 0), (0.3, 0.1, 2))
    qtbot.waitUntil(lambda: "(0.3, 0.1, 2) is not made of whole numbers" in panel.exact_note.text())
    assert panel.rotation.text_at(0, 0) == "0.8690"
    state.set_axis((0.1234, 0, 0), (0, 0, 1))
    qtbot.waitUntil(lambda: "M: not exact: u has 0.1234" in panel.exact_note.text())
    assert panel.rotation.text_at(0, 0) == "√3/2"
    assert panel.matrix.text_at(0, 0) == "0.8660"
    panel.exact.setChecked(False)
    qtbot.waitUntil(lambda: panel.rotation.text_at(0, 0) == "0.8660")
    assert not panel.exact_note.isVisible()
    assert panel.matrix.cells[0][3].width() == narrow, "the column narrows back"


def test_matrix_panel_folds_wide_exact_entries_into_a_1024_side_dock(qtbot, state, window_type):
    state.set_axis((1, 2, 3), (1, 1, 1))
    state.set_angle(30.0)
    panel = MatrixPanel(state)
    panel.set_stacked(True)
    scroll = in_side_dock(qtbot, panel)
    bar = scroll.horizontalScrollBar()
    qtbot.waitUntil(lambda: bar.maximum() == 0)
    panel.exact.setChecked(True)
    qtbot.waitUntil(lambda: panel.exact_note.text() == "R and M are exact.")
    QApplication.processEvents()
    assert "√" in panel.matrix.text_at(0, 0)
    assert bar.maximum() == 0, (panel.folds.level, panel.minimumSizeHint().width())
    assert not last_columns_outside(scroll, (panel.rotation, panel.matrix))
    panel.exact.setChecked(False)
    qtbot.waitUntil(lambda: panel.matrix.text_at(0, 0).replace(".", "").isdigit())
    QApplication.processEvents()
    assert bar.maximum() == 0


def test_matrix_panel_folds_exact_entries_no_further_than_its_dock_needs(qtbot, state, window_type):
    from PySide6.QtWidgets import QScrollArea

    state.set_axis((1, 2, 3), (1, 1, 1))
    state.set_angle(30.0)
    panel = MatrixPanel(state)
    panel.set_stacked(True)
    scroll = QScrollArea()
    scroll.setWidgetResizable(True)
    scroll.setWidget(panel)
    qtbot.addWidget(scroll)
    scroll.resize(2400, 900)
    scroll.show()
    qtbot.waitExposed(scroll)
    panel.exact.setChecked(True)
    qtbot.waitUntil(lambda: panel.exact_note.text() == "R and M are exact.")
    one_line = panel.matrix.minimumSizeHint().width() + 2 * panel.layout().contentsMargins().left()
    # Room for M's exact entries on one line, not for formula (3)'s: only the formula folds.
    scroll.resize(one_line + 20 + scroll.verticalScrollBar().sizeHint().width(), 900)
    qtbot.waitUntil(lambda: panel.two_line_symbols)
    QApplication.processEvents()
    assert panel.matrix.fold == 0, panel.folds.level
    assert panel.matrix.shown_at(0, 0) == "(1 + √3)/3"
