"""``advcoord compare``: SI, DI, SU and DU on one graph along the budget (information or sophistication?)."""

from __future__ import annotations

from pathlib import Path

from ..errors import InvalidInput
from ..graph.comparison import compare
from ..graph.comparison_report import comparison_json
from .commands import graph_from_args
from .protect import figure_format
from .text import dump_json

__all__ = ["compare_command"]


def _cell(v) -> str:
    if v.efficiency is None:
        return "-"
    if v.interval is not None and not v.proven:
        return f"{float(v.efficiency):.4f} ± {(v.interval[1] - v.interval[0]) / 2:.4f}"
    if not v.proven and v.lower is not None:
        return f"[{float(v.lower):.4f}, {float(v.efficiency):.4f}]"
    return f"{float(v.efficiency):.4f}"


def compare_command(args) -> int:
    graph = graph_from_args(args)
    if graph is None:
        raise InvalidInput("graph", "give --graph FILE or --family NAME (a ring is --family ring --param n=12)")
    gammas = None if args.gammas is None else [g for g in args.gammas.split(",") if g]
    c = compare(
        alpha=args.alpha,
        graph=graph,
        gammas=gammas,
        points=None if gammas is not None else args.points,
        ties=args.ties,
        samples=args.samples,
        seed=args.seed,
        time_limit=args.time_limit,
        models=[m for m in args.models.split(",") if m],
    )
    if args.figure:
        from ..graph.draw.comparison_figure import render_comparison

        Path(args.figure).write_bytes(render_comparison(c, fmt=figure_format(args.figure, "figure")))
    if args.json:
        dump_json(comparison_json(c))
        return 0
    print(f"{c.graph.name} ({c.graph.agents} agents, {c.graph.edges} edges)  α = {c.alpha}  ties = {c.ties}")
    print(f"{'γ':>8} {'B':>5}  {'SI':>17}  {'DI':>17}  {'SU (mean)':>17}  {'DU (mean)':>17}  order")
    for p in c.points:
        cells = "  ".join(f"{_cell(getattr(p, k)):>17}" for k in ("si", "di", "su", "du"))
        print(f"{str(p.gamma):>8} {p.budget:>5}  {cells}  {p.order}")
    if c.crossings:
        print("SI and DU cross between γ = " + "; ".join(_crossing(c, a, b) for a, b in c.crossings))
    else:
        print("SI and DU do not cross at these budgets")
    print("worst cases: a number is proven, [lower, found] is not; means: ± half the 95 % interval")
    if c.note:
        print(f"note: {c.note}")
    return 0


def _crossing(c, a, b) -> str:
    """'a and b', saying when points between them tie or are undecided."""
    between = [p.order for p in c.points if a < p.gamma < b]
    return f"{a} and {b}" + (f" ({', '.join(sorted(set(between)))} in between)" if between else "")
