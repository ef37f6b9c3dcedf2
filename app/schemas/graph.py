"""The graph of a request: an edge list (labels kept, weights optional), its text, or a named family."""

from __future__ import annotations

from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field, StrictFloat, StrictInt, StrictStr

from solvers.graph.read.graphs import Family

from .fields import _RATIONAL, Label, _rational_schema

__all__ = ["GraphIn"]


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
            list[Annotated[list[Label | StrictFloat], Field(min_length=2, max_length=3)]],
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
