"""Two turns made one, and a matrix read back as an axis: the app's screw display."""

import json

import numpy as np
import pytest

import freerot as fr
from app.core.screws import parse_motion, read_motion, two_turns

Z = (0.0, 0.0, 1.0)


def test_two_turns_about_parallel_axes_make_one_turn_about_a_parallel_axis():
    # 90° about the Z line through the origin, then 90° about the Z line through (1, 0, 0):
    # p ↦ R(Rp − e1) + e1 = −p + (1, −1, 0) in the XY plane, a half turn about the Z line
    # through its fixed point (1/2, −1/2, 0).
    result = two_turns(fr.Axis((0, 0, 0), Z), 90.0, fr.Axis((1, 0, 0), Z), 90.0)
    reading = result.product
    assert reading.kind == "rotation"
    assert reading.angle_degrees == pytest.approx(180.0)
    np.testing.assert_allclose(reading.screw.axis.direction, Z, atol=1e-15)
    np.testing.assert_allclose(reading.screw.axis.point, (0.5, -0.5, 0.0), atol=1e-15)
    assert "with no slide: a rotation" in reading.summary()
    np.testing.assert_allclose(result.product.matrix, result.second @ result.first)


def test_turns_that_cancel_about_parallel_axes_make_a_translation():
    result = two_turns(fr.Axis((0, 0, 0), Z), 70.0, fr.Axis((2, 0, 0), Z), -70.0)
    reading = result.product
    assert reading.kind == "translation"
    assert reading.screw.angle == 0.0
    translation = result.product.matrix[:3, 3]
    assert reading.screw.slide == pytest.approx(np.linalg.norm(translation))
    assert "no axis of rotation" in reading.summary()


def test_half_turns_about_skew_axes_make_a_screw_with_a_slide():
    # Half turns about the X axis and about the Y line through (0, 0, 1): their product
    # is a half turn about Z with a slide of 2 along it, by hand.
    result = two_turns(fr.Axis((0, 0, 0), (1, 0, 0)), 180.0, fr.Axis((0, 0, 1), (0, 1, 0)), 180.0)
    reading = result.product
    assert reading.kind == "screw"
    assert reading.angle_degrees == pytest.approx(180.0)
    np.testing.assert_allclose(np.abs(reading.screw.axis.direction), Z, atol=1e-12)
    assert abs(reading.screw.slide) == pytest.approx(2.0)
    np.testing.assert_allclose(fr.matrix_from_screw(reading.screw), reading.matrix, atol=1e-12)
    assert "a screw motion" in reading.summary()


def test_the_product_read_back_is_the_same_motion():
    rng = np.random.default_rng(3)
    for _ in range(50):
        a = fr.Axis(rng.normal(size=3), rng.normal(size=3))
        b = fr.Axis(rng.normal(size=3), rng.normal(size=3))
        result = two_turns(a, float(rng.uniform(-180, 180)), b, float(rng.uniform(-180, 180)))
        back = fr.matrix_from_screw(result.product.screw)
        np.testing.assert_allclose(back, result.product.matrix, atol=1e-12)


@pytest.mark.parametrize(
    "text",
    [
        "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1",
        "[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]",
        "array([[1., 0., 0., 0.],\n [0., 1., 0., 0.],\n [0., 0., 1., 0.],\n [0., 0., 0., 1.]])",
        "1, 0, 0; 0, 1, 0; 0, 0, 1",
        "1 0 0 0 | 0 1 0 0 | 0 0 1 0",
    ],
)
def test_pasted_forms_of_the_identity(text):
    np.testing.assert_array_equal(parse_motion(text), np.eye(4))
    assert read_motion(parse_motion(text)).kind == "identity"


def test_r_and_t_apart_and_a_turn_found_from_them():
    motion = fr.transform_about_axis(fr.Axis((1, 2, 3), (0, 1, 1)), 40.0, degrees=True)
    r = "\n".join(" ".join(repr(float(v)) for v in row) for row in motion[:3, :3])
    t = " ".join(repr(float(v)) for v in motion[:3, 3])
    reading = read_motion(parse_motion(r, t))
    assert reading.kind == "rotation" and reading.angle_degrees == pytest.approx(40.0)
    axis = reading.screw.axis
    offset = axis.point - np.array([1.0, 2.0, 3.0])
    c = np.array([0.0, 1.0, 1.0]) / np.sqrt(2)
    np.testing.assert_allclose(offset - (offset @ c) * c, 0.0, atol=1e-12)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("1 2 3", "matrix: expected 16 numbers"),
        ("1 0 0 0 1 0 0 0 x", "matrix: expected numbers, got 'x'"),
        ("1 0 0 0 1 0 0 0 nan", "matrix: expected finite numbers"),
    ],
)
def test_text_that_is_not_a_matrix_is_refused(text, message):
    with pytest.raises(ValueError, match=message):
        parse_motion(text)


@pytest.mark.parametrize(
    ("matrix", "reason"),
    [
        (np.diag([1.0, 1.0, -1.0, 1.0]), "reflection"),
        (np.diag([2.0, 1.0, 1.0, 1.0]), "orthogonal"),
        (np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1.0]]), "bottom_row"),
    ],
)
def test_a_matrix_that_is_not_a_rigid_motion_is_refused_with_the_reason(matrix, reason):
    with pytest.raises(fr.NotRigidMotionError) as error:
        read_motion(matrix)
    assert error.value.reason == reason


