"""The path game (solvers/graph/dynamic/game.py): never rules out a state some policy holds,
agrees with the master where both decide, and decides targets the master could not."""

from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers.graph.dynamic.basins import forest_floor, free_basins
from solvers.graph.dynamic.game import path_game_value, rerooted
from solvers.graph.dynamic.levels import move_levels
from solvers.graph.dynamic.options import OptionMaster
from solvers.graph.dynamic.paths import short_paths
from solvers.graph.dynamic.policy import state_profile
from solvers.graph.dynamic.pool import CutPool
from solvers.graph.dynamic.rounds import run_master
from solvers.graph.dynamic.search import _decide
from solvers.graph.read.graphs import parse_graph
from solvers.resistance_trees import potentials

from .graphs import random_graph
from .test_master import _policy

ALPHAS = [Fraction(0), Fraction(1, 5), Fraction(3, 10), Fraction(1, 2), Fraction(2, 3)]


def _code(profile: str) -> int:
    return sum(1 << i for i, a in enumerate(profile) if a == "y")


def _random_holds(base: int, seed: int, high: int, per_class: int):
    """(graph, levels, budget, basins, t, strict) for the stable states of four random
    policies of budget 1–2 (each agent defended or attacked at random, not the reduced
    form the game searches) on a random graph of 3 to ``high`` − 1 agents, a third
    weighted; ``strict`` where t is the only stable state and alone in its class."""
    rng = np.random.default_rng(base + seed)
    g = random_graph(rng, seed, 3, high)
    budget = 1 + seed % 2
    levels = move_levels(g, ALPHAS[seed % len(ALPHAS)])
    basins = free_basins(levels)
    for _ in range(4):
        sp = potentials(_policy(rng, levels, budget))
        for k in sp.stable:
            strict = len(sp.stable) == 1 and sp.classes[k].size == 1
            for t in sp.classes[k][:per_class]:
                yield g, levels, budget, basins, int(t), strict


@pytest.mark.parametrize("seed", range(30))
def test_no_state_a_random_policy_holds_is_ruled_out(seed):
    """Random policies on random graphs of 3–6 agents (:func:`_random_holds`): the game's
    value at every stable state is ≥ 0, and ≥ 1 where that state is the only stable one
    and alone in its class."""
    checked = 0
    for _, levels, budget, basins, t, strict in _random_holds(300, seed, 7, 2):
        assert path_game_value(levels, t, budget, basins=basins) >= (1 if strict else 0)
        assert not rerooted(levels, t, budget, strict)
        checked += 1
    assert checked >= 4


@pytest.mark.parametrize("seed", range(24))
def test_the_game_rows_keep_every_state_a_random_policy_holds(seed):
    """The option master with the game as rows (OptionMaster.add_game, with the basins),
    run to the end, finds a policy for every state a random policy of budget 1–2 makes
    stable (uniquely, where it is the only stable state and alone in its class): the rows
    cut off no policy that holds its target (random graphs of 3–5 agents)."""
    checked = 0
    for g, levels, budget, basins, t, strict in _random_holds(700, seed, 6, 1):
        master = OptionMaster(levels, t, budget, 1 if strict else 0, basins.bonus(t))
        master.add_game()
        master.add_paths(short_paths(t, g.n))
        found, _ = run_master(master, levels, t, budget, strict, float("inf"), CutPool(g))
        assert found is not None and found is not False, (state_profile(t, g.n), strict)
        checked += 1
    assert checked >= 4


