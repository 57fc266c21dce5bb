"""The scene's and the panels' colours, in one place so that every view agrees."""

from __future__ import annotations

from dataclasses import dataclass, field, replace


@dataclass(frozen=True)
class Palette:
    """The colours of everything the scene draws and the panels mark, as ``#rrggbb``.

    Attributes
    ----------
    name : str
        ``"default"`` or ``"classic"``.
    world, frame : tuple of 3 str
        The world axes X, Y, Z and the axis frame's a, b, c, in that order.
    axis, point, orbit, model, model_detail, ghost, wrong_ghost, guide, mark : str
        The rotation axis, u and the fixed points, the orbit, the model (and its
        second part), the ghost at the start, the ghost moved by the printed
        formula, the guides of the composite's steps, a picked point.
    angles : dict of str to str
        The arcs of θ, α and β, by ``"theta"``, ``"alpha"``, ``"beta"``.
    wrong_ink, right_ink : str
        Text that is wrong (the printed formula, a wrong answer) and right (the
        correction, a right answer), on a light panel.
    dark_wrong_ink, dark_right_ink : str
        The same on a dark panel.
    changed_accent, wrong_accent, right_accent : str
        Light pastels behind matrix entries that a step changed, that are wrong
        and that are right; :func:`shade` tones them to the panel.
    """

    name: str
    world: tuple[str, str, str]
    frame: tuple[str, str, str]
    axis: str
    point: str
    orbit: str
    model: str
    model_detail: str
    ghost: str
    wrong_ghost: str
    guide: str
    mark: str
    angles: dict[str, str] = field(hash=False)
    wrong_ink: str
    right_ink: str
    dark_wrong_ink: str
    dark_right_ink: str
    changed_accent: str
    wrong_accent: str
    right_accent: str

    def inks(self, dark: bool) -> tuple[str, str]:
        """The wrong and the right ink for a dark or a light panel."""
        if dark:
            return self.dark_wrong_ink, self.dark_right_ink
        return self.wrong_ink, self.right_ink


#: Red, green and blue for X, Y, Z and a, b, c, and red against green for wrong
#: and right: the colours of the textbooks, which one man in twelve sees as two.
CLASSIC = Palette(
    name="classic",
    world=("#d62728", "#2ca02c", "#1f5fd6"),
    frame=("#d62728", "#2ca02c", "#1f5fd6"),
    axis="#e07000",
    point="#111111",
    # Gold dark enough for 3:1 on white, a little further from the orange axis.
    orbit="#a88a00",
    model="#3b78c2",
    model_detail="#1b2a3a",
    ghost="#9aa3ad",
    wrong_ghost="#c0392b",
    guide="#5a4fcf",
    mark="#e6007e",
    angles={"theta": "#b35900", "alpha": "#5a4fcf", "beta": "#8e44ad"},
    wrong_ink="#b03020",
    right_ink="#1d7a33",
    dark_wrong_ink="#ff8a7a",
    dark_right_ink="#6fd08c",
    changed_accent="#fde7c8",
    wrong_accent="#f6c9c2",
    right_accent="#d4f5d9",
)

#: The default: colours that stay apart with protanopia, deuteranopia and
#: tritanopia as well as with normal vision. X, Y, Z (and a, b, c) are a red, a
#: teal and a violet that differ in lightness and along the blue-yellow axis,
#: the one a red-green deficiency keeps; they were chosen by their least
#: CIEDE2000 under Machado's simulation (app.core.colour_vision), each with a
#: contrast of at least 3:1 on the light and on the dark scene background.
#: Wrong and right are Okabe and Ito's vermilion and blue, never red and green. The axis
#: is their orange darkened, in the same hue, to 3:1 on white (WCAG's least for graphics).
DEFAULT = replace(
    CLASSIC,
    name="default",
    world=("#f02d00", "#2da596", "#961eff"),
    frame=("#f02d00", "#2da596", "#961eff"),
    axis="#c38700",
    orbit="#cc79a7",
    wrong_ghost="#d55e00",
    wrong_ink="#a63c00",
    right_ink="#005a9c",
    dark_wrong_ink="#ffa066",
    dark_right_ink="#8ccaf5",
    wrong_accent="#f9d2b8",
    right_accent="#cde6f7",
)

PALETTES = {p.name: p for p in (DEFAULT, CLASSIC)}

BACKGROUND = "white"
#: The scene's captions and the orientation axes' letters on BACKGROUND.
TEXT_COLOUR = "#000000"

#: The scene's background and text in the dark theme.
DARK_BACKGROUND = "#1f2226"
DARK_TEXT_COLOUR = "#eeeeee"
#: The scene's background and text in a high-contrast theme: black and white.
HIGH_CONTRAST_BACKGROUNDS = {"light": ("#ffffff", "#000000"), "dark": ("#000000", "#ffffff")}
#: The shade behind matrix entries a step changed, behind a wrong entry, and behind a right one.
CHANGED_ACCENT = DEFAULT.changed_accent
WRONG_ACCENT = DEFAULT.wrong_accent
RIGHT_ACCENT = DEFAULT.right_accent
#: The least contrast between a shaded entry and its text: WCAG's level AA for body text.
MINIMUM_CONTRAST = 4.5


#: The named colours the palette itself uses, such as BACKGROUND.
_NAMED = {"white": "#ffffff", "black": "#000000"}


