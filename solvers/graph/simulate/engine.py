"""Log-linear learning on any graph under a static attack: ``simulate(graph=...)``.

Each chunk of a replica runs the per-step kernel when a good share of revisions flip
(the mean flip probability at the chunk's start is at least ``PER_STEP_RATE``) and the
jump chain otherwise (:mod:`solvers.graph.simulate.kernel`); chunk boundaries depend only on the
state, so the same arguments give the same result.  Replica r uses seed ``seed + r``.
"""

from __future__ import annotations

import math
import time

import numpy as np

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
    trace_windows,
)
from ..read.graphs import parse_graph
from .kernel import SMALL_DEGREE, jump, per_step, per_step_small, prob_tables, seed_state
from .kernel_weighted import jump_weighted

__all__ = ["PER_STEP_RATE", "simulate_on_graph"]

PER_STEP_RATE = 0.01
_CHUNK_STEPS = 1 << 24
_CHUNK_FLIPS = 1 << 18


def _initial(graph, initial, target, rng):
    if initial == "random":
        return rng.integers(0, 2, graph.n).astype(np.uint8)
    if initial in ("all-x", "all-y"):
        return np.full(graph.n, 1 if initial == "all-x" else 0, np.uint8)
    prof = target if initial == "target" else initial
    if prof is None:
        raise InvalidInput("initial", "'target' needs a target profile")
    if not isinstance(prof, str) or len(prof) != graph.n or set(prof) - {"x", "y"}:
        raise InvalidInput("initial", f"expected target, random, all-x, all-y or {graph.n} letters x/y")
    return np.array([1 if c == "x" else 0 for c in prof], np.uint8)


def _counts(graph, state, target_arr):
    e, r = graph.edges, graph.edge_weights
    si, sj = state[e[:, 0]], state[e[:, 1]]
    mismatch = int(np.sum(state != target_arr)) if target_arr.size else 0
    return np.array([int(r[(si == 1) & (sj == 1)].sum()), int(r[(si == 0) & (sj == 0)].sum()), mismatch], np.int64)


