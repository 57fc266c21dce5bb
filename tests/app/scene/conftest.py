"""Fixtures for the scene's tests: a scene on an off-screen plotter of a given size."""

import pytest
import pyvista as pv

from app.core.lesson import Lesson
from app.io import models
from app.scene.scene import Scene


@pytest.fixture
def scene_of():
    """Make a scene of ``size`` showing the first model, as the window's does; closed after."""
    plotters = []

    def make(size):
        plotter = pv.Plotter(off_screen=True, window_size=size)
        plotters.append(plotter)
        scene = Scene(plotter)
        # The scene reads no file: like the window, the test hands it the mesh of the first model.
        scene.show(Lesson(), models.builtin_model(Lesson().model), render=False)
        return scene

    yield make
    for plotter in plotters:
        plotter.close()


@pytest.fixture
def scene(scene_of):
    return scene_of((400, 300))
