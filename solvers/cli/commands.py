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
    simulation_json,
    table1_cell_json,
    validation_json,
    worst_case_json,
)
from ..ring.closed_form import saturation
from .exits import EXIT_NOT_PROVEN
from .progress import Progress

if TYPE_CHECKING:
    from ..ring.policies import Policy

# Realizing, validating and simulating load numba kernels: those commands import them when they run.

__all__ = [
    "worst_case_command",
    "saturation_command",
    "curve_command",
    "realize_command",
    "validate_command",
    "simulate_command",
    "table1_command",
    "figure_command",
    "graph_from_args",
]


def _dump(data) -> None:
    print(json.dumps(data, indent=2))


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
    protected = None if args.protected is None else _labels(graph, args.protected, "protected")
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
    )
    code = 0 if wc.proven else EXIT_NOT_PROVEN
    if args.picture:
        _picture(args.picture, graph, wc, args.labels)
    if args.json:
        _dump(worst_case_json(wc))
        return code
    if not wc.proven:
        print("NOT PROVEN: the worst case lies in the interval below; the attack shown reaches its upper end")
    if graph is not None:
        return _print_graph_worst_case(wc, code)
    where = "n → ∞" if wc.n is None else f"n = {wc.n}, budget ⌊γn⌋ = {wc.budget}"
    print(f"{wc.model}  α = {wc.alpha}  γ = {wc.gamma}  ({where}, ties = {wc.ties})")
    print(f"{efficiency_text(wc.efficiency, wc.lower_bound, wc.proven)}   policy: {wc.policy}   method: {wc.method}")
    for p in wc.patterns:
        amount = f"share {p.share}" if p.share is not None else f"× {p.repetitions}"
        shape = f"x^{p.lx} y^{p.ly}" if p.kind == "pattern" else p.kind
        need = "" if p.adversaries is None else f", {p.adversaries} adversaries each"
        print(f"  {shape:<14} {amount}{need}")
    if wc.offensive_adversaries:
        print(f"  + {wc.offensive_adversaries} offensive adversary (Definition 3)")
    used = (
        f"{wc.adversaries_used} of {wc.budget} adversaries"
        if wc.adversaries_used is not None
        else f"{wc.adversaries_per_agent} adversaries per agent"
    )
    print(f"uses {used}" + (" (offensive one not counted)" if wc.offensive == "free" else ""))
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
    fmt = Path(path).suffix.lstrip(".").lower()
    att = wc.attack
    data = render_attack(
        graph,
        att.profile,
        [graph.index(x) for x in att.x_adversaries],
        [graph.index(y) for y in att.y_adversaries],
        fmt=fmt,
        labels=labels,
        title=f"{graph.name}: SI, α = {wc.alpha}, {wc.budget} adversaries: η "
        + (f"= {wc.efficiency}" if wc.proven else f"∈ [{wc.lower_bound or 0}, {wc.efficiency}] (not proven)"),
    )
    Path(path).write_bytes(data)


def efficiency_text(value, lower, proven: bool) -> str:
    """ "efficiency = v ≈ …" when proven, else the interval [lower, v] it lies in."""
    if proven:
        return f"efficiency = {value}  ≈ {float(value):.6f}"
    low = Fraction(0) if lower is None else lower
    return f"efficiency ∈ [{low}, {value}]  ≈ [{float(low):.6f}, {float(value):.6f}]"


def _print_graph_worst_case(wc, code: int) -> int:
    g, att, cert = wc.graph, wc.attack, wc.certificate
    print(f"SI on {g.name} ({g.agents} agents, {g.edges} edges)  α = {wc.alpha}  budget {wc.budget}  ties = {wc.ties}")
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


def saturation_command(args) -> int:
    s = saturation(args.alpha)
    if args.json:
        _dump(saturation_json(s))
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
        _dump(curve_json(c))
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
        _dump(ring_attack_json(at))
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


def _indices(tokens: list, field: str) -> tuple[int, ...]:
    """Ring agents 0..n−1 named by ``tokens`` (see :func:`_tokens`)."""
    try:
        return tuple(int(t) for t in tokens)
    except ValueError:
        raise InvalidInput(field, f"expected agent indices 0..n−1, got {tokens!r}") from None


