"""The paper run backwards in the scene: p carried with the model, the target pose at M."""

import numpy as np

import freerot as fr
from app.core.lesson import Lesson

POINT, DIRECTION, DEGREES = (1.0, -1.0, 0.0), (1.0, 2.0, 2.0), 90.0
MARKED = (0.6, 0.1, -0.2)


def turn(point=POINT, direction=DIRECTION, degrees=DEGREES):
    """The paper's M, written out factor by factor: T⁻¹·Rx(−α)·Ry(−β)·Rz(θ)·Ry(β)·Rx(α)·T."""
    c = np.array(direction) / np.linalg.norm(direction)
    d = np.hypot(c[1], c[2])
    alpha, beta = np.arctan2(c[1], c[2]), np.arctan2(-c[0], d)
    theta = np.radians(degrees)

    def rotation(axis, angle):
        cos, sin = np.cos(angle), np.sin(angle)
        i, j = [k for k in range(3) if k != axis]
        matrix = np.eye(4)
        matrix[i, i], matrix[j, j] = cos, cos
        # Rx and Rz with −sin above the diagonal, Ry with +sin above it, as in the paper.
        sign = -1.0 if axis == 1 else 1.0
        matrix[i, j], matrix[j, i] = -sign * sin, sign * sin
        return matrix

    shift, back = np.eye(4), np.eye(4)
    shift[:3, 3], back[:3, 3] = -np.array(point), np.array(point)
    factors = (
        back,
        rotation(0, -alpha),
        rotation(1, -beta),
        rotation(2, theta),
        rotation(1, beta),
        rotation(0, alpha),
        shift,
    )
    return np.linalg.multi_dot(factors)


def ball_centre(scene, role="marked"):
    """The ball's centre as its mesh holds it, before its matrix."""
    points = np.asarray(scene.actors[role].GetMapper().GetInput().GetPoints().GetData())
    return points.mean(axis=0)


def test_the_independent_turn_is_freerots():
    axis = fr.Axis(POINT, DIRECTION)
    expected = fr.transform_about_axis(axis, DEGREES, degrees=True)
    np.testing.assert_allclose(turn(), expected, atol=1e-12)


def test_p_is_carried_with_the_model_to_m_p_after_the_turn(scene):
    m = turn()
    scene.backwards.show_exercise("land", MARKED, m)
    rest = Lesson(point=POINT, direction=DIRECTION, angle=0.0)
    scene.show(rest, render=False)
    ball = scene.actors["marked"]
    assert ball.GetVisibility() and scene.actors["label_marked_0"].GetVisibility()
    centre = np.r_[ball_centre(scene), 1.0]
    np.testing.assert_allclose((ball.user_matrix @ centre)[:3], MARKED, atol=1e-9)
    scene.show(rest.replace(angle=DEGREES), render=False)
    np.testing.assert_allclose(ball.user_matrix, m, atol=1e-12)
    np.testing.assert_allclose((ball.user_matrix @ centre)[:3], (m @ np.r_[MARKED, 1.0])[:3])
    # Its word goes with it.
    np.testing.assert_allclose(scene.labels.anchor("marked_0"), (m @ np.r_[MARKED, 1.0])[:3])
    assert "target_pose" not in scene.actors or not scene.actors["target_pose"].GetVisibility()


def test_the_landing_marker_stands_where_it_was_typed_whatever_the_angle(scene):
    scene.backwards.show_exercise("land", MARKED, turn())
    scene.backwards.set_landing((0.3, 0.4, 0.5))
    scene.show(Lesson(point=POINT, direction=DIRECTION, angle=DEGREES), render=False)
    cube = scene.actors["landing"]
    assert cube.GetVisibility()
    np.testing.assert_allclose(cube.user_matrix, np.eye(4))
    np.testing.assert_allclose(ball_centre(scene, "landing"), (0.3, 0.4, 0.5), atol=1e-9)
    scene.backwards.set_landing(None)
    assert not cube.GetVisibility()


def test_the_target_ghost_stands_at_the_exercises_turn_while_the_model_follows_the_lesson(scene):
    m = turn()
    scene.backwards.show_exercise("turn", MARKED, m)
    student = Lesson(point=(0.0, 0.0, 0.0), direction=(0.0, 0.0, 1.0), angle=40.0)
    scene.show(student, render=False)
    target = scene.actors["target_pose"]
    assert target.GetVisibility() and scene.actors["label_target_0"].GetVisibility()
    np.testing.assert_allclose(target.user_matrix, m, atol=1e-12)
    # The one VTK matrix it is drawn with is M too, not the model's.
    vtk_matrix = target.GetUserMatrix()
    drawn = np.array([[vtk_matrix.GetElement(i, j) for j in range(4)] for i in range(4)])
    np.testing.assert_allclose(drawn, m, atol=1e-12)
    model = fr.transform_about_axis(fr.Axis((0, 0, 0), (0, 0, 1)), 40.0, degrees=True)
    np.testing.assert_allclose(scene.actors["model"].user_matrix, model, atol=1e-12)
    # Told apart from the model and the mistake's ghost by its colour.
    colours = {
        role: scene.actors[role].GetProperty().GetColor()
        for role in ("target_pose", "mistake_ghost", "ghost")
    }
    assert len(set(colours.values())) == 3


def test_nothing_is_drawn_off_the_backwards_kinds(scene):
    scene.backwards.show_exercise("land", MARKED, turn())
    scene.backwards.show_exercise("step", MARKED, turn())
    assert not scene.actors["marked"].GetVisibility()
    scene.backwards.show_exercise("turn", MARKED, turn())
    scene.backwards.show_exercise(None, MARKED, np.eye(4))
    assert not scene.actors["target_pose"].GetVisibility()
    assert not scene.actors["label_target_0"].GetVisibility()


def test_the_words_take_a_new_themes_text_colour_at_once(scene):
    import pyvista as pv

    scene.backwards.show_exercise("land", MARKED, turn())
    scene.backwards.set_landing((0.3, 0.4, 0.5))
    scene.set_colours("#1f2226", "#eeeeee")
    for key in ("marked_0", "landing_0"):
        colour = scene.labels.actor(key).GetTextProperty().GetColor()
        np.testing.assert_allclose(colour, pv.Color("#eeeeee").float_rgb)
