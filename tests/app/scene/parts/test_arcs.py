"""The arcs of θ, α and β: a new θ alone redraws θ's arc alone; α near ±X, where it is
undefined, finite, said so, and swept through a jump."""

import math
import re

import numpy as np
import pytest

import freerot as fr
from app.core.angles import SWEEP_SECONDS, angle_marks
from app.core.lesson import Lesson

EIGHT_EPSILON = 8 * np.finfo(np.float64).eps


def _alpha_label(scene):
    return scene.labels.actor("angle_1")


def _arc_sweep_degrees(scene):
    """The angle the α arc spans, from its first point to its last, about X."""
    points = np.asarray(scene.actors["arc_alpha"].mapper.dataset.points)
    first, last = points[0], points[-1]
    return math.degrees(math.atan2(np.cross(first, last)[0], first @ last))


@pytest.mark.parametrize("direction", [(1.0, 1e-12, 0.0), (1.0, 0.0, 1e-300), (1.0, 0.0, 0.0)])
def test_near_x_alpha_is_shown_finite_said_undefined_and_the_model_still_turns_by_r(
    scene, direction
):
    lesson = Lesson(direction=direction, angle=70.0, method="composite", step=2)
    scene.show(lesson, render=False)
    label = _alpha_label(scene)
    text = label.GetInput()
    assert label.GetVisibility(), "α's label speaks though its arc may be a point"
    assert "undefined" in text, text
    numbers = [float(n.replace("−", "-")) for n in re.findall(r"[−-]?\d+(?:\.\d+)?", text)]
    assert all(math.isfinite(n) for n in numbers)
    points = np.asarray(scene.actors["arc_alpha"].mapper.dataset.points)
    assert np.isfinite(points).all() and math.isfinite(scene.alpha_sweep.shown())
    # After the last step the scene's model stands where R puts it, within 8 ε.
    scene.show(lesson.replace(step=7), render=False)
    r = fr.transform_about_axis(lesson.axis, 70.0, degrees=True)
    moving = scene.stage.motion.array("moving")
    assert np.abs(moving - r).max() <= EIGHT_EPSILON


def test_on_x_itself_alpha_s_label_says_it_is_undefined_with_no_arc_drawn(scene):
    scene.show(Lesson(direction=(1.0, 0.0, 0.0), step=2), render=False)
    assert _alpha_label(scene).GetInput() == "α undefined here\n(c on X: 0° taken)"
    assert _alpha_label(scene).GetVisibility()
    assert not scene.actors["arc_alpha"].GetVisibility()


def test_far_from_x_alpha_s_label_is_its_value_alone(scene):
    scene.show(Lesson(direction=(1.0, 1.0, 1.0), step=2), render=False)
    assert _alpha_label(scene).GetInput() == "α = 45.0°"


def test_a_jump_of_alpha_near_x_is_swept_through_and_the_arc_reaches_the_new_alpha(scene):
    now = [100.0]
    scene.alpha_sweep.clock = lambda: now[0]
    before = Lesson(direction=(1.0, 0.02, 0.02), step=2)
    after = before.replace(direction=(1.0, 0.02, -0.02))
    scene.show(before, render=False)
    assert _arc_sweep_degrees(scene) == pytest.approx(45.0)
    scene.show(after, render=False)
    # c turned by 2.3°, α by 90°: the arc starts from where it stood, not at the new α.
    assert scene.alpha_sweep.sweeping
    assert _arc_sweep_degrees(scene) == pytest.approx(45.0)
    assert _alpha_label(scene).GetInput() == "α jumped −90.0°\n(c near X)"
    now[0] += SWEEP_SECONDS / 2
    assert scene.alpha_sweep.advance(), "half way, it sweeps on"
    assert _arc_sweep_degrees(scene) == pytest.approx(0.0, abs=1e-9)
    now[0] += SWEEP_SECONDS / 2
    assert not scene.alpha_sweep.advance(), "arrived"
    assert _arc_sweep_degrees(scene) == pytest.approx(-45.0)
    own = angle_marks(after, scene.placement)["alpha"].points
    np.testing.assert_allclose(scene.actors["arc_alpha"].mapper.dataset.points, own, atol=1e-12)
    assert not scene.alpha_sweep.advance(), "nothing more to draw"


