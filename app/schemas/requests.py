"""Request bodies.  Rationals are JSON numbers (read as the decimal they print as) or
strings such as "3/10"; booleans, NaN and infinities are refused; unknown fields too."""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, PlainValidator, StrictBool, StrictInt, StrictStr, WithJsonSchema

from solvers.graph.read.graphs import Family

__all__ = [
    "Rational",
    "GraphIn",
    "AttackFigureRequest",
    "WorstCaseRequest",
    "CurveRequest",
    "RealizeRequest",
    "PolicyIn",
    "ValidateRequest",
    "AttackSpec",
    "SimulateRequest",
]


def _rational(value):
    """A JSON number (not a boolean, finite) or a string of at most 64 characters."""
    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        raise ValueError("expected a rational: a number or a string such as '3/10'")
    if isinstance(value, float) and not math.isfinite(value):
        raise ValueError("must be a finite number")
    if isinstance(value, str) and len(value) > 64:
        raise ValueError("at most 64 characters")
    return value


def _positive_number(maximum: float):
    def check(value):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError("expected a number")
        if not math.isfinite(value) or not 0 < value <= maximum:
            raise ValueError(f"must satisfy 0 < value <= {maximum:g}")
        return value

    return check


def _rational_schema(description: str, example: str) -> WithJsonSchema:
    return WithJsonSchema(
        {
            "anyOf": [{"type": "integer"}, {"type": "number"}, {"type": "string", "maxLength": 64}],
            "description": f'{description}; a rational: "3/10", "0.3", 0.3 or an integer',
            "examples": [example],
        }
    )


def _positive_schema(maximum: float, description: str, example: float) -> WithJsonSchema:
    return WithJsonSchema(
        {
            "type": "number",
            "exclusiveMinimum": 0,
            "maximum": maximum,
            "description": description,
            "examples": [example],
        }
    )


def _positive(maximum: float) -> PlainValidator:
    """The validator of a number in (0, maximum]: ``Annotated[float | int, _positive(m), _positive_schema(m, ...)]``."""
    return PlainValidator(_positive_number(maximum))


_RATIONAL = PlainValidator(_rational)
Rational = Annotated[int | float | str, _RATIONAL, _rational_schema("a rational number", "3/10")]
Alpha = Annotated[
    int | float | str,
    _RATIONAL,
    _rational_schema("payoff bonus α ∈ [0, 1) of an x–x link (x–x pays 1+α, y–y pays 1)", "3/10"),
]
Gamma = Annotated[
    int | float | str,
    _RATIONAL,
    _rational_schema("budget: the fraction γ ∈ [0, 1] of agents the adversary may influence", "3/5"),
]
Model = Annotated[
    Literal["SI", "DI", "SU", "DU"],
    Field(
        description="adversary class: static/dynamic × informed/uninformed (SI, DI, SU, DU); upper case",
        examples=["SI"],
    ),
]
Ties = Annotated[
    Literal["adversary", "strict"],
    Field(
        description="adversary: a target tied with another stochastically stable state counts (the paper's η); "
        "strict: the target must be the unique one",
        examples=["adversary"],
    ),
]
Offensive = Annotated[
    Literal["counted", "free"],
    Field(
        description="DI on a finite ring: count Definition 3's offensive adversary in ⌊γn⌋ (counted) or give it "
        "for free (free, the reading of the paper's Table 1 cell DI α = 0.3, n = 20)",
        examples=["counted"],
    ),
]
RingN = Annotated[
    StrictInt,
    Field(ge=3, le=2000, description="ring size n (finite worst case, budget ⌊γn⌋); omit for n → ∞", examples=[30]),
]
K = Annotated[
    StrictInt, Field(ge=1, le=1000, description="ring connectivity k (SU and DU; SI and DI need 1)", examples=[1])
]
Profile = Annotated[
    StrictStr,
    Field(
        pattern="^[xy]+$",
        min_length=3,
        max_length=20_000,
        description="one letter per agent around the ring, x or y",
        examples=["xxyyyyyyyy"],
    ),
]
Agent = Annotated[StrictInt, Field(ge=0, le=999_999, description="agent index, 0-based", examples=[2])]
Label = Annotated[
    StrictInt | Annotated[StrictStr, Field(min_length=1, max_length=200)],
    Field(description="an agent: its index on a ring, its label on a graph", examples=[2]),
]


