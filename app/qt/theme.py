"""Themes: the system's colours, or a light or dark palette chosen in View > Theme.

The choice is remembered in the settings. Everything drawn in the app's own
colours asks here, so that text keeps its contrast on either background. When
the system asks for high contrast (its accessibility hint, or a palette of pure
black and white), Light and Dark become black-on-white and white-on-black and
the scene follows: the user's need outranks the app's taste.
"""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import QCoreApplication, QSettings, Qt
from PySide6.QtGui import QAction, QActionGroup, QColor, QGuiApplication, QPalette
from PySide6.QtWidgets import QApplication, QMenu, QWidget

from app.core import palette

#: The themes offered, in menu order.
THEMES = ("system", "light", "dark")
SETTING = "view/theme"

#: The least contrast between a palette's text and its window, and between its
#: entered text and the fields' base, for the palette to count as high contrast.
HIGH_CONTRAST = 15.0

#: The application's dynamic properties that keep the look the system gave it.
SYSTEM_PALETTE_PROPERTY = "freerotSystemPalette"
SYSTEM_STYLE_PROPERTY = "freerotSystemStyle"


def _contrast(colours: QPalette, back: QPalette.ColorRole, front: QPalette.ColorRole) -> float:
    return palette.contrast_ratio(colours.color(back).name(), colours.color(front).name())


def is_high_contrast(colours: QPalette | None = None, *, ask_system: bool = True) -> bool:
    """Whether a palette (by default the application's) is a high-contrast one.

    It is when the system says so (Qt's accessibility hint, from Windows' and
    macOS's high-contrast settings) or when its text and window are far apart
    and the window is black or white, as in Windows' high-contrast themes; the
    usual light greys (#efefef) and dark greys (#2b2d31) are not.

    Parameters
    ----------
    colours : QPalette, optional
    ask_system : bool
        Whether the system's accessibility hint counts as well as the colours.
    """
    if ask_system:
        application = QGuiApplication.instance()
        if isinstance(application, QGuiApplication):
            # The style hints own the accessibility hints: keep them alive while asking.
            style_hints = QGuiApplication.styleHints()
            preference = style_hints.accessibility().contrastPreference()
            if preference == Qt.ContrastPreference.HighContrast:
                return True
    colours = colours if colours is not None else QGuiApplication.palette()
    role = QPalette.ColorRole
    least = min(
        _contrast(colours, role.Window, role.WindowText), _contrast(colours, role.Base, role.Text)
    )
    window = colours.color(role.Window).value()
    return least >= HIGH_CONTRAST and (window <= 16 or window >= 248)


def high_contrast_palette(dark: bool) -> QPalette:
    """White on black (``dark``) or black on white, with a yellow or blue highlight."""
    back, front = ("#000000", "#ffffff") if dark else ("#ffffff", "#000000")
    highlight, highlighted = ("#ffff00", "#000000") if dark else ("#0000c0", "#ffffff")
    result = QPalette(QColor(back))
    role = QPalette.ColorRole
    for group in (QPalette.ColorGroup.Active, QPalette.ColorGroup.Inactive):
        for name in (role.Window, role.Base, role.AlternateBase, role.Button, role.ToolTipBase):
            result.setColor(group, name, QColor(back))
        for name in (role.WindowText, role.Text, role.ButtonText, role.ToolTipText):
            result.setColor(group, name, QColor(front))
        result.setColor(group, role.PlaceholderText, QColor(front))
        result.setColor(group, role.Highlight, QColor(highlight))
        result.setColor(group, role.HighlightedText, QColor(highlighted))
        result.setColor(group, role.Link, QColor("#ffff00" if dark else "#0000c0"))
    disabled = QPalette.ColorGroup.Disabled
    for name in (role.WindowText, role.Text, role.ButtonText):
        result.setColor(disabled, name, QColor("#a0a0a0" if dark else "#606060"))
    return result


def theme_palette(name: str, system: QPalette, high_contrast: bool) -> QPalette:
    """The palette theme ``name`` gives on a system with palette ``system``.

    A high-contrast system keeps its own colours for "system" and gets black and
    white for "light" and "dark", never the app's softer greys.
    """
    if name == "system":
        return QPalette(system)
    if high_contrast:
        return high_contrast_palette(name == "dark")
    return dark_palette() if name == "dark" else light_palette()


