"""Where a lesson puts the axis items: bounds and the vertex farthest from the axis."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from app.core.lesson import Lesson
from app.core.placement import Vertices, bounds, placement


def _float64_search(points, u, c):
    relative = points.astype(np.float64) - u
    heights = relative @ c
    return int(np.argmax(np.einsum("ij,ij->i", relative, relative) - heights**2))


def _axis(rng, scale):
    c = rng.normal(size=3)
    return rng.normal(size=3) * scale, c / np.linalg.norm(c)


@settings(max_examples=60, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    exponent=st.floats(-3, 4),
    shape=st.sampled_from(["cloud", "needle", "lattice", "far axis"]),
    dtype=st.sampled_from([np.float32, np.float64]),
)
def test_the_float32_search_finds_the_vertex_a_float64_search_finds(seed, exponent, shape, dtype):
    rng = np.random.default_rng(seed)
    scale = 10.0**exponent
    count = int(rng.integers(4096, 20000))
    u, c = _axis(rng, scale)
    if shape == "needle":
        # Nearly on the axis: the distances are tiny beside |p − u|, where float32 loses most.
        along = np.outer(rng.normal(size=count) * scale, c)
        points = along + u + rng.normal(size=(count, 3)) * scale * 1e-5
    elif shape == "lattice":
        # Many vertices at exactly the same distance: the first of them is the answer.
        points = rng.integers(-3, 4, size=(count, 3)) * scale
    else:
        points = rng.normal(size=(count, 3)) * scale
    if shape == "far axis":
        u = u * 1000.0
    points = points.astype(dtype)
    assert Vertices(points).farthest(u, c) == _float64_search(points, u, c)


def test_a_sphere_about_a_diameter_gives_a_point_on_its_equator():
    import pyvista as pv

    points = np.asarray(pv.Sphere(radius=50.0, theta_resolution=200, phi_resolution=101).points)
    assert points.dtype == np.float32 and len(points) > 4096
    u, c = np.zeros(3), np.array([0.0, 0.0, 1.0])
    index = Vertices(points).farthest(u, c)
    assert index == _float64_search(points, u, c)
    assert abs(points[index, 2]) < 1e-6 * 50


def test_bounds_are_the_coordinates_themselves():
    rng = np.random.default_rng(3)
    points = rng.normal(size=(1000, 3)).astype(np.float32)
    low, high = bounds(points)
    assert low.dtype == high.dtype == np.float64
    np.testing.assert_array_equal(low, points.min(axis=0))
    np.testing.assert_array_equal(high, points.max(axis=0))


@pytest.mark.parametrize("shape", [(0, 3), (5, 2), (3,)])
def test_vertices_of_the_wrong_shape_are_refused(shape):
    with pytest.raises(ValueError, match=r"expected vertices of shape \(N, 3\) with N ≥ 1"):
        bounds(np.zeros(shape))
    with pytest.raises(ValueError, match=r"got shape"):
        Vertices(np.zeros(shape)).farthest(np.zeros(3), np.array([0.0, 0.0, 1.0]))


def test_the_orbit_point_is_the_farthest_vertex_unless_the_lesson_names_one():
    points = np.array([[0.0, 0.0, 0.0], [3.0, 0.0, 1.0], [0.0, 2.0, 5.0]])
    lesson = Lesson(point=(0.0, 0.0, 0.0), direction=(0.0, 0.0, 1.0))
    place = placement(points, lesson)
    np.testing.assert_array_equal(place.farthest, [3.0, 0.0, 1.0])
    np.testing.assert_array_equal(place.orbit_point, place.farthest)
    named = placement(points, Lesson(point=(0, 0, 0), direction=(0, 0, 1), orbit_point=(0, 2, 5)))
    np.testing.assert_array_equal(named.orbit_point, [0.0, 2.0, 5.0])
    np.testing.assert_array_equal(named.farthest, [3.0, 0.0, 1.0])


@pytest.mark.parametrize("far", [1e20, 1e300])
def test_coordinates_past_single_precision_are_searched_in_double(far):
    rng = np.random.default_rng(5)
    points = rng.normal(size=(5000, 3))
    points[17] = (far, 0.0, 0.0)
    u, c = np.zeros(3), np.array([0.0, 0.0, 1.0])
    assert Vertices(points).farthest(u, c) == 17


@pytest.mark.parametrize(
    ("offset", "far"),
    [(0.0, False), (10.0, False), (49.0, False), (51.0, True), (3000.0, True)],
)
def test_a_model_is_far_from_the_axis_beyond_fifty_of_its_radii(offset, far):
    # A cube of radius √3 about (offset, 0, 0), and the Z axis through the origin.
    corners = np.array([(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    points = corners + (offset * np.sqrt(3), 0.0, 0.0)
    place = placement(points, Lesson(point=(0, 0, 0), direction=(0, 0, 1), angle=30))
    assert place.distance == pytest.approx(offset * np.sqrt(3))
    assert place.far_from_axis is far


def test_the_kept_farthest_answer_serves_its_own_axis_alone():
    points = np.random.default_rng(7).normal(size=(5000, 3))
    kept = Vertices(points)
    axes = [(np.zeros(3), np.array([0.0, 0.0, 1.0])), (np.ones(3), np.array([1.0, 0.0, 0.0]))]
    for u, c in axes + axes[::-1]:
        assert kept.farthest(u, c) == Vertices(points).farthest(u, c)
    assert Vertices(points).farthest(*axes[0]) != Vertices(points).farthest(*axes[1])


def _screen(camera, view_angle, view, points):
    """Where a perspective camera puts ``points`` on a view of ``view`` pixels, shape (N, 2)."""
    position, focal, up = (np.asarray(v, dtype=float) for v in camera)
    back = (position - focal) / np.linalg.norm(position - focal)
    right = np.cross(up, back)
    relative = points - position
    depth = -(relative @ back)
    slope = np.tan(np.radians(view_angle) / 2)
    width, height = view
    x = (relative @ right) / (depth * slope) * height / 2 + width / 2
    y = (relative @ up) / (depth * slope) * height / 2 + height / 2
    return np.column_stack((x, y))


def test_a_fit_below_a_caption_keeps_every_point_under_it_and_in_view():
    from app.core.placement import fit_below

    points = np.random.default_rng(2).normal(size=(200, 3)) * (1.0, 1.0, 3.0)
    towards = np.array([2.6, -3.4, 2.2]) / np.linalg.norm([2.6, -3.4, 2.2])
    up = np.array([0.0, 0.0, 1.0]) - towards[2] * towards
    up /= np.linalg.norm(up)
    view, top = (1024.0, 768.0), 200.0
    camera, _ = fit_below(points, towards, up, 30.0, view, top)
    xy = _screen(camera, 30.0, view, points)
    assert xy[:, 1].max() <= view[1] - top and xy[:, 1].min() >= 0
    assert xy[:, 0].min() >= 0 and xy[:, 0].max() <= view[0]
    # And it fills the band: the points reach within a tenth of its top or of its sides.
    assert xy[:, 1].max() > 0.9 * (view[1] - top) or np.ptp(xy[:, 0]) > 0.8 * view[0]
    plain, _ = fit_below(points, towards, up, 30.0, view, 0.0)
    assert _screen(plain, 30.0, view, points)[:, 1].max() > view[1] - top, "without, it would"


@pytest.mark.parametrize("method", ["composite", "frame"])
@pytest.mark.parametrize("direction", [(1.0, 1.0, 1.0), (1.0, 0.0, 0.0), (0.2, -0.5, 0.3)])
def test_swept_corners_hold_the_framed_corners_at_every_angle(
    method: str, direction: tuple[float, float, float]
) -> None:
    from app.core.placement import model_matrix, step_corners, swept_corners

    corners = np.array([(x, y, z) for x in (-1.0, 2.0) for y in (0.0, 1.0) for z in (3.0, 4.0)])
    directions = np.random.default_rng(3).normal(size=(200, 3))
    steps = 7 if method == "composite" else 5
    for step in range(steps + 1):
        lesson = Lesson(point=(1.0, -2.0, 0.5), direction=direction, method=method, step=step)
        lesson = lesson.replace(fraction=0.4 if step % 2 else 1.0)
        swept = swept_corners(corners, lesson)
        assert swept is not None
        # A hull holds a point set when it reaches at least as far in every direction.
        reach = (swept @ directions.T).max(axis=0)
        for angle in np.linspace(-180.0, 180.0, 61):
            turned = lesson.replace(angle=float(angle))
            shown = model_matrix(turned)
            framed = np.vstack(
                (
                    corners @ shown[:3, :3].T + shown[:3, 3],
                    step_corners(corners, turned, np.zeros(3), 1e9),
                )
            )
            assert np.all((framed @ directions.T).max(axis=0) <= reach + 1e-9), (step, angle)
