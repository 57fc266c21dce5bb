"""The angles drawn in the scene, and the labels laid out after projection."""

import itertools

import numpy as np
import pytest
import pyvista as pv

import freerot as fr
from app.core.label_layout import surface_samples
from app.core.lesson import Lesson, ViewOptions
from app.core.placement import model_matrix
from app.io import models
from app.scene.scene import Scene
from tests.app.scene.label_boxes import assert_apart_and_inside, drawn_boxes

VISIBLE_AT = {
    # step: which arcs show, for the composite method
    0: {"theta"},
    1: set(),
    2: {"alpha"},
    3: {"beta"},
    4: {"theta"},
    7: {"theta"},
}


@pytest.fixture
def scene(scene_of):
    # Room for the labels laid out after projection.
    return scene_of((640, 400))


def _shown(scene):
    return {
        name for name in ("theta", "alpha", "beta") if scene.actors[f"arc_{name}"].GetVisibility()
    }


@pytest.mark.parametrize("step", sorted(VISIBLE_AT))
def test_each_arc_shows_at_its_steps_with_its_value(scene, step):
    lesson = Lesson(point=(0.2, 0.0, 0.0), direction=(1, 1, 1), angle=60.0, step=step)
    scene.show(lesson)
    assert _shown(scene) == VISIBLE_AT[step]
    texts = {
        scene.actors[f"label_angle_{i}"].GetInput()
        for i in range(3)
        if scene.actors[f"label_angle_{i}"].GetVisibility()
    }
    expected = {"theta": "θ = 60.0°", "alpha": "α = 45.0°", "beta": "β = −35.3°"}
    assert texts == {expected[name] for name in VISIBLE_AT[step]}


def test_the_theta_arc_runs_from_the_point_at_rest_to_where_it_turns(scene):
    lesson = Lesson(point=(0.2, 0.0, 0.0), direction=(1, 2, 3), angle=75.0)
    scene.show(lesson)
    place = scene.placement
    points = np.asarray(scene.actors["arc_theta"].mapper.dataset.points)
    c = lesson.axis.direction
    first, last = points[0] - place.orbit_foot, points[-1] - place.orbit_foot
    rest = place.orbit_point - place.orbit_foot
    turned = fr.matrix_from_axis_angle(c, 75.0, degrees=True) @ rest
    np.testing.assert_allclose(first / np.linalg.norm(first), rest / np.linalg.norm(rest))
    np.testing.assert_allclose(
        last / np.linalg.norm(last), turned / np.linalg.norm(turned), atol=1e-12
    )
    np.testing.assert_allclose(points @ c, place.orbit_foot @ c, atol=1e-12)


def test_the_alpha_arc_grows_with_its_step_and_ends_on_z(scene):
    lesson = Lesson(direction=(1, 1, 1), step=2, fraction=0.5)
    scene.show(lesson)
    mesh = scene.actors["arc_alpha"].mapper.dataset
    before = mesh
    half = np.asarray(mesh.points)[-1].copy()
    scene.show(lesson.replace(fraction=1.0))
    assert scene.actors["arc_alpha"].mapper.dataset is before, "points move, the mesh stays"
    end = np.asarray(mesh.points)[-1]
    np.testing.assert_allclose(end[:2], 0.0, atol=1e-12)
    assert end[2] > 0
    angle = np.degrees(np.arccos(half @ end / np.linalg.norm(half) / np.linalg.norm(end)))
    assert angle == pytest.approx(22.5)


def test_an_axis_along_x_has_no_alpha_to_draw(scene):
    scene.show(Lesson(direction=(1, 0, 0), step=2))
    assert not scene.actors["arc_alpha"].GetVisibility()


def test_the_axis_points_are_marked_and_stay_while_the_model_turns(scene):
    lesson = Lesson(direction=(0, 1, 1), angle=80.0)
    scene.show(lesson)
    np.testing.assert_array_equal(scene.actors["fixed_points"].user_matrix, np.eye(4))
    centres = np.asarray(scene.actors["fixed_points"].mapper.dataset.points)
    offsets = centres - lesson.axis.point
    c = lesson.axis.direction
    distance = np.linalg.norm(offsets - np.outer(offsets @ c, c), axis=1)
    assert distance.max() < 0.03 * scene.placement.radius


VIEWS = [
    ("default", {}),
    ("step 2", {"step": 2}),
    ("step 3", {"step": 3}),
    ("far axis", {"point": (6.0, -4.0, 0.0), "direction": (0, 0, 1)}),
    ("along z", {"direction": (0, 0, 1)}),
]


