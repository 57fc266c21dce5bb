"""Nothing told by colour alone, and View > Classic colours switched live and remembered."""

import re

import numpy as np
import pyvista as pv
from PIL import Image

from app.core.palette import CLASSIC, DEFAULT
from app.qt import colours
from app.qt.widgets.errata_panel import ErrataPanel, ErratumView


def _plain(rich: str) -> str:
    """What a rich-text label says with its colours and styles taken away."""
    return re.sub(r"<[^>]+>", "", rich).strip()


def test_printed_and_corrected_errata_differ_by_more_than_colour(qtbot, state):
    panel = ErrataPanel(state)
    qtbot.addWidget(panel)
    views = panel.findChildren(ErratumView)
    assert len(views) == 3
    for view in views:
        printed, corrected = view.printed_word.text(), view.corrected_word.text()
        # In words and marks, without the markup that carries the colour ...
        assert _plain(printed) == "✗ Printed" and _plain(corrected) == "✓ Correct"
        # ... and in style: the printed word is struck through, the correct one is not.
        assert "<s>" in printed and "<s>" not in corrected
    gram_schmidt = _plain(panel.gram_schmidt.text())
    assert "✗ printed v2′" in gram_schmidt and "✓ correct v2′" in gram_schmidt
    # The printed matrix's wrong entries are underlined as well as shaded.
    wrong = panel.printed.cells[1][2].shading()
    assert "underline" in wrong and "underline" not in panel.printed.cells[0][0].shading()
    assert "red" not in panel.wrong_ghost.text()


def _colour(actor) -> str:
    return pv.Color(actor.prop.color).hex_rgb


def _pixels_near(path, colour: str) -> int:
    """How many pixels of a PNG are within a small distance of ``colour``."""
    image = np.asarray(Image.open(path).convert("RGB"), dtype=float)
    target = np.array(pv.Color(colour).int_rgb, dtype=float)
    return int((np.linalg.norm(image - target, axis=2) < 12).sum())


def test_classic_colours_switch_the_scene_and_panels_live_and_are_remembered(
    window, settings, tmp_path
):
    action = window.classic_colours
    scene = window.scene
    assert not action.isChecked() and window.context.colours.current is DEFAULT
    assert _colour(scene.actors["world_x"]) == DEFAULT.world[0]
    try:
        action.trigger()
        assert action.isChecked() and window.context.colours.current is CLASSIC
        assert colours.saved_palette(settings) is CLASSIC
        for index, name in enumerate("xyz"):
            assert _colour(scene.actors[f"world_{name}"]) == CLASSIC.world[index]
        for index, name in enumerate("abc"):
            assert _colour(scene.actors[f"frame_{name}"]) == CLASSIC.frame[index]
        label = scene.labels.actor("frame_1").GetTextProperty().GetColor()
        assert pv.Color(label).hex_rgb == CLASSIC.frame[1]
        errata = window.errata_panel.findChildren(ErratumView)
        assert all(CLASSIC.wrong_ink in view.printed_word.text() for view in errata)
        assert all(CLASSIC.right_ink in view.corrected_word.text() for view in errata)
        assert CLASSIC.frame[0] in window.frame_panel.frame.column_titles()[0]
        # An image exported from the window is in the colours the window shows.
        out = tmp_path / "classic.png"
        assert window.document.export_image(str(out), size=(320, 200))
        assert _pixels_near(out, CLASSIC.world[1]) > 20
        assert _pixels_near(out, DEFAULT.world[1]) == 0
    finally:
        action.trigger()
    assert not action.isChecked() and window.context.colours.current is DEFAULT
    assert colours.saved_palette(settings) is DEFAULT
    assert _colour(scene.actors["world_y"]) == DEFAULT.world[1]
    errata = window.errata_panel.findChildren(ErratumView)
    assert all(DEFAULT.wrong_ink in view.printed_word.text() for view in errata)


def test_the_practice_verdicts_are_marked_again_in_a_new_palette(qtbot, state):
    from app.core.practice import PracticeSession
    from app.qt.widgets.practice_panel import PracticePanel

    palette = colours.Colours()
    panel = PracticePanel(state, PracticeSession(seed=11), colours=palette)
    qtbot.addWidget(panel)
    answer = panel.session.exercise.rotation
    for i, row in enumerate(panel.entries):
        for j, field in enumerate(row):
            field.setText(f"{answer[i, j] + (0.3 if (i, j) == (0, 1) else 0.0):.4f}")
    panel.check()
    wrong, right = panel.entries[0][1], panel.entries[0][0]
    assert DEFAULT.wrong_ink in wrong.styleSheet() and "dashed" in wrong.styleSheet()
    assert _plain(panel.feedback.text()).startswith("✗ 1 not right yet")
    palette.use(CLASSIC)
    assert CLASSIC.wrong_ink in wrong.styleSheet() and "dashed" in wrong.styleSheet()
    assert CLASSIC.right_ink in right.styleSheet() and "solid" in right.styleSheet()
    assert CLASSIC.wrong_ink in panel.feedback.text()
    palette.use(DEFAULT)
    assert DEFAULT.right_ink in right.styleSheet()
