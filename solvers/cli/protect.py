"""``advcoord protect``: the defender's question on a graph (see :mod:`solvers.graph.protect.search`)."""

from __future__ import annotations

from pathlib import Path

from ..errors import InvalidInput
from ..graph.protect.api import protect, protection_curve
from ..report import protection_curve_json, protection_json
from .commands import graph_from_args
from .text import dump_json, shown_labels
from .exits import EXIT_NOT_PROVEN

__all__ = ["protect_command", "figure_format"]


def figure_format(path: str, field: str) -> str:
    """The picture format of ``path`` from its suffix (png, svg or pdf), named ``field`` when unknown."""
    from ..ring.figure import FORMATS

    fmt = Path(path).suffix.lstrip(".").lower()
    if fmt not in FORMATS:
        raise InvalidInput(field, f"the file name must end in {', '.join('.' + f for f in FORMATS)}, got {path!r}")
    return fmt


def _print(p) -> None:
    status = "proven" if p.proven else f"NOT PROVEN ({p.status.value}), at most {p.upper_bound}"
    who = shown_labels(p.protected) if p.protected else "nobody"
    print(
        f"K = {p.protect}: V = {p.efficiency} ≈ {float(p.efficiency):.6f} ({status}); protect: {who}; "
        f"{len(p.rounds)} rounds, {p.seconds:.2f} s"
    )


def protect_command(args) -> int:
    graph = graph_from_args(args)
    if graph is None:
        raise InvalidInput("graph", "give --graph FILE or --family NAME (a ring is --family ring --param n=30)")
    if (args.figure or args.csv) and not args.up_to:
        raise InvalidInput("figure" if args.figure else "csv", "goes with --up-to (it shows every K)")
    kwargs = dict(
        alpha=args.alpha, gamma=args.gamma, budget=args.budget, graph=graph, ties=args.ties, time_limit=args.time_limit
    )
    if args.up_to:
        curve = protection_curve(max_protect=args.protect, **kwargs)
        steps = curve.steps
        if args.csv:
            Path(args.csv).write_text(curve.csv())
        if args.figure:
            from ..graph.draw.pictures import render_protection_curve

            Path(args.figure).write_bytes(render_protection_curve(curve, fmt=figure_format(args.figure, "figure")))
    else:
        steps = (protect(protect=args.protect, **kwargs),)
    last = steps[-1]
    if args.picture:
        _picture(args.picture, graph, last, args.labels)
    if args.json:
        dump_json(protection_curve_json(curve) if args.up_to else protection_json(last))
    else:
        first = steps[0]
        print(
            f"SI on {first.graph.name} ({first.graph.agents} agents, {first.graph.edges} edges)  α = {first.alpha}  "
            f"{first.budget} adversaries  ties = {first.ties}"
        )
        print(f"unprotected: V(0) = {first.unprotected} ≈ {float(first.unprotected):.6f}")
        for p in steps:
            _print(p)
        att = last.attack
        print(
            f"attack left: y-adversaries {shown_labels(att.y_adversaries)}; "
            f"x-adversaries {shown_labels(att.x_adversaries)}; η = {att.efficiency}"
        )
        if last.note:
            print(f"note: {last.note}")
    return 0 if all(p.proven for p in steps) else EXIT_NOT_PROVEN


def _picture(path: str, graph, p, labels: bool = False) -> None:
    from ..graph.draw.pictures import render_attack

    att = p.attack
    data = render_attack(
        graph,
        att.profile,
        [graph.index(x) for x in att.x_adversaries],
        [graph.index(y) for y in att.y_adversaries],
        fmt=figure_format(path, "picture"),
        protected=[graph.index(v) for v in p.protected],
        labels=labels,
        title=f"{graph.name}: {len(p.protected)} protected (K = {p.protect}), {p.budget} adversaries, α = {p.alpha}: "
        f"V = {p.efficiency}" + ("" if p.proven else " (NOT PROVEN)"),
    )
    Path(path).write_bytes(data)
