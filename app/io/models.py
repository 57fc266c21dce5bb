"""The models a lesson can rotate: built-in shapes and files. No Qt.

Built-in models are centred on the origin and scaled to a radius of about 1,
so that the default axis through the origin crosses them. A loaded file keeps
its own coordinates, since a user's axis is given in them.
"""

from __future__ import annotations

import functools
import os
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pyvista as pv

import freerot as fr
from app.io.mesh_files import SUPPORTED_SUFFIXES as SUPPORTED_SUFFIXES
from app.io.mesh_files import ModelLoadError as ModelLoadError
from app.io.mesh_files import read_mesh
from app.io.mesh_reader import FAINT_SHARE, lighter


def _centred(mesh: pv.PolyData, radius: float = 1.0) -> pv.PolyData:
    """The mesh moved to the origin and scaled so its bounding sphere has ``radius``."""
    mesh = mesh.copy()
    centre = np.asarray(mesh.center)
    mesh.points = np.asarray(mesh.points, dtype=np.float64) - centre
    size = float(np.max(np.linalg.norm(mesh.points, axis=1)))
    mesh.points = mesh.points * (radius / size)
    return mesh


def _bundled(name: str) -> pv.PolyData:
    """One of the PLY files that ship inside pyvista, read with VTK's own reader.

    ``pyvista.examples`` would read the same file, but importing it and
    ``pv.read``'s reader classes costs about 30 ms of every start for a file of
    2,452 triangles.
    """
    from vtkmodules.vtkIOPLY import vtkPLYReader

    reader = vtkPLYReader()
    reader.SetFileName(str(Path(pv.__file__).parent / "examples" / name))
    reader.Update()
    return pv.wrap(reader.GetOutput())


def airplane() -> pv.PolyData:
    """Pyvista's bundled airplane."""
    return _centred(_bundled("airplane.ply"))


def ant() -> pv.PolyData:
    """Pyvista's bundled ant."""
    return _centred(_bundled("ant.ply"))


# Opposite faces of a die add up to 7.
_DIE_FACES = (
    ("1", (0.0, 0.0, 1.0)),
    ("6", (0.0, 0.0, -1.0)),
    ("2", (1.0, 0.0, 0.0)),
    ("5", (-1.0, 0.0, 0.0)),
    ("3", (0.0, 1.0, 0.0)),
    ("4", (0.0, -1.0, 0.0)),
)


def die() -> pv.PolyData:
    """A cube with raised numbers 1 to 6, opposite faces adding up to 7.

    The cell array ``"part"`` is 0 on the cube and 1 on the numbers, so that
    they can be coloured apart.
    """
    half = 0.5
    cube = pv.Cube(x_length=2 * half, y_length=2 * half, z_length=2 * half).triangulate()
    cube.cell_data["part"] = np.zeros(cube.n_cells)
    pieces = [cube]
    for label, normal in _DIE_FACES:
        glyph = pv.Text3D(label, depth=0.06, height=0.55, center=(0.0, 0.0, 0.0))
        glyph = glyph.triangulate()
        # Text3D lies in the XY plane facing +Z; turn it to face along the normal.
        glyph = _face_along(glyph, np.array(normal))
        glyph.points = glyph.points + np.array(normal) * (half + 0.03)
        glyph.cell_data["part"] = np.ones(glyph.n_cells)
        pieces.append(glyph)
    merged = pieces[0].merge(pieces[1:])
    return _centred(pv.PolyData(merged.extract_surface(algorithm=None)))


def _face_along(mesh: pv.PolyData, normal: np.ndarray) -> pv.PolyData:
    """Rotate a mesh facing +Z so that it faces ``normal``, keeping text upright."""
    up = np.array([0.0, 0.0, 1.0]) if abs(normal[2]) < 0.5 else np.array([0.0, 1.0, 0.0])
    z = normal / np.linalg.norm(normal)
    y = up - (up @ z) * z
    y /= np.linalg.norm(y)
    x = np.cross(y, z)
    frame = np.column_stack((x, y, z))
    mesh = mesh.copy()
    mesh.points = fr.from_frame(frame, (0.0, 0.0, 0.0), np.asarray(mesh.points, dtype=np.float64))
    return mesh


# The outline of a capital F, in units of its stroke width.
_F_OUTLINE = (
    (0.0, 0.0), (1.0, 0.0), (1.0, 2.0), (2.5, 2.0), (2.5, 3.0), (1.0, 3.0),
    (1.0, 4.0), (3.0, 4.0), (3.0, 5.0), (0.0, 5.0),
)  # fmt: skip


