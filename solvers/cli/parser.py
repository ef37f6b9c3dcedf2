"""The ``advcoord`` argument parser.  It imports no solver, so ``advcoord --help`` and a
mistyped argument answer at once; :func:`solvers.cli.main` loads a command's module only
when it runs."""

from __future__ import annotations

import argparse
import re
import sys
from importlib.metadata import PackageNotFoundError, version

from ..defaults import DEFAULT_TIME_LIMIT, MAX_CURVE_POINTS
from .exits import EXIT_INVALID
from .study_parsers import add_graph_study_parsers
from .sweep import add_sweep_parsers

__all__ = ["build_parser"]

_TIES = ["adversary", "strict"]


def _version() -> str:
    try:
        return version("advcoord")
    except PackageNotFoundError:  # running from a source tree without an install
        return "unknown"


class _Parser(argparse.ArgumentParser):
    """argparse with the product's error line: ``advcoord: error: <field>: <reason>``, status 2."""

    def error(self, message: str):
        match = re.match(r"argument (?:--)?([\w-]+)(?:/[\w-]+)?: (.*)", message, re.S)
        if match:
            message = f"{match.group(1).replace('-', '_')}: {match.group(2)}"
        print(f"advcoord: error: {message}\n(see `{self.prog} --help`)", file=sys.stderr)
        sys.exit(EXIT_INVALID)


class _Formatter(argparse.ArgumentDefaultsHelpFormatter):
    """Shows "(default: …)" where there is a default worth showing."""

    def _get_help_string(self, action):
        if action.required or action.default in (None, False, argparse.SUPPRESS):
            return action.help
        return super()._get_help_string(action)


def _parser(sub, name: str, help_text: str) -> argparse.ArgumentParser:
    return sub.add_parser(name, help=help_text, description=help_text, formatter_class=_Formatter)


def _ring(p, *, n_required: bool = False, k: bool = True) -> None:
    p.add_argument(
        "--model",
        required=True,
        choices=["SI", "DI", "SU", "DU"],
        help="adversary class: static/dynamic × informed/uninformed",
    )
    p.add_argument("--alpha", required=True, help="payoff bonus α ∈ [0,1) of x–x links, e.g. 3/10 or 0.3")
    p.add_argument(
        "--n",
        type=int,
        required=n_required,
        default=None,
        help="ring size" if n_required else "ring size (SI/DI; omitted: n → ∞)",
    )
    if k:
        p.add_argument("--k", type=int, default=1, help="ring connectivity (SU/DU)")
    p.add_argument(
        "--ties",
        default="adversary",
        choices=_TIES,
        help="adversary: a target tied with another stable state counts (paper's η); "
        "strict: the target must be the unique stable state",
    )
    p.add_argument(
        "--offensive",
        default="counted",
        choices=["counted", "free"],
        help="DI on a ring: count Definition 3's offensive adversary in ⌊γn⌋, or not",
    )


def _graph_options(p) -> None:
    g = p.add_argument_group("any graph (instead of a ring)")
    g.add_argument(
        "--graph",
        help="a graph file: edge list (.txt/.edges/.edgelist/.el), GraphML (.graphml), GML "
        "(.gml) or node-link JSON (.json)",
    )
    g.add_argument(
        "--family",
        help="a named graph: ring, k-ring, path, grid, torus, random-regular, erdos-renyi, "
        "watts-strogatz, barabasi-albert, karate, florentine, davis, les-miserables, tutte",
    )
    g.add_argument(
        "--param",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="a parameter of --family, e.g. --param n=30 --param seed=1 (repeat)",
    )
    g.add_argument(
        "--weight",
        metavar="ATTR",
        help="weigh the edges by this attribute (GraphML, GML, JSON, a family's data); an edge list's "
        "third column is then its weight.  Left out: the unweighted game",
    )


def _worst_case_parser(sub) -> None:
    p = _parser(sub, "worst-case", "least efficiency an adversary can force, with the attack and its proof")
    _ring(p)
    p.add_argument("--gamma", help="budget: fraction γ ∈ [0,1] of the agents, e.g. 3/5")
    p.add_argument("--budget", type=int, help="on a graph: the number of adversaries (instead of --gamma)")
    _graph_options(p)
    p.add_argument(
        "--protected",
        action="append",
        default=None,
        metavar="LABEL",
        help="on a graph: an agent no adversary may take (repeat): the worst case left when the "
        "defender protects these agents",
    )
    p.add_argument("--picture", help="on a graph: write a picture of the attack (.png, .svg or .pdf)")
    p.add_argument("--labels", action="store_true", help="with --picture: write each agent's label beside it")
    p.add_argument(
        "--method",
        default="auto",
        choices=["auto", "milp", "exact"],
        help="auto: on a ring the MILP, the exact method if it does not prove its answer; on a graph "
        "a forest's or cycle's dynamic program, else attacks then the MILP; exact: the dynamic "
        "program only; milp: the MILP only",
    )
    p.add_argument(
        "--time-limit",
        type=float,
        default=DEFAULT_TIME_LIMIT,
        help="seconds for a MILP solve (a graph: for the whole search)",
    )
    p.add_argument("--cross-check", action="store_true", help="also run the exact method (milp)")
    p.add_argument(
        "--deterministic", action="store_true", help="DI on a graph: over deterministic policies only (the same value)"
    )
    p.add_argument("--json", action="store_true", help="print the result as JSON (the HTTP API's shape)")


