"""The caption over the scene: what the lesson shows, in type a projector can read. No Qt.

One text actor, made once: a new angle changes its words, and the words are
set (and rasterised again) only when they differ from those shown.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import matplotlib
import pyvista as pv
import vtkmodules.vtkRenderingFreeType  # noqa: F401 - the text renderer's implementation
from vtkmodules.vtkCommonCore import VTK_FONT_FILE
from vtkmodules.vtkRenderingCore import vtkTextActor, vtkTextProperty, vtkTextRenderer

import freerot as fr
from app.core.label_layout import Box
from app.core.lesson import Lesson
from app.scene.parts.base import Part, Stage

#: The longest caption, "Step 6 of 7: Undo the X rotation: −α (−45.0°)" and its like.
CAPTION_CHARACTERS = 48
#: VTK's own fonts lack Greek letters; matplotlib's DejaVu Sans has them.
CAPTION_FONT = str(Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSans.ttf")


def caption_lines(text: str, lines: int) -> str:
    """A caption on one line, on two after the step number, or on three before the angle."""
    if lines >= 2:
        text = text.replace(": ", ":\n", 1)
    if lines < 3:
        return text
    if " (" in text.split("\n", 1)[-1]:
        head, _, angle = text.rpartition(" (")
        return f"{head}\n({angle}"
    if "\n" not in text and " " in text:
        # The whole turn's caption has no step number: it breaks at the first space past
        # its middle, which keeps "θ = 60°" together.
        spaces = [at for at, letter in enumerate(text) if letter == " "]
        middle = next((at for at in spaces if at >= len(text) / 2), spaces[-1])
        return f"{text[:middle]}\n{text[middle + 1 :]}"
    return text


@dataclass
class CaptionStyle:
    """How the caption is set: its font, whether for a projector, and its scale."""

    font: str = CAPTION_FONT
    presentation: bool = False
    text_scale: float = 1.0


class CaptionPart(Part):
    """The caption at the scene's top left, on a veil of the background."""

    roles = ("caption",)

    def __init__(self, stage: Stage) -> None:
        super().__init__(stage)
        self.style = CaptionStyle()
        #: The caption's type size in points, and whether its longest line fits the scene.
        self.points = 0
        self.fits = True
        self._rect: Box | None = None
        self._shown: tuple[object, ...] | None = None

    def clear(self) -> None:
        """Remove the caption."""
        self.remove("caption")
        self._shown = None
        self._rect = None

    def forget(self) -> None:
        """Set the caption again at the next refresh, as after a change of its type's scale."""
        self._shown = None

    def boxes(self) -> list[Box]:
        """Where the caption stands, in the renderer's pixels, so that labels keep off it."""
        if "caption" not in self.stage.actors or self._rect is None:
            return []
        return [self._rect]

    def refresh(self, lesson: Lesson, text_of: Callable[[Lesson], str]) -> bool:
        """Write ``text_of(lesson)`` as the caption, laid out for the scene's size now.

        Returns
        -------
        bool
            Whether the caption was set anew; False when it was already shown as it is.
        """
        stage, style = self.stage, self.style
        text = text_of(lesson)
        width, height = stage.plotter.window_size
        key = (text, width, height, style.presentation, style.font, stage.text_colour)
        if self._shown == key:
            return False
        self._shown = key
        size, lines = self._layout(lesson, text_of, width)
        shown = caption_lines(text, lines)
        bottom = height - lines * 2.6 * size * self._dpi_scale() - 14
        self._rect = Box(8.0, bottom - 6, 24 + self.width_of(shown, size), height)
        actor = self._actor()
        prop = actor.GetTextProperty()
        # The type is set at twice the size, as pyvista's add_text set it.
        prop.SetFontSize(int(2 * size))
        prop.SetFontFile(style.font)
        prop.SetColor(pv.Color(stage.text_colour).float_rgb)
        # A veil of the background behind the letters, so that the caption reads over the model.
        prop.SetBackgroundColor(pv.Color(stage.background).float_rgb)
        actor.SetPosition(16, bottom)
        if actor.GetInput() != shown:
            actor.SetInput(shown)
        self.points = size
        self.fits = self.width_of(shown, size) <= width - 24
        return True

    def _actor(self) -> vtkTextActor:
        actor = self.stage.actors.get("caption")
        if actor is None:
            actor = vtkTextActor()
            prop = actor.GetTextProperty()
            prop.SetFontFamily(VTK_FONT_FILE)
            prop.SetBackgroundOpacity(0.7)
            actor.PickableOff()
            self.stage.plotter.renderer.AddActor(actor)
            self.stage.actors["caption"] = actor
        return actor

    def _dpi_scale(self) -> float:
        window = getattr(self.stage.plotter, "render_window", None)
        return float(window.GetDPI()) / 72.0 if window is not None else 1.0

    def width_of(self, text: str, size: int) -> float:
        """The width in pixels of ``text`` set as the caption at type size ``size``."""
        prop = vtkTextProperty()
        prop.SetFontSize(2 * size)
        prop.SetFontFamily(VTK_FONT_FILE)
        prop.SetFontFile(self.style.font)
        box = [0, 0, 0, 0]
        vtkTextRenderer().GetBoundingBox(prop, text, box, round(72 * self._dpi_scale()))
        return float(box[1] - box[0])

    def _layout(
        self, lesson: Lesson, text_of: Callable[[Lesson], str], width: int
    ) -> tuple[int, int]:
        """One type size and line count for every step, chosen so that the longest caption fits.

        The size follows the scene's width, as large as a projector needs; a
        caption too long for one line at that size is set on two, after the
        step number, and only if even that does not fit is the type made smaller.
        """
        count = fr.STEP_COUNTS[lesson.method]
        texts = [text_of(lesson.replace(step=k, fraction=1.0)) for k in range(count + 1)]
        scale = self._dpi_scale()
        presentation = self.style.presentation
        largest = round((26 if presentation else 14) * self.style.text_scale)
        size = int(max(8, min(largest, width / (34 * scale))))
        room = width - 32
        widest = max(self.width_of(t, size) for t in texts)
        if widest <= room:
            return size, 1
        split = [caption_lines(t, 2) for t in texts]
        widest = max(self.width_of(t, size) for t in split)
        lines = 2
        if widest > room and presentation:
            # Beside presentation's column of steps and R and M the scene is too narrow for
            # two lines in a projector's type: the angle goes on a third.
            split = [caption_lines(t, 3) for t in texts]
            widest = max(self.width_of(t, size) for t in split)
            lines = 3
        while widest > room and size > 8:
            size = max(8, int(size * room / widest))
            widest = max(self.width_of(t, size) for t in split)
        return size, lines
