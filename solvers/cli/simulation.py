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


def _run(args, initial: str, **where):
    """The simulation of ``where`` (graph= or n=, policy=) with the run's options, a progress bar on stderr."""
    from ..ring.simulate import simulate

    bar = Progress("simulate")
    try:
        return simulate(
            alpha=args.alpha,
            beta=args.beta,
            steps=args.steps,
            replicas=args.replicas,
            seed=args.seed,
            initial=initial,
            time_limit=args.time_limit,
            progress=bar.update,
            lanes=args.lanes,
            **where,
        )
    finally:
        bar.close()


def _print_run(res, at_label: str = "target", skipped: bool = False) -> None:
    err = "" if res.stderr is None else f" ± {res.stderr:.4f}"
    at = "" if res.time_at_target is None else f", at {at_label} {res.time_at_target:.4f} of the time"
    print(f"simulated η = {res.mean_efficiency:.4f}{err} (β = {res.beta:g}, {_runs(res)} steps{at})")
    extra = " (skipped steps included)" if skipped else ""
    print(
        f"speed: {res.steps_per_second:.3g} revision steps/s{extra}, {res.flips_per_second:.3g} flips/s "
        f"({res.flips} flips)"
    )


def _simulate_frontier_command(args, graph) -> int:
    """DI on a graph: the frontier policy simulated (what it achieves, not a worst case)."""
    from ..graph.api import graph_budget
    from ..graph.read.graphs import parse_graph

    g = parse_graph(graph)
    _, budget = graph_budget(args.gamma, args.budget, g)
    policy = {"kind": "frontier", "budget": budget}
    res = _run(args, args.initial or "random", graph=g, policy=policy)
    if args.json:
        dump_json({"policy": policy, "simulation": simulation_json(res)})
        return 0
    print(f"DI frontier policy on {g.name}  α = {args.alpha}  budget {budget}: simulated, not a worst case")
    _print_run(res, "all-y")
    return 0


def _simulate_graph_command(args, graph) -> int:
    if args.model == "DI":
        return _simulate_frontier_command(args, graph)
    wc = worst_case(args.model, alpha=args.alpha, gamma=args.gamma, budget=args.budget, ties=args.ties, graph=graph)
    res = _run(args, args.initial or "target", graph=graph, policy=wc)
    if args.json:
        dump_json({"graph_attack": worst_case_json(wc), "simulation": simulation_json(res)})
        return 0
    assert wc.graph is not None  # a worst case on a graph
    print(
        f"SI on {wc.graph.name}  α = {wc.alpha}  budget {wc.budget}: exact η = {wc.efficiency} ≈ "
        f"{float(wc.efficiency):.4f}" + ("" if wc.proven else " (NOT PROVEN)")
    )
    _print_run(res)
    return 0


def simulate_command(args) -> int:
    from ..ring.realize import realize

    graph = graph_from_args(args)
    if graph is not None:
        return _simulate_graph_command(args, graph)
    if args.n is None or args.gamma is None:
        raise InvalidInput("n" if args.n is None else "gamma", "required on a ring (or give --graph/--family)")
    attack = realize(args.model, alpha=args.alpha, gamma=args.gamma, n=args.n, ties=args.ties, offensive=args.offensive)
    initial = args.initial or ("random" if attack.model == "DU" else "target")
    res = _run(args, initial, n=args.n, policy=attack)
    if args.json:
        dump_json({"attack": ring_attack_json(attack), "simulation": simulation_json(res)})
        return 0
    print(
        f"{attack.model}  α = {attack.alpha}  γ = {attack.gamma}  n = {attack.n}  ({attack.policy.kind}, "
        f"{attack.adversaries_used} of {attack.budget} adversaries)"
    )
    print(f"target {shown_profile(attack.profile)}   exact η = {attack.efficiency} ≈ {float(attack.efficiency):.4f}")
    _print_run(res, skipped=True)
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
