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
    efficiency_text,
    graph_labels,
    parse_tokens,
    ring_indices,
    shown_labels,
    shown_profile,
)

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
    if not wc.proven:
        print("NOT PROVEN: the worst case lies in the interval below; the attack shown reaches its upper end")
    if wc.dynamic is not None:
        return _print_graph_dynamic(wc, code)
    if wc.attack is not None:
        return _print_graph_worst_case(wc, code)
    where = "n → ∞" if wc.n is None else f"n = {wc.n}, budget ⌊γn⌋ = {wc.budget}"
    if wc.graph is not None:
        where = f"on {wc.graph.name}, {wc.graph.agents} agents, budget {wc.budget}"
    print(f"{wc.model}  α = {wc.alpha}  γ = {wc.gamma}  ({where}, ties = {wc.ties})")
    print(f"{efficiency_text(wc.efficiency, wc.lower_bound, wc.proven)}   policy: {wc.policy}   method: {wc.method}")
    for p in wc.patterns:
        amount = f"share {p.share}" if p.share is not None else f"× {p.repetitions}"
        shape = f"x^{p.lx} y^{p.ly}" if p.kind == "pattern" else p.kind
        need = "" if p.adversaries is None else f", {p.adversaries} adversaries each"
        print(f"  {shape:<14} {amount}{need}")
    if wc.offensive_adversaries:
        print(f"  + {wc.offensive_adversaries} offensive adversary (Definition 3)")
    free = wc.offensive_adversaries if wc.offensive == "free" else 0  # given outside the budget
    used = (
        f"{wc.adversaries_used - free} of {wc.budget} adversaries"
        if wc.adversaries_used is not None
        else f"{wc.adversaries_per_agent} adversaries per agent"
    )
    print(f"uses {used}" + (f", plus {free} offensive one given free" if free else ""))
    cert = wc.certificate
    if cert is not None:
        exact_steps = sum(s.source == "exact" for r in cert.rounds for s in r.trace)
        check = "" if cert.cross_check is None else f", exact method: {cert.cross_check}"
        print(
            f"certificate: {cert.status.value} ({cert.solves} HiGHS solves, {exact_steps} exact pricing steps, "
            f"{len(cert.rounds)} rounds, {cert.nodes} nodes{check}) {cert.message}".rstrip()
        )
    return _with_note(wc, code)


def _with_note(wc, code: int) -> int:
    if wc.note:
        print(f"note: {wc.note}")
    return code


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


def _print_graph_worst_case(wc, code: int) -> int:
    g, att, cert = wc.graph, wc.attack, wc.certificate
    print(
        f"{wc.model} on {g.name} ({g.agents} agents, {g.edges} edges)  α = {wc.alpha}  budget {wc.budget}  "
        f"ties = {wc.ties}"
    )
    print(f"{efficiency_text(wc.efficiency, wc.lower_bound, wc.proven)}   method: {wc.method}")
    if wc.protected is not None:
        print(f"protected ({len(wc.protected)}): {shown_labels(wc.protected)}")
    print(f"x-adversaries ({len(att.x_adversaries)}): {shown_labels(att.x_adversaries)}")
    print(f"y-adversaries ({len(att.y_adversaries)}): {shown_labels(att.y_adversaries)}")
    ys = [g.labels[i] for i, c in enumerate(att.profile) if c == "y"]
    print(f"agents at y in the target ({len(ys)}): {shown_labels(ys)}")
    bound = "-" if cert.lower_bound is None else f"{cert.lower_bound} ≈ {float(cert.lower_bound):.6f}"
    print(
        f"certificate: {cert.status.value}, proven lower bound {bound}, {cert.nodes} nodes, "
        f"{cert.solve_seconds:.2f} s {cert.message}".rstrip()
    )
    return _with_note(wc, code)


def _print_graph_dynamic(wc, code: int) -> int:
    g, d, cert = wc.graph, wc.dynamic, wc.certificate
    kind = "randomized" if d.randomized else "deterministic"
    print(f"DI ({kind} policies) on {g.name} ({g.agents} agents, {g.edges} edges)  α = {wc.alpha}  budget {wc.budget}")
    print(f"{efficiency_text(wc.efficiency, wc.lower_bound, wc.proven)}   method: {wc.method}   ties = {wc.ties}")
    print(f"target {shown_profile(d.profile)}   static worst case (SI): {d.si_efficiency}")
    at = d.table[d.profile]
    print(f"at the target: {'; '.join(_placement_text(pl) for pl in at)}")
    busy = sum(1 for support in d.table.values() if any(pl["x_adversaries"] or pl["y_adversaries"] for pl in support))
    shape = "one placement per state" if d.deterministic else "some states draw among several placements"
    print(f"the policy places adversaries in {busy} of {len(d.table)} states ({shape}; --json prints every state)")
    print(f"search: {d.targets_decided} targets decided, {d.cut_rounds} master solves, {cert.solve_seconds:.2f} s")
    return _with_note(wc, code)


def _placement_text(pl: dict) -> str:
    parts = [
        f"{kind} on {shown_labels(pl[key])}"
        for kind, key in (("x", "x_adversaries"), ("y", "y_adversaries"))
        if pl[key]
    ]
    return ", ".join(parts) or "no adversary"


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


def _read_attack(source: str) -> tuple[str, Policy]:
    from ..ring.policies import Policy

    text = sys.stdin.read() if source == "-" else Path(source).read_text()
    data = json.loads(text)
    if isinstance(data, dict) and isinstance(data.get("attack"), dict):  # worst-case --json on a graph
        att = data["attack"]
        return att["profile"], Policy(
            "static", len(att["profile"]), tuple(att["x_adversaries"]), tuple(att["y_adversaries"])
        )
    pol = data.get("policy") if isinstance(data, dict) else None
    if not isinstance(pol, dict) or "profile" not in data:
        raise InvalidInput("attack", "expected the JSON printed by `advcoord realize --json`")
    return data["profile"], Policy(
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
    policy: Policy | dict
    if args.attack is not None:
        profile, policy = _read_attack(args.attack)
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
