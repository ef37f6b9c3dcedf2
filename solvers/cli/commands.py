"""What each ``advcoord`` command does with its parsed arguments (see :mod:`solvers.cli`)."""

from __future__ import annotations

import json
import sys
from fractions import Fraction
from pathlib import Path
from typing import TYPE_CHECKING

from ..api import curve, worst_case
from ..defaults import MAX_CURVE_POINTS
from ..errors import InvalidInput
from ..report import (
    curve_json,
    ring_attack_json,
    saturation_json,
    validation_json,
    worst_case_json,
)
from ..ring.closed_form import saturation
from .exits import EXIT_NOT_PROVEN
from .text import (
    dump_json,
    graph_labels,
    parse_tokens,
    ring_indices,
    shown_profile,
)
from .worst_case_text import print_worst_case

if TYPE_CHECKING:
    from ..ring.policies import Policy

# Realizing, validating and simulating load numba kernels: those commands import them when they run.

__all__ = [
    "worst_case_command",
    "saturation_command",
    "curve_command",
    "realize_command",
    "validate_command",
    "graph_from_args",
]


def graph_from_args(args):
    """The graph of --graph FILE or --family NAME --param k=v, or None for a ring."""
    if args.graph and args.family:
        raise InvalidInput("graph", "give --graph FILE or --family NAME, not both")
    if args.param and not args.family:
        raise InvalidInput("param", "--param goes with --family")
    weight = getattr(args, "weight", None)
    if weight is not None and not (args.graph or args.family):
        raise InvalidInput("weight", "--weight goes with --graph or --family")
    if args.graph:
        from ..graph.read.files import read_graph_file

        return read_graph_file(args.graph, weight=weight)
    if args.family:
        from ..graph.read.graphs import parse_graph

        params = {}
        for item in args.param:
            key, sep, value = item.partition("=")
            if not sep or not key:
                raise InvalidInput("param", f"expected KEY=VALUE, got {item!r}")
            params[key] = int(value) if value.lstrip("-").isdigit() else value
        return parse_graph({"family": args.family, **params}, weight=weight)
    return None


def worst_case_command(args) -> int:
    graph = graph_from_args(args)
    if args.protected is not None and graph is None:
        raise InvalidInput("protected", "protected agents apply to a graph (give --graph or --family)")
    protected = None if args.protected is None else graph_labels(graph, args.protected, "protected")
    if args.deterministic and (graph is None or str(args.model).upper() != "DI"):
        raise InvalidInput("deterministic", "--deterministic applies to DI on a graph (give --graph or --family)")
    wc = worst_case(
        args.model,
        alpha=args.alpha,
        gamma=args.gamma,
        k=args.k,
        n=args.n,
        ties=args.ties,
        method=args.method,
        time_limit=args.time_limit,
        cross_check=args.cross_check,
        offensive=args.offensive,
        graph=graph,
        budget=args.budget,
        protected=protected,
        randomized=False if args.deterministic else None,
    )
    code = 0 if wc.proven else EXIT_NOT_PROVEN
    if args.picture:
        _picture(args.picture, graph, wc, args.labels)
    if args.json:
        dump_json(worst_case_json(wc))
        return code
    return print_worst_case(wc, code)


def _picture(path: str, graph, wc, labels: bool = False) -> None:
    from ..graph.draw.pictures import render_attack

    if graph is None:
        raise InvalidInput(
            "picture",
            "pictures of an attack are drawn on graphs (give --graph or --family); for rings use `advcoord figure`",
        )
    att = wc.attack
    if att is None:
        raise InvalidInput("picture", "pictures show a static placement; this DI answer is a policy (--json prints it)")
    fmt = Path(path).suffix.lstrip(".").lower()
    data = render_attack(
        graph,
        att.profile,
        [graph.index(x) for x in att.x_adversaries],
        [graph.index(y) for y in att.y_adversaries],
        fmt=fmt,
        labels=labels,
        title=f"{graph.name}: {wc.model}, α = {wc.alpha}, {wc.budget} adversaries: η "
        + (f"= {wc.efficiency}" if wc.proven else f"∈ [{wc.lower_bound or 0}, {wc.efficiency}] (not proven)"),
    )
    Path(path).write_bytes(data)


