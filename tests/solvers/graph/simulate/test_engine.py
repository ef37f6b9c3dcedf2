"""Log-linear learning on graphs (solvers.engine through simulate(graph=...)): the Gibbs law, both
kernels, chunking, reproducibility, bad input."""

import importlib
import itertools
from fractions import Fraction

import numpy as np
import pytest

from solvers import InvalidInput, simulate, worst_case
from solvers.graph.read.graphs import parse_graph

GRAPH = {"edges": [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2], [3, 4], [4, 5]]}
sim_module = importlib.import_module("solvers.engine.run")


def _gibbs_mean(graph, alpha, beta, xs, ys):
    """E[η] under the stationary law ∝ exp(β φ) (log-linear learning on a potential game)."""
    g = parse_graph(graph)
    a = float(alpha)
    P = np.array(list(itertools.product([0, 1], repeat=g.n)))
    e = g.edges
    w = (1 + a) * np.sum(P[:, e[:, 0]] & P[:, e[:, 1]], 1) + np.sum((1 - P[:, e[:, 0]]) & (1 - P[:, e[:, 1]]), 1)
    phi = w + (1 + a) * P[:, xs].sum(1) + (1 - P[:, ys]).sum(1)
    pi = np.exp(beta * (phi - phi.max()))
    pi /= pi.sum()
    return float(np.sum(pi * w / ((1 + a) * g.m)))


@pytest.mark.parametrize("rate", [0.0, 2.0])  # 0: always per step, 2: always the jump chain
@pytest.mark.parametrize("beta", [0.5, 1.5])
def test_both_kernels_follow_the_gibbs_law(monkeypatch, rate, beta):
    monkeypatch.setattr(sim_module, "PER_STEP_RATE", rate)
    res = simulate(
        alpha="1/2",
        beta=beta,
        graph=GRAPH,
        policy={"x_adversaries": [1], "y_adversaries": [4]},
        steps=2_000_000,
        replicas=4,
        initial="random",
        seed=3,
    )
    exact = _gibbs_mean(GRAPH, Fraction(1, 2), beta, [1], [4])
    assert abs(res.mean_efficiency - exact) < 5 * res.stderr + 1e-3


def test_the_branch_free_kernel_is_the_same_chain(monkeypatch):
    monkeypatch.setattr(sim_module, "PER_STEP_RATE", 0.0)
    runs = []
    for small_degree in (8, -1):  # per_step_small, then per_step
        monkeypatch.setattr(sim_module, "SMALL_DEGREE", small_degree)
        runs.append(
            simulate(
                alpha="1/2", beta=1, graph=GRAPH, policy={"y_adversaries": [4]}, steps=200_000, seed=5, initial="random"
            )
        )
    assert runs[0].flips > 0 and runs[0].replica_means == runs[1].replica_means and runs[0].flips == runs[1].flips


def test_chunks_do_not_change_the_run(monkeypatch):
    kw = dict(
        alpha="3/10",
        beta=2,
        graph={"family": "ring", "n": 30},
        policy={"y_adversaries": list(range(0, 30, 3))},
        steps=300_000,
        replicas=2,
        seed=1,
        initial="random",
    )
    whole = simulate(**kw)
    monkeypatch.setattr(sim_module, "_CHUNK_STEPS", 1000)
    monkeypatch.setattr(sim_module, "_CHUNK_FLIPS", 50)
    assert simulate(**kw).replica_means == whole.replica_means


def test_a_worst_case_attack_holds_its_target_at_large_beta():
    ring = {"family": "ring", "n": 20}
    wc = worst_case("SI", alpha="1/2", gamma="3/5", graph=ring, ties="strict")
    res = simulate(alpha="1/2", beta=25, graph=ring, policy=wc, steps=10**8, replicas=2)
    assert res.time_at_target > 0.999 and abs(res.mean_efficiency - float(wc.efficiency)) < 1e-4


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(policy={"y_adversaries": ["nope"]}), "y_adversaries[0]"),
        (dict(policy={"kind": "static"}), "policy.kind"),
        (dict(policy={"x_adversaries": [0], "y_adversaries": [0]}), "y_adversaries"),
        (dict(n=6), "n"),
        (dict(initial="xy"), "initial"),
        (dict(beta=0), "beta"),
        (dict(policy="static"), "policy"),
    ],
)
def test_bad_input(kwargs, field):
    kwargs = {"alpha": "1/2", "beta": 1, "graph": GRAPH, "policy": {}, "steps": 10, "initial": "random", **kwargs}
    with pytest.raises(InvalidInput) as err:
        simulate(**kwargs)
    assert err.value.field == field
