"""The exact DI worst case on small graphs (issue 22, item 2): against an exhaustive search
over every policy on one edge, at most the static worst case, the returned policy
re-evaluated from scratch, the cheap impossibility test never wrong, the input checks."""

import itertools
from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers import InvalidInput, worst_case
from solvers.graph.dynamic import DIPolicy, evaluate_policy, resistance_table, state_welfare
from solvers.graph.dynamic.bounds import outpriced, rival_ceilings
from solvers.graph.dynamic.constructed import frontier_policy
from solvers.graph.dynamic.levels import move_levels
from solvers.graph.dynamic.policy import state_profile
from solvers.graph.dynamic.pool import CutPool
from solvers.graph.dynamic import search
from solvers.graph.dynamic.search import _decide, impossible
from solvers.graph.read.graphs import parse_graph
from solvers.resistance_trees import potentials

EDGE = {"edges": [["a", "b"]]}
PLACEMENTS = [(0, 0), (1, 0), (2, 0), (0, 1), (0, 2)]  # adversary on a, on b: 0 none, 1 x, 2 y


def _stable_states(res: np.ndarray) -> list[int]:
    """The Markov chain tree theorem on the 4 states, by every functional graph: ρ(r) is
    the least weight of a choice of one move out of every other state that leads to r."""
    rho = []
    for r in range(4):
        others, best = [s for s in range(4) if s != r], None
        for moves in itertools.product((0, 1), repeat=3):
            succ = {s: s ^ (1 << i) for s, i in zip(others, moves)}
            if all(_reaches(succ, s, r) for s in succ):
                w = sum(int(res[s, i]) for s, i in zip(others, moves))
                best = w if best is None else min(best, w)
        rho.append(best)
    return [r for r in range(4) if rho[r] == min(rho)]


def _reaches(succ: dict, s: int, r: int) -> bool:
    for _ in range(4):
        if s == r:
            return True
        s = succ[s]
    return s == r


def _exhaustive_edge(alpha: Fraction, budget: int, ties: str, randomized: bool) -> Fraction:
    """min η over every stationary policy on one edge: each of the 4 states draws a support
    of placements within the budget (randomized: any 1 or 2 of them, enough on 2 agents:
    a support needs at most one placement per attacked agent), judged by the tree theorem
    on all states directly (not by recurrent classes).  Only a state's resistances matter,
    so each state ranges over the distinct rows its supports give."""
    g = parse_graph(EDGE)
    fits = [pl for pl in PLACEMENTS + [(a, b) for a in (1, 2) for b in (1, 2)] if sum(map(bool, pl)) <= budget]
    supports = [[pl] for pl in fits] + ([list(p) for p in itertools.combinations(fits, 2)] if randomized else [])
    welfare = state_welfare(g, alpha, np.arange(4))
    total = alpha.numerator + alpha.denominator
    options: list[set] = [set() for _ in range(4)]  # the distinct resistance rows a state can get
    for c in supports:
        adv = np.array(c, np.uint8)[None, :, :].repeat(4, axis=0)
        table = resistance_table(g, alpha, DIPolicy(adv, budget))
        for s in range(4):
            options[s].add(tuple(table[s].tolist()))
    best = Fraction(1)
    for choice in itertools.product(*options):
        res = np.array(choice)
        stable = _stable_states(res)
        if ties == "adversary" or len(stable) == 1:
            best = min(best, Fraction(int(min(welfare[stable])), total))
    return best


@pytest.fixture(params=["options", "compact"])
def master_kind(request, monkeypatch):
    """Either master alone: the option master (the compact one after its share of the
    time), or the compact master only."""
    if request.param == "compact":
        monkeypatch.setattr(search, "_OPTION_LIMIT", 0)
    return request.param


@pytest.mark.parametrize("alpha", [Fraction(0), Fraction(3, 10), Fraction(1, 2), Fraction(9, 10)])
@pytest.mark.parametrize(
    "budget, randomized",
    [(1, True), (1, False), (2, False)],
    ids=["B1-randomized", "B1-deterministic", "B2-deterministic"],
)
@pytest.mark.parametrize("ties", ["adversary", "strict"])
def test_one_edge_equals_the_exhaustive_search(alpha, budget, ties, randomized, master_kind):
    wc = worst_case("DI", alpha=alpha, budget=budget, graph=EDGE, ties=ties, randomized=randomized, time_limit=60)
    assert wc.proven and wc.efficiency == _exhaustive_edge(alpha, budget, ties, randomized)