def saturation_command(args) -> int:
    s = saturation(args.alpha)
    if args.json:
        dump_json(saturation_json(s))
        return 0
    print(f"α = {s.alpha}: ℓ* = {s.ell_star}, value = {s.value} ≈ {float(s.value):.6f}")
    print(
        f"γ_sat SI = {s.gamma_sat_si} ≈ {float(s.gamma_sat_si):.6f}, "
        f"γ_sat DI = {s.gamma_sat_di} ≈ {float(s.gamma_sat_di):.6f}"
    )
    return 0


def curve_command(args) -> int:
    if not 2 <= args.points <= MAX_CURVE_POINTS:
        raise InvalidInput("points", f"must be between 2 and {MAX_CURVE_POINTS}, got {args.points}")
    grid = [Fraction(i, args.points - 1) for i in range(args.points)]
    c = curve(
        args.model,
        alpha=args.alpha,
        gammas=grid,
        k=args.k,
        n=args.n,
        ties=args.ties,
        method=args.method,
        offensive=args.offensive,
    )
    code = EXIT_NOT_PROVEN if c.unproven else 0
    if args.json:
        dump_json(curve_json(c))
        return code
    print("gamma,gamma_exact,efficiency,efficiency_exact" if args.csv else f"{'gamma':>10}  {'efficiency':<10}  exact")
    for g, e in zip(c.gammas, c.efficiencies):
        print(f"{float(g)},{g},{float(e)},{e}" if args.csv else f"{str(g):>10}  {float(e):<10.6f}  {e}")
    if c.unproven:
        print(f"NOT PROVEN: {len(c.unproven)} points (method milp stopped early)", file=sys.stderr)
    return code


def realize_command(args) -> int:
    from ..ring.realize import realize

    at = realize(args.model, alpha=args.alpha, gamma=args.gamma, n=args.n, ties=args.ties, offensive=args.offensive)
    if args.json:
        dump_json(ring_attack_json(at))
        return 0
    print(
        f"{at.model}  α = {at.alpha}  γ = {at.gamma}  n = {at.n}  ({at.policy.kind} policy, "
        f"{at.adversaries_used} of {at.budget} adversaries)"
    )
    print(f"target    {shown_profile(at.profile)}")
    marks = "".join("X" if i in at.x_at_target else "Y" if i in at.y_at_target else "." for i in range(at.n))
    print(f"at target {shown_profile(marks)}   (X/Y: an x/y-adversary on that agent)")
    print(f"exact η = {at.efficiency} ≈ {float(at.efficiency):.6f}")
    return 0


def _policy_from_args(args, n: int) -> Policy:
    from ..ring.policies import Policy

    defend = tuple(t.strip() == "1" for t in args.defend.split(",") if t.strip())
    target = args.target or (args.profile if args.kind != "static" else None)
    xs = ring_indices(args.x_adversary, "x_adversary") + ring_indices(
        parse_tokens(args.x_adversaries, "x_adversaries"), "x_adversaries"
    )
    ys = ring_indices(args.y_adversary, "y_adversary") + ring_indices(
        parse_tokens(args.y_adversaries, "y_adversaries"), "y_adversaries"
    )
    return Policy(args.kind, n, xs, ys, target, defend, args.random_count)


def _read_policy_table(source: str) -> dict:
    try:
        data = json.loads(sys.stdin.read() if source == "-" else Path(source).read_text())
    except (OSError, ValueError) as err:
        raise InvalidInput("policy_file", f"cannot read a JSON policy from {source!r}: {err}") from None
    if not isinstance(data, dict) or "table" not in data:
        raise InvalidInput("policy_file", 'expected {"table": {profile: [placement, ...]}, "budget": B}')
    return data


