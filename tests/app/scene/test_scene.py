"""The scene on an off-screen plotter: what each step of each derivation does to the actors."""

import numpy as np
import pytest
import pyvista as pv

import freerot as fr
from app.core.lesson import Lesson, ViewOptions
from app.core.placement import GUIDES, frame_matrix, printed_matrix
from app.scene.scene import Scene

AXES = {
    "general": ((0.2, -0.4, 0.3), (1.0, 1.0, 1.0)),
    "+X": ((0.0, 0.5, 0.0), (1.0, 0.0, 0.0)),
    "-X": ((0.0, 0.0, 0.0), (-1.0, 0.0, 0.0)),
    "+Z": ((0.3, 0.0, 0.0), (0.0, 0.0, 1.0)),
    "-Z": ((0.0, 0.0, 0.0), (0.0, 0.0, -2.0)),
    "in XZ": ((0.0, 0.0, 0.0), (1.0, 0.0, 1.0)),
}


@pytest.mark.parametrize("method", fr.DECOMPOSITIONS)
@pytest.mark.parametrize("name", AXES)
def test_every_step_carries_the_model_and_the_axis_by_the_product_so_far(scene, method, name):
    point, direction = AXES[name]
    lesson = Lesson(point=point, direction=direction, angle=75.0, method=method)
    scene.show(lesson, render=False)
    decomposition = fr.decompose(lesson.axis, 75.0, method, degrees=True)
    for step in range(1, fr.STEP_COUNTS[method] + 1):
        for fraction in (0.0, 0.5, 1.0):
            shown = lesson.replace(step=step, fraction=fraction)
            scene.show(shown, render=False)
            expected = decomposition.product(step, fraction)
            for role in ("model", "axis", "axis_point"):
                matrix = scene.actors[role].user_matrix
                assert np.all(np.isfinite(matrix)), (role, step)
                np.testing.assert_allclose(matrix, expected, atol=1e-12, err_msg=role)
            # The triad goes with the steps but is not turned by θ about its own c.
            without_turn = fr.decompose(lesson.axis, 0.0, method).product(step, fraction)
            np.testing.assert_allclose(
                scene.actors["frame_c"].user_matrix, without_turn, atol=1e-12
            )


def test_at_composite_step_3_the_axis_lies_along_z_through_the_origin(scene):
    lesson = Lesson(point=(0.2, -0.4, 0.3), direction=(1.0, 2.0, 0.5), angle=40.0, step=3)
    scene.show(lesson, render=False)
    place = scene.placement
    matrix = scene.actors["axis"].user_matrix
    start = matrix[:3, :3] @ place.arrow_start + matrix[:3, 3]
    end = matrix[:3, :3] @ place.arrow_end + matrix[:3, 3]
    np.testing.assert_allclose(start[:2], 0.0, atol=1e-12)
    np.testing.assert_allclose(end[:2], 0.0, atol=1e-12)
    assert end[2] > start[2], "the arrow points along +Z"


def test_after_the_last_step_everything_is_back_and_the_model_has_turned(scene):
    lesson = Lesson(point=(0.2, -0.4, 0.3), direction=(0.0, 1.0, 1.0), angle=50.0, step=7)
    scene.show(lesson, render=False)
    u = np.append(lesson.point, 1.0)
    np.testing.assert_allclose(scene.actors["axis"].user_matrix @ u, u, atol=1e-12)
    whole = fr.transform_about_axis(lesson.axis, 50.0, degrees=True)
    np.testing.assert_allclose(scene.actors["model"].user_matrix, whole, atol=1e-12)
    # The axis is its own image under the rotation, so carrying it leaves it where it was.
    place = scene.placement
    carried = scene.actors["axis"].user_matrix
    np.testing.assert_allclose(
        carried[:3, :3] @ place.arrow_end + carried[:3, 3], place.arrow_end, atol=1e-12
    )
    assert not np.allclose(carried, np.eye(4)), "the axis is carried by the whole rotation"


def test_guides_show_while_the_step_that_aims_at_them_is_shown(scene):
    lesson = Lesson()
    for method, steps in GUIDES.items():
        for step in range(fr.STEP_COUNTS[method] + 1):
            scene.show(lesson.replace(method=method, step=step), render=False)
            expected = steps.get(step, ())
            for role in ("guide_xz", "guide_z"):
                assert bool(scene.actors[role].GetVisibility()) == (role in expected), (
                    method,
                    step,
                    role,
                )
    assert GUIDES["composite"][2] == ("guide_xz",) and GUIDES["composite"][3] == ("guide_z",)


