"""Process memory settings: large buffers are given back to the system when freed.

glibc's ``malloc`` serves a request above its mmap threshold with its own mapping (unmapped again by
``free``), but by default it *raises* that threshold to the size of each mapping freed, up to 32 MiB: after
the first few freed upload pieces or CSV chunks every later one of 1–32 MiB comes from the heap, whose
freed memory stays in the process (fragmented among small objects) and in its RSS. A 520 MB CSV ingest
then left the server ~100 MB larger, and its peak higher by as much. A fixed threshold keeps each large
buffer a mapping of its own, so the peak is what is really alive.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import sys

MMAP_THRESHOLD_BYTES = 1 << 20
"""Allocations of at least this size get a mapping of their own (glibc's default starts at 128 KiB)."""

_M_MMAP_THRESHOLD = -3
_done = False


def release_large_allocations() -> bool:
    """Fix glibc's mmap threshold at :data:`MMAP_THRESHOLD_BYTES` (once per process); False where the C
    library is not glibc or refuses."""
    global _done
    if _done:
        return True
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return False
    mallopt.argtypes = (ctypes.c_int, ctypes.c_int)
    mallopt.restype = ctypes.c_int
    _done = mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD_BYTES) == 1
    return _done
