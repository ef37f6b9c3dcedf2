"""Validation: the exact stochastically stable states of a static placement (one minimum
cut) and attacks as the solvers pass them around, each validated that way."""

from ...lazy import lazy_exports

_EXPORTS = {
    "GraphAttack": ".attack",
    "GraphStability": ".mincut",
    "attack_from": ".attack",
    "better": ".attack",
    "graph_static_stability": ".mincut",
    "no_attack": ".attack",
    "potential_scaled": ".mincut",
    "profile_welfare": ".mincut",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