def test_a_new_c_far_from_the_last_draws_its_alpha_at_once(scene):
    now = [100.0]
    scene.alpha_sweep.clock = lambda: now[0]
    scene.show(Lesson(direction=(0.0, 1.0, 1.0), step=2), render=False)
    scene.show(Lesson(direction=(0.0, -1.0, 1.0), step=2), render=False)
    assert not scene.alpha_sweep.sweeping
    assert _arc_sweep_degrees(scene) == pytest.approx(-45.0)


def test_within_three_degrees_of_x_alpha_s_label_says_how_near_and_its_arc_is_faint(scene):
    scene.show(Lesson(direction=(1.0, 0.02, 0.001), step=2), render=False)
    text = _alpha_label(scene).GetInput()
    assert text == "α = 87.1°\n(c 1.1° from X, where α is undefined)"
    assert scene.actors["arc_alpha"].prop.opacity < 1.0
    scene.show(Lesson(direction=(1.0, 0.1, 0.0), step=2), render=False)
    assert _alpha_label(scene).GetInput() == "α = 90.0°", "5.7° from X is not near"
    assert scene.actors["arc_alpha"].prop.opacity == 1.0


def test_a_jump_while_alpha_s_step_is_not_shown_asks_for_no_frames(scene):
    scene.show(Lesson(direction=(1.0, 0.02, 0.02), step=0), render=False)
    scene.show(Lesson(direction=(1.0, 0.02, -0.02), step=0), render=False)
    assert not scene.alpha_sweep.sweeping and not scene.alpha_sweep.advance()
    scene.show(Lesson(direction=(1.0, 0.02, -0.02), step=2), render=False)
    assert _arc_sweep_degrees(scene) == pytest.approx(-45.0)
    assert _alpha_label(scene).GetInput().startswith("α = −45.0°\n(c ")


LESSON = Lesson(point=(0.2, 0.0, 0.0), direction=(1, 1, 1), angle=60.0)


def _points_time(scene, role):
    return scene.actors[role].GetMapper().GetInput().GetPoints().GetMTime()


def test_a_new_angle_leaves_alpha_as_drawn_and_moves_theta_as_a_fresh_draw_would(scene):
    scene.show(LESSON.replace(step=2, fraction=0.5))
    assert scene.actors["arc_alpha"].GetVisibility()
    alpha_time = _points_time(scene, "arc_alpha")
    alpha_text = scene.labels.actor("angle_1").GetInput()
    scene.show(LESSON.replace(step=2, fraction=0.5, angle=75.0))
    assert _points_time(scene, "arc_alpha") == alpha_time, "α does not depend on θ"
    assert scene.labels.actor("angle_1").GetInput() == alpha_text
    # The step's progress grows α: then it is drawn again.
    scene.show(LESSON.replace(step=2, fraction=0.8, angle=75.0))
    assert _points_time(scene, "arc_alpha") > alpha_time
    # θ drawn on its own at each new angle is the θ of a whole new drawing.
    for angle in (75.0, 120.0, -30.0):
        lesson = LESSON.replace(step=4, angle=angle)
        scene.show(lesson)
        fresh = angle_marks(lesson, scene.placement)["theta"]
        drawn = np.asarray(scene.actors["arc_theta"].GetMapper().GetInput().GetPoints().GetData())
        np.testing.assert_allclose(drawn, fresh.points, atol=1e-6)
        assert scene.labels.actor("angle_0").GetInput() == fresh.text
        np.testing.assert_allclose(scene.labels._labels["angle_0"].base, fresh.label_point)
