"""What a mesh file's body declares past its header, checked before VTK reads it. No Qt, no VTK.

VTK's readers trust what a file's body says as much as its header: a PLY
face whose list of corners counts 2³¹−1 or −1, or 255 where the file holds
three, or names a vertex past the last, and an OBJ face naming a texture
coordinate or a normal the file never defines, each crashed the reader. So a
PLY's lists are walked, every count checked against what follows it and every
corner of a face against the vertices, and an OBJ's faces are scanned for the
indices of texture coordinates and normals, each checked against how many
the file defines. Each refusal says what was expected and what was found.
"""

from __future__ import annotations

import mmap
import re
import struct
import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import BinaryIO

import numpy as np

#: A PLY property: (None, TYPE) for a value, (COUNT_TYPE, ITEM_TYPE) for a list.
PlyProperty = tuple[str | None, str]
#: A PLY element: its name, its count and its properties, as the header declares them.
PlyElement = tuple[str, int, Sequence[PlyProperty]]

_PLY_CODES = {
    "char": "b", "uchar": "B", "int8": "b", "uint8": "B", "short": "h", "ushort": "H",
    "int16": "h", "uint16": "H", "int": "i", "uint": "I", "int32": "i", "uint32": "I",
    "float": "f", "float32": "f", "double": "d", "float64": "d",
}  # fmt: skip
#: How much of an OBJ is scanned at a time.
OBJ_CHUNK_BYTES = 16 << 20
#: About how many lines of an ASCII PLY are checked at a time.
ASCII_LINES_AT_A_TIME = 1 << 16


class BodyRefused(ValueError):
    """A file whose body does not hold what it declares, with the reason in one line."""


def check_ply_lists(
    path: Path, start: int, binary: str | None, elements: Sequence[PlyElement], max_items: int
) -> None:
    """Refuse a PLY whose lists count below 0, above ``max_items``, or more items than follow.

    Parameters
    ----------
    path : Path
    start : int
        Where the body starts, after ``end_header``.
    binary : str or None
        ``"<"`` or ``">"`` for a binary body of that byte order, None for ASCII.
    elements : sequence of PlyElement
    max_items : int
        The most items a list may hold.
    """
    if not any(kind is not None for _, _, properties in elements for kind, _ in properties):
        return  # no list: the header's sizes were the whole check
    vertices = next((count for name, count, _ in elements if name == "vertex"), 0)
    with open(path, "rb") as stream:
        if binary is None:
            stream.seek(start)
            _walk_ascii(stream, elements, max_items, vertices)
            return
        with mmap.mmap(stream.fileno(), 0, access=mmap.ACCESS_READ) as data:
            position = start
            for element in elements:
                corners = _corners_of(element, vertices)
                position = _walk_binary(data, position, binary, element, max_items, corners)


def _corners_of(element: PlyElement, vertices: int) -> int | None:
    """How many vertices a list of whole numbers in ``element`` may name: a face's; else None.

    A face's lists of whole numbers are its corners (``vertex_indices``), which
    VTK's reader follows without a check.
    """
    return vertices if element[0] == "face" else None


def _bad_corner(name: str, index: int, corner: int, vertices: int) -> BodyRefused:
    return BodyRefused(
        f"malformed: {name} {index} names vertex {corner}, expected 0 to {vertices - 1} "
        f"(the file's {vertices} vertices); export it again"
    )


#: The PLY types of whole numbers, whose lists in a face are its corners.
_WHOLE = frozenset(kind for kind, code in _PLY_CODES.items() if code not in "fd")


def _refused_count(name: str, index: int, count: int, max_items: int) -> BodyRefused:
    return BodyRefused(
        f"malformed: {name} {index} declares a list of {count} items, expected 0 to "
        f"{max_items}; the file is damaged or its header is wrong, export it again"
    )


def _cut_short(name: str, index: int, total: int) -> BodyRefused:
    return BodyRefused(
        f"malformed: the file ends inside {name} {index} of the {total} its header declares; "
        "it was cut short or its lists are wrong, export it again"
    )


