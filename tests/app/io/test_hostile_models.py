"""Model files from strangers: refused at once with a reason that says what to do, or loaded.

Across modules: ``app.io.mesh_files``' checks, ``app.io.gltf_check`` and the
reader child of ``app.io.mesh_reader``.
"""

import json
import os
import pwd
import re
import signal
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import pyvista as pv

from app.io import mesh_files
from app.io.gltf_check import GltfRefused, check_gltf
from app.io.mesh_files import ModelLoadError, read_mesh
from app.io.mesh_reader import write_result
from tests.app.io.fuzz_cases import write_valid

ROOT = Path(__file__).resolve().parents[3]


def gltf(folder: Path, uri: str = "mesh.bin", stride: int | None = None, name="model.gltf"):
    """A triangle whose buffer is the file ``uri``, with an optional byteStride."""
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], dtype=np.float32)
    indices = np.array([0, 1, 2], dtype=np.uint32)
    data = points.tobytes() + indices.tobytes()
    (folder / "mesh.bin").write_bytes(data)
    view = {"buffer": 0, "byteOffset": 0, "byteLength": points.nbytes}
    if stride is not None:
        view["byteStride"] = stride
    document = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": len(data), "uri": uri}],
        "bufferViews": [
            view,
            {"buffer": 0, "byteOffset": points.nbytes, "byteLength": indices.nbytes},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5125, "count": 3, "type": "SCALAR"},
        ],
    }  # fmt: skip
    path = folder / name
    path.write_text(json.dumps(document), encoding="utf-8")
    return path


def test_a_link_named_as_another_format_is_read_as_the_format_its_name_says(tmp_path):
    # The name the user chose picks the reader: a link named .obj to a glTF whose buffer
    # lies outside its folder is read as an OBJ, which follows no URI, never as the glTF.
    inner = tmp_path / "inner"
    inner.mkdir()
    gltf(tmp_path, name="beside.gltf")  # ../mesh.bin from inner: a triangle to be read
    gltf(inner, uri="../mesh.bin", name="evil.gltf")
    (inner / "model.obj").symlink_to("evil.gltf")
    with pytest.raises(ModelLoadError, match=r"^model\.obj: the file holds no points; .* OBJ"):
        read_mesh(inner / "model.obj")


def test_a_gltf_with_its_buffer_beside_it_loads(tmp_path):
    mesh = read_mesh(gltf(tmp_path))
    assert mesh.n_points == 3 and mesh.n_cells == 1


@pytest.mark.parametrize(
    ("uri", "reason"),
    [
        ("../secret.bin", "got one that leaves it ('..')"),
        ("parts/../../secret.bin", "got one that leaves it ('..')"),
        ("%2e%2e/secret.bin", "got one that leaves it ('..')"),
        ("%252e%252e/secret.bin", "got one that leaves it ('..')"),
        ("/etc/passwd", "got an absolute path"),
        ("file:///etc/passwd", "got a URI with a scheme"),
        ("FILE:mesh.bin", "got a URI with a scheme"),
        ("http://example.com/mesh.bin", "got a URI with a scheme"),
        ("C:/Windows/win.ini", "got a URI with a scheme"),
        ("..\\secret.bin", "got an absolute path or a backslash"),
        ("missing.bin", "no such file"),
    ],
)
def test_a_gltf_uri_outside_its_folder_is_refused_naming_it(tmp_path, uri, reason):
    folder = tmp_path / "model"
    folder.mkdir()
    (tmp_path / "secret.bin").write_bytes(bytes(64))
    with pytest.raises(GltfRefused) as caught:
        check_gltf(gltf(folder, uri), 1000)
    message = str(caught.value)
    assert message.startswith(f"buffers[0].uri {uri!r}"[:40]) and reason in message, message


def test_a_gltf_link_out_of_its_folder_and_a_device_are_refused(tmp_path):
    folder = tmp_path / "model"
    folder.mkdir()
    (tmp_path / "secret.bin").write_bytes(bytes(64))
    os.symlink(tmp_path / "secret.bin", folder / "link.bin")
    with pytest.raises(GltfRefused, match="got a link that points outside it"):
        check_gltf(gltf(folder, "link.bin"), 1000)
    if hasattr(os, "mkfifo"):
        os.mkfifo(folder / "pipe.bin")
        with pytest.raises(GltfRefused, match="expected a regular file, got a FIFO"):
            check_gltf(gltf(folder, "pipe.bin"), 1000)


