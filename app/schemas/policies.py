"""Adversary policies in a request: a static placement, a ring policy, or a DI policy state by state."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, StrictBool, StrictInt, StrictStr, model_validator

from .fields import Gamma, Label, Model, Offensive, Profile, Ties, _Strict

__all__ = ["PlacementIn", "PolicyIn", "AttackSpec"]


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
        "random_count drawn each step; table (on a graph of at most 16 agents; the default when `table` "
        "is given): a DI policy given state by state in `table` (validated exactly; simulated drawing "
        "each state's placement uniformly from its list)",
        examples=["static"],
    )
    table: (
        Annotated[
            dict[Annotated[StrictStr, Field(pattern="^[xy]+$", max_length=100_000)], list[PlacementIn]],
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

    @model_validator(mode="before")
    @classmethod
    def _a_table_means_kind_table(cls, data):
        """A policy given with a table and no kind is a DI policy state by state, as in Python and the CLI."""
        if isinstance(data, dict) and data.get("table") is not None and "kind" not in data:
            return {**data, "kind": "table"}
        return data


class AttackSpec(_Strict):
    """Realize the worst case of ``model`` at budget ``gamma`` on the ring, then simulate it."""

    model: Model
    gamma: Gamma
    ties: Ties = "adversary"
    offensive: Offensive = "counted"