def _curve_parser(sub) -> None:
    p = _parser(sub, "curve", "worst-case efficiency at γ = 0, 1/(P−1), …, 1")
    _ring(p)
    p.add_argument("--points", type=int, default=101, help=f"grid points P, 2..{MAX_CURVE_POINTS}")
    p.add_argument("--method", default="exact", choices=["auto", "milp", "exact"], help="solver per point")
    fmt = p.add_mutually_exclusive_group()
    fmt.add_argument(
        "--csv",
        action="store_true",
        help="print CSV: gamma (float), gamma_exact (p/q), efficiency (float), efficiency_exact (p/q)",
    )
    fmt.add_argument("--json", action="store_true", help="print the result as JSON (the HTTP API's shape)")


def _attack_parsers(sub) -> None:
    p = _parser(sub, "realize", "the worst-case attack on an n-ring: target profile, placement or policy")
    _ring(p, n_required=True, k=False)
    p.add_argument("--gamma", required=True, help="budget: fraction γ ∈ [0,1] of the agents")
    p.add_argument("--json", action="store_true", help="print the attack as JSON (input for `validate --attack`)")

    v = _parser(sub, "validate", "exact stochastic stability of a profile under a policy")
    v.add_argument("--alpha", required=True, help="payoff bonus α ∈ [0,1)")
    v.add_argument(
        "--attack",
        help="a `realize --json` (ring) or `worst-case --json` (graph) output file "
        "('-': standard input): validate its target under its placement or policy",
    )
    v.add_argument("--profile", help="the profile, e.g. xxyyyyyyyy (with --kind)")
    v.add_argument(
        "--kind",
        default="static",
        choices=["static", "aggressive", "frontier", "aggressive-all-y", "random-uninformed"],
        help="policy kind (with --profile)",
    )
    v.add_argument(
        "--x-adversary",
        action="append",
        default=[],
        metavar="LABEL",
        help="an agent with an x-adversary (static; repeat; any label, e.g. a grid's 0,2)",
    )
    v.add_argument(
        "--y-adversary",
        action="append",
        default=[],
        metavar="LABEL",
        help="an agent with a y-adversary (static; repeat)",
    )
    v.add_argument(
        "--x-adversaries",
        default="",
        help="comma-separated agents with an x-adversary (static), or a JSON list of labels",
    )
    v.add_argument(
        "--y-adversaries",
        default="",
        help="comma-separated agents with a y-adversary (static, random-uninformed: the fixed set)",
    )
    v.add_argument(
        "--policy-file",
        metavar="FILE",
        help='on a graph of at most 16 agents: a DI policy as JSON {"table": {profile: [placement, ...]}, '
        "\"budget\": B} ('-': standard input), judged by resistance trees",
    )
    v.add_argument("--target", help="target profile of a dynamic policy (default: --profile)")
    v.add_argument("--defend", default="", help="aggressive: 1/0 per target segment, comma-separated")
    v.add_argument("--random-count", type=int, default=0, help="random-uninformed: adversaries drawn each step")
    _graph_options(v)
    v.add_argument("--json", action="store_true", help="print the verdict as JSON")


def _simulation_options(p, *, replicas: int) -> None:
    p.add_argument("--beta", type=float, default=25.0, help="log-linear learning parameter β")
    p.add_argument("--steps", type=int, default=1_000_000, help="revision steps per replica")
    p.add_argument("--replicas", type=int, default=replicas, help="independent runs (replica r uses seed+r)")
    p.add_argument("--seed", type=int, default=0, help="random seed")