def dark_palette() -> QPalette:
    """A dark palette with light text, for Qt's Fusion style."""
    window, base, text = QColor("#2b2d31"), QColor("#1f2226"), QColor(palette.DARK_TEXT_COLOUR)
    result = QPalette()
    groups = (QPalette.ColorGroup.Active, QPalette.ColorGroup.Inactive)
    role = QPalette.ColorRole
    for group in groups:
        result.setColor(group, role.Window, window)
        result.setColor(group, role.WindowText, text)
        result.setColor(group, role.Base, base)
        result.setColor(group, role.AlternateBase, window)
        result.setColor(group, role.Text, text)
        result.setColor(group, role.Button, window)
        result.setColor(group, role.ButtonText, text)
        result.setColor(group, role.ToolTipBase, base)
        result.setColor(group, role.ToolTipText, text)
        result.setColor(group, role.PlaceholderText, QColor("#9a9ea6"))
        result.setColor(group, role.Highlight, QColor("#3d6fb6"))
        result.setColor(group, role.HighlightedText, QColor("#ffffff"))
        result.setColor(group, role.Link, QColor("#8ab4f8"))
        result.setColor(group, role.BrightText, QColor("#ff8a80"))
    disabled = QPalette.ColorGroup.Disabled
    for name in (role.WindowText, role.Text, role.ButtonText):
        result.setColor(disabled, name, QColor("#7c8088"))
    result.setColor(disabled, role.Window, window)
    result.setColor(disabled, role.Base, base)
    result.setColor(disabled, role.Button, window)
    return result


def light_palette() -> QPalette:
    """A light palette with black text, for Qt's Fusion style."""
    result = QPalette(QColor("#efefef"))
    role = QPalette.ColorRole
    for group in (QPalette.ColorGroup.Active, QPalette.ColorGroup.Inactive):
        result.setColor(group, role.Base, QColor("#ffffff"))
        result.setColor(group, role.Text, QColor("#000000"))
        result.setColor(group, role.WindowText, QColor("#000000"))
        result.setColor(group, role.ButtonText, QColor("#000000"))
        result.setColor(group, role.Highlight, QColor("#3574c4"))
        result.setColor(group, role.HighlightedText, QColor("#ffffff"))
    return result


def is_dark(colours: QPalette | None = None) -> bool:
    """Whether a palette (by default the application's) has light text on a dark window."""
    colours = colours if colours is not None else QGuiApplication.palette()
    return (
        colours.color(QPalette.ColorRole.Window).lightness()
        < colours.color(QPalette.ColorRole.WindowText).lightness()
    )


def saved_theme(settings: QSettings) -> str:
    """The theme the settings remember, or ``"system"``."""
    name = str(settings.value(SETTING, "system"))
    return name if name in THEMES else "system"


def system_look(application: QApplication) -> tuple[QPalette, str]:
    """The palette and style the system gave ``application``, before any theme changed them.

    They are recorded on the application itself, at the first call: like the
    palette a theme sets, they belong to the one QApplication of the process,
    not to a window, so every window's :class:`ThemeChoice` finds the same.
    """
    kept = application.property(SYSTEM_PALETTE_PROPERTY)
    if not isinstance(kept, QPalette):
        kept = QPalette(application.palette())
        application.setProperty(SYSTEM_PALETTE_PROPERTY, kept)
        application.setProperty(SYSTEM_STYLE_PROPERTY, application.style().name())
    return QPalette(kept), str(application.property(SYSTEM_STYLE_PROPERTY))


class ThemeChoice:
    """The theme a window chose, given to the application.

    Qt has one palette and one style per process, the QApplication's: a theme
    applied here is what every window shows. What belongs to the window is its
    choice, :attr:`name`, so that a second window (or the next test) starts
    from its own settings and not from the first one's.

    Attributes
    ----------
    name : str
        The theme applied last through this object, ``"system"`` before any.
    """

    def __init__(self) -> None:
        self.name = "system"

    def apply(self, name: str) -> None:
        """Give the application the palette of theme ``name``.

        Raises
        ------
        ValueError
            When ``name`` is not one of :data:`THEMES`.
        """
        if name not in THEMES:
            raise ValueError(f"theme: expected one of {', '.join(THEMES)}, got {name!r}")
        self.name = name
        application = QApplication.instance()
        if not isinstance(application, QApplication):
            return
        system_palette, system_style = system_look(application)
        if name == "system":
            application.setStyle(system_style)
            application.setPalette(system_palette)
            return
        # Fusion draws every control from the palette, so the colours hold on every platform.
        application.setStyle("Fusion")
        high = is_high_contrast(system_palette)
        application.setPalette(theme_palette(name, system_palette, high))