class GraphIn(BaseModel):
    """A graph: an edge list (labels kept), or a named family with its parameters."""

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {"family": "karate"},
                {"family": "ring", "n": 20},
                {"edges": [["a", "b"], ["b", "c"], ["c", "a"]]},
                {"edges": [["a", "b", "3/2"], ["b", "c", 1]]},
                {"family": "les-miserables", "weight": "weight"},
            ]
        },
    )

    edges: (
        Annotated[
            list[Annotated[list[Label | float], Field(min_length=2, max_length=3)]],
            Field(
                max_length=300_000,
                description="the edges as [u, v] pairs of agent labels (no self-loops, no repeats), or "
                'all as [u, v, w] with a positive rational weight w ("3/2", 0.5, 2): an x–x edge then pays w·(1+α), '
                "y–y w",
                examples=[[["a", "b"], ["b", "c"]]],
            ),
        ]
        | None
    ) = None
    nodes: (
        Annotated[
            list[Label],
            Field(
                max_length=100_000,
                description="agents, first in agent order (isolated "
                "ones included); the edges add the others as they name them",
                examples=[["a", "b", "c"]],
            ),
        ]
        | None
    ) = None
    text: Annotated[StrictStr, Field(max_length=1_000_000)] | None = Field(
        None,
        description="an edge list as text, read as the command line reads an edge-list file: one 'u v' per line "
        "('u v w' when weight is given: the third column is the weight), a lone label for an agent without "
        "edges, # comments, quotes for labels with spaces; labels are text; a bad line is refused with its number",
        examples=["a b\nb c\n# a comment\n'c d' a\nloner"],
    )
    # the solver's own list: the schema offers exactly the families it builds
    family: Family | None = Field(None, description="a named graph instead of edges", examples=["karate"])
    n: StrictInt | None = Field(
        None,
        description="family size (ring, k-ring, path, random-regular, erdos-renyi, watts-strogatz, barabasi-albert)",
        examples=[30],
    )
    k: StrictInt | None = Field(
        None, description="k-ring: neighbours on each side; watts-strogatz: nearest neighbours", examples=[2]
    )
    d: StrictInt | None = Field(None, description="random-regular: degree", examples=[3])
    m: StrictInt | None = Field(None, description="barabasi-albert: edges per new agent", examples=[2])
    p: (
        Annotated[
            int | float | str,
            _RATIONAL,
            _rational_schema("erdos-renyi: edge probability; watts-strogatz: rewiring probability", "1/10"),
        ]
        | None
    ) = None
    rows: StrictInt | None = Field(None, description="grid, torus: rows", examples=[6])
    cols: StrictInt | None = Field(None, description="grid, torus: columns", examples=[6])
    seed: StrictInt | None = Field(
        None, description="random families: the seed (a graph is reproducible)", examples=[1]
    )
    weight: Annotated[str, Field(min_length=1, max_length=100)] | None = Field(
        None,
        description="a family's edge attribute to read as weights (les-miserables and karate carry "
        "'weight'); with text, any name makes the third column the weight; left out, the game is unweighted",
        examples=["weight"],
    )

    def spec(self) -> dict:
        """The solver's graph specification (None fields dropped)."""
        return self.model_dump(exclude_none=True)


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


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


class PlacementIn(_Strict):
    """One placement of a DI policy's support: disjoint sets of agents by label."""

    x_adversaries: Annotated[
        list[Label], Field(max_length=16, description="agents with an x-adversary", examples=[["b"]])
    ] = []
    y_adversaries: Annotated[
        list[Label], Field(max_length=16, description="agents with a y-adversary", examples=[["a"]])
    ] = []


class PolicyIn(_Strict):
    """An adversary policy on the ring of the profile (its n is the profile's length), or on
    the request's graph (agents by label) a static placement, a DI policy state by state, or
    (simulate) DU's policy and the DI frontier policy."""

    kind: Literal["static", "aggressive", "frontier", "aggressive-all-y", "random-uninformed", "table"] = Field(
        "static",
        description="static (the default): fixed placement; aggressive: Definition 3 aimed at target; frontier / "
        "aggressive-all-y: the dynamic all-y policies (on a graph: frontier with `budget` adversaries, "
        "simulated); random-uninformed: y_adversaries plus "
        "random_count drawn each step; table (on a graph of at most 16 agents): a DI policy given "
        "state by state in `table` (validated exactly; simulated drawing each state's placement "
        "uniformly from its list)",
        examples=["static"],
    )
    table: (
        Annotated[
            dict[Annotated[StrictStr, Field(pattern="^[xy]+$", max_length=16)], list[PlacementIn]],
            Field(
                max_length=65_536,
                description="kind table: profile (x/y per agent, in agent order) → the placements of that "
                "state's support (one for a deterministic policy); a state left out has no adversary",
                examples=[{"xxyy": [{"y_adversaries": ["a"]}]}],
            ),
        ]
        | None
    ) = None
    budget: (
        Annotated[
            StrictInt,
            Field(
                ge=0,
                le=100_000,
                description="kind table: the most adversaries a placement may use; kind frontier on a graph: "
                "the policy's adversaries",
                examples=[1],
            ),
        ]
        | None
    ) = None
    x_adversaries: Annotated[
        list[Label],
        Field(max_length=100_000, description="agents with an x-adversary (static only)", examples=[[0, 1]]),
    ] = []
    y_adversaries: Annotated[
        list[Label],
        Field(
            max_length=100_000,
            description="agents with a y-adversary (static; random-uninformed: the fixed set)",
            examples=[[2, 9]],
        ),
    ] = []
    target: Profile | None = Field(None, description="the profile a dynamic policy aims at")
    defend: Annotated[
        list[StrictBool],
        Field(
            max_length=20_000,
            description="aggressive: one flag per target "
            "segment (from the first agent whose left neighbour differs): "
            "defend that x-segment",
            examples=[[True, False]],
        ),
    ] = []
    random_count: Annotated[
        StrictInt,
        Field(
            ge=0,
            le=1_000_000,
            description="random-uninformed: adversaries drawn uniformly among the other agents each step",
            examples=[1],
        ),
    ] = 0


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


class AttackSpec(_Strict):
    """Realize the worst case of ``model`` at budget ``gamma`` on the ring, then simulate it."""

    model: Model
    gamma: Gamma
    ties: Ties = "adversary"
    offensive: Offensive = "counted"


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
