"""The dynamic informed adversary on a graph: stationary policies as data, and their exact
evaluation by resistance trees on graphs of up to 16 agents."""

from ...lazy import lazy_exports

_EXPORTS = {
    "DIPolicy": ".policy",
    "MAX_DI_AGENTS": ".policy",
    "evaluate_policy": ".evaluate",
    "policy_potentials": ".evaluate",
    "resistance_table": ".evaluate",
    "state_welfare": ".evaluate",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
