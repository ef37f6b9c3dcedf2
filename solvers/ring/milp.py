"""SI-OPT (Theorem 3.1) and DI (Theorem 3.2), n → ∞, as MILPs over HiGHS: column
generation whose pricing problem is a fractional integer program solved by Dinkelbach.

**Master.**  With pattern points P_p = (c_p/ℓ_p, g_p/ℓ_p) and the limit columns
L_x = (0, 1+α), L_y = (α, 1) for SI and (0, 1) for DI (docs/model.md: what "worst case" means),

    E(γ) = min Σ w_p·g_p/ℓ_p  s.t.  Σ w_p·c_p/ℓ_p ≤ γ,  Σ w_p = 1,  w ≥ 0,

and η* = E/(1+α).  Two rows, so a basic optimum mixes at most two columns (2B).  The
master over the columns found so far is solved exactly in rationals; its duals (μ ≥ 0, π)
give the line y = π − μ·c, below which no found column lies.

**Pricing (Dinkelbach).**  A pattern enters iff its ratio (g + μc)/ℓ < π.  The least ratio
λ* is found by Dinkelbach's iteration λ_{k+1} = N(x_k)/D(x_k), where x_k minimises
F(λ_k) = min N − λ_k·D, N = g + μ(cx + cy), D = lx + ly, until F(λ_k) = 0.  Each F is a
MILP over integer lengths lx, ly and integer counts cx, cy (α = p/q):

  SI  adversary: q·cy ≥ p(ly+1) + 2q,  (q+p)·cx ≥ 2q − p(lx−1);  strict: + 1 on both right
      sides; cx ≥ 0, cx ≤ lx, cy ≤ ly  (the ceilings/floors of docs/model.md as integer variables)
  DI  (q−p)·ly ≥ 2q+p (strict +1), cy = 2, cx = 2d with d binary,
      p(lx−1) ≥ (q−p+1)(1−d), lx ≥ 2 (n → ∞ means many segments: defended at the tie).

With μ > 0 the objective drives cx, cy to their least values; the exact recomputation uses
the least values in any case (segments.pattern_cost).  The objective is scaled to integer
coefficients, so its value at an integer point is an integer and HiGHS's absolute gap 1/2
proves the exact minimum.  λ* ≥ π ends the column generation: then π − μγ, a lower bound
on E(γ) by weak duality, equals the master's value, an attained mixture.

**Length bounds (proof that they suffice).**  The functional h(P) = value + μ·cost − π is
affine, so h ≥ 0 at two points implies h ≥ 0 on the segment between them.
- SI, ly ∈ [ℓ*, ℓ*+q−1]: c_y(ly+q) = c_y(ly) + p, so (ℓ, c, g)(lx, ly+q) = (ℓ, c, g)(lx, ly)
  + q·(1, α, 1): P(lx, ly+q) lies between P(lx, ly) and L_y.  Below ℓ* nothing is feasible.
  DI, ly = ℓ*: c_y ≡ 2, so lengthening a y-segment moves P towards L_y = (0, 1).
- lx ≤ X̄ = ⌊2q/p⌋ + 2 (SI), ⌊(q−p)/p⌋ + 2 (DI), 3 if α = 0: for lx ≥ X̄ the x-count is
  constant (0, or 2 when α = 0), so (ℓ, c, g)(lx+1, ly) = (ℓ, c, g)(lx, ly) + (1, 0, 1+α)
  and P(lx+1, ly) lies between P(lx, ly) and L_x.
L_x and L_y are master columns from the start, so h(L) ≥ 0 by dual feasibility.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from fractions import Fraction
from math import lcm

import pyomo.environ as pyo

from ..certificate import Certificate, DinkelbachStep, PricingRound, Status
from ..defaults import DEFAULT_TIME_LIMIT
from .exact import HullPoint
from ..highs_model import MAX_EXACT_COEFFICIENT, HighsModel
from .milp_master import Master
from .pricing_exact import ExactPricer
from .segments import PatternCost, min_y_length, pattern_cost, pattern_half_welfare

__all__ = ["DEFAULT_TIME_LIMIT", "MilpSolution", "length_bounds", "pricing_model", "solve_asymptotic"]

HIGHS_STEP_SECONDS = 0.05  # a pricing MILP HiGHS has not finished by then is decided by the exact oracle


@dataclass(frozen=True)
class MilpSolution:
    """E(γ) (half-welfare per agent; η = E/(1+α)), the columns mixed, and the evidence."""

    value: Fraction
    mix: tuple[tuple[HullPoint, Fraction], ...]
    certificate: Certificate


def length_bounds(model: str, alpha: Fraction, ties: str) -> tuple[int, int, int, int]:
    """(lx_min, X̄, ly_min, ly_max): the length box the module docstring proves enough."""
    p, q = alpha.numerator, alpha.denominator
    if p == 0:
        x_hi = 3
    else:
        x_hi = 2 * q // p + 2 if model == "SI" else (q - p) // p + 2
    ly_lo = min_y_length(model, alpha, ties)
    ly_hi = ly_lo + q - 1 if model == "SI" else ly_lo
    return (1 if model == "SI" else 2), x_hi, ly_lo, ly_hi


def pricing_model(model: str, alpha: Fraction, ties: str) -> pyo.ConcreteModel:
    """The constraints of the pricing MILP (objective set per Dinkelbach step)."""
    p, q = alpha.numerator, alpha.denominator
    strict = 1 if ties == "strict" else 0
    x_lo, x_hi, y_lo, y_hi = length_bounds(model, alpha, ties)
    m = pyo.ConcreteModel(name=f"pricing_{model}")
    m.lx = pyo.Var(domain=pyo.Integers, bounds=(x_lo, x_hi))
    m.ly = pyo.Var(domain=pyo.Integers, bounds=(y_lo, y_hi))
    m.cx = pyo.Var(domain=pyo.Integers, bounds=(0, x_hi))
    m.cy = pyo.Var(domain=pyo.Integers, bounds=(0, y_hi))
    if model == "SI":
        m.y_count = pyo.Constraint(expr=q * m.cy >= p * (m.ly + 1) + 2 * q + strict)
        m.x_count = pyo.Constraint(expr=(q + p) * m.cx >= 2 * q - p * (m.lx - 1) + strict)
        m.x_fits = pyo.Constraint(expr=m.cx <= m.lx)
        m.y_fits = pyo.Constraint(expr=m.cy <= m.ly)
    else:
        m.defend = pyo.Var(domain=pyo.Binary)
        m.y_held = pyo.Constraint(expr=(q - p) * m.ly >= 2 * q + p + strict)
        m.y_count = pyo.Constraint(expr=m.cy == 2)
        m.x_count = pyo.Constraint(expr=m.cx == 2 * m.defend)
        # undefended only if α(lx−1) > 1−α: many segments are defended at the tie (segments.py)
        m.x_falls = pyo.Constraint(expr=p * (m.lx - 1) >= (q - p + 1) * (1 - m.defend))
        if p == 0 and strict:  # no x-segment can be held uniquely (segments.py): infeasible
            m.x_held = pyo.Constraint(expr=m.lx <= 1)
    return m


def _ratio(pc: PatternCost, alpha: Fraction, mu: Fraction) -> Fraction:
    return (pattern_half_welfare(pc.lx, pc.ly, alpha) + mu * pc.adversaries) / pc.length


def _scaled_costs(alpha: Fraction, mu: Fraction, lam: Fraction) -> dict[str, int] | None:
    """Integer objective coefficients of N − λD (up to a positive factor), or None."""
    coefs = {"lx": 1 + alpha - lam, "ly": 1 - lam, "cx": mu, "cy": mu}
    scale = lcm(*(c.denominator for c in coefs.values()))
    scaled = {k: int(c * scale) for k, c in coefs.items()}
    if max(abs(v) for v in scaled.values()) > MAX_EXACT_COEFFICIENT:
        return None
    return scaled


class _Stats:
    def __init__(self):
        self.solves, self.nodes, self.gap, self.seconds, self.exact, self.slow = 0, 0, 0.0, 0.0, 0, 0

    def add(self, res) -> None:
        self.solves += 1
        self.nodes += res.nodes
        if res.status is Status.OPTIMAL:
            self.gap = max(self.gap, res.mip_gap)
        self.seconds += res.seconds


def _highs_step(pricer, model, alpha, ties, mu, lam, remaining, stats):
    """(status, message, pattern or None) of HiGHS's minimizer of N − λD; None: use the
    exact oracle (coefficients beyond 2^53, or HiGHS slower than HIGHS_STEP_SECONDS)."""
    costs = _scaled_costs(alpha, mu, lam)
    if costs is None:
        return Status.OPTIMAL, "", None
    res = pricer.solve(costs, time_limit=min(remaining, HIGHS_STEP_SECONDS))
    stats.add(res)
    if res.status is Status.TIME_LIMIT and remaining > HIGHS_STEP_SECONDS:
        stats.slow += 1
        return Status.OPTIMAL, "", None
    if res.status is not Status.OPTIMAL:
        return res.status, f"HiGHS stopped: {res.status.value}", None
    v = res.values
    pc = pattern_cost(model, v["lx"], v["ly"], alpha, ties)
    if pc is None or pc.x_adversaries > v["cx"] or pc.y_adversaries > v["cy"]:
        return Status.FAILED, f"HiGHS point {v} breaks the segment rules", None
    return Status.OPTIMAL, "", pc


def _f_value(pc: PatternCost, alpha: Fraction, mu: Fraction, lam: Fraction) -> Fraction:
    return pattern_half_welfare(pc.lx, pc.ly, alpha) + mu * pc.adversaries - lam * pc.length


def _dinkelbach(pricer, oracle, model, alpha, ties, mu, start, deadline, stats):
    """(status, message, trace, least-ratio pattern) of min (g + μc)/ℓ from ``start``.

    HiGHS proposes the minimizer of each F(λ_k); a step that HiGHS finds to be 0 (or
    cannot state in integers below 2^53) is decided by the exact oracle, so the final
    F = 0 of every loop is proven in rationals (pricing_exact)."""
    lam, best, trace = _ratio(start, alpha, mu), start, []
    while True:
        remaining = deadline - time.perf_counter()
        if remaining <= 0:
            return Status.TIME_LIMIT, "time limit reached", trace, best
        status, message, pc = _highs_step(pricer, model, alpha, ties, mu, lam, remaining, stats)
        if status is not Status.OPTIMAL:
            return status, message, trace, best
        source = "highs"
        if pc is None or _f_value(pc, alpha, mu, lam) >= 0:
            point = oracle.solve(mu, lam)
            stats.exact += 1
            pc, source = pattern_cost(model, point.lx, point.ly, alpha, ties), "exact"
            if pc is None or pc.adversaries != point.cx + point.cy:
                return Status.FAILED, f"exact oracle point {point} breaks the segment rules", trace, best
        f_value = _f_value(pc, alpha, mu, lam)
        trace.append(DinkelbachStep(lam, f_value, source))
        if f_value > 0:
            return Status.FAILED, "the pricing minimum lies above a known point", trace, best
        if f_value == 0:
            return Status.OPTIMAL, "", trace, best
        lam, best = _ratio(pc, alpha, mu), pc


def solve_asymptotic(
    model: str, alpha: Fraction, gamma: Fraction, ties: str, *, time_limit: float = DEFAULT_TIME_LIMIT
) -> MilpSolution:
    """E(γ) for SI or DI by column generation with Dinkelbach pricing (arguments checked).

    Every completed pricing round proves the lower bound min(λ*, π) − μγ on E(γ) (the
    dual point (π', μ) with π' = min(λ*, π) is feasible for every column); the
    certificate's ``lower_bound`` is the best of them, as an efficiency."""
    t0 = time.perf_counter()
    deadline = t0 + time_limit
    box = length_bounds(model, alpha, ties)
    pricer = HighsModel(pricing_model(model, alpha, ties))
    oracle = ExactPricer(model, alpha, ties, box)
    build = time.perf_counter() - t0
    master, stats, rounds = Master(model, alpha), _Stats(), []
    seed = pattern_cost(model, box[1], box[2], alpha, ties)
    if seed is None:  # no pattern can be held (DI, α = 0, strict): the limits decide
        value, mix, _, _ = master.solve(gamma)
        cert = Certificate(
            "milp", Status.OPTIMAL, (), 0.0, 0, 0, build, 0.0, "no feasible pattern", lower_bound=value / (1 + alpha)
        )
        return MilpSolution(value, mix, cert)
    status, message, bound = Status.OPTIMAL, "", None
    while True:
        value, mix, mu, pi = master.solve(gamma)
        start = min(master.patterns() + [seed], key=lambda pc: _ratio(pc, alpha, mu))
        status, message, trace, best = _dinkelbach(pricer, oracle, model, alpha, ties, mu, start, deadline, stats)
        if status is Status.OPTIMAL:
            round_bound = min(trace[-1].lam, pi) - mu * gamma
            bound = round_bound if bound is None else max(bound, round_bound)
        done = status is not Status.OPTIMAL or trace[-1].lam >= pi
        rounds.append(PricingRound(mu, pi, tuple(trace), None if done else (best.lx, best.ly)))
        if done:
            break
        if not master.add(best):
            status, message = Status.FAILED, f"pattern {(best.lx, best.ly)} entered twice"
            break
    if status is Status.OPTIMAL and (value != pi - mu * gamma or bound != value):
        status, message = Status.FAILED, "dual bound differs from the primal value"
    if status is Status.OPTIMAL and stats.slow:
        message = f"{stats.slow} pricing MILPs took HiGHS over {HIGHS_STEP_SECONDS:g} s and were decided exactly"
    cert = Certificate(
        "milp",
        status,
        tuple(rounds),
        stats.gap,
        stats.nodes,
        stats.solves,
        build,
        stats.seconds,
        message,
        lower_bound=None if bound is None else bound / (1 + alpha),
    )
    return MilpSolution(value, mix, cert)