def _freerot_output(*args):
    from app.core import report

    axis = fr.Axis((1, 2, 3), (0, 1, 1))
    return report.matrix_report(axis, 40.0, "closed_form", *args)


@pytest.mark.parametrize(
    ("text_format", "precision", "tolerance"),
    [("text", None, 0), ("numpy", None, 0), ("json", None, 0), ("latex", None, 1e-5)],
)
def test_every_output_of_freerot_matrix_is_read_back(text_format, precision, tolerance):
    motion = fr.transform_about_axis(fr.Axis((1, 2, 3), (0, 1, 1)), 40.0, degrees=True)
    read = parse_motion(_freerot_output(text_format, precision))
    np.testing.assert_allclose(read, motion, rtol=0, atol=tolerance)


def test_r_and_t_named_apart_are_read_together():
    motion = fr.transform_about_axis(fr.Axis((1, 2, 3), (0, 1, 1)), 40.0, degrees=True)
    text = _freerot_output("numpy")
    only_r_and_t = "\n".join(line for line in text.split("M = ")[0].splitlines()) + (
        "\nt = np.array(" + repr(list(motion[:3, 3])) + ")"
    )
    np.testing.assert_allclose(parse_motion(only_r_and_t), motion, atol=1e-15)
    document = json.dumps(
        {"rotation": motion[:3, :3].tolist(), "translation": motion[:3, 3].tolist()}
    )
    np.testing.assert_array_equal(parse_motion(document), motion)
    with pytest.raises(ValueError, match="t: expected it in the matrix's text or in its field"):
        parse_motion(only_r_and_t, "1 2 3")


@pytest.mark.parametrize(
    "text",
    [
        # numpy's print() and repr, with exponents and negative zeros.
        "[[ 1.  0.  0.  0.]\n [ 0.  0. -1.  0.]\n [ 0.  1.  0.  0.]\n [ 0.  0.  0.  1.]]",
        "array([[ 1.00000000e+00,  0.00000000e+00,  0.00000000e+00,  0.0],\n"
        "       [ 0.00000000e+00,  6.12323400e-17, -1.00000000e+00,  0.0],\n"
        "       [ 0.00000000e+00,  1.00000000e+00,  6.12323400e-17,  0.0],\n"
        "       [ 0.0, 0.0, 0.0, 1.0]], dtype=float64)",
        "M = np.array([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]])",
        # MATLAB's display, its literal, and its common factor.
        "M =\n\n     1     0     0     0\n     0     0    -1     0\n"
        "     0     1     0     0\n     0     0     0     1\n",
        "ans =\n\n   1.0e+03 *\n\n    0.0010         0         0         0\n"
        "         0         0   -0.0010         0\n         0    0.0010         0         0\n"
        "         0         0         0    0.0010\n",
        "[1 0 0 0; 0 0 -1 0; 0 1 0 0; 0 0 0 1]",
    ],
)
def test_what_numpy_and_matlab_print_is_read(text):
    quarter_turn = fr.transform_about_axis(fr.Axis((0, 0, 0), (1, 0, 0)), 90.0, degrees=True)
    np.testing.assert_allclose(parse_motion(text), quarter_turn, atol=1e-15)


def test_text_with_two_unknown_matrices_is_refused_naming_them():
    with pytest.raises(ValueError, match="matrix: expected one matrix, got several: A, B"):
        parse_motion("A = [1 0 0; 0 1 0; 0 0 1]\nB = [1 0 0; 0 1 0; 0 0 1]")
    with pytest.raises(ValueError, match="matrix: expected JSON"):
        parse_motion("{not json")


@pytest.mark.parametrize("text_format", ["text", "latex"])
@pytest.mark.parametrize(
    ("point", "direction", "degrees"),
    [((0, 0, 0), (1, 1, 0), 45), ((1, 0.5, 0), (0, 0, 1), 30), ((0, 0, 0), (2, 3, 6), 75)],
)
def test_freerots_exact_entries_are_read_back(text_format, point, direction, degrees):
    from app.core import report

    axis = fr.Axis(point, direction)
    text = report.matrix_report(axis, degrees, "closed_form", text_format, None, True, direction)
    assert "√" in text or "\\sqrt" in text
    np.testing.assert_allclose(
        parse_motion(text), fr.transform_about_axis(axis, degrees, degrees=True), atol=1e-12
    )


def test_exact_entries_typed_by_hand_and_one_that_is_not_a_number():
    read = parse_motion("(2 + √2)/4, 1/2, 0; 1/2 1 0; 0 0 3√2/4")
    np.testing.assert_allclose(read[0, :3], [(2 + 2**0.5) / 4, 0.5, 0])
    np.testing.assert_allclose(read[2, 2], 3 * 2**0.5 / 4)
    with pytest.raises(ValueError, match=r"matrix: expected numbers such as .*, got 'x'"):
        parse_motion("1/2 x 0; 0 1 0; 0 0 1")