@pytest.mark.parametrize("seed", range(12))
def test_a_basins_floor_is_its_least_forest_by_networkx(seed):
    """F(D), by classes and Dijkstra, equals networkx's Edmonds over the states of D and
    one node for the rest, moves at r⁻ (random graphs of 3–7 agents, every basin)."""
    rng = np.random.default_rng(500 + seed)
    g = random_graph(rng, seed, 3, 8)
    levels = move_levels(g, ALPHAS[seed % len(ALPHAS)])
    basins = free_basins(levels)
    for inside, floor in zip(basins.inside, basins.floor):
        G = nx.DiGraph()
        for s in np.flatnonzero(inside):
            for i in range(g.n):
                d, w = int(s ^ (1 << i)), int(levels.minus[s, i])
                d = d if inside[d] else -1
                if not G.has_edge(d, int(s)) or G[d][int(s)]["weight"] > w:
                    G.add_edge(d, int(s), weight=w)  # reversed: an out-arborescence from the rest
        tree = nx.minimum_spanning_arborescence(G)
        assert forest_floor(levels.minus, inside) == floor == tree.size(weight="weight")


@pytest.mark.parametrize("G", [nx.path_graph(4), nx.star_graph(3), nx.cycle_graph(4)], ids=["P4", "star4", "C4"])
@pytest.mark.parametrize("alpha, budget", [(Fraction(1, 2), 1), (Fraction(3, 10), 2)])
def test_the_game_and_the_master_agree_where_the_game_decides(G, alpha, budget):
    """Every target the game rules out has an infeasible master, and on these graphs the
    game rules out some (the master, with no time limit, decides every target)."""
    g = parse_graph(G)
    lv = move_levels(g, alpha)
    pool = CutPool(g)
    ruled = 0
    for strict in (False, True):
        for t in range(1 << g.n):
            if rerooted(lv, t, budget, strict):
                ruled += 1
                found, _ = _decide(lv, t, budget, strict, float("inf"), pool)
                assert found is None, (state_profile(t, g.n), strict)
    assert ruled > 0


def test_the_game_rules_out_the_target_the_master_could_not_decide():
    """The 8-path at α = 1/2 with one adversary: its target xyyxxyyx (η = 1/3) took the
    master past 60 s (bench/RESULTS.md, ninth session); the game's value there is −1.  Of
    the 8-path's targets below 2/3 the game leaves four, all-y but one or two end agents
    (yyyyyyyx, yyyyyyxx and their mirror images), at value 0."""
    g = parse_graph(nx.path_graph(8))
    lv = move_levels(g, Fraction(1, 2))
    assert path_game_value(lv, _code("xyyxxyyx"), 1) == -1
    for profile in ["yyyyyyyx", "xyyyyyyy", "yyyyyyxx", "xxyyyyyy"]:
        assert path_game_value(lv, _code(profile), 1) == 0


def test_the_basins_rule_out_the_star_target_no_path_does():
    """The 8-star at α = 1/2 with one adversary: its first target, the centre and four
    leaves at y (η = 8/21), held the masters for 300 s (bench/RESULTS.md, eleventh session)
    and the walker's best path is 0.  All-x's free basin (the states with the centre at
    x) must be climbed out of at r⁻ ≥ 4 (four leaves attacked to y, then the centre), and
    with it the value is −3."""
    g = parse_graph(nx.star_graph(7))
    lv = move_levels(g, Fraction(1, 2))
    t = _code("yyyyyxxx")
    basins = free_basins(lv)
    assert path_game_value(lv, t, 1) == 0
    assert path_game_value(lv, t, 1, basins=basins) == -3
    assert basins.floor.max() == 4


def test_the_game_rows_find_a_policy_the_plain_option_master_is_slow_to():
    """A random tree of 6 agents at α = 1/5 with two adversaries under ``strict``: its
    target yxxyyx is held by a policy the option master with the game's rows finds in its
    second round (without them it had none after 11 rounds and 15 s; bench/RESULTS.md,
    fifteenth session), and the search checks that policy exactly."""
    g = parse_graph(nx.random_labeled_tree(6, seed=2))
    levels = move_levels(g, Fraction(1, 5))
    t = _code("yxxyyx")
    master = OptionMaster(levels, t, 2, 1, free_basins(levels).bonus(t))
    master.add_game()
    master.add_paths(short_paths(t, g.n))
    found, rounds = run_master(master, levels, t, 2, True, float("inf"), CutPool(g))
    assert found is not None and found is not False and rounds <= 3
