"""Shared by the folding tests: the MILP against brute force, and a spy on the models built."""

from __future__ import annotations

from collections.abc import Callable, Iterator

from solvers.certificate import Status
from solvers.graph.exact import milp
from solvers.graph.exact.milp import solve_graph


def check_milp(graph, alpha, truth, protected=None) -> None:
    """solve_graph proves brute force's value for every budget, both conventions."""
    for ties in ("adversary", "strict"):
        for b in range(1, graph.n + 1):
            sol = solve_graph(graph, alpha, b, ties, time_limit=30, protected=protected)
            assert sol.certificate.status is Status.OPTIMAL, (ties, b, sol.certificate.message)
            assert sol.attack.efficiency == truth[ties][b], (ties, b)
            assert len(sol.attack.x_adversaries) + len(sol.attack.y_adversaries) <= b


def spy_on_folds(monkeypatch, wanted: Callable[[object], bool]) -> Iterator[list[bool]]:
    """Records ``wanted(model)`` for every folded model the MILP builds (None when it builds
    the plain one); fails unless there was one and each was wanted."""
    built: list[bool] = []
    real = milp._folded

    def spy(*args):
        model = real(*args)
        built.append(model is not None and wanted(model))
        return model

    monkeypatch.setattr(milp, "_folded", spy)
    yield built
    assert built and all(built)
