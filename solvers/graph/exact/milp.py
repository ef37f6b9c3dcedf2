"""Solve the graph MILP of :mod:`solvers.graph.exact.bilevel` with HiGHS and prove the answer.

The attack HiGHS returns is re-validated by a minimum cut: its efficiency is the
placement's own η (the least welfare over its maximizers; with ``strict`` the maximizer
must be unique), an upper bound on the worst case in any event.  HiGHS's dual bound,
rounded up to the integer lattice of the scaled objective, is the proven lower bound;
``optimal`` means the two are equal.
"""

from __future__ import annotations

import math
import time
from contextvars import ContextVar
from dataclasses import dataclass
from fractions import Fraction

import highspy
import numpy as np

from ...certificate import Certificate, Status, status_from_highs
from ...errors import SolverFailure
from ...highs_banner import silence_highs_banner
from ...highs_run import run_highs
from .bilevel import BilevelModel, build_model
from .fold import MAX_MENU_OPTIONS, PendantFold, two_core
from .folded import ChainFold, FoldedModel
from ..read.graphs import Graph
from ..validate.attack import GraphAttack, attack_from, better, no_attack
from .symmetry import is_vertex_transitive

__all__ = ["GraphSolution", "MILP_PROGRESS", "solve_graph"]

_OPTIONS = {"output_flag": False, "threads": 1, "mip_rel_gap": 0.0, "mip_abs_gap": 0.5, "random_seed": 0}
PRESOLVE_MAX_ROWS = 30_000
"""Larger models run without HiGHS's presolve and without its symmetry detection: neither
watches the time limit (on a 10⁴-agent tree's 1.3·10⁵ rows presolve took 11 s of a 7 s
limit; on a path of 10⁴ agents with a leaf, 1.2·10⁵ rows, symmetry detection took 40 s of
a 4 s limit, before any simplex iteration)."""


@dataclass(frozen=True)
class GraphSolution:
    attack: GraphAttack
    certificate: Certificate
    others: tuple[GraphAttack, ...] = ()  # further attacks met on the way (with ``collect``)


def _efficiency_of_objective(obj_scaled: int, graph: Graph, alpha: Fraction) -> Fraction:
    q = alpha.denominator
    total = int(graph.edge_weights.sum())  # Σ r_e: the objective is q·s·W½ − q·Σ r_e
    return Fraction(obj_scaled + q * total, q * graph.weight_scale) / ((1 + alpha) * graph.total_weight)


def _highs(model, time_limit: float, warm: GraphAttack | None):
    silence_highs_banner()
    b = model.builder
    lb, ub, _, integer = b.arrays()
    h = highspy.Highs()
    for key, val in _OPTIONS.items():
        h.setOptionValue(key, val)
    h.setOptionValue("time_limit", max(float(time_limit), 1e-3))
    if len(b.rows) > PRESOLVE_MAX_ROWS:
        h.setOptionValue("presolve", "off")
        h.setOptionValue("mip_detect_symmetry", False)
    h.addVars(b.size, lb, ub)
    ints = np.flatnonzero(integer).astype(np.int32)
    h.changeColsIntegrality(ints.size, ints, np.array([highspy.HighsVarType.kInteger] * ints.size))
    h.changeColsCost(b.size, np.arange(b.size, dtype=np.int32), b.cost_vector)
    if model.offset:
        h.changeObjectiveOffset(model.offset)
    starts, idx, vals, lo, hi = [], [], [], [], []
    count = 0
    for r_idx, r_coef, r_lo, r_hi in b.rows:
        starts.append(count)
        idx.append(r_idx)
        vals.append(r_coef)
        lo.append(r_lo)
        hi.append(r_hi)
        count += r_idx.size
    inf = highspy.kHighsInf
    status = h.addRows(
        len(b.rows),
        np.clip(lo, -inf, inf),
        np.clip(hi, -inf, inf),
        count,
        np.array(starts, dtype=np.int32),
        np.concatenate(idx).astype(np.int32),
        np.concatenate(vals),
    )
    if status != highspy.HighsStatus.kOk:
        raise SolverFailure(f"HiGHS refused the graph MILP's rows ({status})")
    return h