def rgb(colour: str) -> tuple[float, float, float]:
    """A ``#rrggbb`` colour as red, green and blue in [0, 1]."""
    text = _NAMED.get(colour, colour).lstrip("#")
    if len(text) != 6:
        raise ValueError(f"colour: expected '#rrggbb', got {colour!r}")
    return (int(text[0:2], 16) / 255, int(text[2:4], 16) / 255, int(text[4:6], 16) / 255)


def hex_colour(red: float, green: float, blue: float) -> str:
    """Red, green and blue in [0, 1] as ``#rrggbb``."""
    return "#" + "".join(f"{round(min(1.0, max(0.0, v)) * 255):02x}" for v in (red, green, blue))


def relative_luminance(colour: str) -> float:
    """WCAG 2's relative luminance of an sRGB colour, in [0, 1]."""
    linear = [v / 12.92 if v <= 0.04045 else ((v + 0.055) / 1.055) ** 2.4 for v in rgb(colour)]
    return 0.2126 * linear[0] + 0.7152 * linear[1] + 0.0722 * linear[2]


def contrast_ratio(first: str, second: str) -> float:
    """WCAG 2's contrast ratio of two colours, from 1 (none) to 21 (black on white)."""
    a, b = sorted((relative_luminance(first), relative_luminance(second)), reverse=True)
    return (a + 0.05) / (b + 0.05)


def blend(top: str, bottom: str, amount: float) -> str:
    """``top`` laid over ``bottom`` with opacity ``amount`` in [0, 1]."""
    upper, lower = rgb(top), rgb(bottom)
    red, green, blue = (amount * t + (1 - amount) * b for t, b in zip(upper, lower, strict=True))
    return hex_colour(red, green, blue)


def shade(accent: str, base: str, text: str, minimum: float = MINIMUM_CONTRAST) -> str:
    """A background for ``text``: ``accent`` itself on a light ``base``, a tint of it on a dark one.

    Parameters
    ----------
    accent : str
        The hue, as ``#rrggbb``: a light pastel, as drawn on a light theme.
    base : str
        The background the panel is drawn on.
    text : str
        The colour of the text drawn on the shade.
    minimum : float
        The least contrast ratio between the shade and ``text``.

    Returns
    -------
    str
        ``#rrggbb``, as much of ``accent`` over ``base`` as keeps the contrast.
    """
    for step in range(100, -1, -5):
        candidate = blend(accent, base, step / 100)
        if contrast_ratio(candidate, text) >= minimum:
            return candidate
    return base


#: The least contrast of a label in the scene with the background: WCAG's level AA for
#: large text, which the scene's bold labels are.
LABEL_CONTRAST = 3.0


def readable(colour: str, background: str, minimum: float = LABEL_CONTRAST) -> str:
    """``colour`` itself where it reads on ``background``, else lifted towards white or black.

    Parameters
    ----------
    colour : str
        The text's colour, as ``#rrggbb``.
    background : str
        What it is drawn on.
    minimum : float
        The least contrast ratio between the result and ``background``.

    Returns
    -------
    str
        ``#rrggbb``: ``colour`` blended with white on a dark background (black on a light
        one) by the least amount, in steps of 5 %, that gives ``minimum``.
    """
    if contrast_ratio(colour, background) >= minimum:
        return colour
    towards = "#ffffff" if is_dark_background(background) else "#000000"
    for step in range(5, 101, 5):
        candidate = blend(towards, colour, step / 100)
        if contrast_ratio(candidate, background) >= minimum:
            return candidate
    return towards


#: On a dark scene the black dots of u and the fixed points, the model's dark second
#: part and the grey ghost would be lost: light ones stand in for them there.
DARK_POINT = "#eeeeee"
DARK_MODEL_DETAIL = "#d9e2ec"
DARK_GHOST = "#e6ebf0"


def is_dark_background(background: str) -> bool:
    """Whether ``background`` is dark, so that what is drawn on it must be light."""
    return relative_luminance(background) < 0.18


def scene_strokes(colours: Palette) -> dict[str, str]:
    """Every colour the scene draws as a line, a dot or a label on its background, by name.

    The ghost is left out: it is translucent, and what shows is its blend with
    the background, not its colour.
    """
    strokes = {f"world_{i}": c for i, c in enumerate(colours.world)}
    strokes |= {f"frame_{i}": c for i, c in enumerate(colours.frame)}
    for name in ("axis", "point", "orbit", "model", "model_detail", "wrong_ghost", "guide", "mark"):
        strokes[name] = getattr(colours, name)
    return strokes | {f"angle_{name}": c for name, c in colours.angles.items()}


def on_background(colours: Palette, background: str) -> Palette:
    """``colours`` as the scene draws them on ``background``: unchanged on a light one.

    On a dark background each colour keeps its hue and is lifted towards white just
    enough to reach :data:`LABEL_CONTRAST`; the black dots, the model's dark part and
    the grey ghost become light.
    """
    if not is_dark_background(background):
        return colours

    def lift(colour: str) -> str:
        return readable(colour, background)

    return replace(
        colours,
        world=(lift(colours.world[0]), lift(colours.world[1]), lift(colours.world[2])),
        frame=(lift(colours.frame[0]), lift(colours.frame[1]), lift(colours.frame[2])),
        axis=lift(colours.axis),
        point=DARK_POINT,
        orbit=lift(colours.orbit),
        model=lift(colours.model),
        model_detail=DARK_MODEL_DETAIL,
        ghost=DARK_GHOST,
        wrong_ghost=lift(colours.wrong_ghost),
        guide=lift(colours.guide),
        mark=lift(colours.mark),
        angles={name: lift(colour) for name, colour in colours.angles.items()},
    )
