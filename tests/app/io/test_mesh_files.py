"""The safe loader: every format reads, and every broken file ends in a mesh or a clear error."""

import os
import signal
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import psutil
import pytest

from app.io import mesh_files
from app.io.mesh_files import ModelLoadError, read_mesh
from app.io.mesh_reader import write_result
from tests.app.io.fuzz_cases import FORMATS, cases, write_valid

ROOT = Path(__file__).resolve().parents[3]


def reader_children(ignore: int | None = None) -> list[int]:
    """Process ids of this process's mesh reader children still alive (not other runs').

    ``ignore`` is a reader waiting for the next file, which is meant to stay.
    """
    found = []
    for child in psutil.Process().children(recursive=True):
        try:
            if child.pid != ignore and any(
                "app.io.mesh_reader" in part for part in child.cmdline()
            ):
                found.append(child.pid)
        except (psutil.NoSuchProcess, psutil.ZombieProcess):
            continue
    return found


@pytest.mark.parametrize("kind", FORMATS)
def test_every_supported_format_reads(tmp_path, kind):
    mesh = read_mesh(write_valid(kind, tmp_path))
    assert mesh.n_points == 74 and mesh.n_cells == 144
    assert mesh.is_all_triangles


def test_every_broken_file_ends_in_a_mesh_or_a_clear_error(tmp_path):
    all_cases = list(cases(tmp_path))
    assert len({kind for kind, _, _ in all_cases}) == len(FORMATS)

    def outcome(case):
        _, _, path = case
        try:
            return read_mesh(path)
        except ModelLoadError as error:
            return error

    with ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(outcome, all_cases))
    crashed = 0
    for (kind, name, path), result in zip(all_cases, results, strict=True):
        if isinstance(result, ModelLoadError):
            message = str(result)
            assert message.startswith(path.name + ": ") and "\n" not in message, message
            crashed += "reader crashed" in message
            assert name != "valid", message
        else:
            points = np.asarray(result.points)
            assert np.isfinite(points).all(), (kind, name)
            faces = np.asarray(result.faces).reshape(-1, 4)[:, 1:]
            assert faces.min() >= 0 and faces.max() < len(points), (kind, name)
    assert crashed > 0, "some files crash VTK's readers; here they crashed only the child"
    assert not reader_children()


@pytest.mark.parametrize(
    ("content", "name", "message"),
    [
        (None, "missing.stl", "missing.stl: no such file"),
        (b"solid x\nendsolid x\n", "part.3ds", "part.3ds: unsupported format, expected one of"),
        (b"", "empty.ply", "empty.ply: the file is empty"),
    ],
)
def test_what_need_not_reach_the_reader_is_refused_at_once(tmp_path, content, name, message):
    path = tmp_path / name
    if content is not None:
        path.write_bytes(content)
    with pytest.raises(ModelLoadError, match=message.replace(".", r"\.")):
        read_mesh(path)


def test_size_and_time_limits(tmp_path, monkeypatch):
    path = write_valid("ply-binary", tmp_path)
    monkeypatch.setattr(mesh_files, "MAX_FILE_BYTES", 100)
    with pytest.raises(
        ModelLoadError, match=r"too large, expected at most 100 bytes, got 3.8\d* KiB"
    ):
        read_mesh(path)
    monkeypatch.setattr(mesh_files, "MAX_FILE_BYTES", 1 << 30)
    monkeypatch.setattr(mesh_files, "TIME_LIMIT_SECONDS", 0.01)
    with pytest.raises(ModelLoadError, match=r"too slow to read, stopped after 0.01 s"):
        read_mesh(path)
    assert not reader_children(), "the stopped child is gone"