def test_the_reader_refuses_a_gltf_reaching_outside_before_vtk_opens_it(tmp_path):
    folder = tmp_path / "model"
    folder.mkdir()
    with pytest.raises(ModelLoadError) as caught:
        read_mesh(gltf(folder, "file:///etc/passwd"))
    assert str(caught.value).startswith("model.gltf: buffers[0].uri 'file:///etc/passwd'")


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda d: d["bufferViews"][0].update(byteStride=-12), "byteStride: expected a multiple"),
        (lambda d: d["bufferViews"][0].update(byteStride=4), "byteStride 4 is less than"),
        (lambda d: d["bufferViews"][0].update(byteOffset=-4), "byteOffset: expected a whole"),
        (lambda d: d["bufferViews"][1].update(byteLength=4000), "do not fit buffer 0"),
        (lambda d: d["accessors"][0].update(count=4), "4 elements from byte 0 need 48 bytes"),
        (lambda d: d["accessors"][0].update(byteOffset=2**40), "need"),
        (lambda d: d["accessors"][0].update(count=2**31), "count: expected at most 3000"),
        (lambda d: d["accessors"][0].update(bufferView=7), "bufferView: expected one of"),
        (lambda d: d["buffers"][0].update(byteLength=10**6), "declares 1000000 bytes, got only"),
        (
            lambda d: d["buffers"][0].update(uri="data:application/octet-stream;base64,AAAA"),
            "declares 48 bytes, got only 3",
        ),
    ],
)
def test_a_gltf_whose_sizes_do_not_fit_its_buffer_is_refused(tmp_path, change, message):
    path = gltf(tmp_path)
    document = json.loads(path.read_text(encoding="utf-8"))
    change(document)
    path.write_text(json.dumps(document), encoding="utf-8")
    with pytest.raises(GltfRefused, match=message.replace("(", r"\(")):
        check_gltf(path, 1000)


def test_a_glb_is_checked_from_its_chunks(tmp_path):
    folder = tmp_path / "glb"
    folder.mkdir()
    document = json.loads(gltf(folder).read_text(encoding="utf-8"))
    data = (folder / "mesh.bin").read_bytes()
    del document["buffers"][0]["uri"]
    document["bufferViews"][0]["byteStride"] = -12
    text = json.dumps(document).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text
    body += struct.pack("<II", len(data), 0x004E4942) + data
    path = folder / "model.glb"
    path.write_bytes(b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body)
    with pytest.raises(GltfRefused, match=r"bufferViews\[0\].byteStride"):
        check_gltf(path, 1000)
    document["bufferViews"][0]["byteStride"] = 12
    path.write_bytes(path.read_bytes().replace(b"-12", b"12 "))
    check_gltf(path, 1000)


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="this system cannot make a FIFO")
def test_a_fifo_a_device_and_a_folder_named_as_models_are_refused_at_once(tmp_path):
    os.mkfifo(tmp_path / "pipe.stl")
    with pytest.raises(ModelLoadError, match=r"^pipe.stl: expected a regular file, got a FIFO"):
        read_mesh(tmp_path / "pipe.stl")
    os.symlink("/dev/zero", tmp_path / "zero.ply")
    with pytest.raises(ModelLoadError, match=r"zero.ply: expected a regular file, got a character"):
        read_mesh(tmp_path / "zero.ply")
    (tmp_path / "folder.obj").mkdir()
    with pytest.raises(ModelLoadError, match=r"folder.obj: expected a regular file, got a folder"):
        read_mesh(tmp_path / "folder.obj")


def test_a_5000_character_name_is_one_line(tmp_path):
    with pytest.raises(ModelLoadError) as caught:
        read_mesh(tmp_path / ("m" * 5000 + ".stl"))
    message = str(caught.value)
    assert "the name is too long" in message and len(message) < 200 and "\n" not in message


def test_names_that_are_not_utf8_or_hold_a_newline_load(tmp_path):
    valid = write_valid("obj", tmp_path)
    odd = os.fsdecode(os.fsencode(tmp_path) + b"/caf\xe9 \xff.obj")
    os.rename(valid, odd)
    assert read_mesh(odd).n_points == 74
    newline = tmp_path / "two\nlines.stl"
    write_valid("stl-binary", tmp_path).rename(newline)
    assert read_mesh(newline).n_cells == 144
    newline.write_bytes(b"not an stl at all" * 10)
    with pytest.raises(ModelLoadError) as caught:
        read_mesh(newline)
    assert str(caught.value).startswith("two\\nlines.stl: ") and "\n" not in str(caught.value)