def text_colour(colours: QPalette | None = None) -> str:
    """The palette's text colour as ``#rrggbb``."""
    colours = colours if colours is not None else QGuiApplication.palette()
    return colours.color(QPalette.ColorRole.Text).name()


def base_colour(colours: QPalette | None = None) -> str:
    """The colour text fields and panels' values are drawn on, as ``#rrggbb``."""
    colours = colours if colours is not None else QGuiApplication.palette()
    return colours.color(QPalette.ColorRole.Window).name()


def shade(accent: str, colours: QPalette | None = None) -> tuple[str, str]:
    """The background and text colours for an entry shaded with ``accent``.

    Returns
    -------
    background, text : str
        ``#rrggbb`` each, with a contrast of at least
        :data:`app.core.palette.MINIMUM_CONTRAST` between them.
    """
    text = text_colour(colours)
    return palette.shade(accent, base_colour(colours), text), text


#: The type size, in points, that the scene's labels and captions are drawn for.
BASE_POINTS = 11.0


def text_scale() -> float:
    """How much larger than :data:`BASE_POINTS` the system's font is, never less than 1.

    Windows' and macOS's text scaling make the system font larger; the scene's
    labels, which are drawn by VTK and not by Qt, follow it through this factor.
    """
    points = QGuiApplication.font().pointSizeF()
    return min(4.0, max(1.0, points / BASE_POINTS)) if points > 0 else 1.0


def scene_colours(colours: QPalette | None = None) -> tuple[str, str]:
    """The scene's background and text colours for the palette: dark on dark themes."""
    if is_high_contrast(colours):
        return palette.HIGH_CONTRAST_BACKGROUNDS["dark" if is_dark(colours) else "light"]
    if is_dark(colours):
        return palette.DARK_BACKGROUND, palette.DARK_TEXT_COLOUR
    return palette.BACKGROUND, palette.TEXT_COLOUR


class ThemeMenu(QMenu):
    """View > Theme: System, Light or Dark, one checked, remembered in the settings.

    Parameters
    ----------
    settings : QSettings
    choice : ThemeChoice
        The window's theme, which the menu applies.
    on_change : callable
        Called with no arguments after a new theme is applied.
    """

    def __init__(
        self,
        settings: QSettings,
        choice: ThemeChoice,
        on_change: Callable[[], None],
        parent: QWidget | None = None,
    ) -> None:
        super().__init__(QCoreApplication.translate("ThemeMenu", "&Theme"), parent)
        self.settings = settings
        self.choice = choice
        self.on_change = on_change
        group = QActionGroup(self)
        titles = {
            "system": QCoreApplication.translate("ThemeMenu", "System"),
            "light": QCoreApplication.translate("ThemeMenu", "Light"),
            "dark": QCoreApplication.translate("ThemeMenu", "Dark"),
        }
        self.theme_actions: dict[str, QAction] = {}
        current = saved_theme(settings)
        for name in THEMES:
            action = QAction(titles[name], self, checkable=True)
            action.setChecked(name == current)
            action.triggered.connect(lambda _=False, n=name: self.choose(n))
            group.addAction(action)
            self.addAction(action)
            self.theme_actions[name] = action
        # A high-contrast setting switched on or off while the app runs is followed at once.
        self._style_hints = QGuiApplication.styleHints()
        self._accessibility = self._style_hints.accessibility()
        self._accessibility.contrastPreferenceChanged.connect(self._on_contrast_change)

    def _on_contrast_change(self, *_: object) -> None:
        owner = self.parentWidget()
        # The theme is the application's: the shown window's menu applies it, once.
        if owner is not None and not owner.isVisible():
            return
        self.choose(saved_theme(self.settings))

    def choose(self, name: str) -> None:
        """Apply theme ``name`` and remember it."""
        self.choice.apply(name)
        self.theme_actions[name].setChecked(True)
        self.settings.setValue(SETTING, name)
        self.on_change()