def test_the_checks_on_the_childs_arrays(tmp_path):
    result = tmp_path / mesh_files.RESULT_FILE
    points = np.zeros((3, 3))
    write_result(result, points=points, triangles=np.array([[0, 1, 3]]))
    with pytest.raises(
        ModelLoadError, match="malformed at triangle 0: vertex 3 is not among the 3"
    ):
        mesh_files.mesh_from_result(result, "x.ply")
    write_result(
        result,
        points=np.array([[0, 0, 0], [1, np.nan, 0], [0, 1, 0]]),
        triangles=np.array([[0, 1, 2]]),
    )
    with pytest.raises(
        ModelLoadError, match="malformed at point 1: coordinates that are not finite"
    ):
        mesh_files.mesh_from_result(result, "x.ply")
    write_result(
        result,
        points=np.array([[0, 0, 0], [1, 0, 0], [0, 3e9, 0]]),
        triangles=np.array([[0, 1, 2]]),
    )
    with pytest.raises(
        ModelLoadError,
        match=r"point 2 has a coordinate of 3e\+09; expected coordinates within ±1e\+09",
    ):
        mesh_files.mesh_from_result(result, "x.ply")
    write_result(result, points=points.astype(np.float32), triangles=np.array([[0, 1, 2]]))
    with pytest.raises(ModelLoadError, match=r"expected points of shape \(N, 3\)"):
        mesh_files.mesh_from_result(result, "x.ply")
    result.write_bytes(b"not the child's arrays")
    with pytest.raises(ModelLoadError, match=r"x.ply: unreadable"):
        mesh_files.mesh_from_result(result, "x.ply")
    write_result(result, points=points, triangles=np.array([[0, 1, 2]]))
    result.write_bytes(result.read_bytes()[:-4])
    with pytest.raises(ModelLoadError, match=r"x.ply: unreadable \(its arrays are cut short\)"):
        mesh_files.mesh_from_result(result, "x.ply")
    with open(result, "wb") as stream:
        np.save(stream, np.array([None, "text"], dtype=object), allow_pickle=True)
    with pytest.raises(ModelLoadError, match=r"unreadable .record points holds Python objects"):
        mesh_files.mesh_from_result(result, "x.ply")
    assert os.path.exists(result)


def test_the_childs_records_are_read_back_by_their_place(tmp_path):
    result = tmp_path / mesh_files.RESULT_FILE
    corners = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    faces = np.array([[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]])
    write_result(
        result,
        points=corners,
        triangles=faces,
        display_points=corners[:3] * 2,
        display_triangles=faces[:1],
        faint_points=corners[:3] * 3,
        faint_triangles=faces[:1],
    )
    mesh = mesh_files.mesh_from_result(result, "x.ply")
    np.testing.assert_array_equal(mesh.points, corners)
    for copy, scale in (("display", 2), ("faint", 3)):
        light = mesh_files.display_from_result(result, "x.ply", copy)
        np.testing.assert_array_equal(light.points, corners[:3] * scale)
        assert light.n_cells == 1
    write_result(result, points=corners, triangles=faces)
    assert mesh_files.display_from_result(result, "x.ply") is None
    with pytest.raises(ValueError, match="expected the first of"):
        write_result(result, points=corners, display_points=corners)


def test_the_child_writes_a_lighter_copy_above_the_display_limit(tmp_path):
    import pyvista as pv

    source = tmp_path / "ball.ply"
    ball = pv.Sphere(theta_resolution=60, phi_resolution=60)
    ball.save(source)
    target, log = tmp_path / "out.arrays", tmp_path / "log"
    child = mesh_files.start_reader(source, target, log, display_limit=500)
    assert child.wait(timeout=mesh_files.TIME_LIMIT_SECONDS) == 0, log.read_text()
    mesh_files.release_reader(child)
    full = mesh_files.mesh_from_result(target, "ball.ply")
    light = mesh_files.display_from_result(target, "ball.ply")
    assert full.n_cells == ball.n_cells and light is not None
    assert 300 <= light.n_cells <= 500
    # The clustered points are means of the sphere's points: inside it, near its surface.
    radii = np.linalg.norm(light.points, axis=1)
    assert radii.max() <= 0.5 + 1e-9 and radii.min() > 0.4
    # The ghosts' copy of the lighter copy, a quarter of its size, made by the child too.
    faint = mesh_files.display_from_result(target, "ball.ply", "faint")
    assert faint is not None and 60 <= faint.n_cells <= 500 // 4
    assert np.linalg.norm(faint.points, axis=1).max() <= 0.5 + 1e-9
    child = mesh_files.start_reader(source, target, log, display_limit=10**6)
    assert child.wait(timeout=mesh_files.TIME_LIMIT_SECONDS) == 0
    mesh_files.release_reader(child)
    assert mesh_files.display_from_result(target, "ball.ply") is None, "light enough already"
    assert mesh_files.display_from_result(target, "ball.ply", "faint") is None


def test_a_bad_display_limit_is_a_usage_error(tmp_path):
    from app.io import mesh_reader

    source = write_valid("stl", tmp_path)
    assert mesh_reader.main([str(source), str(tmp_path / "o.arrays"), "--display-limit", "x"]) == 2
    assert not (tmp_path / "o.arrays").exists()


