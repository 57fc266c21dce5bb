"""Two neighbouring steps swapped: the product, written out here factor by factor."""

import math

import numpy as np
import pytest

import freerot as fr
from app.core.step_order import (
    COMMUTING_CASES,
    commuting_case,
    fixes_axis,
    swapped_numbers,
    swapped_order,
    swapped_product,
    turn_about,
)
from tests.app.core.paper_factors import rx, ry, rz
from tests.app.core.paper_factors import translation as t


def paper_factors(u, c, theta):
    """S1 … S7 of §2 for a unit c with c3 > 0: α = atan(c2/c3), β = atan2(−c1, √(c2² + c3²))."""
    u = np.asarray(u, float)
    alpha = math.atan(c[1] / c[2])
    beta = math.atan2(-c[0], math.hypot(c[1], c[2]))
    return [t(-u), rx(alpha), ry(beta), rz(theta), ry(-beta), rx(-alpha), t(u)]


def product(factors, order):
    matrix = np.eye(4)
    for number in order:
        matrix = factors[number - 1] @ matrix
    return matrix


U = (1.0, -2.0, 3.0)
C = np.array([1.0, 2.0, 2.0]) / 3.0
THETA = math.radians(50.0)


@pytest.mark.parametrize("first", range(1, 7))
def test_a_swap_gives_the_product_of_the_factors_in_the_new_order(first):
    decomposition = fr.decompose(fr.Axis(U, C), THETA)
    factors = paper_factors(U, C, THETA)
    order = list(range(1, 8))
    order[first - 1], order[first] = order[first], order[first - 1]
    expected = product(factors, order)
    np.testing.assert_allclose(swapped_product(decomposition, first), expected, atol=1e-13)
    swapped = swapped_order(decomposition, first)
    assert swapped.order == tuple(order)
    np.testing.assert_allclose(swapped.matrix, expected, atol=1e-13)
    # For this general axis no two neighbours commute: the model ends elsewhere.
    assert not swapped.is_the_rotation and swapped.case == ""
    assert np.abs(expected - fr.transform_about_axis(fr.Axis(U, C), THETA)).max() > 1e-3


def test_turning_by_theta_before_beta_turns_about_another_line_through_u():
    # Steps 3 and 4 swapped: Ry(−β)·Ry(β) cancel, leaving Rz(θ) turned back by α only,
    # a turn by θ about Rx(−α)·Z, a line through u that is not the axis.
    decomposition = fr.decompose(fr.Axis(U, C), THETA)
    swapped = swapped_order(decomposition, 3)
    alpha = math.atan(C[1] / C[2])
    np.testing.assert_allclose(
        swapped.matrix, t(U) @ rx(-alpha) @ rz(THETA) @ rx(alpha) @ t(-np.array(U)), atol=1e-13
    )
    assert swapped.reading.kind == "rotation" and not swapped.fixes_axis
    assert math.isnan(swapped.turn)
    line = rx(-alpha)[:3, :3] @ (0, 0, 1)
    assert abs(abs(swapped.reading.screw.axis.direction @ line) - 1.0) < 1e-12
    assert swapped.reading.angle_degrees == pytest.approx(50.0)


def test_translating_after_alpha_is_a_rotation_about_another_line_or_a_screw():
    swapped = swapped_order(fr.decompose(fr.Axis(U, C), THETA), 1)
    assert swapped.reading.kind in ("rotation", "screw") and not swapped.fixes_axis


def test_u_on_the_x_axis_lets_the_translations_pass_alpha():
    axis = fr.Axis((2.0, 0.0, 0.0), C)
    decomposition = fr.decompose(axis, THETA)
    reference = fr.transform_about_axis(axis, THETA)
    for first in (1, 6):
        swapped = swapped_order(decomposition, first)
        assert swapped.case == "along the axis" and swapped.is_the_rotation
        assert swapped.fixes_axis and swapped.turn == pytest.approx(THETA)
        np.testing.assert_allclose(swapped.matrix, reference, atol=1e-13)
    assert not swapped_order(decomposition, 2).is_the_rotation


def test_a_step_that_is_the_identity_for_this_axis_commutes_with_its_neighbours():
    # c in the XZ plane: α = 0, and step 2 and step 6 do nothing.
    axis = fr.Axis(U, (3.0, 0.0, 4.0))
    decomposition = fr.decompose(axis, THETA)
    for first in (1, 2, 5, 6):
        swapped = swapped_order(decomposition, first)
        assert swapped.case == "identity" and swapped.is_the_rotation
    assert swapped_order(decomposition, 3).case == ""


