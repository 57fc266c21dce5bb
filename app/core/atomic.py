"""Writing a file so that it is either the old one or the whole new one, never a part. No Qt.

Every writer of the app goes through :func:`write_atomically`: lessons, images,
animations and web pages. It writes through a symbolic link to the file the
link names, refuses a FIFO, a device or a folder, and keeps hard links whole.
"""

from __future__ import annotations

import contextlib
import errno
import os
import re
import shutil
import stat
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

#: What marks a temporary file as this module's: ``.<stem>.<8 random>.freerot-tmp<suffix>``.
TEMPORARY_MARK = ".freerot-tmp"
#: What marks the copy of a hard-linked file's old content while it is rewritten in place.
#: Unlike a temporary it is never removed as stale: after a crash it holds the old lesson.
BACKUP_MARK = ".freerot-old"
_SUFFIX = r"\.[A-Za-z0-9]{1,8}"
_TEMPORARY = re.compile(r"\..*\.[a-z0-9_]{8}" + re.escape(TEMPORARY_MARK) + f"(?:{_SUFFIX})?")
#: The longest file name most file systems take, in bytes, where the system does not say.
NAME_MAX = 255
#: The random part of a temporary name and the dots around the stem.
_RANDOM_AND_DOTS = 8 + 2
#: A temporary file older than this was left by a save that was interrupted.
STALE_SECONDS = 60.0


def remove_stale_temporaries(target: Path, now: float | None = None) -> list[Path]:
    """Remove what interrupted saves left beside ``target``: this module's temporaries, if stale.

    Only regular files (not links) whose names match the temporary pattern and
    that were last written more than :data:`STALE_SECONDS` ago are removed, so
    a save running at the same time in another window keeps its file. The
    names of the same pattern without the mark, as older versions wrote them,
    are removed only for the target's own stem.

    Returns
    -------
    removed : list of Path
    """
    now = time.time() if now is None else now
    unmarked = re.compile(
        re.escape(f".{target.stem}.") + r"[a-z0-9_]{8}" + re.escape(target.suffix)
    )
    removed: list[Path] = []
    try:
        entries = list(os.scandir(target.parent))
    except OSError:
        return removed
    for entry in entries:
        if not (_TEMPORARY.fullmatch(entry.name) or unmarked.fullmatch(entry.name)):
            continue
        try:
            status = entry.stat(follow_symlinks=False)
            if stat.S_ISREG(status.st_mode) and now - status.st_mtime > STALE_SECONDS:
                os.unlink(entry.path)
                removed.append(Path(entry.path))
        except OSError:
            continue  # another save removed it, or the folder is read-only: not this save's failure
    return removed


class UnsuitableTarget(OSError):
    """A target that a save must not replace with a regular file: a FIFO, a device, a folder."""

    def __str__(self) -> str:
        return f"cannot save to {self.filename}: {self.strerror}"


def _kind(mode: int) -> str | None:
    """What a file of this mode is, if it is not a regular file."""
    kinds = (
        (stat.S_ISDIR, "a folder"),
        (stat.S_ISFIFO, "a FIFO"),
        (stat.S_ISCHR, "a character device"),
        (stat.S_ISBLK, "a block device"),
        (stat.S_ISSOCK, "a socket"),
    )
    if stat.S_ISREG(mode):
        return None
    return next((name for test, name in kinds if test(mode)), "not a regular file")


def resolve_target(target: Path) -> Path:
    """The file a save to ``target`` replaces: ``target``, or the file its links lead to.

    Raises
    ------
    UnsuitableTarget
        When that is a FIFO, a device, a socket or a folder, which a save
        would otherwise turn into a regular file.
    OSError
        When the links go round in a loop, or the target cannot be looked at.
    """
    real = Path(os.path.realpath(target))
    try:
        status = os.stat(real)
    except FileNotFoundError:
        return real  # a new file, or a link to one still to be made
    kind = _kind(status.st_mode)
    if kind is not None:
        raise UnsuitableTarget(
            errno.EINVAL, f"it is {kind}, expected a regular file or a new name", str(target)
        )
    return real


def check_writable(target: Path) -> Path:
    """The file a save to ``target`` replaces (:func:`resolve_target`), known to take one.

    A temporary file is made beside it and removed again, and an existing file
    must be open to writing, so that a folder that takes no file (``/proc``, a
    read-only disk) or a read-only file is refused before a long export starts,
    not after its work is done.

    Raises
    ------
    UnsuitableTarget
        As :func:`resolve_target`.
    OSError
        When the folder takes no new file or the file is not open to writing.
    """
    real = resolve_target(target)
    if real.exists() and not os.access(real, os.W_OK):
        raise PermissionError(errno.EACCES, os.strerror(errno.EACCES), str(target))
    _new_file_beside(real, TEMPORARY_MARK).unlink()
    return real