def test_lighter_keeps_within_the_limit_and_the_bounds():
    import pyvista as pv

    from app.io.mesh_reader import lighter

    ball = pv.ParametricTorus(u_res=200, v_res=120).triangulate()
    points, triangles = np.asarray(ball.points), ball.regular_faces
    assert len(triangles) > 40_000
    merged, kept = lighter(points, triangles, 5_000)
    assert 0.6 * 5_000 <= len(kept) <= 5_000
    assert kept.min() >= 0 and kept.max() < len(merged)
    assert (merged.min(axis=0) >= points.min(axis=0) - 1e-12).all()
    assert (merged.max(axis=0) <= points.max(axis=0) + 1e-12).all()
    assert len(np.unique(np.sort(kept, axis=1), axis=0)) == len(kept), "no triangle twice"
    assert (kept[:, 0] != kept[:, 1]).all() and (kept[:, 1] != kept[:, 2]).all()
    same_points, same = lighter(points, triangles, len(triangles))
    assert len(same_points) == len(points) and len(same) == len(triangles)
    with pytest.raises(ValueError, match="limit: expected at least 1 triangle, got 0"):
        lighter(points, triangles, 0)


def test_the_lighter_copy_keeps_both_sides_of_a_wall_thinner_than_its_cells():
    import pyvista as pv

    from app.io.mesh_reader import lighter

    outer = pv.Sphere(radius=1.0, theta_resolution=80, phi_resolution=80)
    inner = pv.Sphere(radius=0.9, theta_resolution=80, phi_resolution=80)
    count = len(outer.points)
    points = np.vstack((outer.points, inner.points))
    # The inner side faces the hollow: its triangles turn the other way.
    triangles = np.vstack((outer.regular_faces, inner.regular_faces[:, ::-1] + count))
    light_points, light_triangles = lighter(points, triangles, 600)
    assert 0.6 * 600 <= len(light_triangles) <= 600
    radii = np.linalg.norm(light_points, axis=1)
    # Each point is a mean of one side's vertices, on that side: none half-way, where
    # a mixed cell's mean would fall and make the jagged surface drawn as dark specks.
    assert np.minimum(abs(radii - 1.0), abs(radii - 0.9)).max() < 0.03
    corners = light_points[light_triangles]
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    outward = np.einsum("ij,ij->i", normals, corners.mean(axis=1)) > 0
    on_outer = np.linalg.norm(corners.mean(axis=1), axis=1) > 0.95
    # Clustering turns over a few thin triangles anywhere; a merged wall, half of them.
    assert (outward != on_outer).mean() < 0.2, "each side still faces its own way"


def test_a_model_with_a_coordinate_of_300_digits_is_refused_with_the_limit(tmp_path):
    # Finite in double precision, past single precision: the scene could not place or draw it.
    path = tmp_path / "far.obj"
    huge = "1" + "0" * 300
    path.write_text(f"v 0 0 0\nv 1 0 0\nv 0 {huge} 0\nf 1 2 3\n")
    with pytest.raises(ModelLoadError, match=r"far.obj: point 2 has a coordinate of 1e\+300"):
        read_mesh(path)


def test_a_strip_that_no_grid_keeps_gets_no_lighter_copy_and_is_refused_as_flat(tmp_path):
    import pyvista as pv

    from app.io.mesh_reader import lighter

    # 50 000 triangles with their corners on one line: every clustering grid merges each
    # one's corners, so a lighter copy would draw nothing: the child writes the model alone,
    # which the window refuses, since a face on a line draws nothing either.
    count = 50_000
    points = np.column_stack(
        (np.arange(count + 2) * 1e-3, np.zeros(count + 2), np.zeros(count + 2))
    )
    triangles = np.column_stack(
        (np.arange(count), np.arange(1, count + 1), np.arange(2, count + 2))
    )
    same_points, same = lighter(points, triangles, 40_000)
    assert len(same) == count and len(same_points) == len(points)
    path = tmp_path / "strip.ply"
    pv.PolyData.from_regular_faces(points, triangles).save(path)
    target, log = tmp_path / mesh_files.RESULT_FILE, tmp_path / "reader.log"
    child = mesh_files.start_reader(path, target, log, 40_000)
    assert child.wait(timeout=60) == 0, log.read_text()
    mesh_files.release_reader(child)
    assert mesh_files.display_from_result(target, "strip.ply") is None, "the model alone"
    with pytest.raises(ModelLoadError, match=f"none of its {count} faces has an area"):
        mesh_files.mesh_from_result(target, "strip.ply")


def write_big_stl(path, triangles=2_000_000):
    """A binary STL of scattered triangles, 100 MB by default: seconds for VTK to read."""
    records = np.zeros(triangles, dtype=[("normal", "<f4", 3), ("corners", "<f4", 9), ("a", "<u2")])
    records["corners"] = np.random.default_rng(5).random((triangles, 9), dtype=np.float32)
    with open(path, "wb") as stream:
        stream.write(bytes(80) + np.uint32(triangles).tobytes())
        stream.write(records.tobytes())
    return path


