"""The window's docks: each panel in a scrolled dock, placed and tabbed as at first start."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from PySide6.QtCore import QCoreApplication, Qt
from PySide6.QtWidgets import QDockWidget, QMainWindow, QScrollArea, QVBoxLayout, QWidget

from app.qt.controls.wheel import scroll_past_fields

LEFT = Qt.DockWidgetArea.LeftDockWidgetArea
RIGHT = Qt.DockWidgetArea.RightDockWidgetArea
BOTTOM = Qt.DockWidgetArea.BottomDockWidgetArea

#: Each dock by its stable name, in F6's order: its area and whether the wheel scrolls it.
#: The lesson's own fields are turned by the wheel wherever the pointer is: their bar
#: scrolls only while a refusal's line shows, and then the same wheel that made the
#: refusal must be able to undo it.
DOCK_PLACES: dict[str, tuple[Qt.DockWidgetArea, bool]] = {
    "controls": (LEFT, False),
    "steps": (RIGHT, True),
    "frame": (RIGHT, True),
    "plane": (RIGHT, True),
    "errata": (RIGHT, True),
    "practice": (RIGHT, True),
    "matrix": (BOTTOM, True),
    "compare": (BOTTOM, True),
}


def dock_titles() -> dict[str, str]:
    """The docks' titles in the language installed, by name."""
    translate = QCoreApplication.translate
    return {
        "controls": translate("MainWindow", "Axis and angle"),
        "steps": translate("MainWindow", "Steps"),
        "frame": translate("MainWindow", "Frame A"),
        "plane": translate("MainWindow", "§1 Plane"),
        "errata": translate("MainWindow", "Errata"),
        "practice": translate("MainWindow", "Practice"),
        "matrix": translate("MainWindow", "Matrix"),
        "compare": translate("MainWindow", "Compare"),
    }


@dataclass(frozen=True)
class Controls:
    """The left dock's content: the axis and the angle above a stretch.

    Attributes
    ----------
    widget : QWidget
    layout : QVBoxLayout
        Its box, which the compact layout turns to run left to right.
    """

    widget: QWidget
    layout: QVBoxLayout


def controls_box(*fields: QWidget) -> Controls:
    """The axis and angle controls in one column, thin above and below."""
    widget = QWidget()
    layout = QVBoxLayout(widget)
    layout.setSpacing(2 * widget.fontMetrics().height())
    # Thin above and below: on a 1280×720 screen these pixels are what lets the side
    # docks' tabs show their whole titles.
    margin = layout.contentsMargins()
    layout.setContentsMargins(margin.left(), 4, margin.right(), 4)
    for field in fields:
        layout.addWidget(field)
    layout.addStretch(1)
    return Controls(widget, layout)


def dock(
    window: QMainWindow,
    title: str,
    widget: QWidget,
    area: Qt.DockWidgetArea,
    wheel_scrolls: bool = True,
) -> QDockWidget:
    """``widget`` in a scrolled dock of ``window``, in ``area``."""
    made = QDockWidget(title, window)
    made.setObjectName(f"dock_{title}")
    scroll = QScrollArea()
    scroll.setWidget(widget)
    scroll.setWidgetResizable(True)
    scroll.setFrameShape(QScrollArea.Shape.NoFrame)
    # Wide enough for the content, so that no panel opens with a sideways scroll bar.
    scroll.setMinimumWidth(
        min(
            widget.sizeHint().width() + scroll.verticalScrollBar().sizeHint().width(),
            520,
        )
    )
    if wheel_scrolls:
        scroll_past_fields(scroll)
    made.setWidget(scroll)
    window.addDockWidget(area, made)
    return made


def build_docks(window: QMainWindow, panels: Mapping[str, QWidget]) -> dict[str, QDockWidget]:
    """A dock for each of ``panels`` (named as in :data:`DOCK_PLACES`), tabbed as at first start."""
    titles = dock_titles()
    docks = {}
    for name, (area, wheel_scrolls) in DOCK_PLACES.items():
        docks[name] = dock(window, titles[name], panels[name], area, wheel_scrolls)
    # Stable names for saveState, whatever the titles' language.
    for name, made in docks.items():
        made.setObjectName(f"dock_{name}")
    for name in ("frame", "plane", "errata", "practice"):
        window.tabifyDockWidget(docks["steps"], docks[name])
    window.tabifyDockWidget(docks["matrix"], docks["compare"])
    docks["steps"].raise_()
    docks["matrix"].raise_()
    window.resizeDocks([docks["controls"], docks["steps"]], [400, 480], Qt.Orientation.Horizontal)
    window.resizeDocks([docks["matrix"]], [300], Qt.Orientation.Vertical)
    return docks
