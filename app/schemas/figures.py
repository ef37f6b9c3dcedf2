"""Bodies of the drawing data endpoints: Figure 1's series as JSON, a graph's layout."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field

from .graph import GraphIn
from .responses import GraphInfoOut, RationalOut, SaturationResponse, _f

__all__ = ["FigureDataResponse", "LayoutRequest", "LayoutResponse"]


class SeriesPoint(BaseModel):
    gamma: RationalOut = _f("γ, exact", {"exact": "1/2", "value": 0.5})
    efficiency: RationalOut = _f(
        "worst-case η at γ (for a jump at γ = 0: the limit η(0+))", {"exact": "2/3", "value": 0.6667}
    )


class JumpOut(BaseModel):
    gamma: str = _f("where η jumps (always 0)", "0")
    value: RationalOut = _f("η taken at γ = 0 (drawn as a filled dot)", {"exact": "1", "value": 1.0})
    limit: RationalOut = _f("the limit η(0+) (an open dot; the curve starts there)", {"exact": "2/3", "value": 0.6667})


class SeriesOut(BaseModel):
    model: str = _f("adversary class", "DI")
    label: str = _f("the legend's text", "DI: dynamic informed")
    steps: bool = _f("a finite-n step function: each value holds on [γ, next γ)", False)
    jump: JumpOut | None = Field(None, description="a jump at γ = 0 (DI, DU), or null")
    points: list[SeriesPoint] = _f(
        "the exact (γ, η) samples: a grid plus every breakpoint, so the polyline "
        "through them is the exact piecewise-linear curve (n → ∞)",
        [],
    )


class FigureDataResponse(BaseModel):
    alpha: RationalOut = _f("α, exact", {"exact": "1/2", "value": 0.5})
    n: int | None = _f("ring size of SI and DI (None: n → ∞)", None)
    k: int = _f("ring connectivity of SU and DU", 1)
    ties: str = _f("tie convention", "adversary")
    saturation: SaturationResponse | None = Field(
        None, description="Theorem 3.4's γ_sat (ties counted; null for strict ties)"
    )
    series: list[SeriesOut] = _f("one per model, in the order asked", [])


class LayoutRequest(BaseModel):
    model_config = ConfigDict(extra="forbid", json_schema_extra={"examples": [{"graph": {"family": "karate"}}]})

    graph: GraphIn = Field(description="the graph to lay out")


class LayoutResponse(BaseModel):
    graph: GraphInfoOut = Field(description="the graph's name, size and agent labels")
    positions: list[list[float]] = _f(
        "[x, y] in [−1, 1]² per agent, in agent order: a circle for a ring (in cycle "
        "order), a seeded Fruchterman–Reingold force layout otherwise",
        [[1.0, 0.0], [0.31, 0.95]],
    )
    edges: list[list[int]] = _f("the edges as [i, j] agent indices (i < j)", [[0, 1], [1, 2]])
