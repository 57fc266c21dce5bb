import numpy as np

import freerot as fr
from freerot.errata import COMPOSITE_ORDER, FORMULA_3, GRAM_SCHMIDT


def test_three_errata_each_with_both_forms():
    assert fr.ERRATA == (FORMULA_3, COMPOSITE_ORDER, GRAM_SCHMIDT)
    for erratum in fr.ERRATA:
        assert erratum.printed != erratum.corrected
        assert erratum.explanation.endswith(".")
        assert erratum.printed_latex.startswith("$") and erratum.corrected_latex.endswith("$")


def test_formula_3_erratum_names_the_entries_that_differ():
    printed = fr.paper_formula_as_printed((1, 2, 3), 0.5)
    correct = fr.matrix_from_axis_angle((1, 2, 3), 0.5)
    differing = {tuple(int(i) for i in index) for index in np.argwhere(printed != correct)}
    assert differing == set(FORMULA_3.entries)
    assert "(1−cosθ)·c2 + c3" in FORMULA_3.printed
    assert "(1−cosθ)·c2·c3" in FORMULA_3.corrected


def test_the_printed_composite_order_cancels_to_the_identity():
    axis = fr.Axis((0, 0, 0), (1, 2, 3))
    steps = fr.decompose(axis, 0.9).steps
    x, y, z = steps[1].matrix, steps[2].matrix, steps[3].matrix
    printed = x @ y @ z @ np.linalg.inv(z) @ np.linalg.inv(y) @ np.linalg.inv(x)
    np.testing.assert_allclose(printed, np.eye(4), atol=1e-15)
    corrected = np.linalg.inv(x) @ np.linalg.inv(y) @ z @ y @ x
    np.testing.assert_allclose(corrected, fr.transform_about_axis(axis, 0.9), atol=1e-15)


def test_the_corrected_gram_schmidt_step_is_what_the_frame_uses():
    construction = fr.frame_construction((1, 2, 3), helper=(1, 0, 0))
    v1, v2 = construction.c, np.array([1.0, 0.0, 0.0])
    np.testing.assert_allclose(construction.projection, v2 - (v1 @ v2) * v1, atol=1e-16)


def test_printed_composite_product_is_the_identity_for_any_axis_and_angle():
    for direction in ((1, 2, 3), (1, 0, 0), (0, 0, -1), (-2, 5, 0.1)):
        for angle in (0.0, 0.9, -3.0):
            product = fr.printed_composite_product(direction, angle)
            np.testing.assert_allclose(product, np.eye(3), atol=4 * np.finfo(float).eps)
    np.testing.assert_array_equal(
        fr.printed_composite_product((0, 0, 1), 90, degrees=True), np.eye(3)
    )


def test_printed_gram_schmidt_stays_parallel_to_the_helper_and_not_perpendicular():
    c = np.array([1.0, 1.0, 1.0]) / np.sqrt(3)
    helper = np.array([1.0, 0.0, 0.0])
    printed = fr.printed_gram_schmidt(c, helper)
    np.testing.assert_allclose(np.cross(printed, helper), 0.0, atol=1e-15)
    assert abs(printed @ c) > 0.2
    corrected = fr.frame_construction(c).projection
    assert abs(corrected @ c) < 1e-15
    np.testing.assert_array_equal(fr.printed_gram_schmidt(c, (0, 1, -1)), (0, 1, -1))


def test_printed_gram_schmidt_refuses_zero_vectors():
    import pytest

    with pytest.raises(ValueError, match="v2: expected a nonzero"):
        fr.printed_gram_schmidt((1, 0, 0), (0, 0, 0))


def test_every_step_with_a_formula_has_it_in_latex_too():
    for method in fr.DECOMPOSITIONS:
        for step in fr.decompose(fr.Axis((0, 0, 0), (1, 2, 3)), 0.5, method).steps:
            assert bool(step.formula) == bool(step.formula_latex)
            assert not step.formula_latex or step.formula_latex.startswith("$")
