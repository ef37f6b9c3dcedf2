"""The parsers of two commands that study one graph across the adversary classes:
``uninformed`` (the law of η over an uninformed adversary's placements) and ``compare``
(SI, DI, SU and DU along the budget).  Like the rest of the parser, they import no solver."""

from __future__ import annotations

__all__ = ["add_graph_study_parsers"]


def add_graph_study_parsers(sub, make_parser, graph_options) -> None:
    """``uninformed`` and ``compare``, built with the parser's own ``make_parser`` and
    ``graph_options`` (the --graph/--family/--param/--weight group)."""
    _uninformed_parser(sub, make_parser, graph_options)
    _compare_parser(sub, make_parser, graph_options)


def _uninformed_parser(sub, make_parser, graph_options) -> None:
    p = make_parser(
        sub,
        "uninformed",
        "SU or DU on a graph: the law of η over the uninformed adversary's random placements, each draw exact",
    )
    p.add_argument("--model", required=True, choices=["SU", "DU"], help="static or dynamic uninformed adversary")
    p.add_argument("--alpha", required=True, help="payoff bonus α ∈ [0,1), e.g. 3/10")
    p.add_argument("--gamma", help="adversary budget: fraction γ ∈ [0,1] of the agents, e.g. 1/5")
    p.add_argument("--budget", type=int, help="adversary budget as a number of agents (instead of --gamma)")
    p.add_argument(
        "--ties",
        default="adversary",
        choices=["adversary", "strict"],
        help="adversary: least η of the stable states; strict: greatest",
    )
    p.add_argument("--samples", type=int, default=1000, help="draws (every placement once when there are no more)")
    p.add_argument("--seed", type=int, default=0, help="the draws' seed")
    p.add_argument("--confidence", default="19/20", help="coverage of the mean's confidence interval")
    p.add_argument("--time-limit", type=float, default=60.0, help="seconds for the draws (those made by then are kept)")
    graph_options(p)
    p.add_argument("--json", action="store_true", help="print the result as JSON (the HTTP API's shape)")


def _compare_parser(sub, make_parser, graph_options) -> None:
    p = make_parser(
        sub,
        "compare",
        "SI, DI, SU and DU on one graph along the budget: is it more exposed to an informed "
        "adversary or to a sophisticated one?",
    )
    p.add_argument("--alpha", required=True, help="payoff bonus α ∈ [0,1), e.g. 3/10")
    p.add_argument("--points", type=int, default=11, help="budgets γ = 0, 1/(P−1), …, 1")
    p.add_argument("--gammas", help="the budgets instead, comma-separated, e.g. 1/10,1/5,2/5")
    p.add_argument("--ties", default="adversary", choices=["adversary", "strict"], help="the tie rule of every class")
    p.add_argument(
        "--models", default="SI,DI,SU,DU", help="the classes to compute, comma-separated (DI is the slow one)"
    )
    p.add_argument("--samples", type=int, default=200, help="SU and DU draws per budget")
    p.add_argument("--seed", type=int, default=0, help="the draws' seed")
    p.add_argument("--time-limit", type=float, default=120.0, help="seconds for the whole comparison")
    graph_options(p)
    p.add_argument("--figure", help="write the four classes against γ (.png/.svg/.pdf)")
    p.add_argument("--json", action="store_true", help="print the result as JSON (the HTTP API's shape)")
