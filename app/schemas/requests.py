"""Request bodies.  Rationals are JSON numbers (read as the decimal they print as) or
strings such as "3/10"; booleans, NaN and infinities are refused; unknown fields too.
The shared fields are in ``fields``, the graph in ``graph``, the policies in ``policies``."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import ConfigDict, Field, StrictBool, StrictInt, StrictStr

from .fields import (
    K,
    Alpha,
    Gamma,
    Label,
    Model,
    Offensive,
    Rational,
    RingN,
    Ties,
    _positive,
    _positive_schema,
    _Strict,
)
from .graph import GraphIn
from .policies import AttackSpec, PlacementIn, PolicyIn

__all__ = [
    "Rational",
    "GraphIn",
    "AttackFigureRequest",
    "WorstCaseRequest",
    "CurveRequest",
    "RealizeRequest",
    "PlacementIn",
    "PolicyIn",
    "ValidateRequest",
    "AttackSpec",
    "SimulateRequest",
]


class WorstCaseRequest(_Strict):
    model: Model
    alpha: Alpha
    gamma: Gamma | None = Field(
        None, description="the budget as a fraction of the agents (give gamma, or budget on a graph)"
    )
    budget: (
        Annotated[
            StrictInt,
            Field(
                ge=0, le=1_000_000, description="on a graph: the number of adversaries (instead of gamma)", examples=[5]
            ),
        ]
        | None
    ) = None
    graph: GraphIn | None = Field(
        None, description="solve on this graph instead of a ring: SI (any size) or DI (at most 10 agents)"
    )
    randomized: StrictBool | None = Field(
        None,
        description="DI on a graph: the worst case over randomized stationary policies (true, the default) or "
        "deterministic ones (false); the same value, since randomizing never helps an informed adversary",
        examples=[True],
    )
    protected: (
        Annotated[
            list[Label],
            Field(
                max_length=100_000,
                description="on a graph: agents no adversary may "
                "take (the defender protects them): the worst case that is left, "
                "/v1/protect's V for this set",
                examples=[["Medici"]],
            ),
        ]
        | None
    ) = None
    k: K = 1
    n: RingN | None = None
    ties: Ties = "adversary"
    method: Literal["auto", "milp", "exact"] = Field(
        "auto",
        description="auto: the MILP, answered by the exact method if the MILP does not prove optimality "
        "(note says why); milp: the MILP as it is (proven=false when not optimal); exact: the "
        "envelope / dynamic program only",
        examples=["auto"],
    )
    time_limit: Annotated[
        float | int,
        _positive(600),
        _positive_schema(600, "seconds for the MILP; at most the service's request time limit (30 s by default)", 10),
    ] = 10.0
    cross_check: StrictBool = Field(
        False, description="also run the exact method and record its value in the certificate", examples=[False]
    )
    offensive: Offensive = "counted"

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {"model": "SI", "alpha": "3/10", "gamma": "3/5"},
                {"model": "DI", "alpha": 0.5, "gamma": 0.6, "n": 30, "ties": "strict"},
            ]
        },
    )


class CurveRequest(_Strict):
    model: Model
    alpha: Alpha
    gammas: (
        Annotated[
            list[Rational],
            Field(
                min_length=1,
                max_length=10_001,
                description="the budgets γ to solve (give gammas or points)",
                examples=[["0", "1/4", "1/2"]],
            ),
        ]
        | None
    ) = None
    points: (
        Annotated[
            StrictInt,
            Field(
                ge=2,
                le=10_001,
                description="an even grid γ = 0, 1/(P−1), …, 1 of P points (give gammas or points)",
                examples=[11],
            ),
        ]
        | None
    ) = None
    k: K = 1
    n: RingN | None = None
    ties: Ties = "adversary"
    method: Literal["auto", "milp", "exact"] = Field(
        "exact",
        description="exact (one envelope or one set of DP tables for every γ), milp or auto (one MILP per point)",
        examples=["exact"],
    )
    offensive: Offensive = "counted"

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {"model": "DI", "alpha": "1/2", "points": 11},
                {"model": "SI", "alpha": "3/10", "gammas": ["0", "1/2", "1"], "n": 20},
            ]
        },
    )


class RealizeRequest(_Strict):
    model: Model
    alpha: Alpha
    gamma: Gamma
    n: RingN
    ties: Ties = "adversary"
    offensive: Offensive = "counted"

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={"examples": [{"model": "DI", "alpha": "1/2", "gamma": "3/5", "n": 10, "ties": "strict"}]},
    )


class ValidateRequest(_Strict):
    alpha: Alpha
    profile: Annotated[
        StrictStr,
        Field(
            pattern="^[xy]+$",
            min_length=2,
            max_length=100_000,
            description="one letter x or y per agent, in agent order (a ring's agents 0..n−1, or the graph's)",
            examples=["xxyyyyyyyy"],
        ),
    ]
    policy: PolicyIn = Field(description="the policy under which the profile is judged")
    graph: GraphIn | None = Field(
        None, description="judge the profile on this graph (a static placement, or a DI policy of kind table)"
    )

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {
                    "alpha": "1/2",
                    "profile": "xxyyyyyyyy",
                    "policy": {"kind": "aggressive", "target": "xxyyyyyyyy", "defend": [True, False]},
                }
            ]
        },
    )


class SimulateRequest(_Strict):
    alpha: Alpha
    beta: Annotated[
        float | int,
        _positive(10**6),
        _positive_schema(10**6, "log-linear learning parameter β (large: near best response)", 25),
    ] = 25
    n: (
        Annotated[StrictInt, Field(ge=3, le=1_000_000, description="ring size (omit with graph)", examples=[30])] | None
    ) = None
    graph: GraphIn | None = Field(
        None,
        description="simulate on this graph (static attacks: policy with labels, or "
        "attack with model SI) instead of a ring",
    )
    steps: Annotated[
        StrictInt,
        Field(
            ge=1,
            le=10**18,
            description="revision steps per replica (steps where no "
            "one changes are skipped exactly: the work grows with the flips)",
            examples=[1_000_000],
        ),
    ] = 1_000_000
    replicas: Annotated[
        StrictInt, Field(ge=1, le=1000, description="independent runs; replica r uses seed+r", examples=[30])
    ] = 1
    seed: Annotated[StrictInt, Field(ge=0, le=2**31 - 1001, description="random seed", examples=[0])] = 0
    initial: (
        Annotated[
            StrictStr,
            Field(
                max_length=20_000,
                description="target, random, all-x, all-y or a profile (default: target; DU: random)",
                examples=["target"],
            ),
        ]
        | None
    ) = None
    trace: Annotated[
        StrictInt,
        Field(
            ge=0,
            le=1000,
            description="also return the efficiency over time: the run "
            "cut into min(trace, steps) equal windows, each window's mean efficiency "
            "averaged over the replicas (0: none)",
            examples=[100],
        ),
    ] = 0
    lanes: Annotated[
        StrictInt,
        Field(
            ge=1,
            le=64,
            description="static placements on a ring or an unweighted graph of degree ≤ 15: "
            "chains bit-packed per replica, sharing the revision schedule (every revision "
            "simulated: for β where a good share of revisions flip); a replica's mean is over "
            "its lanes, the standard error over replicas",
            examples=[1],
        ),
    ] = 1
    attack: AttackSpec | None = Field(None, description="simulate this worst-case attack (give attack or policy)")
    policy: PolicyIn | None = Field(None, description="simulate this explicit policy (give attack or policy)")

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {
                    "alpha": "1/2",
                    "beta": 25,
                    "n": 30,
                    "steps": 1000000,
                    "replicas": 30,
                    "attack": {"model": "DI", "gamma": "3/5", "ties": "strict"},
                }
            ]
        },
    )


class AttackFigureRequest(_Strict):
    """Draw a static attack on a graph."""

    graph: GraphIn = Field(description="the graph")
    profile: Annotated[
        StrictStr,
        Field(
            pattern="^[xy]+$",
            min_length=2,
            max_length=100_000,
            description="x or y per agent, in agent order",
            examples=["xxyy"],
        ),
    ]
    x_adversaries: Annotated[
        list[Label], Field(max_length=100_000, description="agents with an x-adversary", examples=[["a"]])
    ] = []
    y_adversaries: Annotated[
        list[Label], Field(max_length=100_000, description="agents with a y-adversary", examples=[["c"]])
    ] = []
    protected: Annotated[
        list[Label],
        Field(
            max_length=100_000,
            description="agents the defender protects (ringed in green), e.g. a /v1/protect answer's protected",
            examples=[["b"]],
        ),
    ] = []
    title: Annotated[StrictStr, Field(max_length=200, description="the picture's title", examples=["my attack"])] = ""
    labels: StrictBool = Field(
        False, description="write each agent's label beside it (graphs of at most 500 agents)", examples=[True]
    )
    width: Annotated[StrictInt, Field(ge=200, le=4000, description="pixels at 100 dpi", examples=[800])] = 800
    height: Annotated[StrictInt, Field(ge=150, le=4000, description="pixels at 100 dpi", examples=[800])] = 800