def _small_graph(seed: int):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(3, 5))
    G = nx.gnm_random_graph(n, int(rng.integers(n - 1, n * (n - 1) // 2 + 1)), seed=seed)
    if nx.number_of_isolates(G):
        G = nx.path_graph(n)
    return G, int(rng.integers(1, 3)), [Fraction(1, 5), Fraction(3, 10), Fraction(1, 2), Fraction(2, 3)][seed % 4]


@pytest.mark.parametrize("seed", range(12))
@pytest.mark.parametrize("ties", ["adversary", "strict"])
def test_the_di_worst_case_is_at_most_si_and_its_policy_evaluates_to_it(seed, ties):
    G, budget, alpha = _small_graph(seed)
    wc = worst_case("DI", alpha=alpha, budget=budget, graph=G, ties=ties, time_limit=60)
    si = worst_case("SI", alpha=alpha, budget=budget, graph=G, ties=ties)
    assert wc.efficiency <= si.efficiency and wc.dynamic.si_efficiency == si.efficiency
    g = parse_graph(G)
    v = evaluate_policy(g, alpha, DIPolicy.from_table(g, wc.dynamic.table, budget), wc.dynamic.profile)
    if wc.dynamic.static and wc.efficiency == 1:
        return  # strict with no placement holding a unique state: counted as η = 1, as for SI
    assert v.target_stable and (ties == "adversary" or v.target_unique)
    if wc.proven:
        assert v.efficiency == wc.efficiency == wc.lower_bound
        assert wc.dynamic.deterministic  # randomizing never helps (test_levels.py)


@pytest.mark.parametrize("G", [nx.path_graph(3), nx.complete_graph(3), nx.star_graph(2)], ids=["P3", "K3", "star"])
@pytest.mark.parametrize("alpha, budget", [(Fraction(3, 10), 1), (Fraction(1, 2), 2), (Fraction(0), 1)])
def test_targets_the_quick_test_rules_out_are_ruled_out_by_the_search(G, alpha, budget):
    g = parse_graph(G)
    lv = move_levels(g, alpha)
    for strict in (False, True):
        for t in range(1 << g.n):
            if impossible(lv, t, budget, strict):
                found, _ = _decide(lv, t, budget, strict, float("inf"), CutPool(g))
                assert found is None, state_profile(t, g.n)


@pytest.mark.parametrize("G", [nx.cycle_graph(4), nx.cycle_graph(5), nx.path_graph(4)], ids=["C4", "C5", "P4"])
@pytest.mark.parametrize("alpha, budget", [(Fraction(1, 2), 1), (Fraction(3, 10), 1), (Fraction(1, 2), 2)])
def test_targets_outpriced_by_a_rival_are_ruled_out_by_the_search(G, alpha, budget):
    """Every target whose least attacked tree outweighs a rival's ceiling has an infeasible
    master (no policy found by the cuts); the cycles at α = 1/2 with one adversary have such
    targets (4 of the 4-ring's 6 that the first quick test leaves)."""
    g = parse_graph(G)
    lv = move_levels(g, alpha)
    ceilings = rival_ceilings(lv, budget)
    ruled = 0
    for strict in (False, True):
        for t in range(1 << g.n):
            if outpriced(lv, t, ceilings, strict):
                ruled += 1
                found, _ = _decide(lv, t, budget, strict, float("inf"), CutPool(g))
                assert found is None, state_profile(t, g.n)
    if G.number_of_edges() == G.number_of_nodes() and (alpha, budget) == (Fraction(1, 2), 1):
        assert ruled > 0


def _random_policy(rng, levels, t: int, budget: int) -> np.ndarray:
    """Resistances of a random deterministic policy of the reduced form: in s ≠ t a move
    attacked or not and defenders elsewhere, in t defenders only."""
    size, n = levels.zero.shape
    res = levels.zero.copy()
    for s in range(size):
        agents = rng.permutation(n)
        attack = s != t and rng.random() < 0.7
        if attack:
            res[s, agents[0]] = levels.minus[s, agents[0]]
        for i in agents[int(attack) : int(attack) + int(rng.integers(0, budget - int(attack) + 1))]:
            res[s, i] = levels.plus[s, i]
    return res


@pytest.mark.parametrize("G", [nx.path_graph(3), nx.star_graph(3), nx.cycle_graph(4)], ids=["P3", "star4", "C4"])
@pytest.mark.parametrize("alpha, budget", [(Fraction(3, 10), 1), (Fraction(1, 2), 1), (Fraction(1, 2), 2)])
def test_no_random_policy_holds_a_target_the_search_rules_out(G, alpha, budget, master_kind):
    """The impossibility side, attacked at random: 100 random policies per target the
    search proves impossible, none of which may make it stable (uniquely, for strict).
    On these graphs such policies hold 43 of the 53 targets the search holds within 100
    draws."""
    g, rng = parse_graph(G), np.random.default_rng(7)
    lv = move_levels(g, alpha)
    pool = CutPool(g)
    for strict in (False, True):
        for t in range(1 << g.n):
            found, _ = _decide(lv, t, budget, strict, float("inf"), pool)
            if found is not None:
                continue
            for _ in range(100):
                sp = potentials(_random_policy(rng, lv, t, budget))
                k = next((c for c, members in enumerate(sp.classes) if t in members), None)
                held = k in sp.stable and (not strict or (len(sp.stable) == 1 and sp.classes[k].size == 1))
                assert not held, (state_profile(t, g.n), strict)


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(graph={"family": "ring", "n": 17}, method="exact"), "method"),
        (dict(method="milp"), "method"),
        (dict(protected=["a"]), "protected"),
        (dict(randomized="yes"), "randomized"),
    ],
)
def test_bad_di_graph_input_names_the_field(kwargs, field):
    base = dict(alpha="1/2", budget=1, graph=EDGE)
    with pytest.raises(InvalidInput, match=f"^{field}: "):
        worst_case("DI", **{**base, **kwargs})


