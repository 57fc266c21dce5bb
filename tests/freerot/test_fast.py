"""The compiled path (numba) and the numpy path agree, check the same things and say the same."""

import math

import numpy as np
import pytest

import freerot as fr
from freerot import _closed_form, _fast
from freerot._fast import numpy_only

EPS = np.finfo(np.float64).eps
N = 3 * _fast.THRESHOLD  # large enough for the compiled path, several numpy blocks

pytestmark = pytest.mark.skipif(_fast.load() is None, reason="numba is not installed")


@pytest.fixture
def batch():
    rng = np.random.default_rng(5)
    directions = rng.normal(size=(N, 3)) * rng.choice([1e-200, 1e-3, 1.0, 1e150], size=(N, 1))
    angles = rng.uniform(-10, 10, N)
    angles[:4] = (math.pi / 2, -math.pi / 2, math.pi, -math.pi)
    return directions, angles


def both(function):
    fast = function()
    with numpy_only():
        slow = function()
    return fast, slow


def test_the_backend_is_named():
    assert fr.backend().startswith("numba ")
    with numpy_only():
        assert fr.backend() == "numpy"


def test_batches_agree_to_rounding_and_are_rotations(batch):
    directions, angles = batch
    fast, slow = both(lambda: fr.matrix_from_axis_angle(directions, angles))
    # Both are a few ε from the exact matrix (test_numbers pins each within 8 ε); they
    # scale tiny and huge directions differently, and numba may fuse multiply-adds.
    np.testing.assert_allclose(fast, slow, rtol=0, atol=8 * EPS)
    for matrices in (fast, slow):
        gram = np.einsum("nji,njk->nik", matrices, matrices)
        assert np.max(np.abs(gram - np.eye(3))) <= 16 * EPS
        assert np.max(np.abs(np.linalg.det(matrices) - 1)) <= 16 * EPS
    quarter = fr.matrix_from_axis_angle(directions[:1], angles[:1])[0]
    single = fr.matrix_from_axis_angle(tuple(directions[0]), float(angles[0]))
    np.testing.assert_array_equal(quarter, single)
    np.testing.assert_array_equal(fast[2], fast[2].T)  # a half turn is exactly symmetric


def test_batches_agree_with_the_single_matrix_formula(batch):
    directions, angles = batch
    fast, slow = both(lambda: fr.matrix_from_axis_angle(directions, angles))
    for row in range(0, N, 997):
        single = fr.matrix_from_axis_angle(tuple(directions[row]), float(angles[row]))
        np.testing.assert_allclose(fast[row], single, rtol=0, atol=4 * EPS)
        np.testing.assert_allclose(slow[row], single, rtol=0, atol=4 * EPS)


@pytest.mark.parametrize(
    ("bad", "message"),
    [
        ((0.0, 0.0, 0.0), "direction: expected nonzero vectors, got a zero vector in row 5000"),
        ((np.nan, 1.0, 0.0), "direction: expected directions with finite values"),
        ((np.inf, 1.0, 0.0), "direction: expected directions with finite values"),
    ],
)
def test_both_paths_refuse_a_bad_row_with_the_same_message(batch, bad, message):
    directions, angles = batch
    directions = directions.copy()
    directions[5000] = bad
    for context in (numpy_only, lambda: __import__("contextlib").nullcontext()):
        with context(), pytest.raises(ValueError, match=message.replace("(", r"\(")):
            fr.matrix_from_axis_angle(directions, angles)


@pytest.mark.parametrize("count", [N, _fast.PARALLEL_THRESHOLD])
def test_points_agree_and_in_place_works(count):
    rng = np.random.default_rng(9)
    points = rng.normal(size=(count, 3)) * 100
    axis = fr.Axis((1.0, -2.0, 0.5), (0.3, 0.1, -1.0))
    fast, slow = both(lambda: fr.rotate_points(points, axis, 2.0))
    np.testing.assert_allclose(fast, slow, rtol=4 * EPS, atol=4 * EPS * 100)  # a few ulp
    moved = points.copy()
    assert fr.rotate_points(moved, axis, 2.0, out=moved) is moved
    np.testing.assert_array_equal(moved, fast)


@pytest.mark.parametrize("count", [N, _fast.PARALLEL_THRESHOLD])
@pytest.mark.parametrize("bad", [np.nan, np.inf, 2e300])
def test_a_bad_point_leaves_the_input_untouched_in_place(bad, count):
    rng = np.random.default_rng(2)
    points = rng.normal(size=(count, 3))
    points[count - 10, 1] = bad
    before = points.copy()
    axis = fr.Axis((0, 0, 0), (0, 0, 1))
    for context in (numpy_only, lambda: __import__("contextlib").nullcontext()):
        with context(), pytest.raises(ValueError, match="points: expected"):
            fr.rotate_points(points, axis, 1.0, out=points)
        np.testing.assert_array_equal(points, before)


def test_the_environment_can_choose_numpy(monkeypatch):
    monkeypatch.setenv("FREEROT_BACKEND", "numpy")
    assert fr.backend() == "numpy"


def test_a_bad_point_is_refused_when_writing_elsewhere_too():
    points = np.zeros((_fast.PARALLEL_THRESHOLD, 3))
    points[3, 0] = np.nan
    out = np.empty_like(points)
    with pytest.raises(ValueError, match="points: expected points with finite values"):
        fr.rotate_points(points, fr.Axis((0, 0, 0), (1, 0, 0)), 1.0, out=out)


