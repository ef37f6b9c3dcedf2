"""Request bodies.  Rationals are JSON numbers (read as the decimal they print as) or
strings such as "3/10"; booleans, NaN and infinities are refused."""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, PlainValidator, StrictBool, StrictInt, StrictStr, WithJsonSchema

__all__ = ["Rational", "WorstCaseRequest", "CurveRequest", "RealizeRequest", "PolicyIn", "ValidateRequest",
           "AttackSpec", "SimulateRequest"]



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


Rational = Annotated[
    int | float | str, PlainValidator(_rational),
    WithJsonSchema({"anyOf": [{"type": "integer"}, {"type": "number"}, {"type": "string", "maxLength": 64}],
                    "description": 'a rational: "3/10", "0.3", 0.3 or an integer', "examples": ["3/10"]}),
]


def _positive(maximum: float, description: str):
    return Annotated[float | int, PlainValidator(_positive_number(maximum)),
                     WithJsonSchema({"type": "number", "exclusiveMinimum": 0, "maximum": maximum,
                                     "description": description})]
Model = Literal["SI", "DI", "SU", "DU"]
Ties = Literal["adversary", "strict"]
Profile = Annotated[StrictStr, Field(pattern="^[xy]+$", min_length=3, max_length=20_000, examples=["xxyyyyxxyy"])]
Agent = Annotated[StrictInt, Field(ge=0, le=999_999)]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class WorstCaseRequest(_Strict):
    model: Model = Field(examples=["SI"])
    alpha: Rational
    gamma: Rational
    k: Annotated[StrictInt, Field(ge=1, le=1000)] = 1
    n: Annotated[StrictInt, Field(ge=3, le=2000)] | None = None
    ties: Ties = "adversary"
    method: Literal["milp", "exact"] = "milp"
    time_limit: _positive(60, "seconds for a MILP solve") = 10.0
    cross_check: StrictBool = False

    model_config = ConfigDict(extra="forbid", json_schema_extra={
        "examples": [{"model": "SI", "alpha": "3/10", "gamma": "3/5"},
                     {"model": "DI", "alpha": 0.5, "gamma": 0.6, "n": 30, "ties": "strict"}]})


class CurveRequest(_Strict):
    model: Model
    alpha: Rational
    gammas: Annotated[list[Rational], Field(min_length=1, max_length=10_001, examples=[["0", "1/4", "1/2"]])]
    k: Annotated[StrictInt, Field(ge=1, le=1000)] = 1
    n: Annotated[StrictInt, Field(ge=3, le=2000)] | None = None
    ties: Ties = "adversary"
    method: Literal["milp", "exact"] = "exact"


class RealizeRequest(_Strict):
    model: Model
    alpha: Rational
    gamma: Rational
    n: Annotated[StrictInt, Field(ge=3, le=2000)] = Field(examples=[30])
    ties: Ties = "adversary"


class PolicyIn(_Strict):
    kind: Literal["static", "aggressive", "frontier", "aggressive-all-y", "random-uninformed"]
    x_adversaries: Annotated[list[Agent], Field(max_length=20_000)] = []
    y_adversaries: Annotated[list[Agent], Field(max_length=20_000)] = []
    target: Profile | None = None
    defend: Annotated[list[StrictBool], Field(max_length=20_000)] = []
    random_count: Annotated[StrictInt, Field(ge=0, le=1_000_000)] = 0


class ValidateRequest(_Strict):
    alpha: Rational
    profile: Profile
    policy: PolicyIn

    model_config = ConfigDict(extra="forbid", json_schema_extra={"examples": [
        {"alpha": "1/2", "profile": "xxyyyyyyyy",
         "policy": {"kind": "aggressive", "target": "xxyyyyyyyy", "defend": [True, False]}}]})


class AttackSpec(_Strict):
    """Realize the worst case of ``model`` at budget ``gamma`` on the ring, then simulate it."""

    model: Model
    gamma: Rational
    ties: Ties = "adversary"


class SimulateRequest(_Strict):
    alpha: Rational
    beta: _positive(10**6, "log-linear learning parameter β") = 25
    n: Annotated[StrictInt, Field(ge=3, le=1_000_000)]
    steps: Annotated[StrictInt, Field(ge=1, le=10**18)] = 1_000_000
    replicas: Annotated[StrictInt, Field(ge=1, le=1000)] = 1
    seed: Annotated[StrictInt, Field(ge=0, le=2**31 - 1001)] = 0
    initial: Annotated[StrictStr, Field(max_length=20_000)] | None = None
    attack: AttackSpec | None = None
    policy: PolicyIn | None = None

    model_config = ConfigDict(extra="forbid", json_schema_extra={"examples": [
        {"alpha": "1/2", "beta": 25, "n": 30, "steps": 1000000, "replicas": 30,
         "attack": {"model": "DI", "gamma": "3/5", "ties": "strict"}}]})
