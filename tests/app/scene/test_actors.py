"""The parts' plain actors light a mesh as pyvista's add_mesh did, so the pixels stay the same."""

import numpy as np
import pytest
import pyvista as pv

from app.scene.actors import matrix_of, surface_actor

STYLES = [
    {},
    {"specular": 0.4},
    {"ambient": 0.45, "diffuse": 0.6},
    {"opacity": 0.25, "lighting": False},
    {"line_width": 5.0, "opacity": 0.7},
]


def _lighting(prop):
    return (
        *prop.GetColor(),
        prop.GetOpacity(),
        prop.GetAmbient(),
        prop.GetDiffuse(),
        prop.GetSpecular(),
        prop.GetSpecularPower(),
        *prop.GetSpecularColor(),
        prop.GetInterpolation(),
        prop.GetLighting(),
        prop.GetLineWidth(),
        prop.GetRepresentation(),
    )


@pytest.mark.parametrize("style", STYLES)
def test_a_part_actor_is_lit_as_add_mesh_lit_it(style):
    mesh = pv.Sphere()
    plotter = pv.Plotter(off_screen=True)
    try:
        reference = plotter.add_mesh(mesh, color="#3b78c2", render=False, **style)
        actor = surface_actor(mesh, "#3b78c2", **style)
        assert _lighting(actor.GetProperty()) == pytest.approx(_lighting(reference.prop))
        assert actor.GetMapper().GetScalarVisibility() == reference.mapper.GetScalarVisibility()
    finally:
        plotter.close()


def test_a_smooth_part_actor_is_shaded_by_point_normals_as_add_mesh_shaded_it():
    sphere = pv.Sphere()
    mesh = pv.PolyData(sphere.points, sphere.faces)  # without normals of its own
    plotter = pv.Plotter(off_screen=True)
    try:
        reference = plotter.add_mesh(mesh, color="white", smooth_shading=True, render=False)
        actor = surface_actor(mesh, "white", smooth=True)
        assert actor.GetProperty().GetInterpolation() == reference.prop.GetInterpolation()
        drawn = actor.mapper.dataset
        assert drawn.point_data.active_normals is not None
        assert "Normals" not in mesh.point_data, "the caller's mesh keeps its arrays"
    finally:
        plotter.close()


def test_an_actor_answers_its_matrix_from_its_source_not_from_vtk():
    actor = surface_actor(pv.Sphere(), "red")
    np.testing.assert_array_equal(actor.user_matrix, np.eye(4))
    turned = np.diag([1.0, -1.0, -1.0, 1.0])
    actor.SetUserMatrix(matrix_of(np.eye(4)))
    actor.source = lambda: turned
    np.testing.assert_array_equal(actor.user_matrix, turned)
    assert actor.prop.style == "surface"