def test_randomized_is_refused_off_a_graph_and_for_si():
    with pytest.raises(InvalidInput, match="^randomized: "):
        worst_case("DI", alpha="1/2", gamma="3/5", n=10, randomized=True)
    with pytest.raises(InvalidInput, match="^randomized: "):
        worst_case("SI", alpha="1/2", budget=1, graph=EDGE, randomized=False)


@pytest.mark.parametrize("n", [5, 6, 8])
@pytest.mark.parametrize("alpha", [Fraction(2, 5), Fraction(1, 2), Fraction(3, 5)])
def test_the_built_frontier_policy_holds_all_y_on_rings_as_the_paper_says(n, alpha):
    """One adversary holds all-y on a ring iff α ≤ 1/2, uniquely iff α < 1/2 (the frontier
    policy of the paper's DI all-y case); the built policy does the same on the ring graph."""
    g = parse_graph({"family": "ring", "n": n})
    v = evaluate_policy(g, alpha, frontier_policy(move_levels(g, alpha), 1), "y" * n)
    assert v.target_stable == (alpha <= Fraction(1, 2)) and v.target_unique == (alpha < Fraction(1, 2))


def test_a_search_stopped_by_its_time_limit_answers_a_proven_interval():
    """The 6-path at α = 3/10 with two adversaries (strict) is not decided in 3 s (nor in
    60 s): its first target left, yyxxyy (33/65), is the proven lower bound, and the scan
    past it finds a learned tree policy that holds xxyyxx (36/65, evaluated exactly) — the
    upper end, where the frontier policy's 10/13 was before the scan went past the first
    target left.  (The 6-ring, here before, the path game now proves in 0.1 s.)"""
    ring = {"family": "path", "n": 6}
    wc = worst_case("DI", alpha="3/10", budget=2, graph=ring, ties="strict", time_limit=3)
    assert not wc.proven and wc.certificate.status.value == "time_limit" and wc.method == "di-search"
    assert (wc.lower_bound, wc.efficiency, wc.dynamic.profile) == (Fraction(33, 65), Fraction(36, 65), "xxyyxx")
    g = parse_graph(ring)
    v = evaluate_policy(g, Fraction(3, 10), DIPolicy.from_table(g, wc.dynamic.table, 2), wc.dynamic.profile)
    assert v.target_stable and v.target_unique and v.efficiency == wc.efficiency and "NOT PROVEN" in wc.note


def test_a_static_start_not_proven_in_time_still_answers_and_says_so():
    """With no time for SI, its best placement starts the search anyway (it was refused as bad
    input, naming the graph): an interval, the placement's value, the note and the flag."""
    g = parse_graph(nx.path_graph(4))
    wc = worst_case("DI", alpha="1/2", budget=1, graph=g, time_limit=1e-6)
    assert not wc.dynamic.si_proven and "not proven in time" in wc.note
    assert not wc.proven and wc.lower_bound is not None and wc.lower_bound <= wc.efficiency <= wc.dynamic.si_efficiency
    v = evaluate_policy(g, Fraction(1, 2), DIPolicy.from_table(g, wc.dynamic.table, 1), wc.dynamic.profile)
    assert v.target_stable and v.efficiency == wc.efficiency
    assert worst_case("DI", alpha="1/2", budget=1, graph=g, time_limit=10).dynamic.si_proven


