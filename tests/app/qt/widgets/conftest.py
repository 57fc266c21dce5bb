"""Fixtures for the panels' tests, beside those of ``tests/app/qt/conftest.py``."""

import pytest
from PySide6.QtWidgets import QApplication


@pytest.fixture
def window_type():
    """The application's type at least 11 pt, as the window sets it, for the widths it has."""
    application = QApplication.instance()
    before = application.font()
    font = application.font()
    font.setPointSizeF(max(font.pointSizeF(), 11.0))
    application.setFont(font)
    yield
    application.setFont(before)