def test_a_short_ply_declaring_10_million_vertices_is_refused_from_its_header(tmp_path):
    path = tmp_path / "liar.ply"
    path.write_bytes(
        b"ply\nformat binary_little_endian 1.0\nelement vertex 10000000\nproperty float x\n"
        b"property float y\nproperty float z\nelement face 1\nproperty list uchar int "
        b"vertex_indices\nend_header\n" + bytes(40)
    )
    with pytest.raises(ModelLoadError, match="header declares '10000000 vertex, 1 face', which"):
        read_mesh(path)
    path.write_bytes(path.read_bytes().replace(b"10000000", b"30000000"))
    with pytest.raises(ModelLoadError, match="30000000 vertices, expected at most 20000000"):
        read_mesh(path)


# XML allows either quote, and spaces inside them.
@pytest.mark.parametrize("count", [b'"25000000"', b"' 25000000 '"])
def test_a_compressed_vtp_declaring_more_than_the_cap_is_refused_before_it_inflates(
    tmp_path, count
):
    path = tmp_path / "bomb.vtp"
    pv.Sphere().save(path)
    text = path.read_bytes()
    path.write_bytes(text.replace(b'NumberOfPoints="842"', b"NumberOfPoints=" + count))
    with pytest.raises(ModelLoadError, match="declares 25000000 points, expected at most 2000"):
        read_mesh(path)


def test_the_window_checks_the_mesh_it_receives_before_loading_it(tmp_path):
    result = tmp_path / mesh_files.RESULT_FILE
    header = {"descr": "<f8", "fortran_order": False, "shape": (30_000_000, 3)}
    with open(result, "wb") as stream:
        np.lib.format.write_array_header_1_0(stream, header)
        stream.write(bytes(64))  # far less than declared: nothing may be read
    with pytest.raises(ModelLoadError, match="too large, expected at most 20000000 points"):
        mesh_files.mesh_from_result(result, "big.vtp")


def test_each_failure_says_what_to_do():
    crash = mesh_files.failure_reason("part.ply", -signal.SIGSEGV, b"")
    assert crash == (
        "part.ply: the reader crashed on this PLY file (SIGSEGV); try exporting it again as STL"
    )
    assert "again as PLY or OBJ" in mesh_files.failure_reason("part.stl", -signal.SIGABRT, b"")
    unreadable = mesh_files.failure_reason("part.obj", 3, b"vtk says no\n")
    assert unreadable.startswith("part.obj: unreadable as OBJ (vtk says no); check that it is")


def test_no_surface_is_told_apart_from_no_points(tmp_path):
    result = tmp_path / mesh_files.RESULT_FILE
    write_result(result, points=np.zeros((5, 3)), triangles=np.zeros((0, 3), dtype=np.int64))
    with pytest.raises(ModelLoadError, match="holds 5 points but no faces"):
        mesh_files.mesh_from_result(result, "cloud.ply")


NOBODY = """
import os, sys
sys.path.insert(0, sys.argv[1])
from app.io.mesh_files import check_file, ModelLoadError
os.setgid({gid}); os.setuid({uid})
for path in sys.argv[2:]:
    try:
        check_file(path)
        print("accepted")
    except ModelLoadError as error:
        print(error)
"""


@pytest.mark.skipif(os.name != "posix" or os.geteuid() != 0, reason="needs root to become nobody")
def test_a_file_or_folder_the_user_may_not_open_is_a_clear_refusal(tmp_path):
    nobody = pwd.getpwnam("nobody")
    tmp_path.chmod(0o755)
    closed = tmp_path / "closed"
    closed.mkdir(mode=0o700)
    inside = write_valid("stl-binary", closed)
    private = write_valid("obj", tmp_path)
    private.chmod(0o600)
    result = subprocess.run(
        [
            sys.executable,
            "-c",
            NOBODY.format(uid=nobody.pw_uid, gid=nobody.pw_gid),
            str(ROOT),
            str(inside),
            str(private),
        ],
        capture_output=True,
        text=True,
        timeout=60,
        cwd="/",
    )
    lines = result.stdout.splitlines()
    assert result.returncode == 0, result.stderr
    assert lines == [
        f"{inside.name}: you may not read this file (permission denied); ask its owner or copy it",
        f"{private.name}: you may not read this file (permission denied); ask its owner or copy it",
    ]


