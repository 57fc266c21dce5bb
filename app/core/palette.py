"""The scene's and the panels' colours, in one place so that every view agrees."""

# Colours chosen to stay apart on a projector and for red-green colour blindness
# where it matters most: the axis is orange, the moving model blue.
MODEL_COLOUR = "#3b78c2"
MODEL_DETAIL_COLOUR = "#1b2a3a"
GHOST_COLOUR = "#9aa3ad"
AXIS_COLOUR = "#e07000"
POINT_COLOUR = "#111111"
ORBIT_COLOUR = "#c79a00"
FRAME_COLOURS = ("#d62728", "#2ca02c", "#1f5fd6")
WORLD_AXIS_COLOURS = ("#d62728", "#2ca02c", "#1f5fd6")
WRONG_COLOUR = "#c0392b"
GUIDE_COLOUR = "#5a4fcf"
#: A point picked on the model.
MARK_COLOUR = "#e6007e"
#: The point p of §1 and §4, when it is not the orbit point: picked, so in the picking colour.
PROBE_COLOUR = MARK_COLOUR
BACKGROUND = "white"
#: The angles in the scene: θ in the axis colour family, α and β in the guide violet.
ANGLE_COLOURS = {"theta": "#b35900", "alpha": "#5a4fcf", "beta": "#8e44ad"}
#: The scene's captions and the orientation axes' letters on BACKGROUND.
TEXT_COLOUR = "#000000"

#: The scene's background and text in the dark theme.
DARK_BACKGROUND = "#1f2226"
DARK_TEXT_COLOUR = "#eeeeee"
#: The shade behind matrix entries a step changed, behind a wrong entry, and behind a right one.
CHANGED_ACCENT = "#fde7c8"
WRONG_ACCENT = "#f6c9c2"
RIGHT_ACCENT = "#d4f5d9"
#: The least contrast between a shaded entry and its text: WCAG's level AA for body text.
MINIMUM_CONTRAST = 4.5


def rgb(colour: str) -> tuple[float, float, float]:
    """A ``#rrggbb`` colour as red, green and blue in [0, 1]."""
    text = colour.lstrip("#")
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
