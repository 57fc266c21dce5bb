"""The scene in the default and the classic palette, with normal vision and with deuteranopia.

    scripts/headless .venv/bin/python scripts/colour_screenshots.py [OUT_FOLDER]

Writes colour-deuteranopia.png: the off-screen scene (the same code the window
draws with) in the default palette, then in the classic red, green and blue, each
beside itself as Machado et al.'s deuteranopia simulation shows it
(app.core.colour_vision). Prints each palette's least CIEDE2000 between X, Y, Z
and between a, b, c as rendered, for each kind of eye.
"""

import sys
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from app.core import colour_vision as cv
from app.core.lesson import Lesson
from app.core.palette import CLASSIC, DEFAULT, rgb
from app.io import models
from app.scene.offscreen import OffscreenScene
from app.scene.scene import CAPTION_FONT

ROOT = Path(__file__).resolve().parents[1]
SIZE = (720, 460)
LESSON = Lesson(point=(0.2, 0.0, 0.0), direction=(1.0, 1.0, 1.0), angle=60.0, step=0)
TITLE = 34


def _titled(image: np.ndarray, title: str) -> Image.Image:
    picture = Image.fromarray(image)
    framed = Image.new("RGB", (picture.width, picture.height + TITLE), "white")
    framed.paste(picture, (0, TITLE))
    draw = ImageDraw.Draw(framed)
    draw.text((12, 6), title, fill="black", font=ImageFont.truetype(CAPTION_FONT, 19))
    return framed


def main() -> None:
    """Draw the four views and write them as one picture."""
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "docs"
    mesh = models.model_mesh(LESSON.model)
    rows = []
    for colours, name in ((DEFAULT, "Default palette"), (CLASSIC, "Classic red, green, blue")):
        with OffscreenScene(SIZE, colours=colours) as offscreen:
            offscreen.scene.captions = False
            image = offscreen.draw(LESSON, mesh)
        seen = cv.simulate_image(image, "deuteranopia")
        rows.append((_titled(image, name), _titled(seen, f"{name}, seen with deuteranopia")))
        for group, roles in (("X, Y, Z", colours.world), ("a, b, c", colours.frame)):
            nominal = [rgb(c) for c in roles]
            least = {
                vision or "normal": round(cv.closest_pair(nominal, vision)[0], 1)
                for vision in (None, *cv.DEFICIENCIES)
            }
            print(f"{name}: {group}: least CIEDE2000 of the nominal colours {least}")
    width, height = rows[0][0].size
    sheet = Image.new("RGB", (2 * width + 12, 2 * height + 12), "#d0d0d0")
    for row, (normal, simulated) in enumerate(rows):
        sheet.paste(normal, (0, row * (height + 12)))
        sheet.paste(simulated, (width + 12, row * (height + 12)))
    target = out / "colour-deuteranopia.png"
    sheet.save(target, optimize=True)
    print(f"wrote {target}")


if __name__ == "__main__":
    main()