@pytest.mark.parametrize(("name", "changes"), VIEWS)
@pytest.mark.parametrize("size", [(640, 400), (320, 240)])
def test_labels_are_inside_the_scene_and_never_on_one_another(scene, name, changes, size):
    scene.plotter.window_size = size
    lesson = Lesson(point=(0.2, 0.0, 0.0), direction=(1, 1, 1), angle=60.0).replace(**changes)
    scene.show(lesson)
    if name == "far axis":
        scene.fit_camera()  # the axis moved out of the view fitted to the model before
    scene.plotter.screenshot(return_img=True)
    boxes = scene.labels.boxes()
    shown = {key for key in boxes if scene.actors[f"label_{key}"].GetVisibility()}
    assert {"frame_0", "frame_1", "frame_2", "world_0", "world_1", "world_2"} <= shown
    width, height = size
    for key, box in boxes.items():
        assert box.inside(width, height), (key, box)
    for (k1, b1), (k2, b2) in itertools.combinations(boxes.items(), 2):
        assert not b1.overlaps(b2), (k1, b1, k2, b2)


@pytest.mark.parametrize("step", [0, 3])
def test_labels_as_drawn_in_presentation_keep_apart_and_inside_the_scene(scene, step):
    # The scene's size in presentation on a 1024×768 projector, where at step 3 c and Z
    # both lie on the Z axis.
    scene.plotter.window_size = (680, 600)
    scene.captions = True
    scene.show(Lesson(point=(0.2, 0.0, 0.0), direction=(1, 1, 1), angle=60.0, step=step))
    scene.set_presentation(True)
    scene.plotter.screenshot(return_img=True)
    boxes = assert_apart_and_inside(
        drawn_boxes(scene), scene.plotter.renderer.GetSize(), f"step {step}"
    )
    assert boxes["world_2"][3] - boxes["world_2"][1] > 30, "the letters are a projector's"


def test_labels_keep_off_the_grips_the_user_grabs(scene):
    scene.show(Lesson(point=(0.2, 0.0, 0.0), direction=(1, 1, 1), angle=60.0))
    scene.plotter.screenshot(return_img=True)
    centre = scene.labels.anchor("angle_0")
    scene.labels.grips = lambda: [(centre, 0.2 * scene.placement.radius)]
    (grip,) = scene.labels.grip_boxes()
    assert scene.labels.boxes()["angle_0"].overlaps(grip), "the label sat where the grip is"
    scene.plotter.render_window.Render()
    assert not [key for key, box in scene.labels.boxes().items() if box.overlaps(grip)]


def test_a_label_box_is_the_size_of_its_text_and_near_its_point(scene):
    scene.show(Lesson())
    scene.plotter.screenshot(return_img=True)
    box = scene.labels.boxes()["world_0"]
    assert 8 < box.x1 - box.x0 < 40 and 12 < box.y1 - box.y0 < 40


def test_labels_keep_off_the_caption():
    plotter = pv.Plotter(off_screen=True, window_size=(640, 400))
    try:
        scene = Scene(plotter)
        scene.captions = True
        scene.set_presentation(True)
        lesson = Lesson(point=(0.2, 0.0, 0.0), direction=(1, 1, 1), angle=60, step=3)
        scene.show(lesson, models.builtin_model(lesson.model))
        plotter.screenshot(return_img=True)
        (caption,) = scene.labels.keep_clear()
        boxes = scene.labels.boxes()
        assert boxes, "the step shows labels"
        assert not [key for key, box in boxes.items() if box.overlaps(caption, 0.0)]
    finally:
        plotter.close()


def test_labels_and_the_caption_grow_with_the_systems_text_scaling(scene):
    scene.captions = True
    scene.show(Lesson())
    scene.plotter.screenshot(return_img=True)
    usual = scene.labels.boxes()["world_0"]
    caption = scene.caption_points
    scene.set_text_scale(1.5)
    # A label's size is measured at a render, so the new size is laid out at the next.
    scene.plotter.render()
    scene.plotter.screenshot(return_img=True)
    larger = scene.labels.boxes()["world_0"]
    assert scene.labels.font_size == 33
    assert larger.y1 - larger.y0 > 1.3 * (usual.y1 - usual.y0)
    assert scene.caption_points >= caption
    scene.set_presentation(True)
    assert scene.labels.font_size == 51
    with pytest.raises(ValueError, match=r"scale: expected a number from 0.5 to 4, got nan"):
        scene.set_text_scale(float("nan"))


