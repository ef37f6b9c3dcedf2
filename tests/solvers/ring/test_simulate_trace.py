"""Efficiency over time (``simulate(trace=T)``) on rings and graphs: the windows tile the
run, their step-weighted mean is the run's mean, a frozen run is flat at η, bad input."""

import pytest

from solvers import InvalidInput, realize, simulate
from solvers.model import efficiency

KARATE = {"family": "karate"}


@pytest.fixture(scope="module")
def attack():
    return realize("DI", alpha="1/2", gamma="3/5", n=10, ties="strict")


def _run(attack, where, **kw):
    if where == "ring":
        return simulate(alpha="1/2", beta=3, n=10, policy=attack, **kw)
    return simulate(
        alpha="1/2",
        beta=3,
        graph=KARATE,
        policy={"x_adversaries": [0], "y_adversaries": [33, 32]},
        initial="random",
        **kw,
    )


@pytest.mark.parametrize("where", ["ring", "graph"])
@pytest.mark.parametrize("trace, steps, windows", [(7, 100_000, 7), (50, 20, 20), (1, 999, 1)])
def test_windows_tile_the_run_and_average_to_its_mean(attack, where, trace, steps, windows):
    res = _run(attack, where, steps=steps, replicas=3, seed=1, trace=trace)
    assert len(res.trace) == windows
    assert res.trace[0].start == 0 and res.trace[-1].end == steps
    assert all(a.end == b.start and a.start < a.end for a, b in zip(res.trace, res.trace[1:]))
    weighted = sum((w.end - w.start) * w.efficiency for w in res.trace) / steps
    assert weighted == pytest.approx(res.mean_efficiency, abs=1e-12)
    assert all(0 <= w.efficiency <= 1 for w in res.trace)


@pytest.mark.parametrize("where", ["ring", "graph"])
def test_one_window_is_the_untraced_run(attack, where):
    plain = _run(attack, where, steps=50_000, replicas=2, seed=4)
    traced = _run(attack, where, steps=50_000, replicas=2, seed=4, trace=1)
    assert plain.trace is None
    assert traced.replica_means == plain.replica_means
    assert traced.trace[0].efficiency == pytest.approx(plain.mean_efficiency, abs=1e-15)


def test_a_frozen_run_is_flat_at_the_targets_efficiency(attack):
    """At β = 10⁶ no agent leaves a strict stable state: every window is η(target)."""
    res = simulate(alpha="1/2", beta=10**6, n=10, policy=attack, steps=10**6, trace=10)
    assert res.flips == 0
    eta = float(efficiency(attack.profile, "1/2"))
    assert [w.efficiency for w in res.trace] == pytest.approx([eta] * 10, rel=1e-14)


@pytest.mark.parametrize("trace", [-1, 1001, True, 2.0])
def test_bad_trace(attack, trace):
    with pytest.raises(InvalidInput, match="^trace: "):
        simulate(alpha="1/2", beta=3, n=10, policy=attack, steps=100, trace=trace)
