"""Keep HiGHS's start-up banner off standard output (JSON is printed there)."""

from __future__ import annotations

import os
import sys

import highspy

__all__ = ["silence_highs_banner"]

_BANNER_DONE = False


def silence_highs_banner() -> None:
    """HiGHS prints a banner to fd 1 at its first construction; keep stdout clean (JSON)."""
    global _BANNER_DONE
    if _BANNER_DONE:
        return
    _BANNER_DONE = True
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        with open(os.devnull, "wb") as null:
            os.dup2(null.fileno(), 1)
            highspy.Highs()
    finally:
        os.dup2(saved, 1)
        os.close(saved)
