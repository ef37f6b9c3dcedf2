"""The uninformed adversaries on a graph (SU and DU): the law of η over their random draws,
each draw evaluated exactly (a minimum cut for SU, resistance trees for DU)."""

from ...lazy import lazy_exports

_EXPORTS = {
    "Draw": ".law",
    "EtaLaw": ".law",
    "MAX_SAMPLES": ".api",
    "Uninformed": ".api",
    "uninformed": ".api",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
