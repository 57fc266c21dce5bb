"""Opening a file a stranger sent: only a regular file, never blocking, never more than a cap.

Lessons and models arrive by mail and USB stick, so a name may point at a FIFO
(which blocks an ordinary ``open`` until a writer comes), at ``/dev/zero``
(whose size is 0 and whose content never ends), at a folder, or at a file the
user may not read. Everything here is stdlib only and works on Windows, where
``O_NONBLOCK`` does not exist and a FIFO cannot be named.
"""

from __future__ import annotations

import errno
import os
import stat
from pathlib import Path

from app.core.formatting import number

#: Opening without blocking: a FIFO with no writer opens at once instead of waiting.
_OPEN_FLAGS = (
    os.O_RDONLY
    | getattr(os, "O_NONBLOCK", 0)
    | getattr(os, "O_BINARY", 0)
    | getattr(os, "O_CLOEXEC", 0)
    | getattr(os, "O_NOCTTY", 0)
)

QUOTE_LIMIT = 80


class FileRefused(ValueError):
    """A file that is not read, with the reason in one line, without the file's name."""


def printable(text: str, limit: int = QUOTE_LIMIT) -> str:
    r"""``text`` on one line with control characters escaped, cut to ``limit`` characters.

    A name or a value echoed in a message must neither break the message into
    lines nor fill a terminal: a newline becomes ``\n``, a lone surrogate (a
    name that is not UTF-8) ``\udcff``, and a long text ends in ``…``.
    """
    escaped = "".join(
        character
        if character.isprintable() and not 0xD800 <= ord(character) <= 0xDFFF
        else character.encode("unicode_escape", "backslashreplace").decode("ascii")
        for character in text[: limit + 1]
    )
    if len(text) > limit or len(escaped) > limit:
        return escaped[: limit - 1] + "…"
    return escaped


def display_name(path: str | os.PathLike[str]) -> str:
    """A file's name as a message shows it: the last part, on one line, at most 80 characters."""
    name = Path(os.fsdecode(path)).name or os.fsdecode(path)
    return printable(name)


def kind_of(mode: int) -> str:
    """What a file that is not a regular file is, in words, from its ``st_mode``."""
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISCHR(mode):
        return "a character device"
    if stat.S_ISBLK(mode):
        return "a block device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def os_reason(error: OSError) -> str:
    """The reason an OSError gives, as a user can act on it, in one line."""
    number = error.errno
    if number in (errno.EACCES, errno.EPERM):
        return "you may not read this file (permission denied); ask its owner or copy it"
    if number == errno.ENOENT:
        return "no such file"
    if number == errno.ENOTDIR:
        return "no such file (a part of the path is not a folder)"
    if number == errno.ENAMETOOLONG:
        return "the name is too long for the system; rename the file or move it"
    if number == errno.ELOOP:
        return "the name is a loop of symbolic links"
    reason = error.strerror or type(error).__name__
    return f"cannot be read ({printable(reason)})"


def _checked_descriptor(path: str | os.PathLike[str], limit: int) -> tuple[int, int]:
    """Open ``path`` for reading if it is a regular file of at most ``limit`` bytes.

    Returns
    -------
    descriptor, size : int, int
    """
    try:
        # stat first: on Windows a folder cannot be opened at all, and nothing blocks here.
        mode = os.stat(path).st_mode
    except OSError as error:
        raise FileRefused(os_reason(error)) from None
    except ValueError:  # a NUL in the name
        raise FileRefused("no such file (the name holds a NUL character)") from None
    if not stat.S_ISREG(mode):
        raise FileRefused(f"expected a regular file, got {kind_of(mode)}")
    try:
        descriptor = os.open(path, _OPEN_FLAGS)
    except OSError as error:
        raise FileRefused(os_reason(error)) from None
    try:
        # fstat the descriptor itself: the name may have been swapped after the stat.
        status = os.fstat(descriptor)
        if not stat.S_ISREG(status.st_mode):
            raise FileRefused(f"expected a regular file, got {kind_of(status.st_mode)}")
        if status.st_size > limit:
            raise FileRefused(
                f"too large, expected at most {_size(limit)}, got {_size(status.st_size)}"
            )
    except BaseException:
        os.close(descriptor)
        raise
    return descriptor, status.st_size


def _size(count: int) -> str:
    if count >= 1 << 20:
        return f"{number(count / (1 << 20), significant=4)} MiB"
    if count >= 1000:
        return f"{number(count / 1024, significant=4)} KiB"
    return f"{count} bytes"


def check_regular_file(path: str | os.PathLike[str], limit: int) -> int:
    """Refuse anything but a readable regular file of at most ``limit`` bytes.

    The file is opened (so a file the user may not read is refused here, not
    in a reader) and closed again.

    Returns
    -------
    size : int
        The file's size in bytes.

    Raises
    ------
    FileRefused
        Naming the kind (a folder, a FIFO, a device), the size or the system's reason.
    """
    descriptor, size = _checked_descriptor(path, limit)
    os.close(descriptor)
    return size


def read_part(path: str | os.PathLike[str], start: int, count: int, file_limit: int) -> bytes:
    """At most ``count`` bytes from ``start`` of a regular file of at most ``file_limit`` bytes.

    For a header: the rest of the file is not read.

    Raises
    ------
    FileRefused
        As :func:`read_capped`.
    """
    descriptor, _ = _checked_descriptor(path, file_limit)
    return _read_from(descriptor, start, count)


def _read_from(descriptor: int, start: int, count: int) -> bytes:
    """At most ``count`` bytes from ``start``, then the descriptor is closed."""
    chunks: list[bytes] = []
    try:
        if start:
            os.lseek(descriptor, start, os.SEEK_SET)
        while count > 0:
            chunk = os.read(descriptor, min(count, 1 << 20))
            if not chunk:
                break
            chunks.append(chunk)
            count -= len(chunk)
    except OSError as error:
        raise FileRefused(os_reason(error)) from None
    finally:
        os.close(descriptor)
    return b"".join(chunks)


def read_capped(path: str | os.PathLike[str], limit: int, start: int = 0) -> bytes:
    """The bytes of a regular file, at most ``limit`` of them, read from a non-blocking descriptor.

    At most ``limit + 1`` bytes are read whatever the file claims to be, so a
    file that grows while it is read, or a size that lies, is caught too.

    Parameters
    ----------
    path : path-like
    limit : int
        The most bytes a valid file has.
    start : int
        Where to start reading; the cap counts from there.

    Raises
    ------
    FileRefused
        For anything but a regular file, a file larger than ``limit``, or one that cannot be read.
    """
    descriptor, _ = _checked_descriptor(path, limit + start)
    data = _read_from(descriptor, start, limit + 1)
    if len(data) > limit:
        raise FileRefused(f"too large, expected at most {_size(limit)}, got more")
    return data