_BUILD_SHARE = 0.25  # of the time limit, for the optional rows of each model (all-y, then the main one)
MILP_ROWS_PER_SECOND = 2e4  # rows of the bilevel model built per second, measured on this project's VM


def model_rows(graph: Graph) -> int:
    """About how many rows the bilevel model of ``graph`` has (5|E| + 8|N|)."""
    return 5 * graph.m + 8 * graph.n


def _all_y(graph, alpha, budget, ties, time_limit) -> tuple[GraphAttack | None, Fraction | None]:
    """(a placement holding all-y within the budget or None, a lower bound on the all-y
    branch: 1/(1+α) unless the MILP with every a_i = 0 proves all-y cannot be held)."""
    start = time.perf_counter()
    deadline = start + _BUILD_SHARE * time_limit
    h = _highs(build_model(graph, alpha, budget, ties, profile="all-y", deadline=deadline), time_limit, None)
    run_highs(h, time_limit - (time.perf_counter() - start))
    status = status_from_highs(h.getModelStatus())
    if status is Status.INFEASIBLE:
        return None, None
    if status is not Status.OPTIMAL:
        return None, 1 / (1 + alpha)
    col = np.rint(np.array(h.getSolution().col_value)).astype(np.int64)
    n = graph.n
    return attack_from(graph, alpha, col[n : 2 * n], col[2 * n : 3 * n], ties), 1 / (1 + alpha)


def _objective_of_efficiency(eta: Fraction, graph: Graph, alpha: Fraction) -> Fraction:
    """The scaled MILP objective q·s·W½ − q·Σ r_e of an efficiency η = W½/((1+α)Σ w_e)."""
    q = alpha.denominator
    return eta * (1 + alpha) * graph.total_weight * q * graph.weight_scale - q * int(graph.edge_weights.sum())


MILP_PROGRESS: ContextVar = ContextVar("advcoord_milp_progress", default=None)
"""A callable ``report(incumbent=, bound=, seconds=)`` (floats, not proven) that the main
MILP of :func:`solve_graph` calls about twice a second while HiGHS searches; a sweep's
worker sets it to publish a running job's progress."""


def _watch(h, graph: Graph, alpha: Fraction, warm: GraphAttack | None) -> None:
    """Report HiGHS's incumbent (or the warm attack, while HiGHS has none better) and bound,
    as efficiencies, to ``MILP_PROGRESS`` if set."""
    report = MILP_PROGRESS.get()
    if report is None:
        return
    known = float("inf") if warm is None else float(warm.efficiency)
    offset = alpha.denominator * int(graph.edge_weights.sum())
    scale = float((1 + alpha) * graph.total_weight * alpha.denominator * graph.weight_scale)
    last = [time.perf_counter()]

    def on_interrupt(event) -> None:
        now = time.perf_counter()
        if now - last[0] < 0.5:
            return
        last[0] = now
        out = event.data_out
        incumbent, bound = (out.mip_primal_bound + offset) / scale, (out.mip_dual_bound + offset) / scale
        incumbent = min(incumbent, known) if math.isfinite(incumbent) else known
        report(
            incumbent=incumbent if math.isfinite(incumbent) else None,
            bound=bound if math.isfinite(bound) else None,
            seconds=float(out.running_time),
        )

    h.cbMipInterrupt.subscribe(on_interrupt)