def _read_attack(source: str) -> tuple[str, Policy | dict]:
    """The profile and policy of a JSON answer: ``realize --json`` (a ring), or ``worst-case
    --json`` on a graph (SI's placement, or DI's policy table)."""
    try:
        data = json.loads(sys.stdin.read() if source == "-" else Path(source).read_text())
    except (OSError, ValueError) as err:
        raise InvalidInput("attack", f"cannot read a JSON answer from {source!r}: {err}") from None
    expected = "expected the JSON printed by `advcoord realize --json` or `advcoord worst-case --json` on a graph"
    if not isinstance(data, dict):
        raise InvalidInput("attack", expected)
    try:
        if isinstance(data.get("dynamic"), dict):  # DI's worst-case --json on a graph
            dyn = data["dynamic"]
            return dyn["profile"], {"table": dyn["table"], "budget": data["budget"]}
        if isinstance(data.get("attack"), dict):  # SI's worst-case --json on a graph
            return _static_attack(data["attack"])
        pol = data["policy"]
        return data["profile"], _ring_policy(pol)
    except (KeyError, TypeError):
        raise InvalidInput("attack", expected) from None


def _static_attack(att: dict) -> tuple[str, Policy]:
    from ..ring.policies import Policy

    profile = att["profile"]
    return profile, Policy("static", len(profile), tuple(att["x_adversaries"]), tuple(att["y_adversaries"]))


def _ring_policy(pol: dict) -> Policy:
    from ..ring.policies import Policy

    return Policy(
        pol["kind"],
        pol["n"],
        tuple(pol["x_adversaries"]),
        tuple(pol["y_adversaries"]),
        pol.get("target"),
        tuple(pol["defend"]),
        pol["random_count"],
        pol.get("budget", 0),
    )


def validate_command(args) -> int:
    from ..ring.policies import Policy
    from ..ring.stability import validate

    if (args.attack is None) == (args.profile is None):
        raise InvalidInput("attack", "give exactly one of --attack and --profile")
    graph = graph_from_args(args)
    if args.policy_file is not None and (graph is None or args.attack is not None):
        raise InvalidInput("policy_file", "a DI policy table is judged on a graph (give --graph or --family)")
    placed = args.x_adversary or args.y_adversary or args.x_adversaries or args.y_adversaries
    if placed and (args.policy_file is not None or args.attack is not None):
        field = "policy_file" if args.policy_file is not None else "attack"
        raise InvalidInput(field, f"--{field.replace('_', '-')} gives the adversaries: drop --x/--y-adversary")
    policy: Policy | dict
    if args.attack is not None:
        profile, policy = _read_attack(args.attack)
        if isinstance(policy, dict) and graph is None:
            raise InvalidInput("attack", "a DI policy table is judged on a graph (give --graph or --family)")
    elif args.policy_file is not None:
        profile, policy = args.profile, _read_policy_table(args.policy_file)
    elif graph is not None:
        profile = args.profile
        xs = graph_labels(graph, args.x_adversary, "x_adversary") + graph_labels(
            graph, parse_tokens(args.x_adversaries, "x_adversaries"), "x_adversaries"
        )
        ys = graph_labels(graph, args.y_adversary, "y_adversary") + graph_labels(
            graph, parse_tokens(args.y_adversaries, "y_adversaries"), "y_adversaries"
        )
        policy = Policy("static", graph.n, xs, ys)
    else:
        profile, policy = args.profile, _policy_from_args(args, len(args.profile))
    v = validate(alpha=args.alpha, profile=profile, policy=policy, graph=graph)
    if args.json:
        dump_json(validation_json(v))
        return 0
    verdict = "the unique stable state" if v.target_unique else "stable, tied" if v.target_stable else "NOT stable"
    states = "state" if v.stable_states == 1 else "states"
    print(f"{shown_profile(profile)}: {verdict} ({v.stable_states} stochastically stable {states}, {v.method})")
    worst = "the same" if v.worst_profile == profile else shown_profile(v.worst_profile)
    print(f"η = {v.efficiency} ≈ {float(v.efficiency):.6f}; least-welfare stable state {worst}")
    return 0