def letter_f() -> pv.PolyData:
    """An extruded capital F: it has no symmetry, so every turn shows."""
    outline = np.array([(x, y, 0.0) for x, y in _F_OUTLINE])
    faces = np.concatenate(([len(outline)], np.arange(len(outline))))
    flat = pv.PolyData(outline, faces=faces).triangulate()
    solid = flat.extrude((0.0, 0.0, 1.0), capping=True).triangulate()
    return _centred(pv.PolyData(solid.extract_surface(algorithm=None)).clean())


def chair() -> pv.PolyData:
    """A chair: seat, four legs and a back on one side, so that front, back and up all show."""
    seat = pv.Box(bounds=(-0.5, 0.5, -0.5, 0.5, 0.0, 0.1))
    legs = [
        pv.Box(bounds=(x - 0.05, x + 0.05, y - 0.05, y + 0.05, -0.8, 0.0))
        for x in (-0.42, 0.42)
        for y in (-0.42, 0.42)
    ]
    back = pv.Box(bounds=(-0.5, 0.5, 0.4, 0.5, 0.1, 1.0))
    rail = pv.Box(bounds=(-0.4, 0.4, 0.42, 0.48, 1.0, 1.08))
    merged = seat.merge([*legs, back, rail]).triangulate()
    return _centred(pv.PolyData(merged.extract_surface(algorithm=None)))


#: Built-in models by name, in the order the app lists them.
BUILTIN_MODELS: dict[str, Callable[[], pv.PolyData]] = {
    "airplane": airplane,
    "ant": ant,
    "die": die,
    "letter F": letter_f,
    "chair": chair,
}

#: Readable names of the built-in models.
BUILTIN_TITLES = {
    "airplane": "Airplane",
    "ant": "Ant",
    "die": "Die",
    "letter F": "Letter F",
    "chair": "Chair",
}

#: Above this many triangles the window draws a lighter copy while the scene moves.
#: llvmpipe draws about 40 000 triangles in 13 ms of a 33 ms frame on two cores.
LIGHT_TRIANGLES = 40_000
#: The ghosts of a model with a lighter copy, while the scene moves: faint and
#: translucent, a quarter of the lighter copy looks the same.
FAINT_TRIANGLES = LIGHT_TRIANGLES // FAINT_SHARE


def display_copy(mesh: pv.PolyData, limit: int | None = None) -> pv.PolyData:
    """The mesh itself, or a lighter copy of at most about ``limit`` triangles when it has more.

    The window draws the copy while the scene moves and the mesh itself when it
    stands still. The copy is made by vertex clustering
    (:func:`app.io.mesh_reader.lighter`), a tenth of a second for a million
    triangles; a file's copy is made by the reading child, so this runs only for
    a mesh that came some other way.

    Parameters
    ----------
    mesh : pyvista.PolyData
        Triangles.
    limit : int, optional
        :data:`LIGHT_TRIANGLES` unless given.

    Returns
    -------
    mesh : pyvista.PolyData
    """
    limit = LIGHT_TRIANGLES if limit is None else limit
    if mesh.n_cells <= limit:
        return mesh
    faces = np.asarray(mesh.regular_faces, dtype=np.int64)
    points, triangles = lighter(np.asarray(mesh.points, dtype=np.float64), faces, limit)
    if len(triangles) >= mesh.n_cells:
        return mesh  # nothing lighter: a flat strip or a line of triangles
    reduced: pv.PolyData = pv.PolyData.from_regular_faces(points, triangles)  # type: ignore[arg-type]
    return reduced


@functools.cache
def builtin_model(name: str) -> pv.PolyData:
    """A built-in model by name, built once.

    Parameters
    ----------
    name : str
        A key of :data:`BUILTIN_MODELS`.

    Returns
    -------
    mesh : pyvista.PolyData
        Triangles centred on the origin with a radius of about 1. Do not
        modify it; it is shared.
    """
    if name not in BUILTIN_MODELS:
        choices = ", ".join(repr(n) for n in BUILTIN_MODELS)
        raise ModelLoadError(f"model: expected one of {choices} or a file, got {name!r}")
    return BUILTIN_MODELS[name]()


def load_model(path: str | os.PathLike[str]) -> pv.PolyData:
    """Read a mesh file into triangles, in its own coordinates, safely.

    The file is parsed in a child process with memory and time limits
    (:mod:`app.io.mesh_files`), so a malformed file is an error, never a crash.

    Raises
    ------
    ModelLoadError
        With a one-line reason.
    """
    return read_mesh(path)


def is_file_model(name: str) -> bool:
    """Whether a lesson's model names a file rather than a built-in model."""
    # A name without a suffix is meant as a built-in, and is refused if it is none.
    return name not in BUILTIN_MODELS and bool(Path(name).suffix)


def model_mesh(name: str) -> pv.PolyData:
    """The mesh a lesson names: a built-in model, or a file read with :func:`load_model`.

    Raises
    ------
    ModelLoadError
        With a one-line reason.
    """
    return load_model(name) if is_file_model(name) else builtin_model(name)