def test_vtk_running_out_of_memory_is_too_large_not_a_crash(tmp_path):
    # VTK's C++ aborts on a failed allocation; the reason is the size, not the reader.
    stderr = (
        b"terminate called after throwing an instance of 'std::bad_alloc'\n"
        b"  what():  std::bad_alloc\n"
    )
    assert mesh_files.failure_reason("grid.vtk", -signal.SIGABRT, stderr) == mesh_files.too_large(
        "grid.vtk"
    )
    path = tmp_path / "grid.vtk"
    path.write_text(
        "# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\n"
        "DIMENSIONS -4000 4000 1\nORIGIN 0 0 0\nSPACING 1 1 1\n"
    )
    with pytest.raises(ModelLoadError, match=r"grid.vtk: too large to read within 2 GiB"):
        read_mesh(path)


def test_a_comment_saying_end_header_does_not_end_a_ply_header(tmp_path):
    # VTK skips comments: the header goes on to the real end_header, and so does the check.
    path = tmp_path / "commented.ply"
    path.write_bytes(
        b"ply\nformat binary_little_endian 1.0\ncomment end_header\nelement vertex 10000000\n"
        b"property float x\nproperty float y\nproperty float z\nend_header\n" + bytes(40)
    )
    with pytest.raises(ModelLoadError, match="header declares '10000000 vertex', which needs"):
        read_mesh(path)


@pytest.mark.parametrize(
    ("line", "expected"),
    [
        (b"property flaot z", "expected a type among char, uchar"),
        (b"property float", "expected 'property TYPE NAME'"),
        (b"property list uchar vertex_indices", "expected 'property list COUNT_TYPE ITEM"),
    ],
)
def test_a_ply_property_of_no_known_type_is_named(tmp_path, line, expected):
    path = tmp_path / "typo.ply"
    path.write_bytes(
        b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        + line
        + b"\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
    )
    with pytest.raises(ModelLoadError, match=f"header line 6 '{line.decode()}': {expected}"):
        read_mesh(path)


def test_an_ascii_stl_with_capital_keywords_is_read_as_ascii(tmp_path):
    path = tmp_path / "capitals.stl"
    path.write_bytes(
        b"solid part\n Facet normal 0 0 1\n  Outer loop\n   Vertex 0 0 0\n   Vertex 1 0 0\n"
        b"   Vertex 0 1 0\n  EndLoop\n EndFacet\nendsolid part\n"
    )
    mesh = read_mesh(path)
    assert (mesh.n_points, mesh.n_cells) == (3, 1)


@pytest.mark.parametrize(
    ("name", "content", "reason"),
    [
        (
            "keyword.vtk",
            "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTZ 3 float\n"
            "0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n",
            "Unrecognized keyword: pointz",
        ),
        ("junk.obj", "this is not an obj\nv 1 2\nf a b c\n", "Failed to parse 2th vertex"),
    ],
)
def test_a_file_vtk_gives_up_on_is_told_by_vtk_s_reason_not_as_empty(
    tmp_path, name, content, reason
):
    path = tmp_path / name
    path.write_text(content)
    with pytest.raises(ModelLoadError) as caught:
        read_mesh(path)
    message = str(caught.value)
    assert f"unreadable as {mesh_files.format_name(name)} (VTK's reader: {reason}" in message
    assert "no points" not in message and "\n" not in message


@pytest.mark.parametrize(
    "corners",
    [
        [(1e9, 1e9, 1e9)] * 3,
        [(0, 0, 0), (1, 1, 1), (2, 2, 2)],
        [(-3e8, 5, 7), (1e8, 5, 7), (2e8, 5, 7)],
    ],
    ids=["one point at 1e9", "a diagonal line", "a long line"],
)
def test_a_model_whose_faces_have_no_area_is_refused_as_such(tmp_path, corners):
    # PLY keeps every vertex as written, where an STL reader merges equal ones.
    path = tmp_path / "flat.ply"
    vertices = "".join(f"{x} {y} {z}\n" for x, y, z in corners)
    path.write_text(
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
        "property double z\nelement face 1\nproperty list uchar int vertex_indices\n"
        f"end_header\n{vertices}3 0 1 2\n"
    )
    with pytest.raises(ModelLoadError, match="none of its 1 faces has an area"):
        read_mesh(path)


def test_a_model_with_flat_faces_first_and_one_real_face_after_loads(tmp_path):
    points = np.array([(0, 0, 0), (1, 0, 0), (2, 0, 0), (0, 1, 0)], dtype=np.float64)
    triangles = np.array([(0, 1, 2)] * 100 + [(0, 1, 3)], dtype=np.int64)
    result = tmp_path / mesh_files.RESULT_FILE
    write_result(result, points=points, triangles=triangles)
    assert mesh_files.mesh_from_result(result, "slivers.ply").n_cells == 101