def test_the_frame_triad_is_carried_onto_the_world_axes_by_a_transpose(scene):
    lesson = Lesson(direction=(1.0, 2.0, 3.0), method="frame", step=2)
    scene.show(lesson, render=False)
    carried = scene.actors["frame_a"].user_matrix
    frame = fr.frame_from_axis(lesson.axis.direction)
    np.testing.assert_allclose(carried[:3, :3] @ frame, np.eye(3), atol=1e-12)


def test_the_wrong_ghost_follows_the_printed_formula_and_is_off_by_default(scene):
    lesson = Lesson(point=(0.5, 0.0, 0.0), direction=(1.0, 2.0, 3.0), angle=60.0)
    scene.show(lesson, render=False)
    assert not scene.actors["wrong_ghost"].GetVisibility()
    scene.show(lesson.replace(view=ViewOptions(wrong_ghost=True)), render=False)
    assert scene.actors["wrong_ghost"].GetVisibility()
    matrix = scene.actors["wrong_ghost"].user_matrix
    printed = fr.paper_formula_as_printed(lesson.axis.direction, 60.0, degrees=True)
    np.testing.assert_allclose(matrix[:3, :3], printed, atol=0)
    u = lesson.axis.point
    np.testing.assert_allclose(matrix[:3, :3] @ u + matrix[:3, 3], u, atol=1e-15)
    np.testing.assert_array_equal(printed_matrix(lesson), matrix)


def test_frame_labels_move_with_the_triad(scene):
    lesson = Lesson(direction=(1.0, 1.0, 1.0), step=3)
    scene.show(lesson, render=False)
    anchor = scene.labels.anchor("frame_2")
    tip = scene.placement.frame[:, 2] * 0.55 * scene.placement.radius + lesson.axis.point
    carried = frame_matrix(lesson)
    np.testing.assert_allclose(anchor, carried[:3, :3] @ tip + carried[:3, 3], atol=1e-12)
    np.testing.assert_allclose(anchor[:2], 0.0, atol=1e-12)


@pytest.mark.parametrize("method", fr.DECOMPOSITIONS)
@pytest.mark.parametrize("name", AXES)
def test_the_triad_is_the_same_at_step_0_and_after_the_last_step(scene, method, name):
    point, direction = AXES[name]
    lesson = Lesson(point=point, direction=direction, angle=75.0, method=method)
    scene.show(lesson, render=False)
    at_rest = {n: scene.actors[f"frame_{n}"].user_matrix for n in "abc"}
    scene.show(lesson.replace(step=fr.STEP_COUNTS[method]), render=False)
    for n in "abc":
        np.testing.assert_allclose(scene.actors[f"frame_{n}"].user_matrix, at_rest[n], atol=1e-12)


def test_an_unrendered_step_change_keeps_the_meshes(scene):
    lesson = Lesson()
    scene.show(lesson, render=False)
    datasets = {
        role: actor.GetMapper().GetInput()
        for role, actor in scene.actors.items()
        if not role.startswith("label_")
    }
    for step in range(8):
        scene.show(lesson.replace(step=step, fraction=0.3), render=False)
    for role, dataset in datasets.items():
        assert scene.actors[role].GetMapper().GetInput() is dataset, role


def test_translucent_parts_blend_without_the_order_independent_passes(scene):
    """Those passes cost every frame the same; the image tests show the ghosts as before."""
    assert not scene.plotter.renderer.GetUseOIT()


def test_a_new_model_without_its_mesh_is_refused_and_the_scene_stays(scene):
    shown = scene.actors["model"].GetMapper().GetInput()
    with pytest.raises(ValueError, match="expected the mesh of model 'die', got none"):
        scene.show(Lesson(model="die"), render=False)
    assert scene.actors["model"].GetMapper().GetInput() is shown
    assert scene.lesson.model == "airplane"


