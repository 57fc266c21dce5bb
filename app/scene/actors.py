"""Plain VTK actors for the scene's parts, styled as pyvista's ``add_mesh`` styles them. No Qt.

``add_mesh`` costs about a millisecond an actor (its argument checks, a
``vtkDataSetMapper`` and pyvista's wrappers); a start adds some thirty. These
are a ``vtkActor`` and a ``vtkPolyDataMapper`` with the same lighting, so the
pixels are the same, made in a few microseconds.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pyvista as pv
from numpy.typing import NDArray
from vtkmodules.vtkCommonMath import vtkMatrix4x4
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkProperty

FloatArray = NDArray[np.float64]

#: pyvista's theme's specular power, which every ``add_mesh`` actor had.
SPECULAR_POWER = 100.0
#: pyvista's theme's point size.
POINT_SIZE = 5.0


class PartMapper(vtkPolyDataMapper):
    """A polydata mapper that also answers ``dataset``, as pyvista's mappers do."""

    @property
    def dataset(self) -> Any:
        """The mesh drawn, wrapped as a pyvista mesh."""
        return pv.wrap(self.GetInput())

    @dataset.setter
    def dataset(self, mesh: pv.PolyData) -> None:
        self.SetInputData(mesh)


class PartProperty(vtkProperty):
    """An actor's property that also names its ``style``, as pyvista's does."""

    @property
    def style(self) -> str:
        """How the faces are drawn: "surface", "wireframe" or "points"."""
        return str(self.GetRepresentationAsString()).lower()


class PartActor(vtkActor):
    """A ``vtkActor`` whose matrix is read from its motion group's numpy source.

    Its ``user_matrix`` is the 4x4 matrix the lesson gave its group (or the
    identity for an actor that never moves), never read back from VTK.
    """

    #: The numpy matrix of the actor's motion group, or None for none.
    source: Callable[[], FloatArray] | None = None

    @property
    def user_matrix(self) -> FloatArray:
        """The 4x4 matrix the actor is drawn with."""
        return np.eye(4) if self.source is None else self.source()

    @property
    def prop(self) -> Any:
        """The actor's property."""
        return self.GetProperty()

    @property
    def mapper(self) -> Any:
        """The actor's mapper."""
        return self.GetMapper()


def surface_actor(
    mesh: pv.PolyData,
    colour: str,
    *,
    opacity: float = 1.0,
    specular: float = 0.0,
    ambient: float = 0.0,
    diffuse: float = 1.0,
    lighting: bool = True,
    line_width: float = 1.0,
    smooth: bool = False,
) -> PartActor:
    """An actor drawing ``mesh`` in one ``colour``, lit as ``add_mesh`` lights it.

    ``smooth`` shades by point normals (Phong), made here when the mesh has none.
    """
    mapper = PartMapper()
    if smooth and mesh.point_data.active_normals is None:
        mesh = mesh.compute_normals(cell_normals=False, split_vertices=False)
    mapper.SetInputData(mesh)
    mapper.ScalarVisibilityOff()
    mapper.InterpolateScalarsBeforeMappingOn()
    prop = PartProperty()
    prop.SetColor(*pv.Color(colour).float_rgb)
    prop.SetOpacity(opacity)
    prop.SetSpecular(specular)
    prop.SetSpecularPower(SPECULAR_POWER)
    prop.SetAmbient(ambient)
    prop.SetDiffuse(diffuse)
    prop.SetLighting(lighting)
    prop.SetLineWidth(line_width)
    prop.SetPointSize(POINT_SIZE)
    if smooth:
        prop.SetInterpolationToPhong()
    else:
        prop.SetInterpolationToFlat()
    actor = PartActor()
    actor.SetMapper(mapper)
    actor.SetProperty(prop)
    return actor


def set_colour(actor: Any, colour: str) -> None:
    """Draw ``actor`` in ``colour`` from now on."""
    actor.GetProperty().SetColor(pv.Color(colour).float_rgb)


def matrix_of(array: FloatArray, matrix: vtkMatrix4x4 | None = None) -> vtkMatrix4x4:
    """``array``, shape (4, 4), copied into ``matrix`` (a new one when None), which is returned."""
    matrix = vtkMatrix4x4() if matrix is None else matrix
    matrix.DeepCopy(tuple(np.asarray(array, dtype=np.float64).ravel().tolist()))
    return matrix