def test_p_of_its_own_is_drawn_with_its_letter_at_the_end_of_its_coordinates(scene):
    assert not scene.actors["probe"].GetVisibility(), "p is the orbit point until chosen"
    assert not scene.actors["label_probe_0"].GetVisibility()
    lesson = Lesson(angle=60.0, probe_point=(0.3, -0.4, 0.2), view=ViewOptions(coordinates=True))
    scene.show(lesson)
    scene.plotter.screenshot(return_img=True)
    probe = scene.actors["probe"]
    assert probe.GetVisibility() and scene.actors["label_probe_0"].GetVisibility()
    assert scene.actors["label_probe_0"].GetInput() == "p"
    np.testing.assert_allclose(probe.mapper.dataset.center, (0.3, -0.4, 0.2), atol=1e-6)
    np.testing.assert_allclose(scene.labels.anchor("probe_0"), (0.3, -0.4, 0.2))
    # The coordinates run u → along a → along b → along c and end at p, not at the orbit point.
    ends = np.asarray(scene.actors["coordinate_c"].mapper.dataset.points)
    assert np.linalg.norm(ends - (0.3, -0.4, 0.2), axis=1).min() < 0.01
    assert scene.actors["orbit_marker"].GetVisibility(), "the orbit point stays, apart"
    assert "probe_0" in scene.labels.boxes()


def _vertices_in(scene, box):
    """How many of 20 000 points over the model's surface, as drawn, fall in a label's box."""
    model = scene.actors["model"]
    matrix = np.asarray(model.user_matrix)
    mesh = scene.mesh.triangulate()
    surface = surface_samples(mesh.points, mesh.faces.reshape(-1, 4)[:, 1:], 20_000)
    points = surface @ matrix[:3, :3].T + matrix[:3, 3]
    renderer = scene.plotter.renderer
    xy = scene.labels.project(points)
    # The projection is the renderer's own.
    renderer.SetWorldPoint(*points[0], 1.0)
    renderer.WorldToDisplay()
    np.testing.assert_allclose(xy[0], renderer.GetDisplayPoint()[:2], atol=1e-6)
    inside = (xy[:, 0] >= box.x0) & (xy[:, 0] <= box.x1) & (xy[:, 1] >= box.y0)
    return int((inside & (xy[:, 1] <= box.y1)).sum())


def test_labels_keep_off_the_model_where_there_is_room(scene):
    lesson = Lesson(point=(0.2, 0.0, 0.0), direction=(1, 1, 1), angle=60.0)
    scene.show(lesson)
    scene.plotter.screenshot(return_img=True)
    shown = scene.labels.boxes()
    assert len(shown) >= 7
    assert {key: _vertices_in(scene, box) for key, box in shown.items()} == dict.fromkeys(shown, 0)
    # Nor the lines, which keep the labels elsewhere as well.
    scene.labels.avoid = scene.labels.lines = None
    scene.plotter.render()
    covered = [k for k, b in scene.labels.boxes().items() if _vertices_in(scene, b)]
    assert covered, "without the footprint some labels sit on the model"


@pytest.mark.parametrize(
    ("point", "direction", "share"),
    # Before, the view took in u and the whole orbit: the model was 4, 21 and 13 pixels wide.
    [
        ((50.0, 0.0, 0.0), (1, 1, 1), 0.03),
        ((6.0, -4.0, 0.0), (0, 0, 1), 0.15),
        ((0, 0, 30), (0, 0, 1), 0.2),
    ],
)
def test_a_far_axis_frames_the_model_and_the_axis_near_it_not_a_far_u(
    scene, point, direction, share
):
    width, height = scene.plotter.window_size
    lesson = Lesson(point=point, direction=direction, angle=60.0)
    scene.show(lesson)
    scene.fit_camera()
    scene.plotter.screenshot(return_img=True)
    xy = scene.labels.project(scene.framed_points())
    assert np.all((xy >= 0) & (xy <= (width, height))), "the model at rest, turned, and the foot"
    shown = (
        np.asarray(scene.mesh.points) @ model_matrix(lesson)[:3, :3].T + model_matrix(lesson)[:3, 3]
    )
    assert np.ptp(scene.labels.project(shown), axis=0).max() > share * width
    if point == (0, 0, 30):
        u = scene.labels.project(np.array([point]))[0]
        assert not (0 <= u[0] <= width and 0 <= u[1] <= height), "u far along the axis is left out"
        # The triad at u is out of view: its letters are not pinned to the edge beside nothing.
        boxes = scene.labels.boxes()
        assert not {"frame_0", "frame_1", "frame_2"} & set(boxes) and "world_0" in boxes
        assert scene.labels.actor("frame_0").GetTextProperty().GetOpacity() == 0.0
        scene.show(lesson.replace(point=(0.0, 0.0, 0.5)))
        assert scene.labels.actor("frame_2").GetTextProperty().GetOpacity() == 1.0


