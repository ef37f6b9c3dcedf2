"""The MILP layer (issue 3): Pyomo/HiGHS column generation and the finite ILP,
against the exact envelope and the exact DP."""

from fractions import Fraction

import highspy
import pyomo.environ as pyo
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from solvers import worst_case
from solvers.certificate import Status, status_from_highs
from solvers.ring.exact import asymptotic_envelope
from solvers.ring.finite import finite_worst_case
from solvers.ring.milp import length_bounds, pricing_model, solve_asymptotic
from solvers.ring.milp_finite import solve_finite
from solvers.ring.segments import x_segment_cost, y_segment_cost

rationals_below_one = st.builds(lambda q, p: Fraction(p % q, q), st.integers(1, 40), st.integers(0, 39))
budgets = st.builds(lambda s, r: Fraction(r % (s + 1), s), st.integers(1, 40), st.integers(1, 40))
models = st.sampled_from(["SI", "DI"])
ties_ = st.sampled_from(["adversary", "strict"])


@settings(max_examples=400, deadline=None)
@given(models, rationals_below_one, budgets, ties_)
def test_milp_equals_exact_envelope(model, alpha, gamma, ties):
    sol = solve_asymptotic(model, alpha, gamma, ties)
    assert sol.certificate.status is Status.OPTIMAL, sol.certificate.message
    assert sol.value == asymptotic_envelope(model, alpha, ties).evaluate(gamma)[0]
    assert sum(share for _, share in sol.mix) == 1
    assert sum(col.cost * share for col, share in sol.mix) <= gamma
    assert sum(col.value * share for col, share in sol.mix) == sol.value


@settings(max_examples=250, deadline=None)
@given(models, rationals_below_one, st.integers(3, 40), st.integers(0, 40), ties_)
def test_finite_ilp_equals_dp(model, alpha, n, budget, ties):
    budget = min(budget, n)
    res, cert = solve_finite(model, alpha, budget, n, ties)
    assert cert.status is Status.OPTIMAL, cert.message
    dp = finite_worst_case(model, alpha, budget, n, ties)
    assert res.efficiency == dp.efficiency
    if res.shape == "patterns":
        assert sum(pc.length * r for pc, r in res.patterns) == n
        assert res.adversaries <= budget


@settings(max_examples=60, deadline=None)
@given(models, rationals_below_one, budgets, ties_)
def test_dinkelbach_trace_decreases_strictly_and_ends_at_zero(model, alpha, gamma, ties):
    cert = solve_asymptotic(model, alpha, gamma, ties).certificate
    if not cert.rounds:  # DI, α = 0, strict: no pattern can be held
        assert (model, alpha, ties, cert.message) == ("DI", 0, "strict", "no feasible pattern")
        return
    for rnd in cert.rounds:
        lams = [step.lam for step in rnd.trace]
        assert all(a > b for a, b in zip(lams, lams[1:]))
        assert all(step.value < 0 for step in rnd.trace[:-1])
        assert rnd.trace[-1].value == 0
    last = cert.rounds[-1]
    assert last.entering is None and last.trace[-1].lam >= last.pi
    assert all(r.entering is not None and r.trace[-1].lam < r.pi for r in cert.rounds[:-1])


def test_dual_bound_equals_value():
    alpha, gamma = Fraction(3, 10), Fraction(3, 5)
    sol = solve_asymptotic("SI", alpha, gamma, "strict")
    last = sol.certificate.rounds[-1]
    assert last.pi - last.mu * gamma == sol.value == Fraction(43, 50)


