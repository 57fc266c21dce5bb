"""Checking a glTF or GLB before VTK sees it: no file outside its folder, no read past a buffer.

A glTF names its binary data by URI. VTK's reader follows what it is given:
``../`` and absolute paths, ``file://`` and ``%2e%2e/`` reach any file the user
may read (``/etc/passwd``, ``/proc/self/mem``, ``/dev/zero``), and a negative
``byteStride`` or an offset past a buffer's end reads memory that is not the
buffer's. So the JSON is read here first, with no network ever: an external
URI must be a plain relative path to a regular file inside the model's own
folder, a ``data:`` URI must hold what its buffer declares, and every buffer
view and accessor must fit the buffer it reads. VTK's reader also trusts the
scene's structure: a primitive of mode 99, a node that is its own child or a
descendant of itself, and a skin naming a joint twice or a node that does not
exist each crashed it, so the nodes must form trees and every reference must
name something that exists. No Qt, no VTK.
"""

from __future__ import annotations

import base64
import binascii
import json
import re
import struct
from pathlib import Path
from typing import Any
from urllib.parse import unquote

from app.core.safe_read import FileRefused, check_regular_file, printable, read_capped, read_part

#: The largest JSON part read; a glTF with its buffers in data: URIs may be this large.
JSON_LIMIT = 256 << 20
#: The largest external buffer or image.
EXTERNAL_LIMIT = 1 << 30
_COMPONENT_BYTES = {5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4}
_TYPE_COMPONENTS = {
    "SCALAR": 1,
    "VEC2": 2,
    "VEC3": 3,
    "VEC4": 4,
    "MAT2": 4,
    "MAT3": 9,
    "MAT4": 16,
}
_SCHEME = re.compile(r"[A-Za-z][A-Za-z0-9+.\-]*:")
_GLB_MAGIC = b"glTF"
_CHUNK_JSON = 0x4E4F534A
_CHUNK_BIN = 0x004E4942


class GltfRefused(ValueError):
    """A glTF that is not given to VTK, with the field and the reason in one line."""


def check_gltf(path: Path, max_points: int) -> tuple[str, ...]:
    """Refuse a glTF or GLB whose URIs leave its folder or whose sizes do not fit its buffers.

    Parameters
    ----------
    path : Path
        A ``.gltf`` or ``.glb`` file.
    max_points : int
        The most points an accessor may declare.

    Returns
    -------
    companions : tuple of str
        The external buffers and images, each once percent-decoded as VTK
        opens it: a relative path, with ``/``, to a regular file in the
        model's folder.

    Raises
    ------
    GltfRefused
        Naming the field (``buffers[0].uri``, ``accessors[2].byteStride``) and
        quoting at most 80 characters of the bad value.
    """
    if path.suffix.lower() == ".glb":
        document, binary_length = _read_glb(path)
    else:
        try:
            text = read_capped(path, JSON_LIMIT)
        except FileRefused as error:
            raise GltfRefused(str(error)) from None
        document, binary_length = _parse_json(text), None
    if not isinstance(document, dict):
        raise GltfRefused("expected a glTF JSON object at the top, got something else")
    folder = path.resolve().parent
    buffer_lengths = _check_buffers(document, folder, binary_length)
    companions = [
        unquote(buffer["uri"])
        for buffer in _list(document, "buffers")
        if isinstance(buffer.get("uri"), str) and not buffer["uri"].startswith("data:")
    ]
    for index, image in enumerate(_list(document, "images")):
        uri = image.get("uri") if isinstance(image, dict) else None
        if isinstance(uri, str) and not uri.startswith("data:"):
            _external_size(folder, uri, f"images[{index}].uri")
            companions.append(unquote(uri))
    view_lengths = _check_buffer_views(document, buffer_lengths)
    _check_accessors(document, view_lengths, max_points)
    _check_meshes(document)
    _check_nodes(document)
    _check_skins(document)
    return tuple(dict.fromkeys(companions))


def _parse_json(data: bytes) -> Any:
    try:
        return json.loads(data.decode("utf-8"))
    except UnicodeDecodeError:
        raise GltfRefused("expected UTF-8 JSON, got binary data") from None
    except (json.JSONDecodeError, RecursionError) as error:
        reason = error.msg if isinstance(error, json.JSONDecodeError) else "nested too deeply"
        raise GltfRefused(f"expected glTF JSON, got text that is not JSON ({reason})") from None