def until(condition, seconds):
    """Whether ``condition()`` holds within ``seconds``, looked at every 20 ms."""
    deadline = time.monotonic() + seconds
    while not condition():
        if time.monotonic() > deadline:
            return False
        time.sleep(0.02)
    return True


def ended(pid):
    """Whether the process has ended (a zombie waits only for its new parent to reap it)."""
    try:
        return psutil.Process(pid).status() == psutil.STATUS_ZOMBIE
    except psutil.NoSuchProcess:
        return True


def reading_child(parent, model):
    """The pid of ``parent``'s child while it has ``model`` open, else None."""
    for child in psutil.Process(parent).children():
        try:
            if any(opened.path == str(model) for opened in child.open_files()):
                return child.pid
        except psutil.Error:
            continue
    return None


@pytest.mark.skipif(sys.platform == "win32", reason="SIGKILL")
def test_a_parent_killed_mid_read_leaves_no_reader_and_no_folder(tmp_path):
    model = write_big_stl(tmp_path / "big.stl")
    temporary = tmp_path / "tmp"
    temporary.mkdir()
    script = "import sys; from app.io.mesh_files import read_mesh; read_mesh(sys.argv[1])"
    app = subprocess.Popen(
        [sys.executable, "-c", script, str(model)],
        cwd=ROOT,
        env={**os.environ, "TMPDIR": str(temporary)},
    )
    try:
        assert until(lambda: reading_child(app.pid, model) is not None, 60), "VTK reads"
        reader = reading_child(app.pid, model)
        (folder,) = temporary.glob("freerot-mesh-*")
        assert folder.name.startswith(f"freerot-mesh-{app.pid}-") and not ended(reader)
        app.send_signal(signal.SIGKILL)
        app.wait()
        # The bound: the child and its 100 MB read's folder gone 2 s after the parent.
        assert until(lambda: ended(reader) and not folder.exists(), 2.0), (
            f"reader {reader} ended: {ended(reader)}; left: {list(temporary.rglob('*'))}"
        )
    finally:
        app.kill()
        app.wait()


def test_only_the_folders_of_ended_processes_are_removed_at_the_next_start(tmp_path):
    finished = subprocess.run(
        [sys.executable, "-c", "import os; print(os.getpid())"],
        capture_output=True,
        text=True,
        check=True,
    )
    gone = int(finished.stdout)
    running = subprocess.Popen(
        [sys.executable, "-c", "import sys; sys.stdin.read()"], stdin=subprocess.PIPE
    )
    stale = tmp_path / f"freerot-mesh-{gone}-crashed"
    (stale / "work-x").mkdir(parents=True)
    (stale / mesh_files.RESULT_FILE).write_bytes(bytes(1000))
    another = tmp_path / f"freerot-mesh-{running.pid}-running"
    mine = tmp_path / f"freerot-mesh-{os.getpid()}-mine"
    unknown = tmp_path / "freerot-mesh-a1b2c3"  # no owner in its name: kept
    kept = tmp_path / "kept"
    for folder in (another, mine, unknown, kept):
        folder.mkdir()
    (kept / "notes.txt").write_text("mine")
    link = tmp_path / f"freerot-mesh-{gone}-link"
    link.symlink_to(kept, target_is_directory=True)
    try:
        assert mesh_files.remove_stale_folders(tmp_path) == [stale]
    finally:
        running.stdin.close()
        running.wait()
    assert not stale.exists()
    assert another.is_dir() and mine.is_dir() and unknown.is_dir()
    assert link.is_symlink() and (kept / "notes.txt").read_text() == "mine"


def test_a_reader_with_no_pipe_on_stdin_reads_all_the_same(tmp_path):
    # A bundle without a console may give the child no stdin: nothing to watch, no reason to end.
    model = write_valid("stl", tmp_path)
    target = tmp_path / mesh_files.RESULT_FILE
    command = mesh_files.reader_command(model, target)
    assert mesh_files.mesh_reader.WATCH_FLAG in command
    done = subprocess.run(command, stdin=subprocess.DEVNULL, capture_output=True, check=False)
    assert done.returncode == 0, done.stderr
    assert mesh_files.mesh_from_result(target, model.name).n_cells == 144


def test_a_text_file_named_as_a_model_is_told_with_the_right_article(tmp_path):
    # A password file linked as a model: text, which VTK's OBJ reader takes for no points.
    path = tmp_path / "part.obj"
    path.write_text("root:x:0:0:root:/root:/bin/bash\nuser:x:1000:1000::/home/user:/bin/sh\n")
    with pytest.raises(ModelLoadError) as refused:
        read_mesh(path)
    message = str(refused.value)
    assert "check that it is an OBJ file" in message, message
