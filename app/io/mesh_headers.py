"""What a mesh file declares, checked against its size and the app's caps before a reader parses it.

VTK's readers believe a header: a PLY of 200 bytes declaring
``element vertex 10000000`` allocates for ten million points before it finds
the file short, and a header of 2³¹ vertices crashes the reader. Each check
here reads only the header, asks whether the file can hold what it declares
(the fewest bytes each element can take, times the count) and whether the
count is within the caps, and refuses with the number and what to do. No Qt,
no VTK: it runs in the reader child before VTK sees the file.
"""

from __future__ import annotations

import re
import struct
from pathlib import Path

from app.core.safe_read import FileRefused, printable, read_part
from app.io.gltf_check import GltfRefused, check_gltf
from app.io.mesh_bodies import BodyRefused, PlyProperty, check_obj_indices, check_ply_lists

HEADER_BYTES = 1 << 16
#: What each format is called in a message.
FORMAT_NAMES = {
    ".stl": "STL",
    ".obj": "OBJ",
    ".ply": "PLY",
    ".vtk": "legacy VTK",
    ".vtp": "VTP",
    ".gltf": "glTF",
    ".glb": "GLB",
}
_PLY_BYTES = {
    "char": 1, "uchar": 1, "int8": 1, "uint8": 1, "short": 2, "ushort": 2, "int16": 2,
    "uint16": 2, "int": 4, "uint": 4, "int32": 4, "uint32": 4, "float": 4, "float32": 4,
    "double": 8, "float64": 8,
}  # fmt: skip
_VTK_BYTES = {
    "bit": 1, "char": 1, "unsigned_char": 1, "short": 2, "unsigned_short": 2, "int": 4,
    "unsigned_int": 4, "long": 8, "unsigned_long": 8, "vtktypeint64": 8, "vtktypeuint64": 8,
    "float": 4, "double": 8,
}  # fmt: skip
_SIMPLIFY = "simplify the model (in MeshLab or Blender, for example) and export it again"


class MeshRefused(ValueError):
    """A mesh file that no reader is given, with the reason in one line (without the name)."""


def format_name(path: str | Path) -> str:
    """The format's name for a message: ``"PLY"``, ``"glTF"``."""
    return FORMAT_NAMES.get(Path(path).suffix.lower(), Path(path).suffix or "mesh")


def check_before_parsing(path: Path, max_points: int, max_triangles: int) -> tuple[str, ...]:
    """Refuse a file whose header declares more than it holds or more than the caps allow.

    Returns
    -------
    companions : tuple of str
        The other files the reader will open, relative to the model's folder
        and checked to be regular files inside it: a glTF's external buffers
        and images; none for the other formats.

    Raises
    ------
    MeshRefused
        With the count, where it was declared, and what to do.
    """
    suffix = path.suffix.lower()
    try:
        if suffix in (".gltf", ".glb"):
            return check_gltf(path, max_points)
        size = path.stat().st_size
        head = read_part(path, 0, HEADER_BYTES, size)
    except (GltfRefused, FileRefused) as error:
        raise MeshRefused(str(error)) from None
    try:
        if suffix == ".ply":
            _check_ply(path, head, size, max_points, max_triangles)
        elif suffix == ".obj":
            check_obj_indices(path)
    except BodyRefused as error:
        raise MeshRefused(str(error)) from None
    if suffix == ".stl":
        _check_stl(head, size, max_triangles)
    elif suffix == ".vtk":
        _check_vtk(head, size, max_points)
    elif suffix == ".vtp":
        _check_vtp(head, max_points, max_triangles)
    return ()


def check_counts(points: int, triangles: int, max_points: int, max_triangles: int) -> None:
    """Refuse a mesh over the caps, before it is written for the window."""
    if points > max_points:
        raise MeshRefused(f"too large: {points} points, expected at most {max_points}; {_SIMPLIFY}")
    if triangles > max_triangles:
        raise MeshRefused(
            f"too large: {triangles} triangles, expected at most {max_triangles}; {_SIMPLIFY}"
        )


