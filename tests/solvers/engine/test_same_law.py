"""Both simulation doors on one engine (issue 21, item 9): on small rings under a static
placement at β = 1, the ring door (``simulate(n=...)``) and the graph door
(``simulate(graph=...)``) run the same kernels, and the time each spends in every state
matches the stationary Gibbs law π(b) ∝ exp(β φ(b)) (φ the potential, enumerated exactly),
for one chain per replica, for 64 bit-packed lanes per replica and for the jump chain.

The statistics: replicas are independent (seeds seed + r; the lanes inside a replica are
not, they share the revision schedule, so a replica's occupancy over its lanes is one
sample).  For each state b, the R replica occupancies are iid with mean π(b) up to the
start's bias (O(τ/S), τ the relaxation time, a few hundred steps here, S = 3·10⁵: below
1e-3 of the spread allowed).  Each state is tested by Student's t with R − 1 degrees of
freedom at level 1e-5 / 2ⁿ (Bonferroni), so a correct engine fails a row with probability
below 1e-5; the same for the difference of the two doors.  Total variation is checked
against a loose 0.01 as well.
"""

import importlib
import math

import numpy as np
import pytest
from scipy import stats

from solvers.model import potential
from solvers.ring.policies import Policy
from solvers.ring.simulate import simulate

engine = importlib.import_module("solvers.engine.run")

ALPHA, BETA, R, STEPS = "3/10", 1.0, 24, 300_000
CASES = [(4, (0,), (2,)), (5, (1,), (3, 4)), (6, (0,), (2, 3))]


def _gibbs(n, xs, ys):
    profiles = ["".join("y" if (s >> i) & 1 else "x" for i in range(n)) for s in range(1 << n)]
    phi = np.array([float(potential(b, ALPHA, x_adversaries=xs, y_adversaries=ys)) for b in profiles])
    w = np.exp(BETA * (phi - phi.max()))
    return w / w.sum()


def _occupancies(door, n, xs, ys, lanes):
    """One occupancy vector per independent replica (R runs of one replica each)."""
    kw = dict(alpha=ALPHA, beta=BETA, steps=STEPS, initial="random", occupancy=True, lanes=lanes)
    if door == "ring":
        kw.update(n=n, policy=Policy("static", n, xs, ys))
    else:
        kw.update(graph={"family": "ring", "n": n}, policy={"x_adversaries": list(xs), "y_adversaries": list(ys)})
    return np.array([simulate(**kw, seed=100 * r).occupancy for r in range(R)])


def _t_limit(n):
    return stats.t.ppf(1 - 1e-5 / (2 * 2**n), R - 1)


@pytest.mark.parametrize("mode", ["per-step", "packed", "jump"])
@pytest.mark.parametrize("n, xs, ys", CASES)
def test_both_doors_follow_the_gibbs_law_and_agree(monkeypatch, mode, n, xs, ys):
    if mode == "jump":
        monkeypatch.setattr(engine, "PER_STEP_RATE", 2.0)  # every chunk on the jump chain
    lanes = 64 if mode == "packed" else 1
    pi = _gibbs(n, xs, ys)
    ring, graph = (_occupancies(door, n, xs, ys, lanes) for door in ("ring", "graph"))
    limit = _t_limit(n)
    for occ in (ring, graph):
        mean, se = occ.mean(0), occ.std(0, ddof=1) / math.sqrt(R)
        assert np.all(np.abs(mean - pi) <= limit * se + 1e-12), np.max(np.abs(mean - pi) / se)
        assert 0.5 * np.abs(mean - pi).sum() < 0.01
    se2 = np.sqrt(ring.var(0, ddof=1) / R + graph.var(0, ddof=1) / R)
    assert np.all(np.abs(ring.mean(0) - graph.mean(0)) <= limit * se2 + 1e-12)


@pytest.mark.parametrize("lanes", [1, 64])
def test_the_two_doors_are_one_run_on_the_same_ring(monkeypatch, lanes):
    """From the same profile, seed and placement the doors give the same run, bit for bit,
    through the one engine entry point."""
    calls = []
    real = engine.run_replicas
    monkeypatch.setattr(engine, "run_replicas", lambda *a: calls.append(a[0].graph.n) or real(*a))
    for module in ("solvers.ring.simulate", "solvers.graph.simulate.engine"):
        monkeypatch.setattr(importlib.import_module(module), "run_replicas", engine.run_replicas)
    kw = dict(alpha=ALPHA, beta=BETA, steps=100_000, replicas=3, seed=9, initial="all-x", lanes=lanes)
    ring = simulate(n=6, policy=Policy("static", 6, (0,), (2, 3)), **kw)
    graph = simulate(graph={"family": "ring", "n": 6}, policy={"x_adversaries": [0], "y_adversaries": [2, 3]}, **kw)
    assert calls == [6, 6]
    assert ring.replica_means == graph.replica_means and ring.flips == graph.flips > 0


def test_packed_lanes_reproduce_and_count_every_lane():
    kw = dict(
        alpha=ALPHA,
        beta=BETA,
        n=30,
        policy=Policy("static", 30, (0,), (5, 9)),
        steps=50_000,
        replicas=2,
        initial="random",
    )
    one, two = simulate(**kw, lanes=64, seed=4), simulate(**kw, lanes=64, seed=4)
    assert one.replica_means == two.replica_means and one.flips == two.flips
    assert one.lanes == 64 and simulate(**kw, lanes=64, seed=5).replica_means != one.replica_means
    assert 0.1 < one.flips / (64 * 2 * 50_000) < 0.5  # a good share of revisions flip at β = 1


def test_packed_lanes_cut_into_chunks_are_the_same_run(monkeypatch):
    kw = dict(alpha=ALPHA, beta=2, n=12, policy=Policy("static", 12, (0,), (3, 7), target="x" * 12), steps=30_000)
    kw.update(replicas=2, seed=3, initial="random", lanes=64, trace=5)
    whole = simulate(**kw)
    monkeypatch.setattr(engine, "_CHUNK_STEPS", 777)
    monkeypatch.setattr(engine, "_CHUNK_FLIPS", 5)
    cut = simulate(**kw)
    assert cut.replica_means == whole.replica_means and cut.flips == whole.flips
    assert cut.time_at_target == whole.time_at_target and cut.trace == whole.trace


@pytest.mark.parametrize(
    "kwargs",
    [
        dict(lanes=0),
        dict(lanes=65),
        dict(lanes=True),
        dict(lanes=2, policy="DI"),
        dict(lanes=2, graph={"edges": [[0, 1, 2], [1, 2, 1]]}),
    ],
)
def test_bad_lanes(kwargs):
    from solvers import InvalidInput
    from solvers.ring.realize import realize

    base = dict(alpha="1/2", beta=1, n=10, policy=Policy("static", 10), steps=10, initial="random")
    if kwargs.get("policy") == "DI":
        kwargs["policy"] = realize("DI", alpha="1/2", gamma="3/5", n=10, ties="strict")
    if "graph" in kwargs:
        base.pop("n")
        base["policy"] = {}
    with pytest.raises(InvalidInput, match="^lanes: "):
        simulate(**{**base, **kwargs})
