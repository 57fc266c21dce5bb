"""The scene's X, Y, Z and a, b, c stay apart for colour-blind eyes, as rendered.

Each element is rendered alone, off-screen, so that its pixels are the ones that
differ from the background; the image is then seen through Machado et al.'s
simulation (app.core.colour_vision), and the median colour of each element's
pixels compared by CIEDE2000. The classic red, green and blue fail the same check
for deuteranopia, so the check is known to be able to fail.
"""

import itertools

import numpy as np
import pytest

from app.core import colour_vision as cv
from app.core.lesson import Lesson
from app.core.palette import CLASSIC, DARK_BACKGROUND, DARK_TEXT_COLOUR, DEFAULT, Palette
from app.io import models
from app.scene.offscreen import OffscreenScene

SIZE = (240, 180)
LEAST = 20.0
LESSON = Lesson(point=(0.2, 0.0, 0.0), direction=(1.0, 1.0, 1.0), angle=60.0)
GROUPS = {"world": ("world_x", "world_y", "world_z"), "frame": ("frame_a", "frame_b", "frame_c")}


@pytest.fixture(scope="module")
def offscreen():
    scene = OffscreenScene(SIZE)
    scene.scene.captions = False
    scene.draw(LESSON, models.model_mesh(LESSON.model))
    yield scene
    scene.close()


def rendered_colours(offscreen, colours: Palette, background: str = "white"):
    """Each element's rendered pixels, as the image seen by each kind of eye, by role."""
    scene = offscreen.scene
    scene.set_palette(colours, render=False)
    scene.set_colours(background, DARK_TEXT_COLOUR if background != "white" else "#000000")
    shown = {role: bool(actor.GetVisibility()) for role, actor in scene.actors.items()}
    offscreen.plotter.hide_axes()
    found = {}
    try:
        for actor in scene.actors.values():
            actor.SetVisibility(False)
        offscreen.plotter.render()
        empty = offscreen.plotter.screenshot(return_img=True)
        for role in itertools.chain(*GROUPS.values()):
            scene.actors[role].SetVisibility(True)
            offscreen.plotter.render()
            image = offscreen.plotter.screenshot(return_img=True)
            scene.actors[role].SetVisibility(False)
            mask = np.any(image != empty, axis=2)
            # A dozen pixels at least: on this small view b, seen end-on, is about 20.
            assert mask.sum() >= 12, f"{role}: expected its pixels in the image, got {mask.sum()}"
            found[role] = {
                vision: np.median(
                    (image if vision is None else cv.simulate_image(image, vision))[mask], axis=0
                )
                / 255.0
                for vision in (None, *cv.DEFICIENCIES)
            }
    finally:
        for role, visible in shown.items():
            scene.actors[role].SetVisibility(visible)
        offscreen.plotter.show_axes()
    return found


def closest(found, roles, vision):
    return cv.closest_pair([found[role][vision] for role in roles])


@pytest.mark.parametrize("background", ["white", DARK_BACKGROUND])
def test_the_default_palette_keeps_xyz_and_abc_apart_under_every_deficiency(offscreen, background):
    found = rendered_colours(offscreen, DEFAULT, background)
    for group, roles in GROUPS.items():
        for vision in (None, *cv.DEFICIENCIES):
            distance, i, j = closest(found, roles, vision)
            assert distance >= LEAST, (
                f"{group} on {background} with {vision or 'normal vision'}: expected "
                f"CIEDE2000 >= {LEAST} between every pair, got {distance:.1f} "
                f"for {roles[i]} and {roles[j]}"
            )


def test_the_classic_palette_fails_the_same_check_for_deuteranopes(offscreen):
    found = rendered_colours(offscreen, CLASSIC)
    for roles in GROUPS.values():
        assert closest(found, roles, None)[0] >= LEAST
        assert closest(found, roles, "deuteranopia")[0] < LEAST
    offscreen.scene.set_palette(DEFAULT, render=False)


def test_the_letters_are_shown_with_their_colours(offscreen):
    scene = offscreen.scene
    scene.set_palette(DEFAULT, render=False)
    offscreen.draw(LESSON)
    for key, text in zip(
        ("world_0", "world_1", "world_2", "frame_0", "frame_1", "frame_2"),
        "XYZabc",
        strict=True,
    ):
        actor = scene.labels.actor(key)
        assert actor.GetVisibility() and actor.GetInput() == text
    assert scene.labels.boxes().keys() >= {"world_0", "world_1", "world_2"}


def test_the_ghosts_are_named_in_words_and_shown_with_them(offscreen):
    from app.core.lesson import ViewOptions

    scene = offscreen.scene
    offscreen.draw(LESSON.replace(view=ViewOptions(wrong_ghost=True)))
    ghost, printed = scene.labels.actor("ghost_0"), scene.labels.actor("wrong_0")
    assert (ghost.GetInput(), printed.GetInput()) == ("start", "as printed")
    assert ghost.GetVisibility() and printed.GetVisibility()
    # The start pose is translucent, the model solid.
    assert scene.actors["ghost"].prop.opacity < 0.5 <= scene.actors["model"].prop.opacity
    offscreen.draw(LESSON.replace(view=ViewOptions(ghost=False)))
    assert not scene.labels.actor("ghost_0").GetVisibility()
    assert not scene.labels.actor("wrong_0").GetVisibility()