def test_half_turns_about_perpendicular_lines_commute():
    # c = −Z: α = 0 and β = 180°, so with θ = 180° steps 3 and 4 are half turns about Y and Z.
    axis = fr.Axis((0.5, 0.5, 0.0), (0.0, 0.0, -1.0))
    decomposition = fr.decompose(axis, math.pi)
    swapped = swapped_order(decomposition, 3)
    assert swapped.case == "half turns" and swapped.is_the_rotation
    np.testing.assert_allclose(ry(math.pi) @ rz(math.pi), rz(math.pi) @ ry(math.pi), atol=1e-15)
    assert swapped_order(fr.decompose(axis, 1.0), 3).case == ""


def test_cases_for_steps_written_out():
    assert commuting_case(t((1, 2, 3)), t((-4, 0, 5))) == "translations"
    assert commuting_case(rz(0.3), rz(-1.1)) == "same axis"
    assert commuting_case(t((0, 0, 2)), rz(0.3)) == "along the axis"
    assert commuting_case(t((0, 1, 0)), rz(0.3)) == ""
    assert commuting_case(rx(0.3), ry(0.4)) == ""
    assert commuting_case(np.eye(4), rx(0.3)) == "identity"
    assert set(COMMUTING_CASES) == {
        "identity",
        "translations",
        "along the axis",
        "same axis",
        "half turns",
    }


def test_the_frame_method_swapped_as_well():
    decomposition = fr.decompose(fr.Axis(U, C), THETA, "frame")
    a = fr.frame_from_axis(C)
    frame, back = np.eye(4), np.eye(4)
    frame[:3, :3], back[:3, :3] = a.T, a
    factors = [t(-np.array(U)), frame, rz(THETA), back, t(U)]
    for first in range(1, 5):
        order = list(range(1, 6))
        order[first - 1], order[first] = order[first], order[first - 1]
        np.testing.assert_allclose(
            swapped_product(decomposition, first), product(factors, order), atol=1e-13
        )


def test_the_check_reads_the_angle_about_the_axis_and_its_fixed_points():
    axis = fr.Axis(U, C)
    for degrees in (-170.0, -30.0, 0.0, 90.0, 180.0):
        matrix = fr.transform_about_axis(axis, degrees, degrees=True)
        assert fixes_axis(matrix, axis)
        assert math.degrees(turn_about(matrix, C)) == pytest.approx(degrees, abs=1e-9) or (
            abs(degrees) == 180.0
        )
    shifted = fr.transform_about_axis(fr.Axis((1.0, -2.0, 3.5), C), 0.5)
    assert not fixes_axis(shifted, axis)


@pytest.mark.parametrize("first", [0, 7, -1, 1.0, True])
def test_a_step_with_no_next_is_refused(first):
    with pytest.raises(ValueError, match="first: expected"):
        swapped_numbers(7, first)


def test_the_ghost_of_swapped_steps_stands_where_the_swapped_product_puts_the_model():
    from app.core.lesson import Lesson
    from app.core.step_order import swapped_matrix

    np.testing.assert_array_equal(swapped_matrix(Lesson()), np.eye(4))
    lesson = Lesson(point=U, direction=(1.0, 2.0, 2.0), angle=50.0, swapped=3, step=5)
    factors = paper_factors(U, C, THETA)
    expected = product(factors, (1, 2, 4, 3, 5, 6, 7))
    np.testing.assert_allclose(swapped_matrix(lesson), expected, atol=1e-13)
    frame = Lesson(point=U, direction=(1.0, 2.0, 2.0), angle=50.0, method="frame", swapped=4)
    assert not np.allclose(swapped_matrix(frame), swapped_matrix(frame.replace(swapped=3)))


def test_steps_that_commute_for_the_axis_draw_no_ghost_and_others_do():
    from app.core.lesson import Lesson
    from app.core.step_order import swap_ghost

    # c = (0, 1, 1) is brought onto Z by Rx(α) alone: β = 0, so Ry(β) is the identity and
    # steps 2 and 3 commute; steps 1 and 2 (T(−u) and Rx(α)) do not.
    lesson = Lesson(point=(1.0, 2.0, 3.0), direction=(0.0, 1.0, 1.0), angle=60.0)
    assert swap_ghost(lesson) is None
    assert swap_ghost(lesson.replace(swapped=2)) is None
    ghost = swap_ghost(lesson.replace(swapped=1))
    assert ghost is not None
    decomposition = fr.decompose(lesson.axis, 60.0, degrees=True)
    steps = [step.matrix for step in decomposition.steps]
    steps[0], steps[1] = steps[1], steps[0]
    np.testing.assert_allclose(ghost, np.linalg.multi_dot(steps[::-1]), atol=1e-12)