def _read_glb(path: Path) -> tuple[Any, int | None]:
    """The JSON chunk of a GLB and the length of its BIN chunk, without reading the BIN data."""
    try:
        head = read_part(path, 0, 20, EXTERNAL_LIMIT)
    except FileRefused as error:
        raise GltfRefused(str(error)) from None
    if len(head) < 20 or head[:4] != _GLB_MAGIC:
        raise GltfRefused("expected a GLB file starting with 'glTF', got other bytes")
    version, total, json_length, json_type = struct.unpack("<IIII", head[4:20])
    size = path.stat().st_size
    if version != 2:
        raise GltfRefused(f"expected GLB version 2, got {version}")
    if total > size:
        raise GltfRefused(f"the header declares {total} bytes, got a file of {size}")
    if json_type != _CHUNK_JSON or json_length > min(JSON_LIMIT, total - 20):
        raise GltfRefused(f"expected a JSON chunk that fits the file, got {json_length} bytes")
    try:
        data = read_part(path, 20, json_length + 8, EXTERNAL_LIMIT)
    except FileRefused as error:
        raise GltfRefused(str(error)) from None
    document = _parse_json(data[:json_length])
    binary_length = None
    rest = data[json_length:]
    if len(rest) == 8:
        length, kind = struct.unpack("<II", rest)
        if kind == _CHUNK_BIN:
            available = total - 20 - json_length - 8
            if length > available:
                raise GltfRefused(f"the BIN chunk declares {length} bytes, got {available}")
            binary_length = length
    return document, binary_length


def _list(document: dict[str, Any], key: str) -> list[Any]:
    value = document.get(key, [])
    if not isinstance(value, list):
        raise GltfRefused(f"{key}: expected a list, got {type(value).__name__}")
    return value


def _count(item: Any, key: str, where: str, minimum: int, default: int | None = None) -> int:
    if not isinstance(item, dict):
        raise GltfRefused(f"{where}: expected an object, got {printable(repr(item))}")
    value = item.get(key, default)
    if type(value) is not int or value < minimum:
        raise GltfRefused(
            f"{where}.{key}: expected a whole number of at least {minimum}, "
            f"got {printable(repr(value))}"
        )
    return value


def _check_buffers(document: dict[str, Any], folder: Path, binary_length: int | None) -> list[int]:
    lengths = []
    for index, buffer in enumerate(_list(document, "buffers")):
        where = f"buffers[{index}]"
        declared = _count(buffer, "byteLength", where, minimum=1)
        uri = buffer.get("uri")
        if uri is None:
            if index != 0 or binary_length is None:
                raise GltfRefused(f"{where}: expected a uri, or the GLB's own BIN chunk, got none")
            available = binary_length
        elif not isinstance(uri, str):
            raise GltfRefused(f"{where}.uri: expected a text, got {printable(repr(uri))}")
        elif uri.startswith("data:"):
            available = _data_length(uri, f"{where}.uri")
        else:
            available = _external_size(folder, uri, f"{where}.uri")
        if available < declared:
            raise GltfRefused(
                f"{where}.byteLength: declares {declared} bytes, got only {available}"
            )
        lengths.append(declared)
    return lengths


def _data_length(uri: str, where: str) -> int:
    """The number of bytes a base64 ``data:`` URI holds, checked by decoding it."""
    header, comma, payload = uri.partition(",")
    if not comma or not header.endswith(";base64"):
        raise GltfRefused(f"{where}: expected a base64 data: URI, got {printable(repr(header))}")
    try:
        return len(base64.b64decode(payload, validate=True))
    except (binascii.Error, ValueError):
        raise GltfRefused(f"{where}: expected base64 data, got other characters") from None


def _external_size(folder: Path, uri: str, where: str) -> int:
    """The size of the file a URI names, if it is a plain relative path inside ``folder``."""
    shown = printable(repr(uri))
    stages = [uri]
    for _ in range(3):  # percent-decoding more than once must not reveal a '..' either
        stages.append(unquote(stages[-1]))
    for stage in stages:
        if _SCHEME.match(stage):
            raise GltfRefused(
                f"{where} {shown}: expected a relative path inside the model's folder, "
                "got a URI with a scheme (file:, http:), which is never followed"
            )
        if stage.startswith(("/", "\\")) or "\\" in stage:
            raise GltfRefused(
                f"{where} {shown}: expected a relative path inside the model's folder, "
                "got an absolute path or a backslash"
            )
        if ".." in stage.split("/"):
            raise GltfRefused(
                f"{where} {shown}: expected a relative path inside the model's folder, "
                "got one that leaves it ('..')"
            )
        if any(ord(c) < 32 for c in stage) or "?" in stage or "#" in stage:
            raise GltfRefused(
                f"{where} {shown}: expected a plain relative path, got control characters, "
                "a query or a fragment"
            )
        try:
            stage.encode("utf-8")
        except UnicodeEncodeError:
            raise GltfRefused(
                f"{where} {shown}: expected a name in UTF-8, got a lone surrogate"
            ) from None
    # VTK decodes a URI once, so that is the file to check, whatever a second decoding shows.
    target = (folder / stages[1]).resolve()
    if not target.is_relative_to(folder):
        raise GltfRefused(
            f"{where} {shown}: expected a file inside the model's folder, "
            "got a link that points outside it"
        )
    try:
        return check_regular_file(target, EXTERNAL_LIMIT)
    except FileRefused as error:
        raise GltfRefused(f"{where} {shown}: {error}") from None


