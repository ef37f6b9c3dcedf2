"""Constructed attacks for graphs the exact solvers do not finish: tilings and held regions,
each validated by a minimum cut (an upper bound on the worst case)."""

from ...lazy import lazy_exports

_EXPORTS = {
    "heuristic_attack": ".heuristic",
    "tiling_attack": ".tiling",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
