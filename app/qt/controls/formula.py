"""A label that shows a LaTeX formula as a sharp image, set when it is first painted.

Setting a formula costs milliseconds in mathtext, and a window holds dozens of
them in panels that may never be opened; so a label draws its formula only when
it is first painted, and the images are cached by text, size, colour and resolution
(:class:`app.io.formula_cache.FormulaCache`, the window's), in memory and on disk.
"""

from __future__ import annotations

from PySide6.QtCore import QEvent, QSize, Qt
from PySide6.QtGui import QPaintEvent, QPixmap, QResizeEvent
from PySide6.QtWidgets import QLabel, QWidget

from app.io.formula_cache import FormulaCache
from app.qt.context import AppContext
from app.qt.controls.updates import on_screen
from app.scene.formulas import FormulaError


class FormulaLabel(QLabel):
    """A formula, drawn by mathtext at the screen's resolution.

    Parameters
    ----------
    latex : str
        The formula, as in :func:`app.scene.formulas.render_formula`.
    scale : float
        The type size relative to the widget's font.
    colour : str, optional
        The ink; by default the palette's text colour.
    """

    def __init__(
        self,
        latex: str = "",
        scale: float = 1.2,
        colour: str | None = None,
        parent: QWidget | None = None,
    ) -> None:
        super().__init__(parent)
        self.scale = scale
        self.colour = colour
        self.latex = ""
        self.fallback = ""
        self._stale = False
        #: The formula at its own size; the label shows it smaller where it is given less width.
        self._full: QPixmap | None = None
        self.set_formula(latex)

    #: How far a formula may shrink to fit its panel's width, rather than push the panel
    #: wider than its dock, where every wrapped line beside it would run off the edge.
    SHRINK = 0.6

    def sizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        """The formula's own size."""
        if self._full is None:
            return super().sizeHint()
        size = self._full.deviceIndependentSize().toSize()
        margins = self.contentsMargins()
        return size.grownBy(margins)

    def minimumSizeHint(self) -> QSize:  # noqa: N802 - Qt's name
        """As narrow as the formula may shrink, as high as it is."""
        if self._full is None:
            hint = super().minimumSizeHint()
            if self._stale:
                # The source standing in for a formula not yet drawn must not widen the
                # panel: below the fold it stays undrawn, and its text is long.
                return QSize(min(hint.width(), 120), hint.height())
            return hint
        full = self.sizeHint()
        return QSize(round(self.SHRINK * full.width()), round(self.SHRINK * full.height()))

    def resizeEvent(self, event: QResizeEvent) -> None:  # noqa: N802 - Qt's name
        """Show the formula whole in the width given, smaller if it must be."""
        super().resizeEvent(event)
        self._fit()

    def _fit(self) -> None:
        full = self._full
        if full is None:
            return
        width = self.contentsRect().width()
        natural = full.deviceIndependentSize().width()
        if width >= natural or width <= 0:
            shown = full
        else:
            ratio = full.devicePixelRatio()
            shown = full.scaledToWidth(
                max(1, round(width * ratio)), Qt.TransformationMode.SmoothTransformation
            )
            shown.setDevicePixelRatio(ratio)
        if self.pixmap().cacheKey() != shown.cacheKey():
            super().setPixmap(shown)

    def set_formula(self, latex: str, fallback: str = "") -> None:
        """Show ``latex``; an empty formula clears the label.

        If mathtext cannot set it, ``fallback`` (or the LaTeX source) is shown
        as text, so a formula is never silently missing.
        """
        if latex == self.latex and fallback == self.fallback and (self._stale or self.drawn):
            return
        self.latex = latex
        self.fallback = fallback
        self._redraw()

    def set_colour(self, colour: str | None) -> None:
        """Draw the formula in ``colour`` (None: the palette's text colour) from now on."""
        if colour != self.colour:
            self.colour = colour
            if self.latex:
                self._redraw()

    @property
    def drawn(self) -> bool:
        """Whether the label shows its formula now (as an image or, failing that, as text)."""
        return not self._stale and bool(self.latex)

    def ensure_drawn(self) -> None:
        """Draw the formula now even if the label is hidden, such as for a picture of it."""
        if self._stale:
            self._draw()

    def paintEvent(self, event: QPaintEvent) -> None:  # noqa: N802 - Qt's name
        """Draw a formula set while hidden, now that it is painted.

        Not on show: a dock behind another's tab is shown but never painted.
        """
        self.ensure_drawn()
        super().paintEvent(event)

    def changeEvent(self, event: QEvent) -> None:  # noqa: N802 - Qt's name
        """Draw again when the font, the style sheet or the palette changes."""
        super().changeEvent(event)
        changes = (QEvent.Type.FontChange, QEvent.Type.StyleChange, QEvent.Type.PaletteChange)
        if event.type() in changes and self.latex:
            self._redraw()

    def _redraw(self) -> None:
        if on_screen(self) or not self.latex:
            self._draw()
        else:
            self._stale = True
            self._full = None
            # The source stands in, so that the label has a size and so gets painted.
            self.setText(self.fallback or self.latex)

    def _draw(self) -> None:
        self._stale = False
        self._full = None
        latex, fallback = self.latex, self.fallback
        if not latex:
            self.clear()
            return
        ratio = self.devicePixelRatioF()
        points = self.font().pointSizeF() * self.scale
        colour = self.colour or self.palette().windowText().color().name()
        try:
            png = _formulas_of(self).png(latex, points, colour, round(self.logicalDpiY() * ratio))
        except FormulaError:
            self.setText(fallback or latex)
            return
        pixmap = QPixmap()
        pixmap.loadFromData(png, "PNG")
        pixmap.setDevicePixelRatio(ratio)
        self._full = pixmap
        self.setPixmap(pixmap)
        self.updateGeometry()
        self._fit()


def _formulas_of(label: QWidget) -> FormulaCache:
    """The formula images of the label's window; a label on its own keeps none on disk."""
    context = AppContext.of(label)
    return context.formulas if context is not None else FormulaCache()