@pytest.mark.skipif(sys.platform == "win32", reason="symbolic links need a privilege")
def test_a_model_behind_a_link_is_read_by_the_name_the_user_chose(tmp_path):
    # The file a link leads to may have no suffix, or one of another format, and lie
    # anywhere: the reader is picked by the link's name, and no message names the target.
    pv.Cube().triangulate().save(tmp_path / "cube.stl")
    blob = tmp_path / "store" / "blob"
    blob.parent.mkdir()
    (tmp_path / "cube.stl").rename(blob)
    link = tmp_path / "link.stl"
    link.symlink_to(blob)
    mesh = read_mesh(link)
    assert mesh.n_points == 8 and mesh.n_cells == 12
    secret = tmp_path / "shadow.stl"
    secret.symlink_to("/etc/shadow")
    other = tmp_path / "host.obj"
    other.symlink_to("/etc/hostname")
    for path in (secret, other):
        with pytest.raises(ModelLoadError) as refused:
            read_mesh(path)
        message = str(refused.value)
        assert message.startswith(f"{path.name}: ") and "/etc/" not in message, message
        assert "pyvista" not in message, message


def _ply_with_face_lists(folder, count_type, counts, ascii_text=False):
    """A PLY of a triangle whose faces' lists declare ``counts``.

    A count up to 4 is followed by as many corners (0 1 2 0), a larger or negative
    one by three: the file is short of what it declares.
    """
    codes = {"uchar": "<B", "int": "<i", "uint": "<I"}
    head = (
        f"ply\nformat {'ascii' if ascii_text else 'binary_little_endian'} 1.0\n"
        "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        f"element face {len(counts)}\nproperty list {count_type} int vertex_indices\nend_header\n"
    ).encode()
    if ascii_text:
        body = b"0 0 0\n1 0 0\n0 1 0\n" + b"".join(
            b"%d %s\n" % (count, " ".join(map(str, _corners(count))).encode()) for count in counts
        )
    else:
        body = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], "<f4").tobytes() + b"".join(
            struct.pack(codes[count_type], count) + np.array(_corners(count), "<i4").tobytes()
            for count in counts
        )
    path = folder / "faces.ply"
    path.write_bytes(head + body)
    return path


def _corners(count):
    return [0, 1, 2, 0][:count] if 0 <= count <= 4 else [0, 1, 2]


def _gltf_changed(folder, change):
    path = gltf(folder)
    document = json.loads(path.read_text(encoding="utf-8"))
    change(document)
    path.write_text(json.dumps(document), encoding="utf-8")
    return path


def _obj_without_texture_coordinates(folder):
    path = folder / "part.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n", encoding="utf-8")
    return path


def _skin_cycle(document):
    document["nodes"] = [{"mesh": 0, "skin": 0}, {"children": [2]}, {"children": [1]}]
    document["skins"] = [{"joints": [1, 2]}]


def _primitive(**fields):
    return lambda document: document["meshes"][0]["primitives"][0].update(fields)


def _nodes(*nodes):
    return lambda document: document.update(nodes=list(nodes))


#: The eight files that crashed VTK's readers (issue 36, item 7), and what each is told.
CRASHING_FILES = [
    (
        _obj_without_texture_coordinates,
        r"part\.obj: malformed: a face names texture coordinate 1, but the file defines none "
        r"\(no 'vt' lines\)",
    ),
    (
        lambda folder: _ply_with_face_lists(folder, "int", [2**31 - 1]),
        r"faces\.ply: malformed: face 0 declares a list of 2147483647 items, expected 0 to "
        r"20000000",
    ),
    (
        lambda folder: _ply_with_face_lists(folder, "uchar", [3] * 100 + [255]),
        r"faces\.ply: malformed: the file ends inside face 100 of the 101 its header declares",
    ),
    (
        lambda folder: _ply_with_face_lists(folder, "uint", [4_000_000_000]),
        r"faces\.ply: malformed: face 0 declares a list of 4000000000 items",
    ),
    (
        lambda folder: _gltf_changed(folder, _primitive(mode=99)),
        r"model\.gltf: meshes\[0\]\.primitives\[0\]\.mode: expected a mode from 0 to 6 "
        r"\(points to triangle fan\), got 99",
    ),
    (
        lambda folder: _gltf_changed(
            folder, _nodes({"mesh": 0, "children": [1]}, {"children": [0]})
        ),
        r"model\.gltf: nodes\[0\]: expected a tree of nodes, got a cycle through node 0",
    ),
    (
        lambda folder: _gltf_changed(folder, _nodes({"mesh": 0, "children": [0]})),
        r"model\.gltf: nodes\[0\]\.children: expected other nodes, got itself \(0\)",
    ),
    (
        lambda folder: _gltf_changed(folder, _skin_cycle),
        r"model\.gltf: nodes\[1\]: expected a tree of nodes, got a cycle through node 1",
    ),
]


