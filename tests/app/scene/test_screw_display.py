"""The screw's axis, the second turn's axis and the moved model on either background."""

import numpy as np
import pytest
import pyvista as pv

import freerot as fr
from app.core import palette
from app.scene import screw_display
from app.scene.screw_display import ScrewDisplay, screw_colours


@pytest.mark.parametrize("background", [palette.DARK_BACKGROUND, "#000000"])
def test_every_screw_colour_shows_on_a_dark_background(background):
    for role, colour in screw_colours(background).items():
        assert palette.contrast_ratio(colour, background) >= palette.LABEL_CONTRAST, role


def test_the_light_background_keeps_the_screw_s_colours():
    assert screw_colours(palette.BACKGROUND) == {
        "screw_axis": screw_display.SCREW_COLOUR,
        "second_axis": screw_display.SECOND_AXIS_COLOUR,
        "product_model": screw_display.PRODUCT_COLOUR,
    }


def test_the_second_axis_is_drawn_lighter_on_the_dark_scene(scene):
    scene.set_colours(palette.DARK_BACKGROUND, palette.DARK_TEXT_COLOUR)
    quarter_turn = np.array([[0.0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    screw = fr.screw_from_matrix(quarter_turn)
    second = fr.Axis([0.0, 0.0, 0.0], [1.0, 0.0, 0.0])
    ScrewDisplay(scene).show(screw, quarter_turn, second_axis=second, render=False)
    drawn = pv.Color(scene.actors["second_axis"].prop.color).hex_rgb
    assert palette.contrast_ratio(drawn, palette.DARK_BACKGROUND) >= palette.LABEL_CONTRAST


def test_the_screw_axis_is_labelled_by_the_model_even_far_from_the_origin(scene_of):
    from app.core.lesson import Lesson
    from app.io import models
    from tests.app.scene.label_boxes import assert_by_their_points

    scene = scene_of((731, 396))
    # A part 30 units along X: the screw axis's own point is O, 30 units off the view.
    mesh = models.builtin_model(Lesson().model).translate((30.0, 0.0, 0.0), inplace=False)
    scene.show(Lesson(point=(30.0, 0.0, 0.0), direction=(0, 0, 1), angle=60.0), mesh)
    scene.plotter.screenshot(return_img=True)
    scene.fit_camera()
    turn = np.eye(4)
    screw = fr.Screw(fr.Axis([0.0, 0.0, 0.0], [-1.0, 0.0, 0.0]), np.pi / 2, 0.0)
    ScrewDisplay(scene).show(screw, turn, label="screw axis")
    assert "screw_0" in scene.labels.boxes(), "the label is drawn"
    assert scene.labels.actor("screw_0").GetTextProperty().GetOpacity() == 1.0
    assert scene.labels.actor("screw_0").GetInput() == "screw axis"
    assert_by_their_points(scene, "screw")
    # No label on the screw's line.
    x = np.linspace(25.0, 35.0, 400)
    line = scene.labels.project(np.column_stack((x, np.zeros_like(x), np.zeros_like(x))))
    for key, box in scene.labels.boxes().items():
        inside = (line[:, 0] > box.x0) & (line[:, 0] < box.x1)
        assert not (inside & (line[:, 1] > box.y0) & (line[:, 1] < box.y1)).any(), key


def test_the_turn_order_ghost_is_drawn_where_its_matrix_puts_the_model_and_goes_with_the_screw(
    scene,
):
    quarter_turn = np.array([[0.0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    wrong = np.array([[1.0, 0, 0, 2], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]])
    screw = fr.screw_from_matrix(quarter_turn)
    display = ScrewDisplay(scene)
    display.show(screw, quarter_turn, ghost=wrong, render=False)
    ghost = scene.actors["turn_order_ghost"]
    assert ghost.GetVisibility()
    np.testing.assert_array_equal(ghost.user_matrix, wrong)
    assert ghost.prop.opacity == screw_display.GHOST_OPACITY
    assert pv.Color(ghost.prop.color).hex_rgb == pv.Color(scene.colours.wrong_ghost).hex_rgb
    word = scene.actors["label_turn_order_0"]
    assert word.GetVisibility() and word.GetInput() == scene.mistake_ghost_text
    display.show(screw, quarter_turn, render=False)
    assert not ghost.GetVisibility() and not word.GetVisibility(), "no mistake, no ghost"
    display.show(screw, quarter_turn, ghost=wrong, render=False)
    display.hide(render=False)
    assert not ghost.GetVisibility() and not word.GetVisibility()