class _Replica:
    """One replica's run: the state, its neighbour counts and random streams, advanced in
    chunks (each picks its kernel from the state at its start)."""

    def __init__(self, graph, state, adv, tables, p, q, seed, target_arr, beta):
        self.graph, self.state, self.adv, self.tables, self.p, self.q = graph, state, adv, tables, p, q
        self.seed, self.target, self.beta = seed, target_arr, beta
        r = graph.edge_weights
        self.kx = np.zeros(graph.n, np.int64)  # Σ r_e over each agent's x-neighbours
        np.add.at(self.kx, graph.edges[:, 0], r * state[graph.edges[:, 1]])
        np.add.at(self.kx, graph.edges[:, 1], r * state[graph.edges[:, 0]])
        self.counts = _counts(graph, state, target_arr)
        self.sums = np.zeros(2)  # Σ welfare over steps, steps at the target
        self.rng = seed_state(seed)
        self.flips, self.first_jump, self.done = 0, True, 0
        self.small = int(graph.degrees.max(initial=0)) <= SMALL_DEGREE
        self.chunk = max(1, min(_CHUNK_STEPS, (1 << 62) // max((q + p) * int(r.sum()), 1)))  # sums cannot overflow

    def advance_to(self, end: int, clock) -> None:
        if self.graph.weighted:
            return self._advance_weighted(end, clock)
        indptr, indices = self.graph.csr
        offset, prob, thr = self.tables
        state, kx, adv, p, q = self.state, self.kx, self.adv, self.p, self.q
        while self.done < end:
            remaining = end - self.done
            px = prob[offset + 3 * kx + adv]
            rate = float(np.mean(np.where(state == 1, 1.0 - px, px)))
            if rate >= PER_STEP_RATE:
                kernel = per_step_small if self.small else per_step
                k, done = kernel(
                    state,
                    kx,
                    indptr,
                    indices,
                    adv,
                    offset,
                    thr,
                    min(remaining, self.chunk),
                    _CHUNK_FLIPS,
                    self.rng,
                    self.counts,
                    self.target,
                    p,
                    q,
                    self.sums,
                )
            else:
                k, done = jump(
                    state,
                    kx,
                    indptr,
                    indices,
                    adv,
                    offset,
                    prob,
                    remaining,
                    _CHUNK_FLIPS,
                    self.seed,
                    self.first_jump,
                    self.counts,
                    self.target,
                    p,
                    q,
                    self.sums,
                )
                self.first_jump = False
            self.done += done
            self.flips += k
            clock.advance(done)

    def _advance_weighted(self, end: int, clock) -> None:
        g = self.graph
        indptr, indices = g.csr
        weights = g.csr_weights
        while self.done < end:
            k, done = jump_weighted(
                self.state,
                self.kx,
                g.weighted_degrees,
                indptr,
                indices,
                weights,
                self.adv,
                self.p,
                self.q,
                g.weight_scale,
                self.beta,
                end - self.done,
                _CHUNK_FLIPS,
                self.seed,
                self.first_jump,
                self.counts,
                self.target,
                self.sums,
            )
            self.first_jump = False
            self.done += done
            self.flips += k
            clock.advance(done)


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
) -> SimulationResult:
    """Mean efficiency of log-linear learning on ``graph`` under a static placement
    (``trace`` as in :func:`solvers.ring.simulate.simulate`)."""
    a = parse_alpha(alpha)
    b = check_beta(beta)
    g = parse_graph(graph)
    steps = check_int(steps, "steps", 1, MAX_STEPS)
    replicas = check_int(replicas, "replicas", 1, MAX_REPLICAS)
    seed = check_int(seed, "seed", 0, 2**31 - 1 - MAX_REPLICAS)
    if steps * replicas > MAX_TOTAL_STEPS:
        raise InvalidInput("steps", f"steps × replicas must be at most {MAX_TOTAL_STEPS}, got {steps * replicas}")
    sx, sy = g.indicator(x_adversaries, "x_adversaries"), g.indicator(y_adversaries, "y_adversaries")
    if (sx & sy).any():
        raise InvalidInput("y_adversaries", "an agent has an x- and a y-adversary (one per agent)")
    adv = (sx + 2 * sy).astype(np.int64)
    if target is not None and (len(target) != g.n or set(target) - {"x", "y"}):
        raise InvalidInput("target", f"expected {g.n} letters x/y (one per agent, in agent order)")
    target_arr = np.array([1 if c == "x" else 0 for c in target], np.uint8) if target else np.zeros(0, np.uint8)
    p, q = a.numerator, a.denominator
    tables = None if g.weighted else prob_tables(g.degrees, p, q, b)
    clock = Clock(steps * replicas, time_limit, progress)
    means, hits_total, flips_total, running = [], 0, 0, []
    ends = trace_ends(trace, steps)
    for r in range(replicas):
        state = _initial(g, initial, target, np.random.default_rng(seed + r))
        run, at_ends = _Replica(g, state, adv, tables, p, q, seed + r, target_arr, b), []
        full = (q + p) * int(g.edge_weights.sum())  # q·s·W½ of all-x
        for end in ends:
            run.advance_to(end, clock)
            at_ends.append(float(run.sums[0]) / full)
        running.append(at_ends)
        means.append(run.sums[0] / steps / full)
        hits_total += int(run.sums[1])
        flips_total += run.flips
    wall = max(time.perf_counter() - clock.start, 1e-9)
    mean = float(np.mean(means))
    stderr = float(np.std(means, ddof=1) / math.sqrt(replicas)) if replicas > 1 else None
    return SimulationResult(
        mean,
        stderr,
        hits_total / (steps * replicas) if target else None,
        steps * replicas / wall,
        flips_total / wall,
        tuple(means),
        flips_total,
        steps,
        replicas,
        b,
        seed,
        None,
        trace_windows(ends, running, trace > 0),
    )
