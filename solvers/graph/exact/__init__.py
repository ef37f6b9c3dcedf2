"""Exact solvers of the informed static attack: the forest dynamic program and the bilevel MILP."""

from ...lazy import lazy_exports

_EXPORTS = {
    "ForestAttack": ".forest",
    "GraphSolution": ".milp",
    "MILP_PROGRESS": ".milp",
    "ForestCost": ".forest_work",
    "forest_cost": ".forest_work",
    "is_forest": ".forest",
    "solve_forest_dp": ".forest",
    "solve_graph": ".milp",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
