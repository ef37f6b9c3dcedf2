"""The exact worst case of the dynamic informed adversary on a small graph.

**Method.**  The static worst case (SI) is a DI policy, so its η bounds the answer; its
exact value comes first (:func:`solvers.graph.solve.solve_si`), then the frontier policy
built for the graph (:mod:`.constructed`), judged exactly, where it does better.  Then the
targets t of lower welfare than the better of the two are taken in increasing welfare.  For each, column-and-constraint
generation decides whether some policy makes t stochastically stable (``strict``: the only
stable state):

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

Before its master a target is tried by three quick tests: :func:`.bounds.impossible` (its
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
stands.  A run stopped by its time limit returns the best policy found and the welfare
of the first undecided target as a proven lower bound.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ...errors import InvalidInput
from ...resistance_trees import potentials
from ..read.graphs import Graph
from .basins import Basins, free_basins
from .bounds import impossible, outpriced, rival_ceilings
from .cuts import least_tree
from .evaluate import MAX_CLASSES, evaluate_policy, state_welfare
from .game import rerooted
from .levels import Levels, move_levels, policy_from_levels
from .master import Master
from .options import OptionMaster, option_count
from .paths import short_paths, violated_paths
from .pool import CutPool
from .policy import MAX_DI_AGENTS, DIPolicy, state_profile
from .starts import aimed_policy, frontier_start, static_start

__all__ = ["MAX_SEARCH_AGENTS", "DISearch", "di_search"]

MAX_SEARCH_AGENTS = 10
_POOL_BATCH = 8
_PATH_BATCH = 20  # path cuts added per candidate (:mod:`.paths`)
_OPTION_LIMIT = 200_000  # option columns; past it the compact master (:mod:`.master`) alone
_OPTION_SHARE = 1 / 4  # of a target's time left, for the option master
_SUBTOUR_ROUNDS = 8  # then the master gets the flow rows (Master.add_flow)
# Then the option master gets the game's rows (OptionMaster.add_game): from the start they
# slowed the masters that decide in a few rounds (bench/RESULTS.md, fifteenth session).
_GAME_ROUNDS = 8
_LEARN_ROUNDS = 20  # rounds of learning the defenders of a target's tree policy (:mod:`.tree_policy`)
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


def _stray_sets(succ: np.ndarray, t: int) -> list[np.ndarray]:
    """The states whose successors never reach t, each cycle among them and (with more than
    one) the states each cycle drains: every such set needs a move out of it."""
    reach = np.zeros(succ.size, bool)
    reach[t] = True
    for _ in range(succ.size):
        step = ~reach & (succ >= 0)
        grown = step & reach[np.where(succ >= 0, succ, t)]
        if not grown.any():
            break
        reach |= grown
    stray = np.flatnonzero(~reach)
    if not stray.size:
        return []
    groups, seen = [stray], np.zeros(succ.size, bool)
    label = np.full(succ.size, -1, np.int64)
    for s0 in stray:
        path, s = [], int(s0)
        while not seen[s]:
            seen[s] = True
            path.append(s)
            s = int(succ[s])
        if s in path:
            label[path[path.index(s) :]] = len(groups) - 1
            groups.append(np.array(path[path.index(s) :], np.int64))
    cycles = len(groups) - 1
    while (label[stray] < 0).any():
        todo = stray[label[stray] < 0]
        label[todo] = label[succ[todo]]
    if cycles > 1:  # each cycle's basin: the states it drains
        groups += [stray[label[stray] == c] for c in range(cycles)]
    return groups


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
        found, r = _run_master(master, levels, t, budget, strict, time.perf_counter() + share * left, pool)
        rounds += r
        if found is not False or time.perf_counter() > deadline:
            return found, rounds
    return False, rounds


def _run_master(master, levels: Levels, t: int, budget: int, strict: bool, deadline: float, pool: CutPool):
    """:func:`_decide` with one master until ``deadline``.

    The pool's cuts enter the master when a candidate violates them (at most
    :data:`_POOL_BATCH` a round); the exact check runs on a candidate that violates none."""
    thr = 1 if strict else 0
    rounds, subtours, used = 0, 0, set[int]()
    while True:
        if rounds == _GAME_ROUNDS and isinstance(master, OptionMaster):
            master.add_game()
        status, defend, attack, succ, cost = master.solve(deadline - time.perf_counter())
        rounds += 1
        if status == "kInfeasible":
            return None, rounds
        if status != "kOptimal":
            return False, rounds
        res = np.where(defend, levels.plus, np.where(attack, levels.minus, levels.zero))
        paths = violated_paths(res, succ, t, thr, _PATH_BATCH)
        if paths:
            master.add_paths(paths)
        stray = [master.add_subtour(group) for group in _stray_sets(succ, t)]
        if any(stray):  # the x were no tree into t: C undercounted it
            subtours += 1
            if subtours > _SUBTOUR_ROUNDS:
                master.add_flow()
            continue
        known = pool.violated(t, res, cost + thr - 0.5, used)[:_POOL_BATCH]
        if not known:
            sp = potentials(res, MAX_CLASSES)
            where = [k for k, c in enumerate(sp.classes) if t in c]
            unique = len(sp.stable) == 1 and bool(where) and sp.classes[where[0]].size == 1
            if where and where[0] in sp.stable and (not strict or unique):
                return policy_from_levels(levels, defend, attack, budget), rounds
            for k, cls in enumerate(sp.classes):
                roots = [int(cls[0])] if t not in cls else ([int(s) for s in cls if s != t][:1] if strict else [])
                for r in roots:
                    if sp.potential[k] < cost + thr - 0.5:
                        known += [
                            j for j in pool.add(least_tree(res, k, list(sp.classes), root=r)[1]) if pool.roots[j] != t
                        ]
        if not known and not paths:
            raise RuntimeError("DI search: a candidate failed its exact check but gave no new cut")
        master.add_cuts([pool.allowed[j] for j in known])
        used.update(known)
        if time.perf_counter() > deadline:
            return False, rounds


def di_search(graph: Graph, alpha: Fraction, budget: int, *, ties: str, time_limit: float) -> DISearch:
    """The module docstring's search (arguments checked by the caller).  Past
    :data:`MAX_SEARCH_AGENTS` (up to :data:`~.policy.MAX_DI_AGENTS`) only the quick test
    decides targets: the answer is the better starting policy, proven when no target below
    it survives the test, else an interval whose lower end is the first target it leaves."""
    if graph.n > MAX_DI_AGENTS:
        raise InvalidInput("graph", f"DI policies are evaluated on graphs of at most {MAX_DI_AGENTS} agents")
    exact = graph.n <= MAX_SEARCH_AGENTS
    start = time.perf_counter()
    deadline = start + time_limit
    total = (alpha.numerator + alpha.denominator) * int(graph.edge_weights.sum())
    si_eta, si_profile, si_policy, si_proven = static_start(graph, alpha, budget, ties, 0.5 * time_limit)
    levels = move_levels(graph, alpha)
    best_eta, best_profile, best_policy = frontier_start(graph, alpha, levels, budget, ties, si_eta) or (
        si_eta,
        si_profile,
        si_policy,
    )
    welfare = state_welfare(graph, alpha, np.arange(1 << graph.n))
    order = [
        int(s) for s in np.lexsort((np.arange(welfare.size), welfare)) if Fraction(int(welfare[s]), total) < best_eta
    ]
    rounds = decided = 0

    def result(eta: Fraction, bound: Fraction, profile: str, policy: DIPolicy) -> DISearch:
        seconds = time.perf_counter() - start
        static = policy is si_policy
        return DISearch(eta, bound, eta == bound, profile, policy, static, si_eta, si_proven, decided, rounds, seconds)

    pool = CutPool(graph) if exact else None
    ceilings = rival_ceilings(levels, budget) if exact else None
    basins: Basins | None = None  # found at the first target the game and the option master take
    done: set[int] = set()
    left = None  # beyond the exact search: the first target the quick test leaves
    for t in order:
        if t in done:
            continue
        eta = Fraction(int(welfare[t]), total)
        if basins is None and exact and option_count(levels, t, budget) <= _OPTION_LIMIT:
            basins = free_basins(levels, start + _BASIN_SHARE * time_limit)
        if _ruled_out(levels, t, budget, ties == "strict", ceilings, basins):
            decided += 1
            if pool is not None:
                done.update(int(m[t]) for m in pool.maps)
            if time.perf_counter() > deadline:  # t is ruled out: its welfare bounds every target left
                return result(
                    best_eta, eta if left is None else Fraction(int(welfare[left]), total), best_profile, best_policy
                )
            continue
        aimed = aimed_policy(graph, alpha, levels, budget, t, eta, ties, _LEARN_ROUNDS if exact else 0)
        if aimed is not None:  # every target below t is ruled out, or left (then its welfare is the bound)
            return result(
                eta, eta if left is None else Fraction(int(welfare[left]), total), state_profile(t, graph.n), aimed
            )
        if pool is None:
            left = t if left is None else left
            if time.perf_counter() > deadline:
                break
            continue
        found, r = _decide(levels, t, budget, ties == "strict", deadline, pool, basins)
        rounds += r
        if found is False:
            return result(best_eta, eta, best_profile, best_policy)
        decided += 1
        done.update(int(m[t]) for m in pool.maps)  # a target's images under automorphisms share its verdict
        if found is not None:
            v = evaluate_policy(graph, alpha, found, state_profile(t, graph.n))
            assert v.target_stable and v.efficiency == eta and (ties != "strict" or v.target_unique)
            return result(eta, eta, state_profile(t, graph.n), found)
    return result(
        best_eta, best_eta if left is None else Fraction(int(welfare[left]), total), best_profile, best_policy
    )
