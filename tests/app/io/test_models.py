"""The built-in models."""

from __future__ import annotations

import numpy as np
import pytest
from pyvista import examples

from app.io import models


@pytest.mark.parametrize(
    ("build", "load"), [(models.airplane, examples.load_airplane), (models.ant, examples.load_ant)]
)
def test_bundled_models_are_pyvistas_own_centred(build, load):
    mesh, original = build(), load()
    assert mesh.n_cells == original.n_cells
    assert np.array_equal(mesh.faces, original.faces)
    points = np.asarray(mesh.points)
    assert np.isclose(np.max(np.linalg.norm(points, axis=1)), 1.0)
    # The same shape: centring and scaling only.
    moved = np.asarray(original.points, dtype=float) - np.asarray(original.center)
    assert np.allclose(points * np.max(np.linalg.norm(moved, axis=1)), moved)