@pytest.mark.parametrize("model", ["SI", "DI"])
@pytest.mark.parametrize("ties", ["adversary", "strict"])
@pytest.mark.parametrize("alpha", [Fraction(0), Fraction(1, 7), Fraction(1, 2), Fraction(2, 3), Fraction(99, 100)])
def test_pricing_constraints_encode_the_segment_counts(model, alpha, ties):
    """For every (lx, ly) in the box, the least counts the Pyomo rows allow are SPEC §4's."""
    m = pricing_model(model, alpha, ties)
    x_lo, x_hi, y_lo, y_hi = length_bounds(model, alpha, ties)

    def allowed(**values) -> bool:
        for name, val in values.items():
            getattr(m, name).set_value(val, skip_validation=True)
        return all(_satisfied(con) for con in m.component_data_objects(pyo.Constraint))

    for lx in range(x_lo, x_hi + 1):
        for ly in range(y_lo, min(y_hi, y_lo + 12) + 1):
            least = next(
                (
                    (cx, cy)
                    for cx in range(0, lx + 1)
                    for cy in range(0, ly + 1)
                    for d in ((0, 1) if model == "DI" else (None,))
                    if allowed(lx=lx, ly=ly, cx=cx, cy=cy, **({} if d is None else {"defend": d}))
                ),
                None,
            )
            costs = (x_segment_cost(model, lx, alpha, ties), y_segment_cost(model, ly, alpha, ties))
            assert least == (None if None in costs else costs)


def _satisfied(con) -> bool:
    body = pyo.value(con.body)
    return (con.lower is None or body >= pyo.value(con.lower)) and (con.upper is None or body <= pyo.value(con.upper))


def test_every_highs_model_status_maps_to_a_status():
    expected = {"kOptimal": Status.OPTIMAL, "kInfeasible": Status.INFEASIBLE, "kTimeLimit": Status.TIME_LIMIT}
    members = highspy.HighsModelStatus.__members__
    assert set(expected) <= set(members)
    for name, member in members.items():
        assert status_from_highs(member) is expected.get(name, Status.FAILED)
    assert status_from_highs("kSomethingNew") is Status.FAILED


def test_one_millisecond_time_limit_is_a_status_not_an_exception():
    alpha, gamma = Fraction(1234, 9999), Fraction(5, 9)
    wc = worst_case("SI", alpha=alpha, gamma=gamma, time_limit=0.001)
    assert wc.certificate.status is Status.TIME_LIMIT
    exact = worst_case("SI", alpha=alpha, gamma=gamma, method="exact").efficiency
    assert wc.efficiency >= exact  # a feasible attack, not yet proven least
    res, cert = solve_finite("DI", Fraction(1234, 9999), 1500, 2000, "adversary", time_limit=1e-6)
    assert cert.status is Status.TIME_LIMIT


@pytest.mark.parametrize("model", ["SI", "DI"])
@pytest.mark.parametrize(
    "alpha, gamma",
    [
        ("0.3", 0),
        ("0.3", 1),
        (0, "1/2"),
        (0, 1),
        ("99/100", "1/2"),
        ("99/100", 1),
        ("1/2", "1/1000"),
    ],
)
def test_degenerate_inputs_agree_with_exact(model, alpha, gamma):
    for n in (None, 10, 37):
        wc = worst_case(model, alpha=alpha, gamma=gamma, n=n, cross_check=True)
        assert wc.certificate.status is Status.OPTIMAL, wc.certificate.message
        assert wc.certificate.cross_check == wc.efficiency
        assert wc.efficiency == worst_case(model, alpha=alpha, gamma=gamma, n=n, method="exact").efficiency


@pytest.mark.parametrize("model", ["SI", "DI"])
def test_budget_too_small_for_any_y_segment_leaves_all_x(model):
    wc = worst_case(model, alpha="0.7", gamma="0.1", n=10)  # budget 1 holds nothing (α > 1/2)
    assert wc.efficiency == 1 and wc.policy == "none" and wc.certificate.status is Status.OPTIMAL


@pytest.mark.parametrize(
    "model, alpha, expected",
    [
        ("SI", "0.3", Fraction(43, 65)),
        ("SI", "0.5", Fraction(16, 25)),
        ("SI", "0.7", Fraction(11, 17)),
        ("DI", "0.3", Fraction(37, 65)),
        ("DI", "0.5", Fraction(13, 24)),
        ("DI", "0.7", Fraction(107, 204)),
    ],
)
def test_table1_bounds_by_milp(model, alpha, expected):
    wc = worst_case(model, alpha=alpha, gamma="0.6", ties="strict", cross_check=True)
    assert wc.efficiency == expected == wc.certificate.cross_check
    assert wc.certificate.status is Status.OPTIMAL and wc.certificate.mip_gap <= 1e-9