def _tokens(text: str, field: str) -> list:
    """The labels of "a,b,3" or of a JSON list ``["0,1", "0,2"]``."""
    if not text.lstrip().startswith("["):
        return [t.strip() for t in text.split(",") if t.strip()]
    try:
        items = json.loads(text)
    except json.JSONDecodeError as err:
        raise InvalidInput(field, f"expected a JSON list of labels: {err}") from None
    if not isinstance(items, list) or not all(isinstance(t, (str, int)) and not isinstance(t, bool) for t in items):
        raise InvalidInput(field, "expected a JSON list of labels (strings or integers)")
    return items


def _labels(graph, tokens: list, field: str) -> tuple:
    """The graph's agents named by ``tokens``: a label as written (or its text, "0,2" for
    the grid agent (0, 2)), else the integer it spells."""
    out = []
    for token in tokens:
        for candidate in (token, int(token) if isinstance(token, str) and token.lstrip("-").isdigit() else None):
            if candidate is not None:
                try:
                    out.append(graph.labels[graph.index(candidate)])
                    break
                except InvalidInput:
                    continue
        else:
            raise InvalidInput(field, f"no agent labelled {token!r} in the graph")
    return tuple(out)


PROFILE_SHOWN = 80  # agents of a profile or a list printed in full; --json prints everything


def shown_profile(profile: str) -> str:
    """A profile as printed: whole up to 80 agents, else its start and its length."""
    if len(profile) <= PROFILE_SHOWN:
        return profile
    return f"{profile[: PROFILE_SHOWN - 20]}… ({len(profile)} agents; --json prints them all)"


def shown_labels(labels) -> str:
    """Labels as printed: separated by spaces, one with a space, comma or quote in JSON
    quotes; past 80 labels, the count of the rest."""
    from ..graph.read.graphs import label_text

    def one(lab) -> str:
        text = str(label_text(lab))
        return json.dumps(text, ensure_ascii=False) if any(c in text for c in ' ,"') or not text else text

    labels = list(labels)
    head = " ".join(one(lab) for lab in labels[:PROFILE_SHOWN])
    more = len(labels) - PROFILE_SHOWN
    return (head + (f" … and {more} more" if more > 0 else "")) or "-"


def _policy_from_args(args, n: int) -> Policy:
    from ..ring.policies import Policy

    defend = tuple(t.strip() == "1" for t in args.defend.split(",") if t.strip())
    target = args.target or (args.profile if args.kind != "static" else None)
    xs = _indices(args.x_adversary, "x_adversary") + _indices(
        _tokens(args.x_adversaries, "x_adversaries"), "x_adversaries"
    )
    ys = _indices(args.y_adversary, "y_adversary") + _indices(
        _tokens(args.y_adversaries, "y_adversaries"), "y_adversaries"
    )
    return Policy(args.kind, n, xs, ys, target, defend, args.random_count)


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
    if args.attack is not None:
        profile, policy = _read_attack(args.attack)
    elif graph is not None:
        profile = args.profile
        xs = _labels(graph, args.x_adversary, "x_adversary") + _labels(
            graph, _tokens(args.x_adversaries, "x_adversaries"), "x_adversaries"
        )
        ys = _labels(graph, args.y_adversary, "y_adversary") + _labels(
            graph, _tokens(args.y_adversaries, "y_adversaries"), "y_adversaries"
        )
        policy = Policy("static", graph.n, xs, ys)
    else:
        profile, policy = args.profile, _policy_from_args(args, len(args.profile))
    v = validate(alpha=args.alpha, profile=profile, policy=policy, graph=graph)
    if args.json:
        _dump(validation_json(v))
        return 0
    verdict = "the unique stable state" if v.target_unique else "stable, tied" if v.target_stable else "NOT stable"
    print(f"{shown_profile(profile)}: {verdict} ({v.stable_states} stochastically stable states, {v.method})")
    worst = "the same" if v.worst_profile == profile else shown_profile(v.worst_profile)
    print(f"η = {v.efficiency} ≈ {float(v.efficiency):.6f}; least-welfare stable state {worst}")
    return 0