def _check_buffer_views(document: dict[str, Any], buffer_lengths: list[int]) -> list[int]:
    lengths = []
    for index, view in enumerate(_list(document, "bufferViews")):
        where = f"bufferViews[{index}]"
        buffer = _count(view, "buffer", where, minimum=0)
        if buffer >= len(buffer_lengths):
            raise GltfRefused(
                f"{where}.buffer: expected one of the {len(buffer_lengths)} buffers, got {buffer}"
            )
        offset = _count(view, "byteOffset", where, minimum=0, default=0)
        length = _count(view, "byteLength", where, minimum=1)
        if offset + length > buffer_lengths[buffer]:
            raise GltfRefused(
                f"{where}: bytes {offset} to {offset + length} do not fit buffer {buffer} "
                f"of {buffer_lengths[buffer]} bytes"
            )
        if "byteStride" in view:
            stride = view["byteStride"]
            if type(stride) is not int or not 4 <= stride <= 252 or stride % 4:
                raise GltfRefused(
                    f"{where}.byteStride: expected a multiple of 4 from 4 to 252, "
                    f"got {printable(repr(stride))}"
                )
        lengths.append(length)
    return lengths


def _element_bytes(accessor: dict[str, Any], where: str) -> int:
    component = accessor.get("componentType")
    kind = accessor.get("type")
    if type(component) is not int or component not in _COMPONENT_BYTES:
        raise GltfRefused(
            f"{where}.componentType: expected one of {sorted(_COMPONENT_BYTES)}, "
            f"got {printable(repr(component))}"
        )
    if not isinstance(kind, str) or kind not in _TYPE_COMPONENTS:
        raise GltfRefused(
            f"{where}.type: expected one of {', '.join(_TYPE_COMPONENTS)}, "
            f"got {printable(repr(kind))}"
        )
    size = _COMPONENT_BYTES[component]
    if kind.startswith("MAT"):
        rows = int(kind[3])
        column = -(-rows * size // 4) * 4  # matrix columns start on 4-byte boundaries
        return column * rows
    return size * _TYPE_COMPONENTS[kind]


def _check_accessors(document: dict[str, Any], view_lengths: list[int], max_points: int) -> None:
    views = _list(document, "bufferViews")
    for index, accessor in enumerate(_list(document, "accessors")):
        where = f"accessors[{index}]"
        count = _count(accessor, "count", where, minimum=1)
        if count > max_points * 3:
            raise GltfRefused(
                f"{where}.count: expected at most {max_points * 3} elements, got {count}"
            )
        element = _element_bytes(accessor, where)
        if "bufferView" in accessor:
            _fits(accessor, count, element, views, view_lengths, where)
        sparse = accessor.get("sparse")
        if sparse is not None:
            sparse_count = _count(sparse, "count", f"{where}.sparse", minimum=1)
            if sparse_count > count:
                raise GltfRefused(
                    f"{where}.sparse.count: expected at most {count}, got {sparse_count}"
                )
            indices = sparse.get("indices")
            values = sparse.get("values")
            index_bytes = _element_bytes(
                {"componentType": _field(indices, "componentType"), "type": "SCALAR"},
                f"{where}.sparse.indices",
            )
            _fits(indices, sparse_count, index_bytes, [], view_lengths, f"{where}.sparse.indices")
            _fits(values, sparse_count, element, [], view_lengths, f"{where}.sparse.values")


def _field(item: Any, key: str) -> Any:
    return item.get(key) if isinstance(item, dict) else None


def _fits(
    item: Any, count: int, element: int, views: list[Any], lengths: list[int], where: str
) -> None:
    """Refuse an accessor (or sparse part) that reads past the end of its buffer view."""
    view = _count(item, "bufferView", where, minimum=0)
    if view >= len(lengths):
        raise GltfRefused(f"{where}.bufferView: expected one of the {len(lengths)}, got {view}")
    offset = _count(item, "byteOffset", where, minimum=0, default=0)
    stride = _field(views[view], "byteStride") if views else None
    stride = element if stride is None else stride
    if stride < element:
        raise GltfRefused(
            f"{where}: bufferView {view}'s byteStride {stride} is less than an element's "
            f"{element} bytes"
        )
    end = offset + stride * (count - 1) + element
    if end > lengths[view]:
        raise GltfRefused(
            f"{where}: {count} elements from byte {offset} need {end} bytes, "
            f"got a bufferView of {lengths[view]}"
        )


#: A primitive's modes: points, lines, line loop, line strip, triangles, strip, fan.
PRIMITIVE_MODES = range(7)


def _reference(value: Any, key: str, where: str, document: dict[str, Any]) -> int:
    """An index ``value`` into ``document[key]``, refused unless it names an item there."""
    total = len(_list(document, key))
    if type(value) is not int or not 0 <= value < total:
        raise GltfRefused(
            f"{where}: expected one of the {total} {key} (0 to {total - 1}), "
            f"got {printable(repr(value))}"
        )
    return value


def _references(item: Any, field: str, key: str, where: str, document: dict[str, Any]) -> list[int]:
    """The indices into ``document[key]`` listed in ``item[field]``, each checked."""
    values = _field(item, field)
    if values is None:
        return []
    if not isinstance(values, list):
        raise GltfRefused(f"{where}.{field}: expected a list, got {type(values).__name__}")
    return [
        _reference(value, key, f"{where}.{field}[{number}]", document)
        for number, value in enumerate(values)
    ]


def _check_meshes(document: dict[str, Any]) -> None:
    for index, mesh in enumerate(_list(document, "meshes")):
        primitives = _field(mesh, "primitives")
        if not isinstance(primitives, list):
            raise GltfRefused(f"meshes[{index}].primitives: expected a list, got none")
        for number, primitive in enumerate(primitives):
            where = f"meshes[{index}].primitives[{number}]"
            mode = _field(primitive, "mode")
            if mode is not None and (type(mode) is not int or mode not in PRIMITIVE_MODES):
                raise GltfRefused(
                    f"{where}.mode: expected a mode from 0 to 6 (points to triangle fan), "
                    f"got {printable(repr(mode))}"
                )
            attributes = _field(primitive, "attributes")
            if not isinstance(attributes, dict):
                raise GltfRefused(f"{where}.attributes: expected an object, got none")
            for name, accessor in attributes.items():
                _reference(accessor, "accessors", f"{where}.attributes.{printable(name)}", document)
            if _field(primitive, "indices") is not None:
                _reference(primitive["indices"], "accessors", f"{where}.indices", document)


#: What a node may name besides its children, and the list each names an item of.
_NODE_REFERENCES = {"mesh": "meshes", "skin": "skins", "camera": "cameras"}


def _check_nodes(document: dict[str, Any]) -> None:
    """Refuse nodes that are not trees (a node its own child, two parents, a cycle)."""
    nodes = _list(document, "nodes")
    parents: dict[int, int] = {}
    for index, node in enumerate(nodes):
        where = f"nodes[{index}]"
        for child in _references(node, "children", "nodes", where, document):
            if child == index:
                raise GltfRefused(f"{where}.children: expected other nodes, got itself ({index})")
            if child in parents:
                raise GltfRefused(
                    f"{where}.children: node {child} is already a child of node "
                    f"{parents[child]}; expected each node to have one parent at most"
                )
            parents[child] = index
        for key, listed in _NODE_REFERENCES.items():
            if _field(node, key) is not None:
                _reference(node[key], listed, f"{where}.{key}", document)
    _check_no_cycle(parents, len(nodes))
    for index, scene in enumerate(_list(document, "scenes")):
        _references(scene, "nodes", "nodes", f"scenes[{index}]", document)
    if "scene" in document:
        _reference(document["scene"], "scenes", "scene", document)


def _check_no_cycle(parents: dict[int, int], count: int) -> None:
    """Refuse a node that is its own ancestor; each node is walked up once."""
    rooted: set[int] = set()
    for start in range(count):
        walk: set[int] = set()
        node: int | None = start
        while node is not None and node not in rooted:
            if node in walk:
                raise GltfRefused(
                    f"nodes[{start}]: expected a tree of nodes, got a cycle through node {node} "
                    "(a node that is its own descendant)"
                )
            walk.add(node)
            node = parents.get(node)
        rooted.update(walk)


def _check_skins(document: dict[str, Any]) -> None:
    for index, skin in enumerate(_list(document, "skins")):
        where = f"skins[{index}]"
        joints = _references(skin, "joints", "nodes", where, document)
        if not joints:
            raise GltfRefused(f"{where}.joints: expected a list of nodes, got none")
        repeated = next((joint for joint in joints if joints.count(joint) > 1), None)
        if repeated is not None:
            raise GltfRefused(
                f"{where}.joints: expected each node once, got node {repeated} more than once"
            )
        if _field(skin, "skeleton") is not None:
            _reference(skin["skeleton"], "nodes", f"{where}.skeleton", document)
        if _field(skin, "inverseBindMatrices") is not None:
            _reference(
                skin["inverseBindMatrices"], "accessors", f"{where}.inverseBindMatrices", document
            )
