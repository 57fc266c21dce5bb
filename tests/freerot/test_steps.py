import math

import numpy as np
import pytest

import freerot as fr

AXIS = fr.Axis((1, -2, 0.5), (1, 2, 3))


@pytest.mark.parametrize("method", fr.DECOMPOSITIONS)
def test_step_counts_and_names(method):
    decomposition = fr.decompose(AXIS, 0.8, method)
    assert len(decomposition.steps) == {"composite": 7, "frame": 5}[method]
    assert decomposition.steps[0].name == "Translate by −u"
    assert decomposition.steps[-1].name == "Translate back by +u"
    assert all(step.explanation for step in decomposition.steps)


@pytest.mark.parametrize("method", fr.DECOMPOSITIONS)
def test_at_zero_is_identity_and_at_one_the_step(method):
    for step in fr.decompose(AXIS, 0.8, method).steps:
        np.testing.assert_array_equal(step.at(0), np.eye(4))
        np.testing.assert_array_equal(step.at(1), step.matrix)


@pytest.mark.parametrize("method", fr.DECOMPOSITIONS)
def test_at_is_continuous_at_both_ends(method):
    for step in fr.decompose(AXIS, 0.8, method).steps:
        np.testing.assert_allclose(step.at(1e-9), np.eye(4), atol=1e-8)
        np.testing.assert_allclose(step.at(1 - 1e-9), step.matrix, atol=1e-8)


def test_at_half_of_a_rotation_is_half_the_angle():
    step = fr.decompose(AXIS, 0.8).steps[3]
    np.testing.assert_allclose(step.at(0.5)[:3, :3], fr.rot_z(0.4), atol=1e-16)


def test_at_half_of_a_translation_is_half_the_offset():
    step = fr.decompose(AXIS, 0.8).steps[0]
    np.testing.assert_allclose(step.at(0.5)[:3, 3], -0.5 * AXIS.point)


def test_frame_step_part_way_is_a_rotation():
    step = fr.decompose(AXIS, 0.8, "frame").steps[1]
    part = step.at(0.3)[:3, :3]
    np.testing.assert_allclose(part.T @ part, np.eye(3), atol=1e-15)
    assert np.linalg.det(part) == pytest.approx(1.0)


def test_at_checks_t():
    step = fr.decompose(AXIS, 0.8).steps[0]
    with pytest.raises(ValueError, match=r"t: expected a number in \[0, 1\], got 1.5"):
        step.at(1.5)
    with pytest.raises(ValueError, match=r"t: expected a number in \[0, 1\], got nan"):
        step.at(math.nan)


def test_product_so_far():
    decomposition = fr.decompose(AXIS, 0.8)
    steps = decomposition.steps
    np.testing.assert_array_equal(decomposition.product(0), np.eye(4))
    np.testing.assert_allclose(decomposition.product(2), steps[1].matrix @ steps[0].matrix)
    np.testing.assert_allclose(decomposition.product(2, 0.5), steps[1].at(0.5) @ steps[0].matrix)
    with pytest.raises(ValueError, match="count: expected 0 to 7, got 8"):
        decomposition.product(8)


def test_decompose_checks_its_method():
    with pytest.raises(
        ValueError, match="method: expected one of 'composite', 'frame', got 'closed_form'"
    ):
        fr.decompose(AXIS, 0.5, "closed_form")
