"""The C heap's settings for the table dynamic programs.

The forest DP allocates and frees tables of hundreds of kilobytes for every agent.  glibc
serves blocks above its mmap threshold by fresh mappings and trims the heap's free top
eagerly, so each such table costs page faults on first touch: a 5000-agent path at
α = 3/10 took 18.7 s, 11.1 s with the settings below (``bench/RESULTS.md``).  They keep
blocks up to 32 MiB on the heap and up to 64 MiB of its free top in the process.
"""

from __future__ import annotations

import ctypes
import ctypes.util

__all__ = ["keep_freed_blocks"]

_M_TRIM_THRESHOLD, _M_TOP_PAD, _M_MMAP_THRESHOLD = -1, -2, -3
_done = False


def keep_freed_blocks() -> None:
    """Apply the settings once per process (glibc only; elsewhere nothing changes)."""
    global _done
    if _done:
        return
    _done = True
    name = ctypes.util.find_library("c")
    try:
        libc = ctypes.CDLL(name)
        mallopt = libc.mallopt
    except (OSError, AttributeError, TypeError):
        return
    mallopt(_M_MMAP_THRESHOLD, 32 << 20)
    mallopt(_M_TRIM_THRESHOLD, 64 << 20)
    mallopt(_M_TOP_PAD, 16 << 20)