def _walk_binary(
    data: mmap.mmap,
    position: int,
    order: str,
    element: PlyElement,
    max_items: int,
    corners: int | None,
) -> int:
    """Where ``element``'s records end, from ``position``, each list's count checked.

    With ``corners``, the items of its lists of whole numbers must be below it.
    """
    name, total, properties = element
    sizes = [struct.calcsize(_PLY_CODES[kind]) for _, kind in properties]
    lists = [number for number, (count, _) in enumerate(properties) if count is not None]
    if not lists:
        return position + total * sum(sizes)
    if len(lists) == 1 and total:
        end = _uniform_end(data, position, order, element, sizes, lists[0], corners)
        if end is not None:
            return end
    counts = {kind: struct.Struct(order + _PLY_CODES[kind]) for kind, _ in properties if kind}
    lists_of: dict[tuple[str, int], struct.Struct] = {}
    for index in range(total):
        for (kind, item), size in zip(properties, sizes, strict=True):
            if kind is None:
                position += size
                continue
            if position + counts[kind].size > len(data):
                raise _cut_short(name, index, total)
            (count,) = counts[kind].unpack_from(data, position)
            if not 0 <= count <= max_items:
                raise _refused_count(name, index, count, max_items)
            position += counts[kind].size + count * size
            if position > len(data):
                raise _cut_short(name, index, total)
            if corners is not None and item in _WHOLE and count:
                items = lists_of.get((item, count))
                if items is None:
                    items = lists_of[item, count] = struct.Struct(
                        f"{order}{count}{_PLY_CODES[item]}"
                    )
                named = items.unpack_from(data, position - count * size)
                if min(named) < 0 or max(named) >= corners:
                    wrong = min(named) if min(named) < 0 else max(named)
                    raise _bad_corner(name, index, wrong, corners)
    return position


def _uniform_end(
    data: mmap.mmap,
    position: int,
    order: str,
    element: PlyElement,
    sizes: list[int],
    listed: int,
    corners: int | None,
) -> int | None:
    """Where the records end if every list has as many items as the first, else None.

    One pass of numpy over the counts, where the walk item by item takes a
    second for a million faces: nearly every model's faces are all triangles.
    With ``corners``, a list of whole numbers is checked to name items below it.
    """
    name, total, properties = element
    kind, item = properties[listed]
    assert kind is not None
    before, after = sum(sizes[:listed]), sum(sizes[listed + 1 :])
    count_type = np.dtype(order + _PLY_CODES[kind])
    if position + before + count_type.itemsize > len(data):
        return None
    first = int(np.frombuffer(data, count_type, 1, position + before)[0])
    record = before + count_type.itemsize + first * sizes[listed] + after
    if first < 0 or position + total * record > len(data):
        return None
    counts = np.ndarray(
        (total,), count_type, buffer=data, offset=position + before, strides=(record,)
    )
    if not bool((counts == first).all()):
        return None
    if corners is not None and item in _WHOLE and first:
        items = np.ndarray(
            (total, first),
            np.dtype(order + _PLY_CODES[item]),
            buffer=data,
            offset=position + before + count_type.itemsize,
            strides=(record, sizes[listed]),
        )
        wrong = (items < 0) | (items >= corners)
        if wrong.any():
            index = int(np.flatnonzero(wrong.any(axis=1))[0])
            raise _bad_corner(name, index, int(items[index][wrong[index]][0]), corners)
    return position + total * record


def _walk_ascii(
    stream: BinaryIO, elements: Sequence[PlyElement], max_items: int, vertices: int
) -> None:
    """Check each line's lists against the numbers the line holds: one element a line."""
    for element in elements:
        name, total, properties = element
        has_list = any(kind is not None for kind, _ in properties)
        corners = _corners_of(element, vertices)
        index = 0
        while index < total:
            lines = stream.readlines(min(total - index, ASCII_LINES_AT_A_TIME) * 16)
            if not lines:
                raise _cut_short(name, index, total)
            if len(lines) > total - index:  # the next element's: read again after
                stream.seek(-sum(map(len, lines[total - index :])), 1)
                del lines[total - index :]
            if has_list and not _uniform_lines(lines, properties, max_items, corners):
                for number, line in enumerate(lines):
                    _check_ascii_record(line.split(), element, index + number, max_items, corners)
            index += len(lines)


