"""The defender's problem: which K agents to protect, by column-and-constraint generation."""

from ...lazy import lazy_exports

_EXPORTS = {
    "AttackPool": ".search",
    "MAX_PROTECT_TIME": ".api",
    "Protection": ".api",
    "ProtectionCurve": ".api",
    "ProtectionRound": ".search",
    "ProtectionSolution": ".search",
    "ProtectionStep": ".api",
    "protect": ".api",
    "protection_curve": ".api",
    "solve_protection": ".search",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