# --- issue 9 item 1: never a wrong headline number -------------------------------------------------


@pytest.mark.parametrize(
    "alpha, expected", [("1/999983", Fraction(237496, 312495)), ("499999/999983", Fraction(9499841, 14999820))]
)
def test_large_denominators_are_certified_by_exact_pricing(alpha, expected):
    """α = 1/999983 used to print a wrong 'failed' headline (coefficients beyond 2^53)."""
    wc = worst_case("SI", alpha=alpha, gamma="0.6")
    assert wc.method == "milp" and wc.proven and wc.certificate.status is Status.OPTIMAL
    assert wc.efficiency == expected == worst_case("SI", alpha=alpha, gamma="0.6", method="exact").efficiency
    assert wc.lower_bound == wc.certificate.lower_bound == expected
    assert any(step.source == "exact" for rnd in wc.certificate.rounds for step in rnd.trace)


def test_every_round_ends_with_an_exact_zero():
    cert = worst_case("DI", alpha="3/10", gamma="3/5", method="milp").certificate
    assert all(rnd.trace[-1].source == "exact" and rnd.trace[-1].value == 0 for rnd in cert.rounds)


@pytest.mark.parametrize("n", [None, 2000])
def test_default_method_falls_back_to_exact_and_says_why(n):
    wc = worst_case("DI", alpha="1234/9999", gamma="5/9", n=n, time_limit=1e-6)
    exact = worst_case("DI", alpha="1234/9999", gamma="5/9", n=n, method="exact")
    assert wc.method == "exact" and wc.proven and wc.efficiency == exact.efficiency
    assert wc.certificate.status is Status.TIME_LIMIT
    assert wc.note.startswith("the MILP stopped with status time_limit") and "exact method" in wc.note


@pytest.mark.parametrize("n", [None, 2000])
def test_explicit_milp_says_not_proven(n):
    wc = worst_case("DI", alpha="1234/9999", gamma="5/9", n=n, method="milp", time_limit=1e-6)
    exact = worst_case("DI", alpha="1234/9999", gamma="5/9", n=n, method="exact").efficiency
    assert wc.method == "milp" and not wc.proven and wc.note.startswith("NOT PROVEN")
    assert wc.efficiency >= exact and wc.lower_bound is None


def test_a_time_limit_after_one_round_keeps_a_proven_lower_bound(monkeypatch):
    import solvers.ring.milp as milp

    real, calls = milp._dinkelbach, []

    def stop_in_the_second_round(*args):
        calls.append(1)
        if len(calls) == 2:
            return Status.TIME_LIMIT, "time limit reached", [], args[6]
        return real(*args)

    monkeypatch.setattr(milp, "_dinkelbach", stop_in_the_second_round)
    wc = worst_case("SI", alpha="3/10", gamma="3/5", method="milp")
    exact = Fraction(43, 65)
    assert not wc.proven and wc.efficiency > exact
    assert wc.lower_bound is not None and wc.lower_bound <= exact < wc.efficiency
    assert f"proven lower bound: {wc.lower_bound}" in wc.note


def test_cross_check_disagreement_is_failed_and_falls_back(monkeypatch):
    import solvers.ring.milp as milp  # solvers.api looks it up there when a MILP runs

    real = milp.solve_asymptotic

    def off_by_one(*args, **kw):
        sol = real(*args, **kw)
        return milp_solution_with(sol, value=sol.value + Fraction(1, 1000))

    monkeypatch.setattr(milp, "solve_asymptotic", off_by_one)
    explicit = worst_case("SI", alpha="3/10", gamma="3/5", method="milp", cross_check=True)
    assert explicit.certificate.status is Status.FAILED and not explicit.proven
    assert explicit.certificate.lower_bound is None
    auto = worst_case("SI", alpha="3/10", gamma="3/5", cross_check=True)
    assert auto.method == "exact" and auto.efficiency == Fraction(43, 65) and "failed" in auto.note


def milp_solution_with(sol, *, value):
    from dataclasses import replace

    return replace(sol, value=value)
