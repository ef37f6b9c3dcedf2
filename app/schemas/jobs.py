"""Requests and responses of durable jobs (sweeps run on Dask, kept in SQLite)."""

from __future__ import annotations

from typing import Any, Literal, get_args

from pydantic import BaseModel, ConfigDict, Field

from .responses import _f

__all__ = ["JobRequest", "JobProgress", "JobLive", "JobResponse", "JobList", "JobResults", "OPERATION_NAMES"]

Operation = Literal[
    "worst-case", "curve", "realize", "validate", "simulate", "protect", "protection-curve", "uninformed", "compare"
]
OPERATION_NAMES: tuple[str, ...] = get_args(Operation)


class JobRequest(BaseModel):
    """One operation over a list of cases, or over the Cartesian product of a grid."""

    model_config = ConfigDict(
        extra="forbid",
        json_schema_extra={
            "examples": [
                {
                    "operation": "worst-case",
                    "base": {"model": "SI"},
                    "grid": {"alpha": ["1/10", "3/10", "1/2"], "gamma": ["1/5", "2/5", "3/5"]},
                },
                {
                    "operation": "simulate",
                    "cases": [
                        {"alpha": "1/2", "n": 30, "steps": 100000, "seed": 1, "attack": {"model": "SI", "gamma": "3/5"}}
                    ],
                },
            ]
        },
    )

    operation: Operation = Field(
        description="the endpoint each case is a request body of: worst-case, curve, realize, validate, simulate, "
        "protect, protection-curve, uninformed or compare (POST /v1/<operation>)",
        examples=["worst-case"],
    )
    cases: list[dict[str, Any]] | None = Field(
        None,
        description="the cases: request bodies of that endpoint (give cases, or base and grid)",
        examples=[[{"model": "SI", "alpha": "3/10", "gamma": "3/5"}]],
    )
    base: dict[str, Any] | None = Field(
        None, description="the fields every case of the grid shares", examples=[{"model": "SI"}]
    )
    grid: dict[str, list[Any]] | None = Field(
        None,
        description="field: [values]; the cases are the Cartesian "
        "product (first field slowest; a dotted field such as attack.gamma "
        "sets a nested value)",
        examples=[{"alpha": ["1/10", "1/2"], "gamma": ["1/5", "3/5"]}],
    )


class JobProgress(BaseModel):
    done: int = _f("cases with a result (errors included)", 120)
    total: int = _f("cases of the job", 200)
    failed: int = _f("cases whose result is an error", 0)
    fraction: float = _f("done / total; never decreases", 0.6)


class JobLive(BaseModel):
    """What a running graph MILP reported last (floats, about twice a second; not proven)."""

    case: int = _f("the case being solved", 0)
    incumbent: float | None = _f("η of the best attack HiGHS has found: the worst case is at most this", 0.7365)
    bound: float | None = _f("HiGHS's bound: the worst case is at least about this (rounded, not proven)", 0.7266)
    seconds: float = _f("seconds HiGHS has run on this case", 3.4)
    received: float = _f("Unix time of the report", 1781500003.4)


class JobResponse(BaseModel):
    id: str = _f("the job's id", "3f2a9c0d1e4b5a6c")
    operation: str = _f("the operation of every case", "worst-case")
    state: Literal["queued", "running", "done", "failed", "cancelled"] = _f(
        "queued, running, done (every case has a result), failed (the job could not run) or cancelled", "running"
    )
    progress: JobProgress = Field(description="how far it is")
    estimate_s: float = _f("the up-front estimate of the work, in CPU seconds (an upper guess)", 12.5)
    created: float = _f("Unix time of submission", 1781500000.0)
    started: float | None = _f("Unix time it first started running", 1781500000.5)
    finished: float | None = _f("Unix time it ended", None)
    elapsed_s: float = _f("seconds since it started (to its end once finished)", 3.2)
    eta_s: float | None = _f("seconds left at the pace so far; null before the first result", 2.1)
    error: str = _f("why the job failed (cases' own errors are in their results)", "")
    best: dict[str, Any] | None = _f(
        "worst-case and protection jobs: the least efficiency proven over the cases so far, and the case giving it",
        {"case": 3, "efficiency": {"exact": "43/65", "value": 0.66}},
    )
    live: JobLive | None = _f(
        "a graph MILP of the job running now: HiGHS's incumbent and bound, live; null when "
        "none runs or none has reported yet",
        None,
    )
    results_url: str = _f("where the results are", "/v1/jobs/3f2a9c0d1e4b5a6c/results")


class JobList(BaseModel):
    jobs: list[JobResponse] = Field(description="newest first")
    total: int = _f("jobs in the store", 1)
    offset: int = _f("of this page", 0)
    limit: int = _f("page size", 50)


class JobResult(BaseModel):
    case: int = _f("index of the case in the job (grid order)", 0)
    input: dict[str, Any] = _f("the case's request body, as submitted", {"model": "SI", "alpha": "3/10"})
    status: Literal["ok", "error"] = _f("ok, or error (then `error` says why)", "ok")
    error: str = _f("field: reason, for a case that failed", "")
    seconds: float = _f("the case's solve time", 0.01)
    result: dict[str, Any] | None = _f("what the operation's endpoint answers for this body", None)


class JobResults(BaseModel):
    job: str = _f("the job's id", "3f2a9c0d1e4b5a6c")
    state: str = _f("the job's state when read", "done")
    offset: int = _f("index of the first result of this page", 0)
    limit: int = _f("page size", 1000)
    total: int = _f("results so far", 200)
    next: str | None = _f("the next page, null on the last", None)
    results: list[JobResult] = Field(description="in case order")
