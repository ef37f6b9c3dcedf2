"""The paper's question asked of one network: information or sophistication?

Theorem 3.3 compares, on rings, the informed static adversary (SI: it knows the graph) with
the dynamic uninformed one (DU: it only re-places its adversaries at random): at a low
budget DU does more damage, at a high one SI does.  :func:`compare` puts the four classes
side by side on the user's graph along the budget:

- **SI**: the worst case (:func:`solvers.api.worst_case`), proven or an interval.
- **DI**: the exact worst case over every stationary policy, on graphs of at most 10 agents
  (:mod:`solvers.graph.dynamic`); on 11–16 agents an interval whose upper end a built policy
  achieves; beyond, the interval [0, η] of SI's static attack (a DI policy), or on a cycle
  of the ring's aggressive policy when lower.
- **SU**, **DU**: the mean η over the uninformed adversary's random placements, each draw
  exact (:mod:`solvers.graph.uninformed`): the expected damage, with its confidence interval
  (the exact expectation when every placement is enumerated); DU on at most 16 agents.

At each budget the **order** of SI and DU is "information" when SI's η is below DU's (knowing
the graph hurts more), "sophistication" when DU's is below, "tie" when equal, and
"undecided" when SI is an interval or DU's interval overlaps SI.  A **crossing** is a pair
of consecutive budgets whose decided orders differ: the budget where the paper's answer
flips on this network.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from fractions import Fraction

from ..defaults import DEFAULT_COMPARE_POINTS
from ..errors import InvalidInput
from .api import GraphInfo
from .dynamic.policy import MAX_DI_AGENTS
from .read.graphs import Graph, parse_graph

__all__ = ["CLASSES", "MAX_COMPARE_POINTS", "ClassValue", "ComparisonPoint", "Comparison", "compare"]

MAX_COMPARE_POINTS = 101
CLASSES = ("SI", "DI", "SU", "DU")


@dataclass(frozen=True)
class ClassValue:
    """One class at one budget.  SI, DI: ``efficiency`` the worst case found, ``lower`` its
    proven lower bound, ``proven`` when they meet.  SU, DU: ``efficiency`` the draws' mean,
    ``interval`` its confidence interval, ``proven`` when every placement was drawn (the
    exact expectation).  ``efficiency`` None: not available (``note`` says why)."""

    efficiency: Fraction | None
    lower: Fraction | None
    proven: bool
    interval: tuple[float, float] | None
    note: str


@dataclass(frozen=True)
class ComparisonPoint:
    gamma: Fraction
    budget: int
    si: ClassValue
    di: ClassValue
    su: ClassValue
    du: ClassValue
    order: str  # information, sophistication, tie or undecided (SI against DU)


@dataclass(frozen=True)
class Comparison:
    graph: GraphInfo
    alpha: Fraction
    ties: str
    samples: int
    seed: int
    points: tuple[ComparisonPoint, ...]
    crossings: tuple[tuple[Fraction, Fraction], ...]  # (γ before, γ after) where the decided order changes
    note: str


_NOT_ASKED = ClassValue(None, None, False, None, "not asked for (models)")
_LATE = ClassValue(None, None, False, None, "not computed: the time limit was reached first")


_DI_PAST = (
    f"achieved by a DI policy (past {MAX_DI_AGENTS} agents none is judged state by state): [lower, efficiency], "
    "lower 0 under ties='adversary'"
)


def _informed(model: str, alpha, budget: int, g: Graph, ties: str, seconds: float, si=None) -> ClassValue:
    """SI or DI by :func:`solvers.api.worst_case`; DI past MAX_DI_AGENTS from ``si`` when
    SI was computed at this budget (its attack is a DI policy; on a cycle the ring's
    aggressive policy when lower), so SI is not solved twice."""
    from ..api import worst_case
    from .dynamic.api import di_past_bound, di_past_search

    if model == "DI" and budget == 0 and si is not None and si.efficiency is not None:
        return si  # no adversary: the same unattacked game
    if model == "DI" and g.n > MAX_DI_AGENTS and si is not None and si.efficiency is not None:
        eff, _ = di_past_search(alpha, budget, g, ties, si.efficiency)
        return ClassValue(eff, min(di_past_bound(alpha, budget, g, ties), eff), False, None, _DI_PAST)
    wc = worst_case(model, alpha=alpha, budget=budget, graph=g, ties=ties, time_limit=max(seconds, 0.2))
    lower = wc.efficiency if wc.proven else wc.lower_bound
    past = model == "DI" and g.n > MAX_DI_AGENTS
    note = "" if wc.proven else (_DI_PAST if past else "not proven: [lower, efficiency]")
    return ClassValue(wc.efficiency, lower, wc.proven, None, note)


def _uninformed(model: str, alpha, budget: int, g: Graph, ties: str, samples: int, seed: int, seconds: float):
    from .uninformed.api import uninformed

    if model == "DU" and g.n > MAX_DI_AGENTS:
        return ClassValue(
            None,
            None,
            False,
            None,
            f"DU is evaluated exactly on graphs of at most {MAX_DI_AGENTS} agents (a simulation measures a finite β, "
            "not DU's η)",
        )
    u = uninformed(
        model, alpha=alpha, budget=budget, graph=g, ties=ties, samples=samples, seed=seed, time_limit=max(seconds, 0.05)
    )
    law = u.law
    note = "the exact expectation (every placement drawn)" if law.exhaustive else f"mean of {law.draws} draws"
    return ClassValue(law.mean, None, law.exhaustive, law.interval, note)


def _order(si: ClassValue, du: ClassValue) -> str:
    if si.efficiency is None or du.efficiency is None or not si.proven:
        return "undecided"
    lo, hi = (float(du.efficiency),) * 2 if du.proven else du.interval or (0.0, 1.0)
    if du.proven and si.efficiency == du.efficiency:
        return "tie"
    if float(si.efficiency) < lo:
        return "information"
    if float(si.efficiency) > hi:
        return "sophistication"
    return "undecided"


def _models(models) -> set[str]:
    if isinstance(models, str) or not hasattr(models, "__iter__"):
        raise InvalidInput("models", f"expected a list of SI, DI, SU, DU, got {models!r}")
    wanted = {str(m).upper() for m in models}
    if not wanted or wanted - set(CLASSES):
        raise InvalidInput("models", f"expected some of SI, DI, SU, DU, got {sorted(wanted)!r}")
    return wanted


def _budgets(gammas, points, g: Graph) -> list[tuple[Fraction, int]]:
    if gammas is not None and points is not None:
        raise InvalidInput("points", "give gammas or points, not both")
    if gammas is None and points is None:
        points = DEFAULT_COMPARE_POINTS
    if points is not None:
        if isinstance(points, bool) or not isinstance(points, int) or not 2 <= points <= MAX_COMPARE_POINTS:
            raise InvalidInput("points", f"must be an integer in [2, {MAX_COMPARE_POINTS}], got {points!r}")
        gs = [Fraction(i, points - 1) for i in range(points)]
    else:
        if isinstance(gammas, (str, bytes)) or not hasattr(gammas, "__len__"):
            raise InvalidInput("gammas", f"expected a list of budgets γ, got {gammas!r}")
        gs = [_gamma_at(x, i) for i, x in enumerate(gammas)]
        if not 1 <= len(gs) <= MAX_COMPARE_POINTS:
            raise InvalidInput("gammas", f"give 1 to {MAX_COMPARE_POINTS} budgets, got {len(gs)}")
    return sorted({(g_, int(g_ * g.n)) for g_ in gs})


def _gamma_at(x, i: int) -> Fraction:
    from ..model import parse_gamma

    try:
        return parse_gamma(x)
    except InvalidInput as err:
        raise InvalidInput(f"gammas[{i}]", err.reason) from None


def compare(
    *,
    alpha: object,
    graph,
    gammas=None,
    points: int | None = None,
    ties: str = "adversary",
    samples: int = 200,
    seed: int = 0,
    time_limit: float = 120.0,
    weight: str | None = None,
    models=CLASSES,
) -> Comparison:
    """SI, DI, SU and DU on ``graph`` at each budget γ (``gammas``, or ``points`` evenly
    spaced in [0, 1], 11 when neither is given); ``time_limit`` seconds for the whole call,
    shared by the budgets and classes (a class reached after it is not computed); ``models``:
    the classes to compute (DI's exact search is the slow one)."""
    from ..model import parse_alpha
    from ..ring.segments import parse_ties
    from ..simulation import check_int
    from .uninformed.api import MAX_SAMPLES, check_time_limit

    a, ties = parse_alpha(alpha), parse_ties(ties)
    g = parse_graph(graph, weight=weight)
    plan = _budgets(gammas, points, g)
    samples = check_int(samples, "samples", 1, MAX_SAMPLES)
    seed = check_int(seed, "seed", 0, 2**32 - 1)
    limit = check_time_limit(time_limit)
    wanted = _models(models)
    end = time.perf_counter() + limit
    out = []
    for i, (gam, b) in enumerate(plan):
        values = []
        for k, model in enumerate(CLASSES):
            left = end - time.perf_counter()
            if model not in wanted:
                values.append(_NOT_ASKED)
                continue
            if left <= 0:
                values.append(_LATE)
                continue
            share = left / ((len(plan) - i) * 4 - k)
            if model in ("SI", "DI"):
                values.append(_informed(model, a, b, g, ties, share, values[0] if values else None))
            else:
                values.append(_uninformed(model, a, b, g, ties, samples, seed, share))
        si, di, su, du = values
        out.append(ComparisonPoint(gam, b, si, di, su, du, _order(si, du)))
    decided = [p for p in out if p.order in ("information", "sophistication")]
    crossings = tuple((p.gamma, q.gamma) for p, q in zip(decided, decided[1:]) if p.order != q.order)
    note = (
        ""
        if g.n <= MAX_DI_AGENTS
        else f"past {MAX_DI_AGENTS} agents DI is an interval [lower, a DI policy's η] and DU is not available"
    )
    return Comparison(
        GraphInfo(g.name, g.n, g.m, g.labels, g.weighted), a, ties, samples, seed, tuple(out), crossings, note
    )
