"""The finite-n worst case (SI and DI) as an integer linear program handed to HiGHS as
matrices, checked against the DP of :mod:`solvers.ring.finite`.

Segment lengths with the same cost form runs r = [a_r, b_r] of cost v_r.  Integer
variables per run: k_r segments with total length L_r, a_r·k_r ≤ L_r ≤ b_r·k_r (any such
total splits into k_r lengths in [a_r, b_r]), for x-runs and y-runs:

    min  p·Σ_x L_r − (2q+p)·m                     (= q·Σg − q·n; α = p/q)
    s.t. Σ_x k_r = Σ_y k_r = m ≥ 1,  Σ L_r = n,
         Σ v_r·k_r ≤ B'                           (B' = ⌊γn⌋, or ⌊γn⌋ − 1 for DI's
                                                   offensive adversary)

On a ring any m x-lengths and m y-lengths interleave into a profile, so this is exactly
the set of segment profiles (finite.py's docstring).  The objective is integral, so the
absolute gap 1/2 proves the exact optimum.  The ring without segments (all-x, all-y),
DI's static and dynamic all-y options and DI's single-pair profiles (costed by the
single-segment tie rule) are taken from :mod:`solvers.ring.finite`.
"""

from __future__ import annotations

import time
from collections import Counter
from fractions import Fraction

import numpy as np
import highspy

from ..certificate import Certificate, Status, status_from_highs
from ..errors import SolverFailure
from .finite import FiniteWorstCase, all_y_option, dynamic_budget, single_pair_option
from ..highs_banner import silence_highs_banner
from ..highs_run import run_highs
from .segments import feasible_pattern_cost, x_segment_cost, y_segment_cost

__all__ = ["solve_finite"]

_HIGHS_OPTIONS = {
    "output_flag": False,
    "threads": 1,
    "mip_rel_gap": 0.0,
    "mip_abs_gap": 0.5,
    "random_seed": 0,
    # measured in bench/bench_milp.py: both only cost time on these ILPs
    "mip_heuristic_run_feasibility_jump": False,
    "presolve_rule_off": 1 << 15,
}  # probing


def _runs(cost_of, n: int) -> np.ndarray:
    """Rows (first, last, cost) of the maximal runs of equal finite cost over 1..n."""
    runs: list[list[int]] = []
    for length in range(1, n + 1):
        c = cost_of(length)
        if c is None:
            continue
        if runs and runs[-1][2] == c and runs[-1][1] == length - 1:
            runs[-1][1] = length
        else:
            runs.append([length, length, c])
    return np.array(runs, dtype=np.int64).reshape(-1, 3)


def _split(total: int, count: int, first: int) -> list[int]:
    """``count`` lengths ≥ ``first`` summing to ``total``, as equal as possible."""
    base, extra = divmod(total - count * first, count) if count else (0, 0)
    return [first + base + (1 if i < extra else 0) for i in range(count)]


def _matrices(xr, yr, n, avail, alpha):
    """The ILP above as A_eq·z = b_eq, A_ub·z ≤ b_ub, objective c·z (z ≥ 0 integer)."""
    nx, ny = len(xr), len(yr)
    size = 2 * (nx + ny)
    kx, lx, ky, ly = (np.arange(nx), nx + np.arange(nx), 2 * nx + np.arange(ny), 2 * nx + ny + np.arange(ny))
    a_eq = np.zeros((2, size), dtype=np.int64)
    a_eq[0, kx], a_eq[0, ky] = 1, -1  # as many x- as y-segments
    a_eq[1, lx], a_eq[1, ly] = 1, 1  # lengths fill the ring
    rows = []
    for k, l, r in ((kx, lx, xr), (ky, ly, yr)):
        for i in range(len(r)):
            low, high = np.zeros(size, dtype=np.int64), np.zeros(size, dtype=np.int64)
            low[k[i]], low[l[i]] = r[i, 0], -1  # a·k ≤ L
            high[l[i]], high[k[i]] = 1, -r[i, 1]  # L ≤ b·k
            rows += [low, high]
    budget, pairs = np.zeros(size, dtype=np.int64), np.zeros(size, dtype=np.int64)
    budget[kx], budget[ky] = xr[:, 2], yr[:, 2]
    pairs[kx] = -1  # m ≥ 1
    a_ub = np.vstack(rows + [budget, pairs])
    b_ub = np.concatenate([np.zeros(len(rows), dtype=np.int64), [avail, -1]])
    p, q = alpha.numerator, alpha.denominator
    cost = np.zeros(size, dtype=np.int64)
    cost[lx], cost[kx] = p, -(2 * q + p)
    return a_eq, np.array([0, n]), a_ub, b_ub, cost


