"""Log-linear learning on any graph under a static attack or a DI policy: ``simulate(graph=...)``.

The graph door of the simulation engine (:mod:`solvers.engine.run`, which the ring door
shares): this module reads the placement or the policy, the target and the initial
profiles.  A DI policy is the frontier policy aimed at a target
(:mod:`solvers.engine.graph_policies`), re-placed after every flip, on graphs of any size
(what it achieves there is a simulation, not a worst case), or a policy given state by
state on graphs of at most 16 agents (the DI worst case's), each step drawing the
state's placement uniformly from its support.  Replica r uses seed ``seed + r``.
"""

from __future__ import annotations

import numpy as np

from ...engine.graph_policies import GRAPH_FRONTIER
from ...engine.placed import GRAPH_TABLE, Placer, static_placer
from ...engine.run import PER_STEP_RATE, make_setup, run_replicas
from ...errors import InvalidInput
from ...model import parse_alpha
from ...simulation import (
    MAX_REPLICAS,
    MAX_STEPS,
    MAX_TOTAL_STEPS,
    Clock,
    SimulationResult,
    check_beta,
    check_int,
    trace_ends,
)
from ..read.graphs import parse_graph

__all__ = ["PER_STEP_RATE", "OCCUPANCY_MAX_N", "simulate_on_graph", "support_shares"]

OCCUPANCY_MAX_N = 16


def _initial(graph, initial, target, lanes):
    """(rng → (lanes, n) uint8 profiles, 1 = x): random draws each lane independently."""
    if initial == "random":
        return lambda rng: rng.integers(0, 2, (lanes, graph.n)).astype(np.uint8)
    if initial in ("all-x", "all-y"):
        return lambda rng: np.full((lanes, graph.n), 1 if initial == "all-x" else 0, np.uint8)
    prof = target if initial == "target" else initial
    if prof is None:
        raise InvalidInput("initial", "'target' needs a target profile")
    if not isinstance(prof, str) or len(prof) != graph.n or set(prof) - {"x", "y"}:
        raise InvalidInput("initial", f"expected target, random, all-x, all-y or {graph.n} letters x/y")
    row = np.array([1 if c == "x" else 0 for c in prof], np.uint8)
    return lambda rng: np.tile(row, (lanes, 1))


def _random_placer(g, adv: np.ndarray, count: int, lanes: int):
    """The jump chain's random share: count/(agents off the static placement) each, or None."""
    count = check_int(count, "random_adversaries", 0, g.n)
    if count == 0:
        return None
    if g.weighted or lanes != 1:
        raise InvalidInput("random_adversaries", "random adversaries run one lane on an unweighted graph")
    free = adv == 0
    room = int(free.sum())
    if count > room:
        raise InvalidInput("random_adversaries", f"at most the {room} agents without an adversary, got {count}")
    return static_placer(g.n, np.where(free, count / room, 0.0))


def _frontier_placer(g, budget, adv: np.ndarray, random_adversaries, goal: np.ndarray) -> Placer:
    """The frontier policy with ``budget`` adversaries aimed at ``goal`` (1 = x), alone (no
    static or random ones)."""
    budget = check_int(budget, "policy.budget", 0, g.n)
    if adv.any() or random_adversaries:
        raise InvalidInput("policy.budget", "the frontier policy places all its adversaries itself")
    if g.weighted:
        raise InvalidInput("policy.kind", "the frontier policy is simulated on unweighted graphs")
    z, one = np.zeros(g.n, np.uint8), np.zeros(1, np.int64)
    return Placer(GRAPH_FRONTIER, z, z, one, one, one, np.zeros(1, np.uint8), 0, np.zeros(g.n), budget, goal)


def support_shares(adv: np.ndarray) -> np.ndarray:
    """(2ⁿ, n, 3) float: in each state, the share of its distinct placements (``adv`` as
    :class:`~solvers.graph.dynamic.policy.DIPolicy` keeps them, padded by repeats) that give
    agent i no adversary, an x- or a y-adversary."""
    size, width, n = adv.shape
    first = np.ones((size, width), bool)
    for j in range(1, width):
        for k in range(j):
            first[:, j] &= ~(adv[:, k] == adv[:, j]).all(axis=1)
    weight = first / first.sum(axis=1, keepdims=True)
    return np.stack([(weight[:, :, None] * (adv == c)).sum(axis=1) for c in range(3)], axis=2)


