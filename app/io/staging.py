r"""A model whose name VTK cannot take, staged under one it can, with its files. No Qt, no VTK.

VTK takes file names as UTF-8, and a name from a USB stick may hold bytes that
are not (Python keeps them as lone surrogates, ``b'mod\xe9le.gltf'``). Such a
model is given to VTK as ``model.<suffix>`` in a private folder, and the files a
glTF names (its buffers and images, already checked to be regular files inside
the model's folder) are linked there in the same relative layout, so that VTK
sees only names it can open and only the files that were checked.
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Sequence
from pathlib import Path, PurePosixPath


def needs_staging(path: Path) -> bool:
    """Whether ``path`` holds bytes that are not UTF-8, which VTK cannot open by name."""
    try:
        str(path).encode("utf-8")
    except UnicodeEncodeError:
        return True
    return False


def _link(source: Path, target: Path, *, symbolic: bool) -> None:
    # A hard link where the system allows one: the very file that was checked, and
    # pyvista resolves a symbolic link back to the name it stands for.
    try:
        os.link(source, target)
    except OSError:
        if symbolic:
            os.symlink(source, target)
        else:
            shutil.copyfile(source, target)


def stage(
    source: Path, folder: Path, companions: Sequence[str] = (), suffix: str | None = None
) -> Path:
    """The name to give VTK for ``source``: itself, or a staged ``model.<suffix>`` in ``folder``.

    Parameters
    ----------
    source : Path
        The model file.
    folder : Path
        A private, empty folder that outlives the read.
    companions : sequence of str
        The files the model names, relative to its folder with ``/`` (as
        :func:`app.io.mesh_headers.check_before_parsing` returns them).
    suffix : str, optional
        The staged model's suffix: that of the name the user chose, when
        ``source`` is the file a link leads to. By default ``source``'s.

    Returns
    -------
    path : Path
        ``source`` when its name is UTF-8, else the staged model, a hard link
        (or a copy, across file systems) whose companions are links at the
        same relative paths.

    Raises
    ------
    ValueError
        For a companion that is not a plain relative path, which the checks
        before parsing never return.
    """
    if not needs_staging(source):
        return source
    relatives = [PurePosixPath(companion) for companion in companions]
    for relative in relatives:
        if relative.is_absolute() or ".." in relative.parts or not relative.parts:
            raise ValueError(
                f"companion: expected a relative path inside the folder, got {str(relative)!r}"
            )
    # The model's own name must not be one its buffers or images take.
    taken = {relative.parts[0] for relative in relatives}
    number = 0
    ending = source.suffix.lower() if suffix is None else suffix
    while (name := f"model{number or ''}{ending}") in taken:
        number += 1
    staged = folder / name
    _link(source, staged, symbolic=False)
    home = source.resolve().parent
    for companion, relative in zip(companions, relatives, strict=True):
        original = home.joinpath(*relative.parts).resolve()
        if not original.is_relative_to(home):
            raise ValueError(f"companion: expected a file inside the folder, got {companion!r}")
        target = folder.joinpath(*relative.parts)
        if target.exists() or target.is_symlink():
            continue
        target.parent.mkdir(parents=True, exist_ok=True)
        _link(original, target, symbolic=True)
    return staged
