"""The fields the request bodies share: rationals (a JSON number, read as the decimal it
prints as, or a string such as "3/10"; booleans, NaN and infinities refused), bounded
positive numbers, the model, tie and ring parameters, agent labels."""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, PlainValidator, StrictInt, StrictStr, WithJsonSchema

__all__ = ["Rational", "Alpha", "Gamma", "Model", "Ties", "Offensive", "RingN", "K", "Profile", "Agent", "Label"]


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


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")
