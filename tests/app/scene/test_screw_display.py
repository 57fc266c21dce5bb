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