def _uniform_lines(
    lines: list[bytes], properties: Sequence[PlyProperty], max_items: int, corners: int | None
) -> bool:
    """Whether ``lines`` are lists alone, each of as many whole numbers as the first, all good.

    One pass of numpy over a block of faces, where the walk line by line takes
    seconds for a million: nearly every model's faces are all triangles. False
    sends the block to that walk, which says what is wrong.
    """
    if len(properties) != 1 or properties[0][1] not in _WHOLE:
        return False
    width = len(lines[0].split())
    with warnings.catch_warnings():
        # numpy warns where it stops short of the end, at what is no whole number.
        warnings.simplefilter("error")
        try:
            values = np.fromstring(b"".join(lines), dtype=np.int64, sep=" ")
        except (ValueError, DeprecationWarning):
            return False
    if not width or len(values) != width * len(lines):
        return False
    table = values.reshape(len(lines), width)
    if not ((table[:, 0] == width - 1).all() and width - 1 <= max_items):
        return False
    items = table[:, 1:]
    return corners is None or bool(((items >= 0) & (items < corners)).all())


def _check_ascii_record(
    words: list[bytes], element: PlyElement, index: int, max_items: int, corners: int | None
) -> None:
    name, _, properties = element
    place = 0
    for kind, item in properties:
        if kind is None:
            place += 1
            continue
        word = words[place] if place < len(words) else b"the line's end"
        try:
            count = int(word)
        except ValueError:
            raise BodyRefused(
                f"malformed: {name} {index}: expected the count of a list, "
                f"got {word[:20].decode('ascii', 'replace')!r}"
            ) from None
        if not 0 <= count <= max_items:
            raise _refused_count(name, index, count, max_items)
        if place + 1 + count > len(words):
            raise BodyRefused(
                f"malformed: {name} {index} declares a list of {count} items, but its line "
                f"holds {len(words) - place - 1}; export it again"
            )
        if corners is not None and item in _WHOLE and count:
            try:
                named = [int(word) for word in words[place + 1 : place + 1 + count]]
            except ValueError:
                named = []  # not whole numbers: the reader refuses them by itself
            if named and (min(named) < 0 or max(named) >= corners):
                raise _bad_corner(
                    name, index, min(named) if min(named) < 0 else max(named), corners
                )
        place += 1 + count


#: What the OBJ check names: the keyword of the lines that define them, in words.
_OBJ_KINDS = ((b"vt", "texture coordinate"), (b"vn", "normal"))
#: Digits read of an index; one of more names more than any file of 1 GiB defines.
_INDEX_DIGITS = 12


def check_obj_indices(path: Path) -> None:
    """Refuse an OBJ whose faces name a texture coordinate or a normal it does not define.

    A relative index (−1 for the last defined) is checked against all the
    file defines, as the reader resolves it no further than that. The file
    is read 16 MiB at a time and each part looked at by numpy: a face scanned
    takes about as long as VTK takes to read it (4 s for 200 MB of faces
    with texture coordinates and normals), one without a slash nearly nothing.
    """
    defined = dict.fromkeys((b"vt", b"vn"), 0)
    named: dict[bytes, set[int]] = {b"vt": set(), b"vn": set()}
    with open(path, "rb") as stream:
        rest = b""
        while chunk := stream.read(OBJ_CHUNK_BYTES):
            # Whole lines only: the last, maybe cut, waits for the next chunk.
            text, newline, rest = (rest + chunk).rpartition(b"\n")
            _scan_obj(text + newline, defined, named)
        _scan_obj(rest + b"\n", defined, named)
    for keyword, what in _OBJ_KINDS:
        indices = named[keyword]
        # The index that names nothing: 0, else the largest.
        wrong = 0 if 0 in indices else max(indices, default=1)
        if not indices or 0 < wrong <= defined[keyword]:
            continue
        name = keyword.decode()
        if not defined[keyword]:
            raise BodyRefused(
                f"malformed: a face names {what} {wrong}, but the file defines none "
                f"(no '{name}' lines); export it again"
            )
        raise BodyRefused(
            f"malformed: a face names {what} {wrong}, expected 1 to {defined[keyword]} "
            f"(the file's '{name}' lines); export it again"
        )


