"""``advcoord uninformed``: SU or DU on a graph, the law of η over the adversary's draws."""

from __future__ import annotations

from ..errors import InvalidInput
from ..graph.uninformed.api import uninformed
from ..graph.uninformed.report import uninformed_json
from .commands import graph_from_args
from .text import dump_json, shown_labels, shown_profile

__all__ = ["uninformed_command"]


def _draw_line(name: str, d) -> str:
    who = "static y-adversaries" if name.startswith("DU") else "y-adversaries"
    where = shown_labels(d.y_adversaries) or "-"
    return (
        f"{name.split()[1]} draw: η = {d.efficiency} ≈ {float(d.efficiency):.6f}; {who} {where}; "
        f"stable state {shown_profile(d.profile)}{'' if d.unique else ' (tied with others)'}"
    )


def uninformed_command(args) -> int:
    graph = graph_from_args(args)
    if graph is None:
        raise InvalidInput("graph", "give --graph FILE or --family NAME (a ring is --family ring --param n=30)")
    u = uninformed(
        args.model,
        alpha=args.alpha,
        gamma=args.gamma,
        budget=args.budget,
        graph=graph,
        ties=args.ties,
        samples=args.samples,
        seed=args.seed,
        confidence=args.confidence,
        time_limit=args.time_limit,
    )
    if args.json:
        dump_json(uninformed_json(u))
        return 0
    law = u.law
    print(
        f"{u.model} on {u.graph.name} ({u.graph.agents} agents, {u.graph.edges} edges)  α = {u.alpha}  "
        f"{u.budget} adversaries  ties = {u.ties}"
    )
    how = "every placement once (exact law)" if law.exhaustive else f"{law.draws} draws, seed {u.seed}"
    lo, hi = law.interval
    print(f"{how}, each by {u.method}: mean η = {law.mean} ≈ {float(law.mean):.6f}")
    if not law.exhaustive:
        print(f"  {float(law.confidence):.0%} confidence interval of the mean: [{lo:.6f}, {hi:.6f}] (an estimate)")
    print("quantiles: " + "  ".join(f"{float(q):g}: {float(v):.6f}" for q, v in law.quantiles))
    print(f"unique stable state in {float(law.unique_share):.1%} of the draws")
    print(_draw_line(f"{u.model} worst", law.worst))
    print(_draw_line(f"{u.model} best", law.best))
    if u.note:
        print(f"note: {u.note}")
    return 0