@pytest.mark.parametrize(("build", "message"), CRASHING_FILES)
def test_files_that_crashed_vtk_are_refused_saying_what_is_wrong(tmp_path, build, message):
    with pytest.raises(ModelLoadError, match=message) as refused:
        read_mesh(build(tmp_path))
    assert "crashed" not in str(refused.value)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (
            lambda d: d.update(skins=[{"joints": [0, 0]}]),
            r"skins\[0\]\.joints: expected each node once, got node 0 more than once",
        ),
        (
            lambda d: d.update(skins=[{"joints": [5]}]),
            r"skins\[0\]\.joints\[0\]: expected one of the 1 nodes \(0 to 0\), got 5",
        ),
        (
            _nodes({"mesh": 0}, {"children": [0]}, {"children": [0]}),
            r"nodes\[2\]\.children: node 0 is already a child of node 1",
        ),
        (
            _primitive(indices=9),
            r"meshes\[0\]\.primitives\[0\]\.indices: expected one of the 2 accessors",
        ),
    ],
)
def test_a_gltf_whose_nodes_or_skins_name_what_is_not_there_is_refused(tmp_path, change, message):
    with pytest.raises(GltfRefused, match=message):
        check_gltf(_gltf_changed(tmp_path, change), 1000)


@pytest.mark.parametrize(
    ("counts", "message"),
    [
        ([2**31 - 1], "face 0 declares a list of 2147483647 items, expected 0 to 20000000"),
        ([-1], "face 0 declares a list of -1 items, expected 0 to 20000000"),
        ([255], "face 0 declares a list of 255 items, but its line holds 3"),
    ],
)
def test_an_ascii_ply_s_lists_are_checked_against_their_lines(tmp_path, counts, message):
    path = _ply_with_face_lists(tmp_path, "int", counts, ascii_text=True)
    with pytest.raises(ModelLoadError, match=message):
        read_mesh(path)


def test_ply_and_obj_files_whose_lists_and_indices_hold_load(tmp_path):
    assert read_mesh(_ply_with_face_lists(tmp_path, "uchar", [3] * 5)).n_cells == 5
    # Triangles and quads mixed take the walk face by face; indented OBJ lines count too.
    assert read_mesh(_ply_with_face_lists(tmp_path, "uchar", [3, 4, 3])).n_cells >= 3
    ascii_text = _ply_with_face_lists(tmp_path, "uchar", [3, 4, 3], ascii_text=True)
    assert read_mesh(ascii_text).n_cells >= 3
    obj = tmp_path / "part.obj"
    obj.write_text(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n  vt 0 0\nvt 1 0\nvn 0 0 1\n"
        "f 1/1/1 2/2/1 4/2/1 3/1/1\n\tf 1//1 2//1 3//-1\nf 1/-1 2/-2 3/1\n",
        encoding="utf-8",
    )
    assert read_mesh(obj).n_cells == 4


@pytest.mark.parametrize("ascii_text", [False, True])
@pytest.mark.parametrize(("counts", "face"), [([3] * 4, 3), ([3, 4, 3, 3], 3)])
def test_a_ply_face_naming_a_vertex_past_the_last_is_refused(tmp_path, ascii_text, counts, face):
    # All triangles take numpy's one pass, triangles and quads the walk face by face.
    path = _ply_with_face_lists(tmp_path, "uchar", counts, ascii_text=ascii_text)
    data = path.read_bytes()
    if ascii_text:
        data = data[: data.rindex(b"\n3 0 1 2")] + b"\n3 0 1 999999\n"
    else:
        data = data[: -3 * 4] + np.array([0, 1, 999999], "<i4").tobytes()
    path.write_bytes(data)
    expected = f"faces.ply: malformed: face {face} names vertex 999999, expected 0 to 2"
    with pytest.raises(ModelLoadError, match=re.escape(expected)):
        read_mesh(path)