def _simulate_graph_command(args, graph) -> int:
    from ..ring.simulate import simulate

    wc = worst_case(args.model, alpha=args.alpha, gamma=args.gamma, budget=args.budget, ties=args.ties, graph=graph)
    bar = Progress("simulate")
    try:
        res = simulate(
            alpha=args.alpha,
            beta=args.beta,
            graph=graph,
            policy=wc,
            steps=args.steps,
            replicas=args.replicas,
            seed=args.seed,
            initial=args.initial or "target",
            time_limit=args.time_limit,
            progress=bar.update,
        )
    finally:
        bar.close()
    if args.json:
        _dump({"graph_attack": worst_case_json(wc), "simulation": simulation_json(res)})
        return 0
    print(
        f"SI on {wc.graph.name}  α = {wc.alpha}  budget {wc.budget}: exact η = {wc.efficiency} ≈ "
        f"{float(wc.efficiency):.4f}" + ("" if wc.proven else " (NOT PROVEN)")
    )
    err = "" if res.stderr is None else f" ± {res.stderr:.4f}"
    at = "" if res.time_at_target is None else f", at target {res.time_at_target:.4f} of the time"
    print(f"simulated η = {res.mean_efficiency:.4f}{err} (β = {res.beta:g}, {res.replicas} × {res.steps} steps{at})")
    print(f"speed: {res.steps_per_second:.3g} revision steps/s, {res.flips_per_second:.3g} flips/s ({res.flips} flips)")
    return 0


def simulate_command(args) -> int:
    from ..ring.realize import realize
    from ..ring.simulate import simulate

    graph = graph_from_args(args)
    if graph is not None:
        return _simulate_graph_command(args, graph)
    if args.n is None or args.gamma is None:
        raise InvalidInput("n" if args.n is None else "gamma", "required on a ring (or give --graph/--family)")
    attack = realize(args.model, alpha=args.alpha, gamma=args.gamma, n=args.n, ties=args.ties, offensive=args.offensive)
    initial = args.initial or ("random" if attack.model == "DU" else "target")
    bar = Progress("simulate")
    try:
        res = simulate(
            alpha=args.alpha,
            beta=args.beta,
            n=args.n,
            policy=attack,
            steps=args.steps,
            replicas=args.replicas,
            seed=args.seed,
            initial=initial,
            time_limit=args.time_limit,
            progress=bar.update,
        )
    finally:
        bar.close()
    if args.json:
        _dump({"attack": ring_attack_json(attack), "simulation": simulation_json(res)})
        return 0
    print(
        f"{attack.model}  α = {attack.alpha}  γ = {attack.gamma}  n = {attack.n}  ({attack.policy.kind}, "
        f"{attack.adversaries_used} of {attack.budget} adversaries)"
    )
    print(f"target {shown_profile(attack.profile)}   exact η = {attack.efficiency} ≈ {float(attack.efficiency):.4f}")
    err = "" if res.stderr is None else f" ± {res.stderr:.4f}"
    at = "" if res.time_at_target is None else f", at target {res.time_at_target:.4f} of the time"
    print(f"simulated η = {res.mean_efficiency:.4f}{err} (β = {res.beta:g}, {res.replicas} × {res.steps} steps{at})")
    print(
        f"speed: {res.steps_per_second:.3g} revision steps/s (skipped steps included), "
        f"{res.flips_per_second:.3g} flips/s ({res.flips} flips)"
    )
    return 0


def table1_command(args) -> int:
    from ..ring.table1 import render_table1, table1

    bar = Progress("table1", unit="cell")
    try:
        cells = table1(
            gamma=args.gamma,
            replicas=args.replicas,
            steps=args.steps,
            beta=args.beta,
            ties=args.ties,
            seed=args.seed,
            progress=bar.update,
        )
    finally:
        bar.close()
    if args.json:
        _dump([table1_cell_json(c) for c in cells])
        return 0
    print(render_table1(cells, args))
    return 0


def figure_command(args) -> int:
    from ..ring.figure import FORMATS, render_figure

    fmt = Path(args.out).suffix.lstrip(".").lower()
    if fmt not in FORMATS:
        raise InvalidInput("out", f"the file name must end in {', '.join('.' + f for f in FORMATS)}, got {args.out!r}")
    data = render_figure(
        alpha=args.alpha,
        models=args.models.split(","),
        n=args.n,
        k=args.k,
        ties=args.ties,
        points=args.points,
        width=args.width,
        height=args.height,
        fmt=fmt,
    )
    Path(args.out).write_bytes(data)
    print(f"wrote {args.out} ({len(data)} bytes, {fmt})")
    return 0