def _simulation_parsers(sub) -> None:
    p = _parser(
        sub,
        "simulate",
        "realize the worst-case attack (on an n-ring, or SI on a graph; DI on a graph: the frontier policy) "
        "and simulate log-linear learning",
    )
    _ring(p, k=False)
    p.add_argument("--gamma", help="budget: fraction γ ∈ [0,1] of the agents")
    p.add_argument("--budget", type=int, help="on a graph: the number of adversaries (instead of --gamma)")
    _graph_options(p)
    _simulation_options(p, replicas=1)
    p.add_argument(
        "--initial", default=None, help="target, random, all-x, all-y or a profile (default: target; DU: random)"
    )
    p.add_argument("--time-limit", type=float, default=None, help="stop early if the run projects past it (s)")
    p.add_argument(
        "--lanes",
        type=int,
        default=1,
        help="static attacks: chains bit-packed per replica (≤ 64, sharing the revision schedule; for β ≈ 1)",
    )
    p.add_argument("--json", action="store_true", help="print attack and simulation as JSON")

    t = _parser(sub, "table1", "the paper's Table 1: simulated beside exact, four models × α × n")
    t.add_argument("--gamma", default="0.6", help="budget fraction γ")
    t.add_argument("--ties", default="strict", choices=_TIES, help="tie convention of the exact values")
    _simulation_options(t, replicas=30)
    t.add_argument("--json", action="store_true", help="print the 36 cells as JSON")


def _figure_parser(sub) -> None:
    p = _parser(sub, "figure", "Figure 1: worst-case efficiency against γ, as PNG, SVG or PDF")
    p.add_argument("--alpha", required=True, help="payoff bonus α ∈ [0,1)")
    p.add_argument("--models", default="SI,DI,SU,DU", help="comma-separated subset of SI, DI, SU, DU")
    p.add_argument("--n", type=int, default=None, help="ring size for SI and DI step curves (omitted: n → ∞)")
    p.add_argument("--k", type=int, default=1, help="ring connectivity (SU/DU)")
    p.add_argument("--ties", default="adversary", choices=_TIES, help="tie convention")
    p.add_argument("--points", type=int, default=201, help="grid points of the n → ∞ curves, 2..2001")
    p.add_argument("--width", type=int, default=800, help="pixels (PNG) at 100 dpi")
    p.add_argument("--height", type=int, default=500, help="pixels (PNG) at 100 dpi")
    p.add_argument("--out", required=True, help="file to write; its suffix .png, .svg or .pdf picks the format")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="advcoord",
        description="Exact worst cases of adversarial influence "
        "on log-linear learning in coordination games on rings and any graph.",
        epilog="Exit status: 0 done, 1 a sweep or job not finished, 2 bad input, "
        "3 NOT PROVEN (an interval: a ring's method milp, a graph's search "
        "cut by its time limit).",
    )
    parser.add_argument("--version", action="version", version=f"advcoord {_version()}")
    sub = parser.add_subparsers(dest="command", required=True)
    _worst_case_parser(sub)
    sat = _parser(sub, "saturation", "Theorem 3.4: ℓ*, the saturation value, γ_sat for SI and DI")
    sat.add_argument("--alpha", required=True, help="payoff bonus α ∈ [0,1)")
    sat.add_argument("--json", action="store_true", help="print the result as JSON")
    _curve_parser(sub)
    _attack_parsers(sub)
    _simulation_parsers(sub)
    _figure_parser(sub)
    _protect_parser(sub)
    add_graph_study_parsers(sub, _parser, _graph_options)
    add_sweep_parsers(sub, _parser)
    return parser


def _protect_parser(sub) -> None:
    p = _parser(
        sub,
        "protect",
        "which K agents to protect (no adversary can take them) so that the informed "
        "static adversary's worst case is best, proven",
    )
    p.add_argument("--alpha", required=True, help="payoff bonus α ∈ [0,1), e.g. 3/10")
    p.add_argument("--gamma", help="adversary budget: fraction γ ∈ [0,1] of the agents, e.g. 2/5")
    p.add_argument("--budget", type=int, help="adversary budget as a number of agents (instead of --gamma)")
    p.add_argument("--protect", type=int, default=1, help="K, the number of agents the defender may protect")
    p.add_argument("--up-to", action="store_true", help="solve every K = 0..--protect: the price of protection")
    p.add_argument(
        "--ties",
        default="adversary",
        choices=["adversary", "strict"],
        help="adversary: a target tied with another stable state counts; strict: it must be unique",
    )
    p.add_argument("--time-limit", type=float, default=60.0, help="seconds for the whole call")
    _graph_options(p)
    p.add_argument("--picture", help="write the graph with the protected agents and the attack left (.png/.svg/.pdf)")
    p.add_argument("--labels", action="store_true", help="with --picture: write each agent's label beside it")
    p.add_argument("--figure", help="with --up-to: write V(K) against K (.png/.svg/.pdf)")
    p.add_argument("--csv", help="with --up-to: write one row per K to this file")
    p.add_argument("--json", action="store_true", help="print the result as JSON (the HTTP API's shape)")