def _scan_obj(text: bytes, defined: dict[bytes, int], named: dict[bytes, set[int]]) -> None:
    """Count ``text``'s definitions into ``defined``; keep its faces' largest index and any 0.

    ``text`` is whole lines. The texture coordinate is the number after a
    token's first slash (``1/2``, ``1/2/3``), the normal the number after its
    second (``1/2/3``, ``1//3``); only face, line and point lines are looked at.
    """
    if text[:1] in (b" ", b"\t") or b"\n " in text or b"\n\t" in text:
        text = re.sub(rb"(?m)^[ \t]+", b"", text)  # VTK reads a line indented too
    for keyword in defined:
        # No other keyword starts so: "vt" and "vn" are whole.
        defined[keyword] += text.count(b"\n" + keyword) + text.startswith(keyword)
    characters = np.frombuffer(text, np.uint8)
    slashes = np.flatnonzero(characters == ord("/"))
    if not len(slashes):
        return
    starts = np.concatenate(([0], np.flatnonzero(characters == ord("\n")) + 1))
    starts = np.minimum(starts[np.searchsorted(starts, slashes, side="right") - 1], len(text) - 2)
    gap = characters[starts + 1]
    kind = characters[starts]
    elements = ((kind == ord("f")) | (kind == ord("l")) | (kind == ord("p"))) & (
        (gap == ord(" ")) | (gap == ord("\t"))
    )
    slashes = slashes[elements]
    blanks = np.flatnonzero(
        (characters == ord(" "))
        | (characters == ord("\t"))
        | (characters == ord("\n"))
        | (characters == ord("\r"))
    )
    token = np.searchsorted(blanks, slashes)
    first = np.ones(len(slashes), dtype=bool)
    first[1:] = token[1:] != token[:-1]
    second = np.zeros(len(slashes), dtype=bool)
    second[1:] = ~first[1:] & first[:-1]
    # Where a number ends: the next character that is no digit (the text ends in a newline).
    stops = np.flatnonzero((characters < ord("0")) | (characters > ord("9")))
    for (keyword, _), slots in zip(_OBJ_KINDS, (first, second), strict=True):
        found = _largest_at(characters, stops, slashes[slots] + 1)
        if found is not None:
            named[keyword].add(found[0])
            if found[1]:
                named[keyword].add(0)


def _largest_at(
    characters: np.ndarray, stops: np.ndarray, starts: np.ndarray
) -> tuple[int, bool] | None:
    """The largest whole number (its sign dropped) at ``starts``, and whether one is 0.

    ``stops`` are where the characters are not digits. None where no number
    starts at any. Only the numbers of the most digits are ever added up: the
    largest is among them; one of more than :data:`_INDEX_DIGITS` digits
    counts as 10 to that power.
    """
    starts = starts + (characters[np.minimum(starts, len(characters) - 1)] == ord("-"))
    ends = stops[np.minimum(np.searchsorted(stops, starts), len(stops) - 1)]
    length = np.where(starts < len(characters), ends - starts, 0)
    starts, length = starts[length > 0], length[length > 0]
    if not len(starts):
        return None
    longest = int(length.max())
    if longest > _INDEX_DIGITS:
        return 10**_INDEX_DIGITS, False
    places = np.arange(longest)
    # A 0 is a number of zeros only, which starts with one.
    leading = characters[starts] == ord("0")
    zeros = characters[np.minimum(starts[leading, None] + places, len(characters) - 1)]
    zero = bool(((zeros == ord("0")) | (places >= length[leading, None])).all(axis=1).any())
    widest = characters[starts[length == longest, None] + places].astype(np.int64) - ord("0")
    return int((widest @ 10 ** places[::-1]).max()), zero
