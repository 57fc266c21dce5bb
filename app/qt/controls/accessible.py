"""What a screen reader calls the controls: names built the same way in every panel."""

from __future__ import annotations

from collections.abc import Sequence

from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import QWidget

from app.qt.i18n import tr_args

#: The components of a vector field, in order.
COMPONENTS = ("x", "y", "z")


def name(widget: QWidget, text: str, description: str = "") -> None:
    """Give ``widget`` an accessible name and, if given, a description."""
    widget.setAccessibleName(text)
    if description:
        widget.setAccessibleDescription(description)


def name_components(fields: Sequence[QWidget], vector_name: str, description: str = "") -> None:
    """Name three fields of a vector "Direction c, x component" and so on.

    Parameters
    ----------
    fields : sequence of QWidget, length 3
    vector_name : str
        The vector, such as "Direction c".
    description : str, optional
        Read after the name, the same for the three fields.
    """
    if len(fields) != len(COMPONENTS):
        raise ValueError(f"fields: expected {len(COMPONENTS)}, got {len(fields)}")
    pattern = QCoreApplication.translate("Accessible", "%1, %2 component")
    for field, component in zip(fields, COMPONENTS, strict=True):
        name(field, tr_args(pattern, vector_name, component), description)