def test_the_scenes_balls_are_pv_spheres_scaled_and_moved():
    from app.scene.geometry import spheres as _spheres

    centres = np.array([[1.0, 2.0, 3.0], [-4.0, 0.5, 0.0]])
    balls = _spheres(centres, 0.25)
    for index, centre in enumerate(centres):
        reference = pv.Sphere(radius=0.25, center=centre)
        count = reference.n_points
        part = np.asarray(balls.points)[index * count : (index + 1) * count]
        np.testing.assert_allclose(part, reference.points, atol=1e-6)
        np.testing.assert_array_equal(
            np.asarray(balls.point_data["Normals"])[index * count : (index + 1) * count],
            reference.point_data["Normals"],
        )
    assert balls.n_cells == 2 * pv.Sphere().n_cells and balls.is_all_triangles
    assert balls.GetPointData().GetNormals() is not None, "shaded smooth, as pv.Sphere's"
    np.testing.assert_array_equal(
        np.asarray(balls.faces).reshape(-1, 4)[pv.Sphere().n_cells :, 1:].min(),
        pv.Sphere().n_points,
    )


@pytest.mark.parametrize("size", [0.7, 6.2, 2469.0])
def test_the_scenes_guide_plane_is_pv_plane_scaled(size):
    from app.scene.geometry import xz_square as _xz_square

    square = _xz_square(size)
    reference = pv.Plane(center=(0, 0, 0), direction=(0, 1, 0), i_size=size, j_size=size)
    np.testing.assert_array_equal(np.asarray(square.faces), np.asarray(reference.faces))
    np.testing.assert_allclose(square.points, reference.points, rtol=0, atol=1e-6 * size)
    np.testing.assert_array_equal(square.point_data["Normals"], reference.point_data["Normals"])
    assert _xz_square(1.0).points.max() == 0.5, "the template is not scaled in place"


@pytest.mark.parametrize(
    ("start", "end", "shaft", "tip"),
    [
        ((0.0, 0.0, 0.0), (1.0, 2.0, 3.0), 0.012, 0.04),
        ((1.0, -2.0, 0.5), (1.0, 5.0, 0.5), 0.01, 0.03),  # along +y, pv.Arrow's special case
        ((0.0, 0.0, 0.0), (0.0, 0.0, -0.2), 0.012, 0.04),  # short: the tip is a quarter
    ],
)
def test_the_scenes_arrows_are_pv_arrows(start, end, shaft, tip):
    from app.scene.geometry import arrow as _arrow

    start, end = np.array(start), np.array(end)
    vector = end - start
    length = float(np.linalg.norm(vector))
    reference = pv.Arrow(
        start=start,
        direction=vector,
        tip_length=min(0.25, 3.5 * tip / length),
        tip_radius=tip / length,
        shaft_radius=shaft / length,
        tip_resolution=24,
        shaft_resolution=24,
        scale=length,
    )
    arrow = _arrow(start, end, shaft, tip)
    np.testing.assert_array_equal(np.asarray(arrow.faces), np.asarray(reference.faces))
    np.testing.assert_allclose(arrow.points, reference.points, atol=1e-5 * max(length, 1.0))


@pytest.mark.parametrize(
    ("start", "end"),
    [
        ((0.0, 0.0, 0.0), (1.0, 2.0, 3.0)),
        ((1.0, -2.0, 0.5), (1.0, 5.0, 0.5)),
        ((0, 0, 0), (0, 0, -1)),
    ],
)
def test_the_scenes_segments_are_closed_tubes_as_vtks(start, end):
    from app.scene.geometry import segment as _segment

    start, end = np.array(start, dtype=float), np.array(end, dtype=float)
    tube = _segment(start, end, 0.05)
    direction = (end - start) / np.linalg.norm(end - start)
    points = np.asarray(tube.points, dtype=np.float64)
    relative = points - start
    along = relative @ direction
    across = np.linalg.norm(relative - np.outer(along, direction), axis=1)
    np.testing.assert_allclose(across, 0.05, rtol=1e-5)
    np.testing.assert_allclose(
        np.sort(np.unique(np.round(along, 5))), [0.0, np.linalg.norm(end - start)], atol=1e-5
    )
    assert tube.points.dtype == np.float32, "as pv.Line's, so that the depth range is the same"
    # The caps have points of their own, for their own normals: merged, the tube is closed.
    assert tube.is_all_triangles and tube.clean().n_open_edges == 0, "capped at both ends"
    normals = np.asarray(tube.point_data["Normals"])
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, rtol=1e-9)
    reference = pv.Line(start, end).tube(radius=0.05, n_sides=12)
    # The twelve sides may start at another angle: the bounds agree to within cos 15°.
    np.testing.assert_allclose(
        tube.bounds, reference.bounds, atol=0.05 * (1 - np.cos(np.pi / 12)) + 1e-6
    )