CROWDED = Lesson(point=(1.0, 0.5, 0.0), direction=(1, 1, 1), angle=90.0)


@pytest.fixture
def projector_scene():
    """The scene as large as a 1024×768 window leaves it beside the panels."""
    plotter = pv.Plotter(off_screen=True, window_size=(730, 390))
    scene = Scene(plotter)
    scene.show(CROWDED, models.builtin_model(CROWDED.model), render=False)
    yield scene
    plotter.close()


def _arc_pixels(scene):
    shown = []
    for name in ("theta", "alpha", "beta"):
        actor = scene.actors[f"arc_{name}"]
        if actor.GetVisibility():
            matrix = np.asarray(actor.user_matrix)
            points = np.asarray(actor.mapper.dataset.points)
            shown.append(points @ matrix[:3, :3].T + matrix[:3, 3])
    return scene.labels.project(np.vstack(shown)) if shown else np.zeros((0, 2))


@pytest.mark.parametrize("step", range(8))
def test_labels_keep_off_the_arcs_and_well_apart_at_every_step(projector_scene, step):
    scene = projector_scene
    scene.show(CROWDED.replace(step=step))
    scene.plotter.screenshot(return_img=True)
    boxes = drawn_boxes(scene)
    arcs = _arc_pixels(scene)
    for key, (x0, y0, x1, y1) in boxes.items():
        inside = (arcs[:, 0] > x0) & (arcs[:, 0] < x1) & (arcs[:, 1] > y0) & (arcs[:, 1] < y1)
        assert not inside.any(), (step, key, scene.labels.actor(key).GetInput())
    for (k1, a), (k2, b) in itertools.combinations(boxes.items(), 2):
        # Two words closer than a third of a line read as one phrase ("start fixed").
        gap = 0.35 * min(a[3] - a[1], b[3] - b[1])
        apart = a[2] + gap <= b[0] or b[2] + gap <= a[0] or a[3] + gap <= b[1] or b[3] + gap <= a[1]
        assert apart, (step, k1, k2, a, b)


@pytest.mark.parametrize("point", [(3.0, 1.0, 0.0), (1.0, 0.5, 0.0), (-2.0, 0.0, 1.5)])
def test_the_fitted_camera_keeps_the_model_in_view_through_every_step(projector_scene, point):
    scene = projector_scene
    width, height = scene.plotter.window_size
    lesson = CROWDED.replace(point=point)
    scene.show(lesson)
    scene.plotter.screenshot(return_img=True)  # past pyvista's reset of the first render
    scene.fit_camera()  # as at the lesson's start, or F
    camera = scene.camera()
    points = np.asarray(scene.mesh.points)
    for step in range(8):
        for fraction in (0.25, 0.5, 1.0):
            shown = lesson.replace(step=step, fraction=fraction)
            scene.show(shown)
            assert scene.camera() == camera, "the steps do not move the camera"
            matrix = model_matrix(shown)
            xy = scene.labels.project(points @ matrix[:3, :3].T + matrix[:3, 3])
            assert np.all((xy >= 0) & (xy <= (width, height))), (step, fraction)


def test_a_step_after_a_new_axis_refits_a_fitted_camera_not_one_turned_by_hand(
    projector_scene,
):
    scene = projector_scene
    width, height = scene.plotter.window_size
    scene.show(CROWDED.replace(point=(0.2, 0.0, 0.0)))  # the lesson at the app's start
    scene.plotter.screenshot(return_img=True)  # past pyvista's reset of the first render
    scene.fit_camera()
    # The user types a u away from O, then steps through the decomposition.
    lesson = CROWDED.replace(point=(3.0, 1.0, 0.0))
    scene.show(lesson)
    points = np.asarray(scene.mesh.points)
    for step in range(8):
        shown = lesson.replace(step=step)
        scene.show(shown)
        matrix = model_matrix(shown)
        xy = scene.labels.project(points @ matrix[:3, :3].T + matrix[:3, 3])
        assert np.all((xy >= 0) & (xy <= (width, height))), step
    # A camera turned by hand stays where the hand left it, in view or not.
    scene.show(lesson)
    scene.plotter.camera.azimuth = 20.0
    turned = scene.camera()
    for step in range(8):
        scene.show(lesson.replace(point=(-3.0, 1.0, 1.0), step=step))
        assert scene.camera() == turned
