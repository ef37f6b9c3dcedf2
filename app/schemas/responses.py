"""Response bodies (the shapes of ``solvers.report``, as the CLI's --json prints them)."""

from __future__ import annotations

from pydantic import BaseModel, Field

__all__ = ["RationalOut", "Problem", "WorstCaseResponse", "SaturationResponse", "CurveResponse",
           "RingAttackResponse", "ValidationResponse", "SimulateResponse", "Readiness"]


class RationalOut(BaseModel):
    exact: str = Field(examples=["43/65"], description="p/q, exact")
    value: float = Field(examples=[0.6615384615384615])


class Problem(BaseModel):
    """RFC 9457 problem details."""

    type: str = "about:blank"
    title: str
    status: int
    detail: str
    errors: list[dict] | None = None


class PatternOut(BaseModel):
    kind: str
    lx: int | None
    ly: int | None
    adversaries: int | None
    x_adversaries: int | None
    y_adversaries: int | None
    cost_per_agent: RationalOut
    share: RationalOut | None
    repetitions: int | None


class DinkelbachStepOut(BaseModel):
    lambda_: RationalOut = Field(alias="lambda")
    F: RationalOut


class RoundOut(BaseModel):
    mu: RationalOut
    pi: RationalOut
    entering: dict | None
    trace: list[DinkelbachStepOut]


class CertificateOut(BaseModel):
    method: str
    status: str = Field(description="optimal, infeasible, time_limit or failed")
    message: str
    dinkelbach_trace: list[DinkelbachStepOut]
    rounds: list[RoundOut]
    mip_gap: float | None
    nodes: int
    solves: int
    build_seconds: float
    solve_seconds: float
    cross_check: RationalOut | None


class WorstCaseResponse(BaseModel):
    model: str
    alpha: RationalOut
    gamma: RationalOut
    k: int
    n: int | None
    ties: str
    method: str
    efficiency: RationalOut
    policy: str
    budget: int | None
    adversaries_used: RationalOut
    patterns: list[PatternOut]
    certificate: CertificateOut | None


class SaturationResponse(BaseModel):
    alpha: RationalOut
    ell_star: int
    value: RationalOut
    gamma_sat_si: RationalOut
    gamma_sat_di: RationalOut


class CurvePoint(BaseModel):
    gamma: RationalOut
    efficiency: RationalOut


class CurveResponse(BaseModel):
    model: str
    alpha: RationalOut
    k: int
    n: int | None
    ties: str
    points: list[CurvePoint]


class PolicyOut(BaseModel):
    kind: str
    n: int
    x_adversaries: list[int]
    y_adversaries: list[int]
    target: str | None
    defend: list[bool]
    random_count: int
    budget: int


class RingAttackResponse(BaseModel):
    model: str
    alpha: RationalOut
    gamma: RationalOut
    n: int
    ties: str
    profile: str
    x_adversaries: list[int]
    y_adversaries: list[int]
    policy: PolicyOut
    budget: int
    adversaries_used: int
    efficiency: RationalOut


class ValidationResponse(BaseModel):
    method: str
    efficiency: RationalOut
    target_stable: bool
    target_unique: bool
    stable_states: int
    worst_profile: str


class SimulationOut(BaseModel):
    mean_efficiency: float
    stderr: float | None
    time_at_target: float | None
    updates_per_second: float
    flips: int
    steps: int
    replicas: int
    beta: float
    seed: int
    replica_means: list[float]


class SimulateResponse(BaseModel):
    attack: RingAttackResponse | None
    simulation: SimulationOut


class Readiness(BaseModel):
    status: str
    workers: int