def _segments_ilp(model, alpha, ties, n, avail, time_limit):
    """(status, gap, nodes, seconds, (lxs, lys) or None) of the ILP above."""
    silence_highs_banner()
    xr = _runs(lambda l: x_segment_cost(model, l, alpha, ties), n)
    yr = _runs(lambda l: y_segment_cost(model, l, alpha, ties), n)
    if avail < 0 or not len(xr) or not len(yr) or xr[0, 0] + yr[0, 0] > n:
        return Status.INFEASIBLE, 0.0, 0, 0.0, None
    h = _highs(*_matrices(xr, yr, n, avail, alpha), time_limit)  # z = [k_x, L_x, k_y, L_y]
    seconds = run_highs(h, time_limit)
    status = status_from_highs(h.getModelStatus())
    info = h.getInfo()
    gap = float(info.mip_gap) if status is Status.OPTIMAL else float("inf")
    if status is not Status.OPTIMAL:
        return status, gap, int(info.mip_node_count), seconds, None
    values = np.rint(np.asarray(h.getSolution().col_value)).astype(np.int64)
    lengths = []
    for r, block in ((xr, values[: 2 * len(xr)]), (yr, values[2 * len(xr) :])):
        ks, ls = block[: len(r)], block[len(r) :]
        lengths.append([x for i in range(len(r)) for x in _split(int(ls[i]), int(ks[i]), int(r[i, 0]))])
    return status, gap, int(info.mip_node_count), seconds, tuple(lengths)


def _highs(a_eq, b_eq, a_ub, b_ub, cost, time_limit: float) -> highspy.Highs:
    """min c·z, A_eq·z = b_eq, A_ub·z ≤ b_ub, z ≥ 0 integer, as a HiGHS instance (rows by CSR)."""
    h = highspy.Highs()
    for key, val in {**_HIGHS_OPTIONS, "time_limit": max(float(time_limit), 1e-3)}.items():
        h.setOptionValue(key, val)
    size, inf = cost.size, highspy.kHighsInf
    cols = np.arange(size, dtype=np.int32)
    h.addVars(size, np.zeros(size), np.full(size, inf))
    h.changeColsIntegrality(size, cols, np.array([highspy.HighsVarType.kInteger] * size))
    h.changeColsCost(size, cols, cost.astype(np.float64))
    mat = np.vstack([a_eq, a_ub])
    row, col = np.nonzero(mat)
    starts = np.searchsorted(row, np.arange(mat.shape[0])).astype(np.int32)
    lower = np.concatenate([b_eq, np.full(len(b_ub), -inf)]).astype(np.float64)
    upper = np.concatenate([b_eq, b_ub]).astype(np.float64)
    if (
        h.addRows(mat.shape[0], lower, upper, row.size, starts, col.astype(np.int32), mat[row, col].astype(np.float64))
        != highspy.HighsStatus.kOk
    ):
        raise SolverFailure("HiGHS refused the finite ring ILP's rows")
    return h


def _as_result(model, alpha, ties, n, avail, lxs, lys, policy, extra) -> FiniteWorstCase:
    """Exact recomputation from the integer solution; checks length and budget."""
    pairs = Counter(zip(sorted(lxs), sorted(lys)))
    pats = tuple((feasible_pattern_cost(model, a, b, alpha, ties), r) for (a, b), r in sorted(pairs.items()))
    used = sum(pc.adversaries * r for pc, r in pats)
    if sum(pc.length * r for pc, r in pats) != n or used > avail or not pats:
        raise ValueError("ILP solution breaks the ring length or the budget")
    half = sum(((1 + alpha) * pc.lx + pc.ly - (2 + alpha)) * r for pc, r in pats)
    return FiniteWorstCase(half / ((1 + alpha) * n), "patterns", pats, used + extra, policy)


def solve_finite(
    model: str, alpha: Fraction, budget: int, n: int, ties: str, *, time_limit: float = 10.0, offensive: str = "counted"
) -> tuple[FiniteWorstCase, Certificate]:
    """The exact finite-n worst case by ILP, with its certificate (arguments checked)."""
    t0 = time.perf_counter()
    options = [FiniteWorstCase(Fraction(1), "all-x", (), 0, "none")]
    runs = [("SI", budget, "static", 0)]
    dyn = dynamic_budget(budget, offensive)
    if model == "DI":
        runs.append(("DI", dyn - 1, "aggressive", 1))
    status, message, gap, nodes, solve_seconds = Status.OPTIMAL, "", 0.0, 0, 0.0
    for family, avail, policy, extra in runs:
        remaining = t0 + time_limit - time.perf_counter()
        st, g, k, secs, found = _segments_ilp(family, alpha, ties, n, avail, remaining)
        gap, nodes, solve_seconds = max(gap, g), nodes + k, solve_seconds + secs
        if st is Status.OPTIMAL:
            lxs, lys = found
            try:
                options.append(_as_result(family, alpha, ties, n, avail, lxs, lys, policy, extra))
            except ValueError as err:
                status, message = Status.FAILED, str(err)
        elif st is not Status.INFEASIBLE:
            status, message = st, f"HiGHS stopped on the {family} ILP: {st.value}"
    if model == "DI":
        single = single_pair_option("DI", alpha, ties, n, dyn - 1, "aggressive", 1)
        options += [single] if single is not None else []
    all_y = all_y_option(model, n, alpha, ties, budget, dyn)
    if all_y is not None:
        options.append(all_y)
    best = min(options, key=lambda o: (o.efficiency, o.adversaries))
    total = time.perf_counter() - t0
    bound = best.efficiency if status is Status.OPTIMAL else None
    cert = Certificate(
        "milp", status, (), gap, nodes, len(runs), total - solve_seconds, solve_seconds, message, lower_bound=bound
    )
    return best, cert