def _short(declared: str, needed: int, size: int) -> MeshRefused:
    return MeshRefused(
        f"malformed: the header declares {declared}, which needs at least {needed} bytes, "
        f"but the file has {size}; it was cut short or its header is wrong, export it again"
    )


def _ply_type(word: str, number: int, line: str) -> str:
    if word not in _PLY_BYTES:
        raise MeshRefused(
            f"malformed: header line {number} {printable(line)!r}: expected a type among "
            f"{', '.join(_PLY_BYTES)}, got {printable(word, 20)!r}"
        )
    return word


def _check_ply(path: Path, head: bytes, size: int, max_points: int, max_triangles: int) -> None:
    # The line that is end_header, not the words inside a comment before it.
    end = re.search(rb"^end_header[ \t]*\r?(?:\n|$)", head, re.MULTILINE)
    if not head.startswith(b"ply") or end is None:
        raise MeshRefused(
            "malformed: expected a PLY header from 'ply' to 'end_header' in its first "
            f"{HEADER_BYTES >> 10} KiB; export it again"
        )
    lines = head[: end.start()].decode("ascii", "replace").splitlines()
    binary = any(line.startswith("format binary") for line in lines)
    order = ">" if any(line.startswith("format binary_big_endian") for line in lines) else "<"
    elements: list[tuple[str, int, int]] = []  # name, count, fewest bytes each
    layout: list[tuple[str, int, list[PlyProperty]]] = []
    for number, line in enumerate(lines, start=1):
        words = line.split()
        if not words:
            continue
        if words[0] == "element":
            if len(words) != 3 or not words[2].isdigit():
                raise MeshRefused(
                    f"malformed: header line {number} {printable(line)!r}: expected "
                    "'element NAME COUNT'"
                )
            elements.append((words[1], int(words[2]), 0))
            layout.append((words[1], int(words[2]), []))
        elif words[0] == "property" and elements:
            name, count, least = elements[-1]
            if len(words) >= 2 and words[1] == "list":
                if len(words) != 5:
                    raise MeshRefused(
                        f"malformed: header line {number} {printable(line)!r}: expected "
                        "'property list COUNT_TYPE ITEM_TYPE NAME'"
                    )
                _ply_type(words[3], number, line)
                # An empty list still has its count.
                each = _PLY_BYTES[_ply_type(words[2], number, line)]
                least += each if binary else 2
                layout[-1][2].append((words[2], words[3]))
            elif len(words) == 3:
                each = _PLY_BYTES[_ply_type(words[1], number, line)]
                least += each if binary else 2
                layout[-1][2].append((None, words[1]))
            else:
                raise MeshRefused(
                    f"malformed: header line {number} {printable(line)!r}: expected "
                    "'property TYPE NAME'"
                )
            elements[-1] = (name, count, least)
    body = size - end.end()
    needed = sum(count * least for _, count, least in elements)
    for name, count, _ in elements:
        if name == "vertex" and count > max_points:
            raise MeshRefused(
                f"too large: the header declares {count} vertices, expected at most "
                f"{max_points}; {_SIMPLIFY}"
            )
        if name == "face" and count > max_triangles:
            raise MeshRefused(
                f"too large: the header declares {count} faces, expected at most "
                f"{max_triangles}; {_SIMPLIFY}"
            )
    if needed > body:
        declared = ", ".join(f"{count} {name}" for name, count, _ in elements)
        raise _short(f"'{printable(declared, 60)}'", needed, body)
    check_ply_lists(path, end.end(), order if binary else None, layout, max_points)


