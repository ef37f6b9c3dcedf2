"""The exact pricing oracle (solvers.ring.pricing_exact) against the scalar segment rules and a
brute-force minimum over the whole length box."""

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from solvers.ring.milp import length_bounds
from solvers.ring.pricing_exact import ExactPricer, count_arrays
from solvers.ring.segments import pattern_half_welfare, x_segment_cost, y_segment_cost

rationals_below_one = st.builds(lambda q, p: Fraction(p % q, q), st.integers(1, 30), st.integers(0, 29))
prices = st.builds(Fraction, st.integers(0, 60), st.integers(1, 17))


@pytest.mark.parametrize("model", ["SI", "DI"])
def test_count_arrays_equal_the_scalar_rules(model, alpha, ties):
    lengths = np.arange(1, 80)
    for side, scalar in (("x", x_segment_cost), ("y", y_segment_cost)):
        got = count_arrays(model, alpha, ties, lengths, side).tolist()
        want = [scalar(model, int(l), alpha, ties) for l in lengths]
        assert got == [-1 if w is None else w for w in want]


@settings(max_examples=300, deadline=None)
@given(
    st.sampled_from(["SI", "DI"]),
    rationals_below_one,
    st.sampled_from(["adversary", "strict"]),
    prices,
    st.builds(Fraction, st.integers(0, 80), st.integers(1, 23)),
)
def test_oracle_equals_brute_force_over_the_box(model, alpha, ties, mu, lam):
    box = length_bounds(model, alpha, ties)
    oracle = ExactPricer(model, alpha, ties, box)
    values = [
        pattern_half_welfare(lx, ly, alpha) + mu * (cx + cy) - lam * (lx + ly)
        for lx in range(box[0], box[1] + 1)
        for ly in range(box[2], box[3] + 1)
        for cx in [x_segment_cost(model, lx, alpha, ties)]
        for cy in [y_segment_cost(model, ly, alpha, ties)]
        if cx is not None and cy is not None
    ]
    if not values:
        assert not oracle.feasible
        return
    point = oracle.solve(mu, lam)
    assert point.value == min(values)
    assert point.cx == x_segment_cost(model, point.lx, alpha, ties)
    assert point.cy == y_segment_cost(model, point.ly, alpha, ties)


def test_oracle_is_exact_where_floats_cannot_tell_values_apart():
    """Two candidates 1e-18 apart in value: the float pre-filter keeps both, the exact
    comparison picks the right one."""
    alpha = Fraction(1, 999983)
    box = length_bounds("SI", alpha, "adversary")
    oracle = ExactPricer("SI", alpha, "adversary", box)
    mu, lam = Fraction(10**18 + 1, 10**18), Fraction(1, 3)
    point = oracle.solve(mu, lam)
    xs, ys = oracle.x, oracle.y
    fx = min((1 + alpha - lam) * int(l) + mu * int(c) for l, c in zip(*xs))
    fy = min((1 - lam) * int(l) + mu * int(c) for l, c in zip(*ys))
    assert point.value == fx + fy - (2 + alpha)