def _name_max(folder: Path) -> int:
    pathconf = getattr(os, "pathconf", None)  # not on Windows
    if pathconf is None:
        return NAME_MAX
    try:
        return int(pathconf(folder, "PC_NAME_MAX"))
    except (OSError, ValueError):
        return NAME_MAX


def temporary_affixes(target: Path, mark: str = TEMPORARY_MARK) -> tuple[str, str]:
    """The prefix and suffix of a temporary name beside ``target`` that fits the folder.

    The stem is shortened, at a character, so that the whole name
    ``.<stem>.<8 random><mark><suffix>`` is no longer than the folder's longest
    name; a suffix other than a short one of letters and digits is left out.

    Returns
    -------
    prefix, suffix : str
        For :func:`tempfile.mkstemp`.
    """
    suffix = target.suffix if re.fullmatch(_SUFFIX, target.suffix) else ""
    room = _name_max(target.parent) - _RANDOM_AND_DOTS - len(os.fsencode(mark + suffix))
    stem = target.stem
    while stem and len(os.fsencode(stem)) > room:
        stem = stem[: max(0, min(len(stem) - 1, room))]
    return f".{stem}.", mark + suffix


def _new_file_beside(target: Path, mark: str) -> Path:
    prefix, suffix = temporary_affixes(target, mark)
    descriptor, name = tempfile.mkstemp(prefix=prefix, suffix=suffix, dir=target.parent)
    os.close(descriptor)
    return Path(name)


def _mode_for(target: Path) -> int:
    """The permissions a new file would get: the old file's, or 0o666 less the umask."""
    try:
        return target.stat().st_mode & 0o777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def _sync_folder(folder: Path) -> None:
    """Flush the folder's entry for the new file, so that the replacement survives a crash."""
    try:
        descriptor = os.open(folder, os.O_RDONLY)
    except OSError:
        return  # some systems cannot open a folder; the file itself is already on disk
    try:
        os.fsync(descriptor)
    except OSError:
        pass
    finally:
        os.close(descriptor)


def _sync_file(path: Path) -> None:
    with open(path, "rb") as handle:
        os.fsync(handle.fileno())


def _copy_into(source: Path, target: Path) -> None:
    """Overwrite ``target``'s content with ``source``'s, keeping its inode and so its links."""
    with open(source, "rb") as reader, open(target, "r+b") as writer:
        shutil.copyfileobj(reader, writer)
        writer.truncate()
        writer.flush()
        os.fsync(writer.fileno())


def _write_in_place(new: Path, target: Path) -> None:
    """Rewrite a hard-linked ``target`` with ``new``'s content, its old content copied first.

    Replacing the name would leave the other links on the old content. The
    copy beside it is flushed before the target is touched; if the rewrite
    fails the old content is put back, and if even that fails the copy stays.
    """
    backup = _new_file_beside(target, BACKUP_MARK)
    try:
        shutil.copyfile(target, backup)
        _sync_file(backup)
        _sync_folder(target.parent)
    except BaseException:
        backup.unlink(missing_ok=True)
        raise
    try:
        _copy_into(new, target)
    except BaseException:
        with contextlib.suppress(OSError):
            _copy_into(backup, target)
            backup.unlink()
        raise
    backup.unlink()


def write_atomically(target: Path, write: Callable[[Path], None]) -> None:
    """Write ``target`` through a temporary file beside it, replaced in one step when complete.

    The temporary file keeps the target's suffix, so writers that choose a
    format by suffix (imageio) work; it is flushed to disk before the
    replacement, and removed if anything fails, so an interrupted write leaves
    the old file whole. Temporary files that a killed save left in the folder
    are removed first (:func:`remove_stale_temporaries`).

    A symbolic link is written through: the file it leads to is replaced,
    beside itself, and the link stays. A FIFO, a device or a folder is refused
    (:func:`resolve_target`). A file with other hard links is rewritten in
    place, after a copy of its old content (:func:`_write_in_place`), so every
    link sees the new content. The temporary name always fits the folder
    (:func:`temporary_affixes`).

    Parameters
    ----------
    target : Path
    write : callable
        ``write(temporary_path)`` writes the content.

    Raises
    ------
    UnsuitableTarget
        For a FIFO, a device or a folder, before anything is written.
    OSError
        When the folder cannot take the file; the message is the system's.
    """
    real = resolve_target(target)
    remove_stale_temporaries(real)
    temporary = _new_file_beside(real, TEMPORARY_MARK)
    try:
        os.chmod(temporary, _mode_for(real))
        write(temporary)
        _sync_file(temporary)
        if _hard_links(real) > 1:
            _write_in_place(temporary, real)
        else:
            os.replace(temporary, real)
            _sync_folder(real.parent)
    finally:
        temporary.unlink(missing_ok=True)


def _hard_links(path: Path) -> int:
    try:
        return os.stat(path).st_nlink
    except OSError:
        return 0