def solve_graph(
    graph: Graph,
    alpha: Fraction,
    budget: int,
    ties: str,
    *,
    time_limit: float = 10.0,
    warm: GraphAttack | None = None,
    strengthen: bool = True,
    protected: np.ndarray | None = None,
    cutoff: Fraction | None = None,
    target: Fraction | None = None,
    collect: bool = False,
) -> GraphSolution:
    """The worst-case static informed attack on ``graph`` (arguments checked).

    ``protected`` (0/1 per agent) forbids adversaries on those agents.  ``cutoff`` asks only
    for attacks with η < cutoff: when there is none the status is ``infeasible`` and the
    lower bound is min(cutoff, η of the empty placement) — the worst case is at least that.
    ``target`` stops the search at the first attack with η ≤ target (status ``time_limit``,
    with HiGHS's bound); ``collect`` returns the other improving attacks HiGHS met, each
    re-validated by a minimum cut, in ``others``.  ``warm``, a validated attack, is kept
    when the MILP finds nothing better (the portfolio's, :mod:`solvers.graph.solve`).
    On a vertex-transitive graph the all-y branch is solved apart with a third of the time.
    The group flip rows (:mod:`solvers.graph.exact.set_rows`) are added on vertex-transitive
    graphs only (rings, k-rings, tori, protected or not): on other sparse graphs they were
    measured to slow HiGHS down (bench/RESULTS.md, issue 20).
    ``strengthen=False`` is the plain formulation (no symmetry, no rounded flip rows), kept
    as the benchmark's baseline."""
    t0 = time.perf_counter()
    base = no_attack(graph, alpha, ties)
    if budget == 0 or (protected is not None and np.all(protected)):
        cert = Certificate(
            "milp", Status.OPTIMAL, (), 0.0, 0, 0, 0.0, 0.0, "no adversary can be placed", lower_bound=base.efficiency
        )
        return GraphSolution(base, cert)
    transitive = strengthen and is_vertex_transitive(graph) and (protected is None or not np.any(protected))
    branch_bound = None  # the all-y branch's lower bound when all-y is solved apart
    if transitive and 2 * model_rows(graph) <= 0.5 * MILP_ROWS_PER_SECOND * time_limit:
        # the all-y branch apart costs a second model: only when both builds take at most half the limit
        held, branch_bound = _all_y(graph, alpha, budget, ties, time_limit / 3)
        warm = better(warm, held)
    folded = _folded(graph, alpha, budget, ties, protected, t0 + _BUILD_SHARE * time_limit) if strengthen else None
    model: FoldedModel | BilevelModel
    if folded is not None:
        model = folded
    else:
        model = build_model(
            graph,
            alpha,
            budget,
            ties,
            vertex_transitive=transitive,
            rounded_cuts=strengthen,
            set_rows=strengthen and is_vertex_transitive(graph),
            protected=protected,
            deadline=t0 + 2 * _BUILD_SHARE * time_limit,
            integer_products=strengthen,
        )
    h = _highs(model, time_limit, warm)
    if cutoff is not None:
        h.setOptionValue("objective_bound", float(_objective_of_efficiency(cutoff, graph, alpha)) - 0.5)
    if target is not None:
        h.setOptionValue("objective_target", float(_objective_of_efficiency(target, graph, alpha)) + 0.5)
    if collect:
        h.setOptionValue("mip_improving_solution_save", True)
    _watch(h, graph, alpha, warm)
    build = time.perf_counter() - t0
    seconds = run_highs(h, time_limit - (time.perf_counter() - t0))
    best = base if warm is None or warm.efficiency >= base.efficiency else warm
    status, bound, best, message = _conclude(h, model, graph, alpha, ties, best, base, cutoff, branch_bound)
    if status is Status.TIME_LIMIT and bound == best.efficiency:
        status, message = Status.OPTIMAL, "stopped at the limit with its bound equal to the attack's efficiency"
    if status is Status.OPTIMAL and bound != best.efficiency:
        status, message = Status.FAILED, f"bound {bound} differs from the attack's η {best.efficiency}"
    info = h.getInfo()
    gap = float(info.mip_gap) if math.isfinite(info.mip_gap) else float("inf")
    cert = Certificate("milp", status, (), gap, int(info.mip_node_count), 1, build, seconds, message, lower_bound=bound)
    return GraphSolution(best, cert, _saved_attacks(h, model, graph, alpha, ties, best) if collect else ())


def _folded(graph, alpha, budget, ties, protected, deadline) -> FoldedModel | None:
    """The model on the 2-core's branches with the pendant trees and the chains of degree-2
    agents folded in (:mod:`solvers.graph.exact.folded`), when the graph has a core and
    either, and the menus are ready by ``deadline``."""
    core = two_core(graph)
    if not core.any() or (core.all() and not np.any(graph.degrees == 2)):
        return None
    fold = PendantFold(graph, alpha, budget, ties, protected, deadline=deadline)
    if not fold.complete or fold.options > MAX_MENU_OPTIONS:
        return None
    chains = ChainFold(fold, alpha, budget, ties, deadline=deadline)
    if not chains.complete or chains.options > MAX_MENU_OPTIONS:
        if core.all():
            return None
        chains = ChainFold(fold, alpha, budget, ties, fold_chains=False)
    return FoldedModel(chains, alpha, budget, ties, deadline=deadline)


