"""``simulate``, ``table1`` and ``figure``: log-linear learning run under an attack, and
the paper's table and figure (see :mod:`solvers.cli`)."""

from __future__ import annotations

from pathlib import Path

from ..api import worst_case
from ..errors import InvalidInput
from ..report import ring_attack_json, simulation_json, table1_cell_json, worst_case_json
from .commands import graph_from_args
from .progress import Progress
from .text import dump_json, shown_profile

__all__ = ["simulate_command", "table1_command", "figure_command"]


def _runs(res) -> str:
    lanes = f" × {res.lanes} lanes" if res.lanes > 1 else ""
    return f"{res.replicas}{lanes} × {res.steps}"


def _simulate_frontier_command(args, graph) -> int:
    """DI on a graph: the frontier policy simulated (what it achieves, not a worst case)."""
    from ..graph.api import graph_budget
    from ..graph.read.graphs import parse_graph
    from ..ring.simulate import simulate

    g = parse_graph(graph)
    _, budget = graph_budget(args.gamma, args.budget, g)
    bar = Progress("simulate")
    try:
        res = simulate(
            alpha=args.alpha,
            beta=args.beta,
            graph=g,
            policy={"kind": "frontier", "budget": budget},
            steps=args.steps,
            replicas=args.replicas,
            seed=args.seed,
            initial=args.initial or "random",
            time_limit=args.time_limit,
            progress=bar.update,
            lanes=args.lanes,
        )
    finally:
        bar.close()
    if args.json:
        dump_json({"policy": {"kind": "frontier", "budget": budget}, "simulation": simulation_json(res)})
        return 0
    print(f"DI frontier policy on {g.name}  α = {args.alpha}  budget {budget}: simulated, not a worst case")
    err = "" if res.stderr is None else f" ± {res.stderr:.4f}"
    print(
        f"simulated η = {res.mean_efficiency:.4f}{err} (β = {res.beta:g}, {_runs(res)} steps, "
        f"at all-y {res.time_at_target:.4f} of the time)"
    )
    print(f"speed: {res.steps_per_second:.3g} revision steps/s, {res.flips_per_second:.3g} flips/s ({res.flips} flips)")
    return 0


def _simulate_graph_command(args, graph) -> int:
    from ..ring.simulate import simulate

    if args.model == "DI":
        return _simulate_frontier_command(args, graph)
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
            lanes=args.lanes,
        )
    finally:
        bar.close()
    if args.json:
        dump_json({"graph_attack": worst_case_json(wc), "simulation": simulation_json(res)})
        return 0
    assert wc.graph is not None  # a worst case on a graph
    print(
        f"SI on {wc.graph.name}  α = {wc.alpha}  budget {wc.budget}: exact η = {wc.efficiency} ≈ "
        f"{float(wc.efficiency):.4f}" + ("" if wc.proven else " (NOT PROVEN)")
    )
    err = "" if res.stderr is None else f" ± {res.stderr:.4f}"
    at = "" if res.time_at_target is None else f", at target {res.time_at_target:.4f} of the time"
    print(f"simulated η = {res.mean_efficiency:.4f}{err} (β = {res.beta:g}, {_runs(res)} steps{at})")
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
            lanes=args.lanes,
        )
    finally:
        bar.close()
    if args.json:
        dump_json({"attack": ring_attack_json(attack), "simulation": simulation_json(res)})
        return 0
    print(
        f"{attack.model}  α = {attack.alpha}  γ = {attack.gamma}  n = {attack.n}  ({attack.policy.kind}, "
        f"{attack.adversaries_used} of {attack.budget} adversaries)"
    )
    print(f"target {shown_profile(attack.profile)}   exact η = {attack.efficiency} ≈ {float(attack.efficiency):.4f}")
    err = "" if res.stderr is None else f" ± {res.stderr:.4f}"
    at = "" if res.time_at_target is None else f", at target {res.time_at_target:.4f} of the time"
    print(f"simulated η = {res.mean_efficiency:.4f}{err} (β = {res.beta:g}, {_runs(res)} steps{at})")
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
        dump_json([table1_cell_json(c) for c in cells])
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
