"""Compiled loops for large batches, when numba is installed (``pip install 'freerot[fast]'``).

numpy cannot move points at memory speed: ``(N, 3) @ (3, 3)`` runs at about
a fifth of a plain copy, and every ufunc pass reads and writes the whole
array again. These loops read each point once and write it once, and check
the input as they go. They are optional: without numba, or with
``FREEROT_BACKEND=numpy`` in the environment, the numpy code is used, and
both give the same results to rounding.

Each kernel returns -1 when all went well, or the index of the first row it
refused, so that the caller can raise the same ValueError as the numpy path
(or, for an angle beyond ±π, reduce the angles and call it again).
"""

from __future__ import annotations

import contextlib
import contextvars
import functools
import os
from collections.abc import Iterator
from typing import Any

#: Below this many points numba's call overhead is not worth it for rotating
#: them (numpy's matmul is quick there); batches of matrices use the kernel
#: from one row on, since numpy pays some thirty ufunc calls for any batch.
THRESHOLD = 2048
#: From this many points, all cores share the work: a copy-speed loop on one
#: core does not reach the memory's bandwidth, and threads pay off above this.
PARALLEL_THRESHOLD = 200_000

#: Set inside :func:`numpy_only`. A context variable, as numpy's own ``errstate`` is: the
#: switch holds for the block that set it, in its thread or task, and for no one else.
_NUMPY_ONLY: contextvars.ContextVar[bool] = contextvars.ContextVar("numpy_only", default=False)


def backend() -> str:
    """The backend for large batches: ``"numba X.Y"`` or ``"numpy"``."""
    compiled = kernels()
    return "numpy" if compiled is None else f"numba {compiled.version}"


def kernels() -> Any:
    """The compiled kernels to use now, or None for the numpy code."""
    if _NUMPY_ONLY.get() or os.environ.get("FREEROT_BACKEND", "").lower() == "numpy":
        return None
    return load()


@contextlib.contextmanager
def numpy_only() -> Iterator[None]:
    """Use the numpy code inside the block, as without numba; for tests and benchmarks."""
    token = _NUMPY_ONLY.set(True)
    try:
        yield
    finally:
        _NUMPY_ONLY.reset(token)


@functools.cache
def load() -> Any:
    """The compiled kernels (the module :mod:`freerot._kernels`), or None without numba.

    Compiling takes about a second the first time; numba caches the result on disk.
    """
    try:
        import numba  # noqa: F401
    except ImportError:
        return None
    # Imported only now: importing numba takes longer than the rest of freerot.
    from freerot import _kernels

    return _kernels