def _saved_attacks(h, model, graph, alpha, ties, best) -> tuple[GraphAttack, ...]:
    """The improving solutions HiGHS saved, as validated attacks other than ``best``."""
    out, seen = [], {(best.x_adversaries, best.y_adversaries)}
    for sol in h.getSavedMipSolutions():
        col = np.rint(np.array(sol.col_value)).astype(np.int64)
        sx, sy = model.placement(col)
        att = attack_from(graph, alpha, sx, sy, ties)
        if att is not None and (att.x_adversaries, att.y_adversaries) not in seen:
            seen.add((att.x_adversaries, att.y_adversaries))
            out.append(att)
    return tuple(out)


def _conclude(h, model, graph, alpha, ties, best, base, cutoff, branch_bound):
    """(status, proven lower bound, best attack, message) from a finished HiGHS run; the
    bound is capped by ``branch_bound``, the all-y branch's, when that was solved apart."""
    status, bound, best, message = _conclude_mixed(h, model, graph, alpha, ties, best, base, cutoff)
    if bound is not None and branch_bound is not None and branch_bound < bound:
        bound = branch_bound
        if status is Status.INFEASIBLE and best.efficiency == bound:
            status, message = Status.OPTIMAL, ""
        elif status is Status.OPTIMAL and best.efficiency != bound:
            status, message = Status.TIME_LIMIT, "the all-y branch was not decided in time"
    return status, bound, best, message


def _conclude_mixed(h, model, graph, alpha, ties, best, base, cutoff):
    status = status_from_highs(h.getModelStatus())
    name = str(getattr(h.getModelStatus(), "name", ""))
    if name == "kObjectiveBound":
        status = Status.INFEASIBLE  # every attack the cutoff leaves is pruned
    elif name == "kObjectiveTarget":
        status = Status.TIME_LIMIT  # stopped at the target: an attack and a bound, no proof
    elif (
        status is Status.OPTIMAL
        and cutoff is not None
        and _efficiency_of_objective(int(round(h.getInfo().objective_function_value)), graph, alpha) >= cutoff
    ):
        status = Status.INFEASIBLE  # a finished search returns its start point when the cutoff prunes all
    info = h.getInfo()
    message, found = "", None
    if status is not Status.INFEASIBLE and (info.primal_solution_status == 2 or status is Status.OPTIMAL):
        col = np.rint(np.array(h.getSolution().col_value)).astype(np.int64)
        found = attack_from(graph, alpha, *model.placement(col), ties)
        if found is None:
            return Status.FAILED, None, best, "the MILP's placement does not hold a unique maximizer"
        if found.efficiency < best.efficiency:
            best = found
    if status is Status.INFEASIBLE:  # no mixed attack (below the cutoff): all-x, or all-y when solved apart
        bound = base.efficiency if cutoff is None else min(base.efficiency, cutoff)
        return (
            (Status.OPTIMAL if best.efficiency == bound else Status.INFEASIBLE),
            bound,
            best,
            ("" if cutoff is None else f"no attack below the cutoff {cutoff}"),
        )
    if status is Status.OPTIMAL:
        value = _efficiency_of_objective(int(round(info.objective_function_value)), graph, alpha)
        bound = min(base.efficiency, value)
        if found is not None and found.efficiency != value and found.efficiency > bound:
            return Status.FAILED, bound, best, f"min-cut η {found.efficiency} differs from the MILP's"
        return status, bound, best, message
    dual = info.mip_dual_bound
    bound = None
    if math.isfinite(dual):
        bound = max(Fraction(0), min(base.efficiency, _efficiency_of_objective(math.ceil(dual - 1e-6), graph, alpha)))
    return status, bound, best, f"HiGHS stopped: {status.value}"
