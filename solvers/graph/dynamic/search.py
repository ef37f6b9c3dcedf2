"""The exact worst case of the dynamic informed adversary on a small graph.

**Method.**  The static worst case (SI) is a DI policy, so its η bounds the answer; its
exact value comes first (:func:`solvers.graph.solve.solve_si`), then the frontier policy
built for the graph (:mod:`.constructed`), judged exactly, where it does better.  Then the
targets t of lower welfare than the better of the two are taken in increasing welfare.
A first scan (at most :data:`_SCAN_SHARE` of the time) tries each by quick tests and by
policies aimed at it (below) until one of those policies holds its target: the best policy
achieved.  Then for each target the scan left below it, in order, column-and-constraint
generation (:mod:`.rounds`) decides whether some policy makes t stochastically stable
(``strict``: the only stable state):

1. the master proposes a policy and a tree into t of cost C: one column per state's
   option (:mod:`.options`) for a quarter of the target's time, then the compact master
   (:mod:`.master`), both with the path cuts of :mod:`.paths` (a rival's tree rerooted
   from the master's own), the first also, after a few rounds, with all of them at once:
   the game of :mod:`.game` as rows over its options (:meth:`.options.OptionMaster.add_game`);
2. the policy's exact stochastic potentials (:mod:`solvers.resistance_trees`) either show
   t stable (uniquely) — then t is the answer, with the policy as its certificate — or
   name the classes whose potential is below C (``strict``: not above it), and a least
   tree into each (:mod:`.cuts`) enters the master as a cut that stands for every tree
   along a ranking of its states (:mod:`.master`), kept in a pool shared by the targets
   (:mod:`.pool`);
3. an infeasible master proves that no policy makes t stable.

In the scan a target is tried by three quick tests: :func:`.bounds.impossible` (its
class alone), :func:`.bounds.outpriced` (its least tree with every move attacked against a
rival's tree that no policy can raise past a ceiling) and :func:`.game.rerooted` (the path
cuts of every path out of t at once, as a game against every policy, with the free basins
of :mod:`.basins` that a tree into t must climb out of); a target they leave, by policies
aimed at it and judged exactly (:func:`.starts.aimed_policy`: the frontier policy and the
policies on its attacked least trees, their defenders learned from the rivals' trees,
:mod:`.tree_policy`).

The master searches deterministic policies only: randomizing never helps (the reduction
in :mod:`.levels`), so ``randomized`` changes what is claimed, not what is searched.

The first stable target is the worst case: every target of lower welfare was proven
impossible, and η of the returned policy, evaluated again from scratch
(:func:`.evaluate.evaluate_policy`), equals its welfare.  Without one the starting policy
stands.  A run stopped by its time limit returns the best policy found (by the scan, the
masters or the start) and the welfare of the first undecided target as a proven lower
bound.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ...errors import InvalidInput
from ..read.graphs import Graph
from .basins import Basins, free_basins
from .bounds import impossible, outpriced, rival_ceilings
from .evaluate import evaluate_policy, state_welfare
from .game import rerooted
from .levels import Levels, move_levels
from .master import Master
from .options import OptionMaster, option_count
from .paths import short_paths
from .policy import MAX_DI_AGENTS, DIPolicy, state_profile
from .pool import CutPool
from .rounds import run_master
from .starts import aimed_policy, frontier_start, static_start

__all__ = ["MAX_SEARCH_AGENTS", "DISearch", "di_search"]

MAX_SEARCH_AGENTS = 10
_OPTION_LIMIT = 200_000  # option columns; past it the compact master (:mod:`.master`) alone
_OPTION_SHARE = 1 / 4  # of a target's time left, for the option master
_LEARN_ROUNDS = 20  # rounds of learning the defenders of a target's tree policy (:mod:`.tree_policy`)
_SCAN_SHARE = 0.15  # of the time limit, for the first scan of the targets (:func:`di_search`)
_BASIN_SHARE = 0.6  # of the time limit, by when the free basins' floors (:mod:`.basins`) stop


@dataclass(frozen=True, eq=False)
class DISearch:
    """The DI worst case: η of ``policy`` at ``profile`` (exact), the proven lower bound,
    and how the search went."""

    efficiency: Fraction
    lower_bound: Fraction
    proven: bool
    profile: str
    policy: DIPolicy
    static: bool  # the static worst case was not beaten
    si_efficiency: Fraction
    si_proven: bool  # false: SI was not proven in time, si_efficiency is its placement's value
    targets_decided: int
    cut_rounds: int
    seconds: float


def _ruled_out(
    levels: Levels, t: int, budget: int, strict: bool, ceilings: np.ndarray | None, basins: Basins | None
) -> bool:
    """The quick tests of the module docstring, cheapest first; the ceilings' test and the
    game only where ``ceilings`` are given and the game's options number at most
    :data:`_OPTION_LIMIT`."""
    if impossible(levels, t, budget, strict):
        return True
    if ceilings is None:
        return False
    if outpriced(levels, t, ceilings, strict):
        return True
    return option_count(levels, t, budget) <= _OPTION_LIMIT and rerooted(levels, t, budget, strict, basins)


def _masters(levels: Levels, t: int, budget: int, threshold: int, basins: Basins | None):
    """The masters tried for target t, each with the share of the time left it may use:
    one column per state's option (:mod:`.options`, while they number at most
    :data:`_OPTION_LIMIT`) for a quarter of it, then the compact one (:mod:`.master`) — the
    first proves most targets faster, the second finds some policies the first does not
    (bench/RESULTS.md, tenth session); both with the path cuts of one and two moves out
    of t (:mod:`.paths`), the first with the game's rows too after
    :data:`_GAME_ROUNDS` rounds, its walker stopping in the free ``basins``."""
    if option_count(levels, t, budget) <= _OPTION_LIMIT:
        yield OptionMaster(levels, t, budget, threshold, None if basins is None else basins.bonus(t)), _OPTION_SHARE
    yield Master(levels, t, budget, threshold), 1.0


def _decide(
    levels: Levels, t: int, budget: int, strict: bool, deadline: float, pool: CutPool, basins: Basins | None = None
):
    """(policy making t stable, rounds) / (None, rounds) when none does / (False, rounds) on
    time, from the masters of :func:`_masters` in turn."""
    rounds = 0
    for master, share in _masters(levels, t, budget, 1 if strict else 0, basins):
        left = deadline - time.perf_counter()
        master.add_paths(short_paths(t, levels.zero.shape[1]))
        found, r = run_master(master, levels, t, budget, strict, time.perf_counter() + share * left, pool)
        rounds += r
        if found is not False or time.perf_counter() > deadline:
            return found, rounds
    return False, rounds


class _Targets:
    """The targets below the starting policy, in increasing welfare, and what is known of
    them: the scan's place, the targets decided (with their images under the graph's
    automorphisms, which share a verdict), the shared pool of cuts and the free basins."""

    def __init__(self, graph: Graph, alpha: Fraction, levels: Levels, budget: int, ties: str, below: Fraction):
        self.graph, self.alpha, self.levels, self.budget, self.ties = graph, alpha, levels, budget, ties
        self.exact = graph.n <= MAX_SEARCH_AGENTS
        self.total = (alpha.numerator + alpha.denominator) * int(graph.edge_weights.sum())
        self.welfare = state_welfare(graph, alpha, np.arange(1 << graph.n))
        ranked = np.lexsort((np.arange(self.welfare.size), self.welfare))
        self.order = [int(s) for s in ranked if self.eta(int(s)) < below]
        self.pool = CutPool(graph) if self.exact else None
        self.ceilings = rival_ceilings(levels, budget) if self.exact else None
        self.basins: Basins | None = None  # found at the first target the game and the option master take
        self.done: set[int] = set()
        self.seen = self.decided = self.rounds = 0

    def eta(self, t: int) -> Fraction:
        return Fraction(int(self.welfare[t]), self.total)

    def settle(self, t: int) -> None:
        self.decided += 1
        if self.pool is not None:
            self.done.update(int(m[t]) for m in self.pool.maps)

    def scan(self, until: float, basins_by: float) -> tuple[list[int], tuple[int, DIPolicy] | None]:
        """On from the scan's place: the quick tests, then the aimed policies, until one
        holds its target (returned with it), every target is seen, or ``until``; and the
        targets left on the way."""
        lv, budget = self.levels, self.budget
        left: list[int] = []
        while self.seen < len(self.order):
            t = self.order[self.seen]
            self.seen += 1
            if t in self.done:
                continue
            if self.basins is None and self.exact and option_count(lv, t, budget) <= _OPTION_LIMIT:
                self.basins = free_basins(lv, basins_by)
            if _ruled_out(lv, t, budget, self.ties == "strict", self.ceilings, self.basins):
                self.settle(t)
            else:
                rounds = _LEARN_ROUNDS if self.exact else 0
                aimed = aimed_policy(self.graph, self.alpha, lv, budget, t, self.eta(t), self.ties, rounds)
                if aimed is not None:
                    return left, (t, aimed)
                left.append(t)
            if time.perf_counter() > until:
                break
        return left, None

    def decide(self, t: int, deadline: float):
        """A policy making t stable / None (no policy does) / False (not decided in time)."""
        if self.pool is None:  # beyond the exact search a target left is not decided
            return False
        found, r = _decide(self.levels, t, self.budget, self.ties == "strict", deadline, self.pool, self.basins)
        self.rounds += r
        if found is not False:
            self.settle(t)
        if found is not None and found is not False:
            v = evaluate_policy(self.graph, self.alpha, found, state_profile(t, self.graph.n))
            assert v.target_stable and v.efficiency == self.eta(t) and (self.ties != "strict" or v.target_unique)
        return found


def di_search(graph: Graph, alpha: Fraction, budget: int, *, ties: str, time_limit: float) -> DISearch:
    """The module docstring's search (arguments checked by the caller).  Past
    :data:`MAX_SEARCH_AGENTS` (up to :data:`~.policy.MAX_DI_AGENTS`) only the quick test
    decides targets: the answer is the better starting policy, proven when no target below
    it survives the test, else an interval whose lower end is the first target it leaves."""
    if graph.n > MAX_DI_AGENTS:
        raise InvalidInput("graph", f"DI policies are evaluated on graphs of at most {MAX_DI_AGENTS} agents")
    start = time.perf_counter()
    deadline = start + time_limit
    si_eta, si_profile, si_policy, si_proven = static_start(graph, alpha, budget, ties, 0.5 * time_limit)
    levels = move_levels(graph, alpha)
    best = frontier_start(graph, alpha, levels, budget, ties, si_eta) or (si_eta, si_profile, si_policy)
    targets = _Targets(graph, alpha, levels, budget, ties, best[0])

    def result(bound: Fraction) -> DISearch:
        eta, profile, policy = best
        seconds, static = time.perf_counter() - start, policy is si_policy
        return DISearch(
            eta,
            bound,
            eta == bound,
            profile,
            policy,
            static,
            si_eta,
            si_proven,
            targets.decided,
            targets.rounds,
            seconds,
        )

    basins_by = start + _BASIN_SHARE * time_limit
    left, hit = targets.scan(start + _SCAN_SHARE * time_limit if targets.exact else deadline, basins_by)
    while True:
        if hit is not None:  # an achieved policy: the answer, or the interval's upper end
            best = (targets.eta(hit[0]), state_profile(hit[0], graph.n), hit[1])
        for t in (t for t in left if t not in targets.done):
            found = targets.decide(t, deadline)
            if found is False:
                return result(targets.eta(t))
            if found is not None:  # every target below t is ruled out
                best = (targets.eta(t), state_profile(t, graph.n), found)
                return result(best[0])
        if hit is not None or targets.seen == len(targets.order):  # every target below is ruled out
            return result(best[0])
        if time.perf_counter() > deadline:  # every target before the scan's place is ruled out
            return result(targets.eta(targets.order[targets.seen]))
        left, hit = targets.scan(deadline, basins_by)
