"""Contrast arithmetic for the theme's shades."""

import pytest

from app.core import palette


def test_contrast_ratio_spans_one_to_twenty_one():
    assert palette.contrast_ratio("#000000", "#ffffff") == pytest.approx(21.0)
    assert palette.contrast_ratio("#777777", "#777777") == pytest.approx(1.0)
    assert palette.contrast_ratio("#ffffff", "#000000") == palette.contrast_ratio(
        "#000000", "#ffffff"
    )


@pytest.mark.parametrize(("base", "text"), [("#ffffff", "#000000"), ("#2b2d31", "#eeeeee")])
@pytest.mark.parametrize(
    "accent", [palette.CHANGED_ACCENT, palette.WRONG_ACCENT, palette.RIGHT_ACCENT]
)
def test_a_shade_keeps_its_text_readable(accent, base, text):
    background = palette.shade(accent, base, text)
    assert palette.contrast_ratio(background, text) >= palette.MINIMUM_CONTRAST
    assert background != base, "the shade must still show"


def test_the_light_theme_keeps_the_accent_itself():
    assert palette.shade(palette.CHANGED_ACCENT, "#ffffff", "#000000") == palette.CHANGED_ACCENT


def test_a_malformed_colour_says_what_was_expected():
    with pytest.raises(ValueError, match="expected '#rrggbb', got 'red'"):
        palette.rgb("red")


@pytest.mark.parametrize("background", ["#ffffff", palette.DARK_BACKGROUND])
def test_the_axes_and_the_triad_show_on_either_scene_background(background):
    # About WCAG's 3:1 for graphics, so that a thin axis line is seen on a projector.
    for colour in (*palette.DEFAULT.world, *palette.DEFAULT.frame):
        assert palette.contrast_ratio(colour, background) >= 2.9, (colour, background)


@pytest.mark.parametrize("colours", [palette.DEFAULT, palette.CLASSIC])
def test_the_wrong_and_right_inks_read_on_light_and_dark_panels(colours):
    for dark, base in ((False, "#ffffff"), (False, "#efefef"), (True, "#2b2d31")):
        for ink in colours.inks(dark):
            assert palette.contrast_ratio(ink, base) >= palette.MINIMUM_CONTRAST, (ink, base)


def test_the_default_palette_never_tells_wrong_from_right_by_red_and_green():
    from app.core import colour_vision as cv

    default = palette.DEFAULT
    for deficiency in cv.DEFICIENCIES:
        for first, second in (
            (default.wrong_ink, default.right_ink),
            (default.dark_wrong_ink, default.dark_right_ink),
            (default.wrong_accent, default.right_accent),
        ):
            assert cv.difference(palette.rgb(first), palette.rgb(second), deficiency) >= 10
    classic = palette.CLASSIC
    assert (
        cv.difference(
            palette.rgb(classic.wrong_ink), palette.rgb(classic.right_ink), "deuteranopia"
        )
        < 10
    )


def test_the_palettes_are_found_by_name():
    assert palette.PALETTES["default"] is palette.DEFAULT
    assert palette.PALETTES["classic"].world == ("#d62728", "#2ca02c", "#1f5fd6")


@pytest.mark.parametrize("background", [palette.BACKGROUND, palette.DARK_BACKGROUND])
@pytest.mark.parametrize("colours", [palette.DEFAULT, palette.CLASSIC])
def test_every_label_colour_reads_on_either_scene_background(colours, background):
    labels = [*colours.world, *colours.frame, *colours.angles.values(), colours.mark]
    for colour in labels:
        shown = palette.readable(colour, background)
        assert palette.contrast_ratio(shown, background) >= palette.LABEL_CONTRAST
        if palette.contrast_ratio(colour, background) >= palette.LABEL_CONTRAST:
            assert shown == colour, "a colour that reads is left as it is"
    # α and β's violets are darker than the dark background allows, so they are lifted.
    assert (
        palette.readable(palette.DEFAULT.angles["alpha"], palette.DARK_BACKGROUND)
        != (palette.DEFAULT.angles["alpha"])
    )


SCENE_BACKGROUNDS = {
    "light": palette.BACKGROUND,
    "dark": palette.DARK_BACKGROUND,
    "high-contrast light": palette.HIGH_CONTRAST_BACKGROUNDS["light"][0],
    "high-contrast dark": palette.HIGH_CONTRAST_BACKGROUNDS["dark"][0],
}


@pytest.mark.parametrize("theme", SCENE_BACKGROUNDS)
@pytest.mark.parametrize("chosen", list(palette.PALETTES.values()), ids=list(palette.PALETTES))
def test_every_colour_the_scene_draws_shows_on_its_theme_s_background(chosen, theme):
    # WCAG's 3:1 for graphics, for every line, dot and label in the colour-blind-safe
    # palette and the classic one: the orange axis (2.25:1) and the classic gold orbit
    # (2.61:1) were fainter on white, and a projector washes them out further.
    background = SCENE_BACKGROUNDS[theme]
    drawn = palette.on_background(chosen, background)
    faint = {
        name: round(palette.contrast_ratio(colour, background), 2)
        for name, colour in palette.scene_strokes(drawn).items()
        if palette.contrast_ratio(colour, background) < palette.LABEL_CONTRAST
    }
    assert not faint, f"below 3:1 on {theme} {background}: {faint}"


@pytest.mark.parametrize(
    ("chosen", "name", "was"),
    [(palette.DEFAULT, "axis", "#e69f00"), (palette.CLASSIC, "orbit", "#c79a00")],
)
def test_the_colours_darkened_to_3_to_1_keep_their_hue(chosen, name, was):
    import colorsys

    hue = colorsys.rgb_to_hls(*palette.rgb(getattr(chosen, name)))[0]
    before = colorsys.rgb_to_hls(*palette.rgb(was))[0]
    # Within 5° of the hue around the circle: still Okabe and Ito's orange, still gold.
    assert min(abs(hue - before), 1 - abs(hue - before)) * 360 < 5, (chosen.name, name)


def test_the_light_scene_keeps_its_palette_and_the_dark_one_keeps_each_hue():
    import colorsys

    for chosen in palette.PALETTES.values():
        assert palette.on_background(chosen, palette.BACKGROUND) == chosen
        dark = palette.on_background(chosen, palette.DARK_BACKGROUND)
        light_strokes = palette.scene_strokes(chosen)
        for name, colour in palette.scene_strokes(dark).items():
            if name in ("point", "model_detail"):
                continue  # black and navy become near white: no hue to keep
            hue = colorsys.rgb_to_hls(*palette.rgb(colour))[0]
            was = colorsys.rgb_to_hls(*palette.rgb(light_strokes[name]))[0]
            assert min(abs(hue - was), 1 - abs(hue - was)) < 0.02, (chosen.name, name)
