"""Log-linear learning under attack, simulated (paper §6, docs/methods.md: simulation): ``simulate``.

Every policy runs on the simulation engine (:mod:`solvers.engine.run`), the ring as a cycle
graph: a static one on the same kernels as ``simulate(graph=...)``, a state-dependent or
random one on the engine's jump chain that re-places the adversaries after every flip
(:mod:`solvers.engine.placed`).  Compiled with numba and exact at large β.
Replica r uses seed ``seed + r``; the same arguments give the same result, run to run.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..errors import InvalidInput
from ..model import parse_alpha, parse_profile, parse_ring_size
from ..simulation import (
    MAX_REPLICAS,
    MAX_STEPS,
    MAX_TOTAL_STEPS,
    MAX_TRACE,
    Clock,
    SimulationResult,
    SimulationTooLong,
    TraceWindow,
    check_beta,
    check_int,
    trace_ends,
)
from ..engine.placed import Placer
from ..engine.run import Setup, make_setup, run_replicas
from .policies import Policy, policy_arrays
from .realize import RingAttack
from .stability import check_policy

if TYPE_CHECKING:
    from ..graph.read.graphs import Graph

__all__ = [
    "MAX_SIM_N",
    "MAX_STEPS",
    "MAX_REPLICAS",
    "MAX_TOTAL_STEPS",
    "MAX_TRACE",
    "INITIALS",
    "SimulationResult",
    "SimulationTooLong",
    "TraceWindow",
    "simulate",
]

MAX_SIM_N = 1_000_000
INITIALS = ("target", "random", "all-x", "all-y")
OCCUPANCY_MAX_N = 16


def _as_policy(policy, n) -> tuple[Policy, str | None]:
    if isinstance(policy, RingAttack):
        return policy.policy, policy.profile
    if not isinstance(policy, Policy):
        raise InvalidInput("policy", f"expected a Policy or a RingAttack, got {type(policy).__name__}")
    return policy, policy.target


def _initial_state(initial, target, n, rng) -> np.ndarray:
    if initial == "random":
        return rng.integers(0, 2, n).astype(np.uint8)
    if initial in ("all-x", "all-y"):
        return np.full(n, 0 if initial == "all-x" else 1, np.uint8)
    if initial == "target":
        if target is None:
            raise InvalidInput("initial", "'target' needs a policy with a target profile")
        profile = target
    else:
        if not isinstance(initial, str) or set(initial) - {"x", "y"}:
            raise InvalidInput("initial", f"must be one of {', '.join(INITIALS)} or a profile, got {initial!r}")
        profile = parse_profile(initial, n=n, field="initial")
    return np.array([0 if c == "x" else 1 for c in profile], np.uint8)


def simulate(
    *,
    alpha: object,
    beta: object,
    n: int | None = None,
    policy,
    steps: int,
    replicas: int = 1,
    seed: int = 0,
    initial: str = "target",
    occupancy: bool = False,
    time_limit: float | None = None,
    progress=None,
    graph=None,
    trace: int = 0,
    weight: str | None = None,
    lanes: int = 1,
) -> SimulationResult:
    """Mean efficiency of log-linear learning at ``beta`` under ``policy`` (see module doc).

    ``progress(done, total)`` is called between chunks with the steps simulated so far
    (all replicas); with ``time_limit`` (seconds) a run whose measured pace projects past
    the limit stops early with :class:`SimulationTooLong` (an ``InvalidInput`` on ``steps``).

    ``graph=`` simulates on that graph (:mod:`solvers.graph.simulate.engine`): ``policy`` is a
    graph worst case (its attack, aimed at its target), or a static placement
    ``{"x_adversaries": [...], "y_adversaries": [...]}`` by label (``initial`` then
    random, all-x, all-y or a profile), with ``"random_adversaries": c`` for c more
    y-adversaries drawn afresh at every step on uniform agents off the static ones (c = 1
    with B − 1 static ones drawn uniformly: the DU policy of the proof of Theorem 2.2),
    the frontier DI policy ``{"kind": "frontier", "budget": B, "target": profile}``, or a DI
    policy state by state: a DI worst case on the graph (its policy, aimed at its target) or
    ``{"table": {profile: [placement, ...]}, "target": profile, "budget": B}`` (at most 16
    agents; each step draws the state's placement uniformly from its list; ``budget``, if
    given, bounds every placement).

    ``trace=T`` (at most MAX_TRACE) also returns the efficiency over time: the run cut into
    min(T, steps) equal windows, each window's mean W_t/W_opt averaged over the replicas.

    ``lanes=L`` (static placements, on a ring or an unweighted graph of degree ≤ 15) runs
    each replica as L ≤ 64 chains bit-packed in machine words (:mod:`solvers.engine.packed`):
    every lane is log-linear learning exactly, the lanes of a replica share the revision
    schedule (which agent revises at each step) and choose independently, so a replica's
    mean is over its lanes and the standard error over replicas, which stay independent.
    Every revision is simulated (no jump chain): for β where a good share of steps flip.
    """
    if graph is not None:
        from ..graph.read.graphs import parse_graph

        return _simulate_graph(
            alpha,
            beta,
            n,
            policy,
            steps,
            replicas,
            seed,
            initial,
            occupancy,
            time_limit,
            progress,
            parse_graph(graph, weight=weight),
            trace,
            lanes,
        )
    if weight is not None:
        raise InvalidInput("weight", "edge weights apply to a graph (give graph=)")
    a = parse_alpha(alpha)
    b = check_beta(beta)
    n = parse_ring_size(n, maximum=MAX_SIM_N)
    steps = check_int(steps, "steps", 1, MAX_STEPS)
    replicas = check_int(replicas, "replicas", 1, MAX_REPLICAS)
    seed = check_int(seed, "seed", 0, 2**31 - 1 - MAX_REPLICAS)
    if steps * replicas > MAX_TOTAL_STEPS:
        raise InvalidInput("steps", f"steps × replicas must be at most {MAX_TOTAL_STEPS}, got {steps * replicas}")
    if occupancy and n > OCCUPANCY_MAX_N:
        raise InvalidInput("occupancy", f"state occupancy is recorded for n <= {OCCUPANCY_MAX_N}, got n = {n}")
    pol, target = _as_policy(policy, n)
    check_policy(pol, n)
    if pol.kind != "static" and lanes != 1:
        raise InvalidInput("lanes", f"bit-packed lanes run static placements; the {pol.kind} policy needs lanes = 1")
    ends = trace_ends(trace, steps)
    setup = _ring_setup(pol, target, a, b, occupancy, lanes)

    def start(rng):
        return (1 - np.stack([_initial_state(initial, target, n, rng) for _ in range(lanes)])).astype(np.uint8)

    start(np.random.default_rng(seed))  # bad input is reported before the run
    clock = Clock(steps * replicas * lanes, time_limit, progress)
    return run_replicas(setup, steps, replicas, seed, start, ends, clock, trace > 0)


def cycle(n: int) -> Graph:
    """The n-ring as a graph: agent i between i − 1 and i + 1 (mod n)."""
    from ..graph.read.graphs import Graph  # networkx: loaded when a graph is needed

    i = np.arange(n, dtype=np.int64)
    edges = np.sort(np.stack([i, (i + 1) % n], axis=1), axis=1)
    return Graph(tuple(range(n)), edges[np.lexsort((edges[:, 1], edges[:, 0]))], name=f"ring {n}", transitive=True)


def _ring_setup(pol: Policy, target, a, b, occupancy, lanes) -> Setup:
    """The ring as a cycle graph on the engine (its states 1 = x; the ring's 0 = x): a static
    policy as its placement, any other as a :class:`Placer` re-placed after each flip."""
    n = pol.n
    adv = np.zeros(n, np.int64)
    adv[list(pol.x_adversaries)], adv[list(pol.y_adversaries)] = 1, 2
    tgt = np.array([1 if c == "x" else 0 for c in target], np.uint8) if target else np.zeros(0, np.uint8)
    placer = None
    if pol.kind != "static":
        share = np.zeros(n)
        if pol.kind == "random-uninformed" and pol.random_count:
            free = n - len(pol.y_adversaries)
            share[:] = min(1.0, pol.random_count / free) if free else 0.0
            share[list(pol.y_adversaries)] = 0.0
        placer = Placer(*policy_arrays(pol), share)
    return make_setup(cycle(n), adv, a.numerator, a.denominator, b, tgt, occupancy, lanes, placer)


def _frontier_policy(policy: dict, n: int) -> tuple[str | None, int]:
    """(target or None for all-y, budget) of a graph's frontier policy, checked."""
    unknown = set(policy) - {"kind", "budget", "target"}
    if unknown:
        raise InvalidInput(f"policy.{sorted(unknown)[0]}", "the frontier policy takes its budget and target only")
    target, budget = policy.get("target"), policy.get("budget")
    if budget is None:
        raise InvalidInput("policy.budget", "the frontier policy needs its number of adversaries")
    if target is not None and (not isinstance(target, str) or len(target) != n or set(target) - {"x", "y"}):
        raise InvalidInput("policy.target", f"expected {n} letters x/y (one per agent, in agent order)")
    return target, budget


def _simulate_graph(
    alpha, beta, n, policy, steps, replicas, seed, initial, occupancy, time_limit, progress, graph, trace, lanes
):
    from ..graph.simulate.engine import simulate_on_graph

    if n is not None:
        raise InvalidInput("n", "does not apply to a graph (the graph gives the agents)")
    attack = getattr(policy, "attack", policy)  # a graph WorstCase carries its attack
    extra, frontier, table = 0, None, None
    dynamic = getattr(policy, "dynamic", None)  # DI on a graph: the policy found, state by state
    if dynamic is not None:
        xs, ys, target, table = (), (), dynamic.profile, dynamic.policy
    elif hasattr(attack, "profile") and hasattr(attack, "y_adversaries"):
        xs, ys, target = attack.x_adversaries, attack.y_adversaries, attack.profile
    elif isinstance(policy, dict) and policy.get("kind") == "frontier":
        xs, ys = (), ()
        target, frontier = _frontier_policy(policy, graph.n)
    elif isinstance(policy, dict) and "table" in policy:
        xs, ys = (), ()
        target, table = _table_policy(policy, graph)
    elif isinstance(policy, dict):
        unknown = set(policy) - {"x_adversaries", "y_adversaries", "random_adversaries"}
        if unknown:
            raise InvalidInput(
                f"policy.{sorted(unknown)[0]}",
                "on a graph a policy is a static placement, with random_adversaries, {'kind': 'frontier', "
                "'budget': B} or {'table': {profile: [placements]}, 'target': profile}",
            )
        xs, ys, target = policy.get("x_adversaries", ()), policy.get("y_adversaries", ()), None
        extra = policy.get("random_adversaries", 0)
    else:
        raise InvalidInput(
            "policy",
            "on a graph: a graph worst case, {'x_adversaries': [...], 'y_adversaries': [...], "
            "'random_adversaries': count}, {'kind': 'frontier', 'budget': B} or {'table': {...}, 'target': ...}",
        )
    if target is None and initial == "target" and frontier is None:
        initial = "random"
    return simulate_on_graph(
        alpha=alpha,
        beta=beta,
        graph=graph,
        x_adversaries=xs,
        y_adversaries=ys,
        steps=steps,
        replicas=replicas,
        seed=seed,
        initial=initial,
        target=target,
        time_limit=time_limit,
        progress=progress,
        trace=trace,
        occupancy=occupancy,
        lanes=lanes,
        random_adversaries=extra,
        frontier_budget=frontier,
        table_policy=table,
    )


def _table_policy(policy: dict, graph):
    """(target or None, DIPolicy) of a policy given state by state (DIPolicy.from_table's form)."""
    from ..graph.dynamic.policy import DIPolicy

    unknown = set(policy) - {"table", "target", "budget"}
    if unknown:
        raise InvalidInput(f"policy.{sorted(unknown)[0]}", "a policy table takes its table, budget and target only")
    target = policy.get("target")
    if target is not None and (not isinstance(target, str) or len(target) != graph.n or set(target) - {"x", "y"}):
        raise InvalidInput("policy.target", f"expected {graph.n} letters x/y (one per agent, in agent order)")
    return target, DIPolicy.from_table(graph, policy["table"], policy.get("budget"))
