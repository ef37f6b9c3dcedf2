"""Requests and responses of the defender's endpoints (which agents to protect)."""

from __future__ import annotations

from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field, StrictInt

from .fields import Alpha, Gamma, Ties, _positive, _positive_schema, _Strict
from .graph import GraphIn
from .responses import GraphAttackOut, GraphInfoOut, RationalOut, _d, _f

__all__ = ["ProtectRequest", "ProtectionCurveRequest", "ProtectionResponse", "ProtectionCurveResponse"]

_Count = Annotated[StrictInt, Field(ge=0, le=1_000_000)]


class _ProtectBase(_Strict):
    alpha: Alpha
    gamma: Gamma | None = Field(
        None, description="the adversary budget as a fraction of the agents, B = ⌊γ|N|⌋ (give gamma or budget)"
    )
    budget: (
        Annotated[
            _Count, Field(description="the adversary budget as a number of agents (instead of gamma)", examples=[6])
        ]
        | None
    ) = None
    graph: GraphIn = Field(description='the network (a ring is {"family": "ring", "n": 30})')
    ties: Ties = "adversary"
    time_limit: Annotated[
        float | int,
        _positive(600),
        _positive_schema(
            600, "seconds for the whole search; at most the service's request time limit (30 s by default)", 20
        ),
    ] = 20.0


class ProtectRequest(_ProtectBase):
    protect: Annotated[
        _Count,
        Field(
            description="K: how many agents the defender may protect (no adversary can take a protected agent)",
            examples=[2],
        ),
    ] = 1

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {"alpha": "3/10", "gamma": "2/5", "graph": {"family": "florentine"}, "protect": 2},
                {"alpha": "1/2", "budget": 18, "graph": {"family": "ring", "n": 30}, "protect": 6},
            ]
        },
    )


class ProtectionCurveRequest(_ProtectBase):
    max_protect: Annotated[_Count, Field(description="solve every K = 0..max_protect", examples=[3])] = 3

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [{"alpha": "1/2", "gamma": "3/5", "graph": {"family": "tutte"}, "max_protect": 2}]
        },
    )


class ProtectionRoundOut(BaseModel):
    protected: list[int | str] = _f("the master problem's candidate set P (labels)", ["Medici"])
    upper_bound: RationalOut = _f(
        "V(K) ≤ this, from the master over the attacks found so far", {"exact": "1", "value": 1.0}
    )
    response: RationalOut | None = _f(
        "η of the adversary's answer to P; null: none below the bound (P proven)", {"exact": "10/13", "value": 0.769}
    )
    lower_bound: RationalOut = _f(
        "the best worst case proven for a candidate so far: V(K) ≥ this", {"exact": "10/13", "value": 0.769}
    )
    attacks: int = _f("attacks (with their images under the graph's automorphisms) in the master", 4)
    seconds: float = _f("wall time of the round", 0.02)


class ProtectionResponse(BaseModel):
    graph: GraphInfoOut = _d("the graph: name, size, agent labels")
    alpha: RationalOut = _f("α, exact", {"exact": "3/10", "value": 0.3})
    gamma: RationalOut = _f("the adversary budget as a fraction of the agents", {"exact": "2/5", "value": 0.4})
    budget: int = _f("adversaries", 6)
    protect: int = _f("K, the protection budget", 2)
    ties: str = _f("tie convention", "adversary")
    protected: list[int | str] = _f("the agents to protect (labels; fewer than K when more do not help)", [])
    efficiency: RationalOut = _f(
        "V(K): the worst case left with these agents protected (when not proven, a proven lower bound on it)",
        {"exact": "10/13", "value": 0.769},
    )
    upper_bound: RationalOut = _f(
        "no choice of K agents leaves more than this (= efficiency when proven)", {"exact": "10/13", "value": 0.769}
    )
    gap: RationalOut = _f("upper_bound − efficiency", {"exact": "0", "value": 0.0})
    proven: bool = _f("efficiency is V(K), proven optimal", True)
    status: str = _f("optimal, time_limit or failed", "optimal")
    unprotected: RationalOut = _f("V(0): the worst case with nobody protected", {"exact": "10/13", "value": 0.769})
    unprotected_proven: bool = _f("V(0) is proven", True)
    attack: GraphAttackOut = _d("the worst attack left against the protected agents (validated by a minimum cut)")
    rounds: list[ProtectionRoundOut] = _d("the search's rounds for this K: master bound, adversary's answer")
    seconds: float = _f("wall time for this K", 0.3)
    note: str = _f("NOT PROVEN with both bounds, or why protection does not help", "")


class ProtectionCurveResponse(BaseModel):
    steps: list[ProtectionResponse] = _d("one result per K = 0..max_protect")
    csv: str = _f(
        "the same as CSV: protect, efficiency (p/q), float, upper_bound, proven, protected, seconds",
        "protect,efficiency,efficiency_float,upper_bound,proven,protected,seconds\n",
    )