def test_the_orbit_is_a_tube_about_a_circle_in_the_frames_plane():
    import freerot as fr
    from app.scene.geometry import circle as _circle

    frame = fr.frame_from_axis(np.array([1.0, 1.0, 1.0]) / np.sqrt(3))
    centre = np.array([0.5, -1.0, 2.0])
    orbit = _circle(centre, frame, 2.0, 0.05)
    points = np.asarray(orbit.points)
    normals = np.asarray(orbit.point_data["Normals"])
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, rtol=1e-9)
    core = points - 0.05 * normals - centre
    np.testing.assert_allclose(np.linalg.norm(core, axis=1), 2.0, rtol=1e-9)
    np.testing.assert_allclose(core @ frame[:, 2], 0.0, atol=1e-9)
    assert orbit.is_all_triangles


@pytest.mark.parametrize("centre", [(0.0, 0.0, 0.0), (3000.0, 3000.0, 3000.0)])
def test_a_small_model_far_from_the_axis_point_is_drawn(centre):
    # u at the origin, a unit ball at 3000: the scene spans five thousand units, the camera
    # stands seven from the ball, and a near plane of a thousandth of the far one hid it.
    plotter = pv.Plotter(off_screen=True, window_size=(400, 300))
    scene = Scene(plotter)
    scene.show(Lesson(model="ball.stl", direction=(1, 1, 1)), pv.Sphere(radius=1, center=centre))
    near, _ = plotter.camera.clipping_range
    distance = np.linalg.norm(np.array(plotter.camera.position) - np.array(centre))
    assert near < distance - 1.0, "the ball lies beyond the near plane"
    image = plotter.screenshot(return_img=True).astype(int)
    model = np.array(pv.Color(scene.colours.model).int_rgb)
    assert np.sum(np.all(np.abs(image - model) < 60, axis=2)) > 1000
    plotter.close()


def test_a_caption_goes_on_three_lines_with_the_angle_last_and_the_whole_turn_s_at_its_middle():
    from app.scene.scene import caption_lines

    step = "Step 6 of 7: Undo the X rotation: −α (−45.0°)"
    assert caption_lines(step, 1) == step
    assert caption_lines(step, 2) == "Step 6 of 7:\nUndo the X rotation: −α (−45.0°)"
    assert caption_lines(step, 3) == "Step 6 of 7:\nUndo the X rotation: −α\n(−45.0°)"
    assert caption_lines("Rotation by θ = 60° about the axis", 3) == (
        "Rotation by θ = 60°\nabout the axis"
    )
    assert caption_lines("Step 1 of 7: Translate by −u", 3) == "Step 1 of 7:\nTranslate by −u"


def _only_the_ghost(scene):
    """An image of the scene with every actor hidden but the ghost of the start pose."""
    for role, actor in scene.actors.items():
        actor.SetVisibility(role == "ghost")
    scene.plotter.render()  # screenshot keeps the last image drawn otherwise
    return scene.plotter.screenshot(return_img=True).astype(int)