@pytest.mark.parametrize("count", [1, 2, _closed_form._FEW, _closed_form._FEW + 1, 100])
def test_small_batches_agree_with_single_matrices_on_both_paths(count):
    rng = np.random.default_rng(count)
    directions = rng.normal(size=(count, 3))
    angles = rng.uniform(-20, 20, count)  # most of them to be reduced
    angles[0] = math.pi / 2
    for result in both(lambda: fr.matrix_from_axis_angle(directions, angles)):
        for row in range(count):
            single = fr.matrix_from_axis_angle(tuple(directions[row]), float(angles[row]))
            np.testing.assert_allclose(result[row], single, rtol=0, atol=8 * EPS)
    # Quarter turns in degrees are exact on every path: here about z, where no product of
    # two components can round.
    about_z = np.tile((0.0, 0.0, 1.0), (count, 1))
    quarter = fr.rot_z(90.0, degrees=True)
    for result in both(
        lambda: fr.matrix_from_axis_angle(about_z, np.full(count, 450.0), degrees=True)
    ):
        np.testing.assert_array_equal(result, np.broadcast_to(quarter, result.shape))


@pytest.mark.parametrize("count", [1, 5, 100])
@pytest.mark.parametrize(
    ("angle", "direction", "message"),
    [
        (math.nan, (1.0, 0.0, 0.0), "angle: expected angles with finite values"),
        (math.inf, (1.0, 0.0, 0.0), "angle: expected angles with finite values"),
        (0.5, (0.0, math.nan, 0.0), "direction: expected directions with finite values"),
        (0.5, (0.0, 0.0, 0.0), r"direction: expected nonzero vectors, got a zero vector in row"),
    ],
)
def test_small_batches_refuse_like_large_ones(count, angle, direction, message):
    directions = np.ones((count, 3))
    angles = np.zeros(count)
    directions[count - 1] = direction
    angles[count - 1] = angle
    for context in (numpy_only, lambda: __import__("contextlib").nullcontext()):
        with context(), pytest.raises(ValueError, match=message):
            fr.matrix_from_axis_angle(directions, angles)


def test_small_batches_keep_tiny_and_huge_directions():
    directions = np.array([[1e-300, 0.0, 1e-300], [0.0, 1e300, 1e300]])
    expected = [fr.matrix_from_axis_angle(row, 0.7) for row in directions]
    for result in both(lambda: fr.matrix_from_axis_angle(directions, np.full(2, 0.7))):
        np.testing.assert_allclose(result, expected, rtol=0, atol=4 * EPS)


def test_large_batches_share_the_cores_and_still_reduce_and_refuse():
    count = _fast.PARALLEL_THRESHOLD
    rng = np.random.default_rng(16)
    directions = rng.normal(size=(count, 3))
    angles = rng.uniform(-np.pi, np.pi, count)
    angles[count // 2] = 1e9  # one angle to reduce: the kernel runs again on reduced angles
    fast, slow = both(lambda: fr.matrix_from_axis_angle(directions, angles))
    np.testing.assert_allclose(fast, slow, rtol=0, atol=8 * EPS)
    single = fr.matrix_from_axis_angle(directions[count // 2], 1e9)
    np.testing.assert_allclose(fast[count // 2], single, rtol=0, atol=8 * EPS)
    directions[count - 1] = 0.0
    with pytest.raises(ValueError, match=f"got a zero vector in row {count - 1}"):
        fr.matrix_from_axis_angle(directions, angles)


_CALL_EVERY_KERNEL = """
import numpy as np
from freerot import _closed_form, _fast
kernels = _fast.load()
rows = np.ones((3, 3))
kernels.rotate_rows(rows, np.eye(3), np.zeros(3), 1e150, np.empty((3, 3)))
kernels.rotate_rows_parallel(rows, np.eye(3), np.zeros(3), 1e150, np.empty((3, 3)))
kernels.first_bad_row(rows, 1e150)
kernels.batch_matrices(rows, np.ones(3), np.empty((3, 3, 3)))
kernels.batch_matrices_parallel(rows, np.ones(3), np.empty((3, 3, 3)))
"""
# The row function that the matrix kernels call is compiled into each of them.
KERNELS = (
    "rotate_rows",
    "rotate_rows_parallel",
    "first_bad_row",
    "batch_matrices",
    "batch_matrices_parallel",
)


def test_a_second_process_loads_every_kernel_from_numbas_cache(tmp_path):
    import os
    import re
    import subprocess
    import sys

    environment = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path), "NUMBA_DEBUG_CACHE": "1"}
    environment.pop("FREEROT_BACKEND", None)

    def start():
        done = subprocess.run(
            [sys.executable, "-c", _CALL_EVERY_KERNEL],
            env=environment,
            capture_output=True,
            text=True,
            check=True,
        )
        return done.stdout + done.stderr

    start()  # compiles, and saves to the cache
    second = start()
    assert "data saved" not in second, second
    loaded = set(re.findall(r"data loaded from '[^']*_kernels\.(\w+)-\d+\.", second))
    assert loaded == set(KERNELS), second


def test_without_numba_the_numpy_code_runs_and_the_kernels_stay_unimported():
    import subprocess
    import sys

    # A None in sys.modules makes `import numba` raise ImportError, as when it is not installed.
    script = """
import sys
sys.modules["numba"] = None
import numpy as np
import freerot as fr
assert fr.backend() == "numpy", fr.backend()
matrices = fr.matrix_from_axis_angle(np.ones((3000, 3)), np.full(3000, 0.5))
assert matrices.shape == (3000, 3, 3)
assert "freerot._kernels" not in sys.modules
"""
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
