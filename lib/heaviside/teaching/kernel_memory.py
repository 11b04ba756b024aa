"""A lesson's kernel gives the memory its cells freed back to the operating system, after every cell.

Drawing a static figure, solving with sympy or evaluating an expansion allocates and frees many
small blocks; the C library's allocator (glibc's malloc, on Linux) keeps the freed memory for
reuse instead of returning it, so a kernel's resident memory only grows as its cells run (some
2.5 MiB a figure). ``malloc_trim(0)`` returns the free pages; after every cell is when nothing is
being allocated. On a C library without ``malloc_trim`` (macOS, musl) nothing is done.

Public API
----------
release_after_every_cell
    Register the trim after every cell of the running IPython kernel (once; no kernel, no-op).
release_freed_memory
    Return the allocator's free memory to the operating system now; True if it could.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import functools

__all__ = ["release_after_every_cell", "release_freed_memory"]


@functools.cache
def _malloc_trim():
    """glibc's ``malloc_trim``, or None where the C library has none."""
    name = ctypes.util.find_library("c")
    try:
        return getattr(ctypes.CDLL(name), "malloc_trim", None) if name else None
    except OSError:
        return None


def release_freed_memory() -> bool:
    """Return the memory the allocator holds free to the operating system (``malloc_trim(0)``)."""
    trim = _malloc_trim()
    if trim is None:
        return False
    trim(0)
    return True


def _after_cell(_result=None) -> None:
    release_freed_memory()


def release_after_every_cell() -> bool:
    """After every cell of the running IPython kernel, :func:`release_freed_memory`; True if registered.

    Registering twice keeps one registration. Outside IPython (a script, the tests) it does nothing.
    """
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython comes with the notebook stack
        return False
    shell = get_ipython()
    if shell is None or _malloc_trim() is None:
        return False
    if _after_cell not in shell.events.callbacks["post_run_cell"]:
        shell.events.register("post_run_cell", _after_cell)
    return True
