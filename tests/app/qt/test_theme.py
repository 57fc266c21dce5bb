"""The dark theme: formulas on a transparent background in the text colour, readable shades."""

import re

import pytest
from PySide6.QtGui import QColor, QImage, QPalette

from app.core import palette
from app.qt import theme
from app.qt.animation import StepPlayer
from app.qt.widgets.errata_panel import ErrataPanel
from app.qt.widgets.steps_panel import StepsPanel


@pytest.fixture
def dark(qapp):
    # The application's palette is one per process: a test's dark theme is undone after it.
    choice = theme.ThemeChoice()
    choice.apply("dark")
    yield
    choice.apply("system")


def _shaded_cells(view):
    for row in view.cells:
        for cell in row:
            style = cell.shading()
            if style:
                background = re.search(r"background: (#[0-9a-f]{6})", style).group(1)
                text = re.search(r"color: (#[0-9a-f]{6})", style).group(1)
                yield background, text


def test_formulas_are_transparent_and_drawn_in_the_text_colour(qtbot, state, dark):
    state.set_step(3)
    panel = StepsPanel(state, StepPlayer(state))
    qtbot.addWidget(panel)
    panel.show()
    panel.formula.ensure_drawn()  # formulas are drawn when first painted
    image = panel.formula.pixmap().toImage().convertToFormat(QImage.Format.Format_ARGB32)
    assert not image.isNull()
    assert image.pixelColor(0, 0).alpha() == 0
    assert image.pixelColor(image.width() - 1, image.height() - 1).alpha() == 0
    inked = [
        image.pixelColor(x, y)
        for x in range(0, image.width(), 2)
        for y in range(image.height())
        if image.pixelColor(x, y).alpha() == 255
    ]
    assert inked, "the formula has no solid ink"
    text = QColor(palette.DARK_TEXT_COLOUR)
    assert all(abs(c.lightness() - text.lightness()) < 8 for c in inked)


def test_every_shade_has_a_contrast_of_at_least_4_5(qtbot, state, dark):
    state.set_step(3)
    steps = StepsPanel(state, StepPlayer(state))
    errata = ErrataPanel(state)
    for widget in (steps, errata):
        qtbot.addWidget(widget)
    views = [steps.step_matrix, steps.product_matrix, errata.printed, errata.gram]
    shades = [shade for view in views for shade in _shaded_cells(view)]
    assert len(shades) >= 8
    for background, text in shades:
        assert text == palette.DARK_TEXT_COLOUR
        assert palette.contrast_ratio(background, text) >= 4.5, background


def test_the_theme_menu_recolours_the_scene_and_is_remembered(window, settings):
    window.theme_menu.choose("dark")
    try:
        assert window.plotter.background_color.hex_rgb == palette.DARK_BACKGROUND
        assert window.scene.text_colour == palette.DARK_TEXT_COLOUR
        assert settings.value(theme.SETTING) == "dark"
        assert theme.saved_theme(settings) == "dark"
    finally:
        window.theme_menu.choose("system")
    assert window.plotter.background_color.hex_rgb != palette.DARK_BACKGROUND


def test_the_errata_inks_read_on_the_dark_theme(dark):
    from app.qt.widgets.errata_panel import inks

    window = theme.base_colour()
    for ink in inks(palette.DEFAULT):
        assert palette.contrast_ratio(ink, window) >= 4.5, ink


def _system_palette(window, text, base=None, entered=None):
    """A palette as a system theme hands it to Qt: its window, text and fields' colours."""
    colours = QPalette(QColor(window))
    for group in (QPalette.ColorGroup.Active, QPalette.ColorGroup.Inactive):
        colours.setColor(group, QPalette.ColorRole.Window, QColor(window))
        colours.setColor(group, QPalette.ColorRole.WindowText, QColor(text))
        colours.setColor(group, QPalette.ColorRole.Base, QColor(base or window))
        colours.setColor(group, QPalette.ColorRole.Text, QColor(entered or text))
    return colours


@pytest.mark.parametrize(
    ("window", "text"),
    [("#000000", "#ffffff"), ("#000000", "#ffff00"), ("#ffffff", "#000000")],
    ids=["high-contrast-black", "high-contrast-1", "high-contrast-white"],
)
def test_a_high_contrast_system_palette_gets_black_and_white_not_our_greys(qapp, window, text):
    system = _system_palette(window, text)
    assert theme.is_high_contrast(system, ask_system=False)
    for name, back in (("light", "#ffffff"), ("dark", "#000000")):
        chosen = theme.theme_palette(name, system, high_contrast=True)
        ink = chosen.color(QPalette.ColorRole.WindowText).name()
        assert chosen.color(QPalette.ColorRole.Window).name() == back
        assert palette.contrast_ratio(back, ink) == pytest.approx(21.0)
    kept = theme.theme_palette("system", system, high_contrast=True)
    assert kept.color(QPalette.ColorRole.WindowText).name() == text
    # The scene follows: pure black or white behind the model, not DARK_BACKGROUND.
    background, _ = theme.scene_colours(system)
    assert background == ("#000000" if window == "#000000" else "#ffffff")


def test_the_usual_light_and_dark_palettes_are_not_high_contrast(qapp):
    for colours in (
        theme.light_palette(),
        theme.dark_palette(),
        _system_palette("#efefef", "#000000", "#ffffff"),
        _system_palette("#fafafa", "#2e3436", "#ffffff"),
    ):
        assert not theme.is_high_contrast(colours, ask_system=False)
        assert (
            theme.theme_palette("dark", colours, high_contrast=False)
            .color(QPalette.ColorRole.Window)
            .name()
            == "#2b2d31"
        )


def test_a_change_of_the_systems_contrast_setting_applies_the_theme_again(qapp, settings):
    from PySide6.QtCore import Qt
    from PySide6.QtGui import QGuiApplication

    changes = []
    menu = theme.ThemeMenu(settings, theme.ThemeChoice(), lambda: changes.append(True))
    hints = QGuiApplication.styleHints()
    hints.accessibility().contrastPreferenceChanged.emit(Qt.ContrastPreference.HighContrast)
    assert changes == [True]
    menu.deleteLater()


def test_a_refusal_reads_in_red_on_either_theme_and_follows_a_change(qtbot, state):
    from app.qt.widgets.axis_editor import AxisEditor

    editor = AxisEditor(state)
    qtbot.addWidget(editor)
    editor.show()
    editor.direction.boxes[0].setValue(0.0)
    editor.direction.boxes[1].setValue(0.0)
    editor.direction.boxes[2].setValue(0.0)
    assert editor.message.isVisible() and "nonzero" in editor.message.text()

    def ink_and_ground():
        colours = editor.message.palette()
        ink = colours.color(QPalette.ColorRole.WindowText)
        return ink, colours.color(QPalette.ColorRole.Window).name()

    from PySide6.QtWidgets import QApplication

    choice = theme.ThemeChoice()
    try:
        for name, least in (("light", 4.5), ("dark", 4.5), ("light", 4.5), ("high", 7.0)):
            if name == "high":
                # Windows' high-contrast black, whose own text is 21:1.
                QApplication.setPalette(theme.high_contrast_palette(dark=True))
            else:
                choice.apply(name)
            QApplication.processEvents()  # a new palette reaches the widgets a turn later
            ink, ground = ink_and_ground()
            # Red, however lifted: the hue says "refused" before the words do.
            hue = ink.hslHue()
            assert (hue >= 330 or hue <= 15) and ink.hslSaturation() > 80, (name, ink.name())
            assert palette.contrast_ratio(ink.name(), ground) >= least, (name, ink.name(), ground)
    finally:
        choice.apply("system")