def _table_placer(g, policy, adv: np.ndarray, random_adversaries) -> Placer:
    """A DI policy state by state (drawn uniformly from each state's support), alone."""
    if adv.any() or random_adversaries:
        raise InvalidInput("policy.table", "a policy table places all its adversaries itself")
    if g.weighted:
        raise InvalidInput("policy.table", "policy tables are simulated on unweighted graphs")
    if policy.n != g.n:
        raise InvalidInput("policy.table", f"the table is for {policy.n} agents, the graph has {g.n}")
    z, one = np.zeros(g.n, np.uint8), np.zeros(1, np.int64)
    mixes = support_shares(policy.adv)
    return Placer(GRAPH_TABLE, z, z, one, one, one, np.zeros(1, np.uint8), 0, np.zeros(g.n), policy.budget, None, mixes)


def simulate_on_graph(
    *,
    alpha,
    beta,
    graph,
    x_adversaries=(),
    y_adversaries=(),
    steps: int,
    replicas: int = 1,
    seed: int = 0,
    initial: str = "target",
    target: str | None = None,
    time_limit: float | None = None,
    progress=None,
    trace: int = 0,
    occupancy: bool = False,
    lanes: int = 1,
    random_adversaries: int = 0,
    frontier_budget: int | None = None,
    table_policy=None,
) -> SimulationResult:
    """Mean efficiency of log-linear learning on ``graph`` under a static placement
    (``trace``, ``occupancy`` and ``lanes`` as in :func:`solvers.ring.simulate.simulate`;
    occupancy indexes a state by the bits of the agents playing y, in agent order).
    ``random_adversaries`` y-adversaries more are drawn afresh at every step on uniform
    agents off the static ones: with one, the DU policy of the proof of Theorem 2.2.
    ``frontier_budget`` B runs the DI frontier policy with B adversaries instead (no static
    placement), aimed at ``target`` (default all-y; the time there is reported);
    ``table_policy`` (a :class:`~solvers.graph.dynamic.policy.DIPolicy`) runs that policy,
    each step drawing the state's placement uniformly from its support."""
    a = parse_alpha(alpha)
    b = check_beta(beta)
    g = parse_graph(graph)
    steps = check_int(steps, "steps", 1, MAX_STEPS)
    replicas = check_int(replicas, "replicas", 1, MAX_REPLICAS)
    seed = check_int(seed, "seed", 0, 2**31 - 1 - MAX_REPLICAS)
    if steps * replicas > MAX_TOTAL_STEPS:
        raise InvalidInput("steps", f"steps × replicas must be at most {MAX_TOTAL_STEPS}, got {steps * replicas}")
    if occupancy and g.n > OCCUPANCY_MAX_N:
        raise InvalidInput("occupancy", f"state occupancy is recorded for n <= {OCCUPANCY_MAX_N}, got n = {g.n}")
    sx, sy = g.indicator(x_adversaries, "x_adversaries"), g.indicator(y_adversaries, "y_adversaries")
    if (sx & sy).any():
        raise InvalidInput("y_adversaries", "an agent has an x- and a y-adversary (one per agent)")
    if target is not None and (len(target) != g.n or set(target) - {"x", "y"}):
        raise InvalidInput("target", f"expected {g.n} letters x/y (one per agent, in agent order)")
    target_arr = np.array([1 if c == "x" else 0 for c in target], np.uint8) if target else np.zeros(0, np.uint8)
    adv = (sx + 2 * sy).astype(np.int64)
    if table_policy is not None:
        placer = _table_placer(g, table_policy, adv, random_adversaries)
    elif frontier_budget is not None:
        if target is None:
            target, target_arr = "y" * g.n, np.zeros(g.n, np.uint8)
        placer = _frontier_placer(g, frontier_budget, adv, random_adversaries, target_arr)
    else:
        placer = _random_placer(g, adv, random_adversaries, lanes)
    setup = make_setup(g, adv, a.numerator, a.denominator, b, target_arr, occupancy, lanes, placer)
    start = _initial(g, initial, target, lanes)
    ends = trace_ends(trace, steps)
    clock = Clock(steps * replicas * lanes, time_limit, progress)
    return run_replicas(setup, steps, replicas, seed, start, ends, clock, trace > 0)