def test_beyond_the_exact_search_a_built_policy_answers_with_a_proven_interval():
    """A 12-ring (past the exact search's 10 agents): the frontier policy aimed at a target
    of 8 y and 4 x agents holds it with three adversaries (the static worst case does
    nothing; aimed at all-y it gives 10/13), judged exactly: 109/156, the ring solver's
    finite DI value.  The lower bound is the first target the quick test leaves, and every
    target below it is one no policy can hold."""
    G = nx.cycle_graph(12)
    wc = worst_case("DI", alpha="3/10", budget=3, graph=G, ties="strict", time_limit=60)
    g = parse_graph(G)
    ring = worst_case("DI", alpha="3/10", gamma="1/4", n=12, ties="strict")
    assert not wc.proven and wc.efficiency == Fraction(109, 156) == ring.efficiency and wc.dynamic.si_efficiency == 1
    assert wc.dynamic.profile.count("x") == 4
    assert wc.lower_bound is not None and wc.lower_bound < wc.efficiency and "beyond the exact search" in wc.note
    v = evaluate_policy(g, Fraction(3, 10), DIPolicy.from_table(g, wc.dynamic.table, 3), wc.dynamic.profile)
    assert v.target_stable and v.target_unique and v.efficiency == wc.efficiency
    lv, total = move_levels(g, Fraction(3, 10)), 13 * 12
    welfare = state_welfare(g, Fraction(3, 10), np.arange(1 << 12))
    below = np.flatnonzero(welfare < wc.lower_bound * total)
    assert below.size and all(impossible(lv, int(t), 3, True) for t in below)


def test_a_di_search_keeps_its_time_limit_while_it_adds_cuts():
    """The Petersen graph's 120 automorphisms multiply the shared cuts (dense rows): the
    limit is checked between them: 3 s took about 4 s, and 24 s before the check (the bound
    here is generous, for a busy machine)."""
    import time

    start = time.perf_counter()
    wc = worst_case("DI", alpha="1/2", budget=1, graph=nx.petersen_graph(), time_limit=3)
    assert time.perf_counter() - start < 12 and wc.lower_bound <= wc.efficiency


@pytest.mark.parametrize(
    "G, eta",
    [
        (nx.path_graph(6), Fraction(8, 15)),
        (nx.path_graph(7), Fraction(5, 9)),
        (nx.path_graph(8), Fraction(4, 7)),
        (nx.star_graph(7), Fraction(4, 7)),
        (nx.path_graph(9), Fraction(7, 12)),
        (nx.star_graph(8), Fraction(7, 12)),
    ],
    ids=["path6", "path7", "path8", "star8", "path9", "star9"],
)
def test_on_longer_paths_and_the_star_too_a_policy_beats_the_frontier_policy(G, eta):
    """The 6- to 9-paths and the 8- and 9-stars in the same setting: proven by the path game
    and its basins before any master, in about 0.1–1 s each on 6–8 agents and 6 s on 9 (the
    7-path took 30 s before them, the 8-path and the 8-star were not proven in 300 s)."""
    g = parse_graph(G)
    wc = worst_case("DI", alpha="1/2", budget=1, graph=G, time_limit=600)
    assert wc.proven and wc.efficiency == wc.lower_bound == eta < Fraction(2, 3)
    v = evaluate_policy(g, Fraction(1, 2), DIPolicy.from_table(g, wc.dynamic.table, 1), wc.dynamic.profile)
    assert v.target_stable and v.efficiency == eta


def test_on_the_five_path_a_policy_beats_the_frontier_policy():
    """α = 1/2, one adversary, ties allowed: the frontier policy holds all-y (2/3); the
    search proves 1/2, with a policy that, evaluated again, holds a target of that welfare."""
    G = nx.path_graph(5)
    g = parse_graph(G)
    built = evaluate_policy(g, Fraction(1, 2), frontier_policy(move_levels(g, Fraction(1, 2)), 1), "yyyyy")
    assert built.target_stable and built.efficiency == Fraction(2, 3)
    wc = worst_case("DI", alpha="1/2", budget=1, graph=G, time_limit=120)
    assert wc.proven and wc.efficiency == wc.lower_bound == Fraction(1, 2)
    v = evaluate_policy(g, Fraction(1, 2), DIPolicy.from_table(g, wc.dynamic.table, 1), wc.dynamic.profile)
    assert v.target_stable and v.efficiency == Fraction(1, 2)