def _check_stl(head: bytes, size: int, max_triangles: int) -> None:
    # VTK reads an ASCII STL's keywords in any case ("Facet", "FACET").
    if head.lstrip()[:5].lower() == b"solid" and b"facet" in head[:HEADER_BYTES].lower():
        return  # ASCII: there is no count to believe
    if size < 84:
        raise MeshRefused(f"malformed: a binary STL has at least 84 bytes, got {size}")
    (count,) = struct.unpack("<I", head[80:84])
    if count > max_triangles:
        raise MeshRefused(
            f"too large: the header declares {count} triangles, expected at most "
            f"{max_triangles}; {_SIMPLIFY}"
        )
    if 84 + 50 * count > size:
        raise _short(f"{count} triangles", 84 + 50 * count, size)


def _check_vtk(head: bytes, size: int, max_points: int) -> None:
    text = head.decode("latin-1")
    binary = re.search(r"^\s*BINARY\s*$", text[:1024], re.MULTILINE) is not None
    match = re.search(r"^\s*POINTS\s+(\d+)\s+(\w+)", text, re.MULTILINE)
    if match is None:
        return  # a dataset without points: the reader says so
    count = int(match.group(1))
    if count > max_points:
        raise MeshRefused(
            f"too large: the header declares {count} points, expected at most {max_points}; "
            f"{_SIMPLIFY}"
        )
    each = 3 * _VTK_BYTES.get(match.group(2).lower(), 4) if binary else 6
    if match.end() + count * each > size:
        raise _short(f"{count} points", match.end() + count * each, size)


def _check_vtp_references(text: str) -> None:
    """Refuse a VTP that is another XML kind or declares entities, naming what it refers to.

    VTK's serial PolyData reader opens only the file it is given: under strace
    a ``PPolyData`` whose pieces are ``../outside.vtp`` and ``/etc/passwd``, a
    multiblock's ``file=``, an external entity and an external DOCTYPE opened
    nothing else. These are refused all the same, so that no reader the file
    could reach ever follows them.
    """
    declaration = re.search(r"<!ENTITY\b[^>]*>?", text) or re.search(r"<!DOCTYPE\b[^>\[]*", text)
    if declaration is not None:
        raise MeshRefused(
            f"refused: a VTP file declares no DOCTYPE or entities, got "
            f"{printable(declaration.group(0))!r}; export it again as VTP or STL"
        )
    root = re.search(r"<VTKFile\b[^>]*>", text)
    kind = None if root is None else re.search(r'\btype\s*=\s*["\']([^"\']*)["\']', root.group(0))
    if root is None or kind is None:
        raise MeshRefused(
            f'malformed: expected <VTKFile type="PolyData"> in its first {HEADER_BYTES >> 10} '
            "KiB; export it again"
        )
    if kind.group(1) != "PolyData":
        reference = re.search(r'\b(Source|file|FileName)\s*=\s*["\'][^"\']*["\']', text)
        names = "" if reference is None else f", which names {printable(reference.group(0))}"
        raise MeshRefused(
            f"refused: expected a VTKFile of type 'PolyData', got "
            f"{printable(kind.group(1), 40)!r}{names}; a model is read from one file only, "
            "so save the whole surface as one VTP or STL"
        )


def _declared(text: str, attribute: str) -> int:
    """The sum of every ``attribute="N"`` in ``text``, in either quotes, as XML allows."""
    values = re.findall(rf"\b{attribute}\s*=\s*([\"'])\s*(\d+)\s*\1", text)
    return sum(int(number) for _, number in values)


def _check_vtp(head: bytes, max_points: int, max_triangles: int) -> None:
    text = head.decode("latin-1")
    _check_vtp_references(text)
    # A compressed VTP may inflate a thousandfold, so its size says nothing: the counts do.
    points, polys, strips = (
        _declared(text, name) for name in ("NumberOfPoints", "NumberOfPolys", "NumberOfStrips")
    )
    if points > max_points:
        raise MeshRefused(
            f"too large: the file declares {points} points, expected at most {max_points}; "
            f"{_SIMPLIFY}"
        )
    if polys + strips > max_triangles:
        raise MeshRefused(
            f"too large: the file declares {polys + strips} polygons, expected at most "
            f"{max_triangles}; {_SIMPLIFY}"
        )
