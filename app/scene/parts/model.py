"""The model and its lighter copy for motion (its ghosts are :mod:`app.scene.parts.ghosts`)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pyvista as pv
from numpy.typing import NDArray
from vtkmodules.vtkCommonCore import vtkLookupTable

from app.core.label_layout import surface_samples
from app.core.palette import Palette
from app.scene.actors import PartActor
from app.scene.parts.base import Part, Stage

FloatArray = NDArray[np.float64]

#: How many points of the model's surface stand for it when labels keep off it.
SURFACE_SAMPLES = 1500
#: Up to this many cells (the light copy's are fewer) they are drawn over the faces.
SURFACE_CELLS = 300_000

MeshSource = Callable[[pv.PolyData], pv.PolyData | None]


def _two_part_colours(actor: PartActor, first: str, second: str) -> None:
    """Colour a model of two parts (cell data "part", 0 or 1) in ``first`` and ``second``."""
    table = vtkLookupTable()
    table.SetNumberOfTableValues(2)
    for index, colour in enumerate((first, second)):
        table.SetTableValue(index, *pv.Color(colour).float_rgb, 1.0)
    table.SetTableRange(0.0, 1.0)
    table.Build()
    mapper = actor.GetMapper()
    # The parts as the mesh's active cell scalars, as pyvista's add_mesh made them.
    mapper.GetInput().GetCellData().SetActiveScalars("part")
    mapper.SetLookupTable(table)
    mapper.SetScalarModeToUseCellData()
    mapper.SetScalarRange(0.0, 1.0)
    mapper.SetColorModeToMapScalars()
    mapper.ScalarVisibilityOn()
    # White under the table's colours, as add_mesh left it: the highlights are white.
    actor.GetProperty().SetColor(1.0, 1.0, 1.0)


class ModelPart(Part):
    """The model (turned by θ and the steps) and its lighter copy.

    While the scene moves the lighter copy is drawn instead of the model: each
    keeps its buffers, so a switch uploads nothing.
    """

    roles = ("model", "model_light")

    def __init__(self, stage: Stage) -> None:
        super().__init__(stage)
        self.mesh: pv.PolyData | None = None
        #: The copy the ghosts and the labels' footprint are made from: the lighter, if any.
        self.shadow: pv.PolyData | None = None
        self._surface = np.zeros((0, 3))
        self.moving = False

    @property
    def detailed(self) -> bool:
        """Whether the model has two parts told apart by colour."""
        return self.mesh is not None and "part" in self.mesh.cell_data

    def build(
        self, mesh: pv.PolyData, palette: Palette, light_source: MeshSource | None
    ) -> pv.PolyData | None:
        """Make the model's actors for ``mesh``; the lighter copy made, or None."""
        self.mesh = mesh
        for role in self.roles:
            self.remove(role)
        light = light_source(mesh) if light_source is not None else None
        if light is mesh or self.detailed:
            light = None
        # A mesh heavy enough for a lighter copy has facets too small to see: flat
        # shading looks the same and spares a copy of it with normals.
        smooth = not self.detailed and light is None
        for role, source in (("model", mesh), ("model_light", light)):
            if source is None:
                continue
            actor = self.add(role, source, palette.model, "moving", specular=0.3, smooth=smooth)
            if self.detailed:
                _two_part_colours(actor, palette.model, palette.model_detail)
        self.shadow = light if light is not None else mesh
        # Labels keep off the model: points spread over its surface stand for it on the
        # screen. Over the faces, by area, since a die's large faces have no vertices inside.
        triangles = np.zeros((0, 3), dtype=np.int64)
        if self.shadow.n_cells <= SURFACE_CELLS:
            faces = np.asarray(self.shadow.triangulate().faces, dtype=np.int64)
            triangles = faces.reshape(-1, 4)[:, 1:]
        self._surface = surface_samples(np.asarray(self.shadow.points), triangles, SURFACE_SAMPLES)
        return light

    def set_moving(self, moving: bool) -> None:
        """Draw the lighter copies (while moving) or the model itself (at rest)."""
        self.moving = moving
        actors = self.stage.actors
        if "model_light" in actors:
            actors["model"].SetVisibility(not moving)
            actors["model_light"].SetVisibility(moving)

    def surface(self) -> FloatArray | None:
        """Sample points of the model's surface where it is drawn now, for the labels."""
        model = self.stage.actors.get("model_light" if self.moving else "model")
        if model is None or not model.GetVisibility() or not len(self._surface):
            return None
        # The lesson's matrix, not one read back from the actor.
        matrix = self.stage.motion.array("moving")
        result: FloatArray = self._surface @ matrix[:3, :3].T + matrix[:3, 3]
        return result

    def colours(self, palette: Palette) -> dict[str, str]:
        """The model's colour, when it is of one colour."""
        return {} if self.detailed else dict.fromkeys(self.roles, palette.model)

    def recolour(self, palette: Palette) -> None:
        """Draw the model and its ghosts in ``palette``."""
        super().recolour(palette)
        if self.detailed:
            for role in ("model", "model_light"):
                if role in self.stage.actors:
                    _two_part_colours(self.stage.actors[role], palette.model, palette.model_detail)