def test_on_the_dark_background_the_ghost_stands_out_at_least_as_on_the_light_one(scene):
    from app.core.palette import DARK_BACKGROUND, DARK_TEXT_COLOUR

    def ghost_levels(background, text):
        """How many levels of 255 the ghost's typical pixel lies from the background."""
        scene.set_colours(background, text)
        image = _only_the_ghost(scene)
        # Leave out the bottom quarter, where the corner axes stand.
        image = image[: image.shape[0] * 3 // 4]
        back = np.array(pv.Color(background).int_rgb)
        ghost = image[np.any(np.abs(image - back) > 3, axis=2)]
        assert len(ghost) > 1000, "the ghost is not drawn"
        return float(np.max(np.abs(np.median(ghost, axis=0) - back)))

    light = ghost_levels("white", "#000000")
    dark = ghost_levels(DARK_BACKGROUND, DARK_TEXT_COLOUR)
    # A projector lifts a dark scene's blacks: its ghost wants at least the light one's step.
    assert dark >= max(30.0, light), (light, dark)


def test_what_the_window_hands_the_scene_is_taken_by_its_constructor():
    from pathlib import Path

    import matplotlib

    from app.core.placement import vertices_of
    from app.io import models

    asked = []

    def light(mesh):
        asked.append("light")
        return mesh.decimate(0.5)

    def faint(mesh):
        asked.append("faint")
        return mesh

    def vertices(mesh):
        asked.append("vertices")
        return vertices_of(mesh.points)

    font = str(Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSerif.ttf")
    plotter = pv.Plotter(off_screen=True, window_size=(400, 300))
    try:
        scene = Scene(
            plotter,
            light_source=light,
            faint_source=faint,
            vertices_source=vertices,
            caption_text=lambda lesson: f"Schritt {lesson.step}",
            fixed_text="fest",
            ghost_text="Anfang",
            printed_ghost_text="wie gedruckt",
            caption_font=font,
            grips=lambda: [(np.zeros(3), 0.1)],
        )
        assert scene.caption_font == font and scene.labels.grips is not None
        scene.captions = True
        lesson = Lesson(step=2, view=ViewOptions(wrong_ghost=True))
        scene.show(lesson, models.builtin_model(lesson.model), render=False)
        assert asked == ["vertices", "light", "faint"]
        assert scene.actors["caption"].GetInput() == "Schritt 2"
        assert scene.actors["caption"].GetTextProperty().GetFontFile() == font
        words = {
            key: scene.labels.actor(key).GetInput() for key in ("fixed_0", "ghost_0", "wrong_0")
        }
        assert words == {"fixed_0": "fest", "ghost_0": "Anfang", "wrong_0": "wie gedruckt"}
        assert len(scene.labels.grip_boxes()) == 1
    finally:
        plotter.close()


@pytest.mark.parametrize(
    "direction", [(1.0, 1e-12, 0.0), (1.0, 0.0, 1e-300), (1.0, 0.0, 0.0), (1.0, 1e-160, 0.0)]
)
def test_the_alpha_arc_stays_finite_and_round_as_the_axis_turns_to_x(scene, direction):
    for fraction in (0.5, 1.0):
        lesson = Lesson(direction=direction, angle=40.0, step=2, fraction=fraction)
        scene.show(lesson, render=False)
        for role in ("arc_alpha", "sector_alpha"):
            points = pv.wrap(scene.actors[role].GetMapper().GetInput()).points
            assert np.isfinite(points).all()
            radius = 0.8 * scene.placement.radius
            assert np.linalg.norm(points, axis=1).max() <= radius * (1 + 1e-12)
        arc = pv.wrap(scene.actors["arc_alpha"].GetMapper().GetInput()).points
        np.testing.assert_allclose(np.linalg.norm(arc, axis=1), radius, rtol=1e-6)


def test_the_ghost_of_swapped_steps_stands_where_the_swapped_product_puts_the_model(scene):
    from app.core.step_order import swapped_order

    lesson = Lesson(point=(0.5, 0.0, 0.0), direction=(1.0, 2.0, 3.0), angle=60.0, step=2)
    scene.show(lesson, render=False)
    assert not scene.actors["swapped_ghost"].GetVisibility()
    assert not scene.actors["label_swapped_0"].GetVisibility()
    scene.show(lesson.replace(swapped=3), render=False)
    assert scene.actors["swapped_ghost"].GetVisibility()
    assert scene.actors["label_swapped_0"].GetVisibility()
    decomposition = fr.decompose(lesson.axis, 60.0, degrees=True)
    expected = swapped_order(decomposition, 3).matrix
    np.testing.assert_allclose(scene.actors["swapped_ghost"].user_matrix, expected, atol=1e-15)
    # Not where the model ends up in the paper's order.
    assert np.abs(expected - decomposition.matrix).max() > 0.1
    scene.show(lesson.replace(swapped=2), render=False)
    expected = swapped_order(decomposition, 2).matrix
    np.testing.assert_allclose(scene.actors["swapped_ghost"].user_matrix, expected, atol=1e-15)
    # T(−u) with u on X and Rx(α) commute: still the rotation, so no ghost inside the model.
    scene.show(lesson.replace(swapped=1), render=False)
    assert swapped_order(decomposition, 1).is_the_rotation
    assert not scene.actors["swapped_ghost"].GetVisibility()
    scene.show(lesson, render=False)
    assert not scene.actors["swapped_ghost"].GetVisibility()


def test_steps_swapped_that_commute_for_the_axis_draw_no_ghost_inside_the_model(scene):
    # β = 0 for c = (0, 1, 1): Ry(β) is the identity, and steps 2 and 3 commute.
    lesson = Lesson(point=(1.0, 2.0, 3.0), direction=(0.0, 1.0, 1.0), angle=60.0, step=7)
    scene.show(lesson.replace(swapped=2), render=False)
    assert not scene.actors["swapped_ghost"].GetVisibility()
    scene.show(lesson.replace(swapped=1), render=False)
    assert scene.actors["swapped_ghost"].GetVisibility()
