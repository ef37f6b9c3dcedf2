"""Request and response of ``POST /v1/uninformed``: SU and DU on a graph, as the law of η."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, StrictInt

from .fields import Alpha, Rational, Ties, _positive, _positive_schema, _Strict
from .graph import GraphIn
from .responses import GraphInfoOut, RationalOut, _d, _f

__all__ = ["UninformedRequest", "UninformedResponse", "CompareRequest", "CompareResponse"]


class UninformedRequest(_Strict):
    model: Annotated[
        Literal["SU", "DU"],
        Field(
            description="SU: a static placement of y-adversaries on uniform agents; DU: B − 1 of them static on "
            "uniform agents and one re-attached to a random agent at every step (the proof of Theorem 2.2)",
            examples=["SU"],
        ),
    ]
    alpha: Alpha
    gamma: Rational | None = Field(
        None, description="the adversary budget as a fraction of the agents, B = ⌊γ|N|⌋ (give gamma or budget)"
    )
    budget: (
        Annotated[
            Annotated[StrictInt, Field(ge=0, le=1_000_000)],
            Field(description="the budget as a number of agents (instead of gamma)", examples=[6]),
        ]
        | None
    ) = None
    graph: GraphIn = Field(description='the network (a ring is {"family": "ring", "n": 30}); DU: at most 16 agents')
    ties: Ties = "adversary"
    samples: Annotated[
        StrictInt,
        Field(ge=1, le=100_000, description="draws (every placement once when there are no more)", examples=[1000]),
    ] = 1000
    seed: Annotated[StrictInt, Field(ge=0, le=2**32 - 1, description="the draws' seed", examples=[0])] = 0
    confidence: Rational = Field("19/20", description="the coverage of the mean's interval, in (0, 1)")
    time_limit: Annotated[
        float | int,
        _positive(600),
        _positive_schema(600, "seconds for the draws; past it the draws made so far are the answer", 20),
    ] = 20.0

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {"model": "SU", "alpha": "3/10", "gamma": "1/5", "graph": {"family": "karate"}, "samples": 500},
                {"model": "DU", "alpha": "1/5", "budget": 3, "graph": {"family": "ring", "n": 10}},
            ]
        },
    )


class DrawOut(BaseModel):
    y_adversaries: list[int | str] = _f("SU: the agents drawn; DU: the static agents T drawn", [0, 5])
    efficiency: RationalOut = _d("η of this draw, exact")
    profile: str = _f("the stable state η was read from (x/y per agent, in agent order)", "xxyy")
    unique: bool = _f("that state is the only stochastically stable one", True)


class QuantileOut(BaseModel):
    quantile: RationalOut = _d("u ∈ [0, 1]")
    efficiency: RationalOut = _d("the ⌈u·N⌉-th smallest η of the draws")


class UninformedResponse(BaseModel):
    model: str = _f("SU or DU", "SU")
    graph: GraphInfoOut = _d("the graph: name, size, agent labels")
    alpha: RationalOut = _d("α")
    gamma: RationalOut = _d("the budget as a fraction of the agents")
    budget: int = _f("B, the number of adversaries", 6)
    ties: str = _f("the tie rule: adversary (least η of the stable states) or strict (greatest)", "adversary")
    method: str = _f("how each draw is evaluated: min-cut (SU) or resistance-trees (DU)", "min-cut")
    samples: int = _f("draws asked for", 1000)
    seed: int = _f("the draws' seed", 0)
    complete: bool = _f("every draw asked for was made (false: the time limit stopped them)", True)
    draws: int = _f("draws made", 1000)
    exhaustive: bool = _f("every placement was drawn once: the law below is exact", False)
    mean: RationalOut = _d("the draws' mean η, exact (the expectation itself when exhaustive)")
    stderr: float = _f("the mean's standard error s/√N (0 when exhaustive)", 0.001)
    confidence: RationalOut = _d("the interval's coverage")
    interval: list[float] = _f("the mean's normal confidence interval (an estimate, not a proof)", [0.76, 0.77])
    quantiles: list[QuantileOut] = _d("η at u = 0, 1/20, 1/4, 1/2, 3/4, 19/20, 1")
    unique_share: RationalOut = _d("the share of draws whose stable state is unique")
    worst: DrawOut = _d("a draw of least η")
    best: DrawOut = _d("a draw of greatest η")
    note: str = _f("what the numbers are not (a stopped run), or an unused weight attribute", "")


class CompareRequest(_Strict):
    alpha: Alpha
    graph: GraphIn = Field(description='the network (a ring is {"family": "ring", "n": 12})')
    points: (
        Annotated[StrictInt, Field(ge=2, le=101, description="budgets γ = 0, 1/(P−1), …, 1", examples=[11])] | None
    ) = None
    gammas: (
        Annotated[
            list[Rational],
            Field(min_length=1, max_length=101, description="the budgets instead of points", examples=[["1/5", "3/5"]]),
        ]
        | None
    ) = None
    ties: Ties = "adversary"
    models: Annotated[
        list[Literal["SI", "DI", "SU", "DU"]],
        Field(
            min_length=1,
            max_length=4,
            description="the classes to compute (DI's exact search is the slow one)",
            examples=[["SI", "SU", "DU"]],
        ),
    ] = ["SI", "DI", "SU", "DU"]
    samples: Annotated[StrictInt, Field(ge=1, le=100_000, description="SU and DU draws per budget", examples=[200])] = (
        200
    )
    seed: Annotated[StrictInt, Field(ge=0, le=2**32 - 1, description="the draws' seed", examples=[0])] = 0
    time_limit: Annotated[
        float | int,
        _positive(600),
        _positive_schema(600, "seconds for the whole comparison, shared by the budgets and classes", 20),
    ] = 20.0

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [{"alpha": "3/10", "graph": {"family": "ring", "n": 8}, "points": 9, "samples": 100}]
        },
    )


class ClassValueOut(BaseModel):
    efficiency: RationalOut | None = _d("SI, DI: the worst case found; SU, DU: the draws' mean; null: not available")
    lower: RationalOut | None = _d("SI, DI: the proven lower bound (equal to efficiency when proven)")
    proven: bool = _f("SI, DI: the worst case is proven; SU, DU: every placement was drawn (the exact mean)", True)
    interval: list[float] | None = _f("SU, DU: the mean's 95 % confidence interval", [0.76, 0.77])
    note: str = _f("why a value is missing, or what it is", "")


class ComparePointOut(BaseModel):
    gamma: RationalOut = _d("γ")
    budget: int = _f("B = ⌊γ|N|⌋", 2)
    si: ClassValueOut = _d("the informed static adversary")
    di: ClassValueOut = _d(
        "the informed dynamic adversary (exact on at most 10 agents, an interval on 11–16, past 16 the interval "
        "[lower, η] of SI's attack or a cycle's aggressive policy, lower the held bound under strict ties, else 0)"
    )
    su: ClassValueOut = _d("the uninformed static adversary")
    du: ClassValueOut = _d("the uninformed dynamic adversary (graphs of at most 16 agents)")
    order: str = _f(
        "information (SI below DU), sophistication (DU below SI), tie, or undecided (SI not proven or DU's interval "
        "overlapping SI)",
        "sophistication",
    )


class CompareResponse(BaseModel):
    graph: GraphInfoOut = _d("the graph: name, size, agent labels")
    alpha: RationalOut = _d("α")
    ties: str = _f("the tie rule of every class", "adversary")
    samples: int = _f("SU and DU draws per budget", 200)
    seed: int = _f("the draws' seed", 0)
    points: list[ComparePointOut] = _d("one entry per budget, in increasing γ")
    crossings: list[list[RationalOut]] = _f(
        "[γ before, γ after] where the decided order of SI and DU changes",
        [[{"exact": "1/4", "value": 0.25}, {"exact": "5/8", "value": 0.625}]],
    )
    note: str = _f("what is not available on this graph", "")
