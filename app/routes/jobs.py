"""Durable jobs: a sweep of one operation's cases run on Dask, kept in SQLite.

Every case is checked as the synchronous endpoint checks its body (the same schema and
limits, except that a case's time limit is the job limit, not the request's), all before
the job is accepted; the work then runs in the background and survives restarts.
"""

from __future__ import annotations

import asyncio
import time
from collections.abc import Callable
from typing import Any, Literal

from fastapi import APIRouter, Path, Query, Request, Response
from fastapi.responses import PlainTextResponse
from pydantic import BaseModel, ValidationError
from starlette.exceptions import HTTPException

from solvers import InvalidInput
from solvers.report import rational_json
from solvers.ring.figure import FORMATS
from solvers.sweep.rows import flat_row, json_record, plot_rows, rows_csv, rows_jsonl
from solvers.sweep.spec import Case, case_field, expand

from ..dispatch import Limits, Prepared
from ..errors import PROBLEM_RESPONSES, picture_response, field_message, field_path
from ..schemas.jobs import JobList, JobRequest, JobResponse, JobResults
from ..schemas.protect import ProtectionCurveRequest, ProtectRequest
from ..schemas.uninformed import CompareRequest, UninformedRequest
from ..schemas.requests import CurveRequest, RealizeRequest, SimulateRequest, ValidateRequest, WorstCaseRequest
from .attacks import prepare_realize, prepare_simulate, prepare_validate
from .protect import prepare_protect, prepare_protection_curve
from .solve import prepare_curve, prepare_worst_case
from .uninformed import prepare_compare, prepare_uninformed

router = APIRouter(prefix="/v1", tags=["jobs"])

# each operation's request body and the function that checks it (it takes that body)
_OPERATIONS: dict[str, tuple[type[BaseModel], Callable[[Any, Limits], Prepared]]] = {
    "worst-case": (WorstCaseRequest, prepare_worst_case),
    "curve": (CurveRequest, prepare_curve),
    "realize": (RealizeRequest, prepare_realize),
    "validate": (ValidateRequest, prepare_validate),
    "simulate": (SimulateRequest, prepare_simulate),
    "protect": (ProtectRequest, prepare_protect),
    "protection-curve": (ProtectionCurveRequest, prepare_protection_curve),
    "uninformed": (UninformedRequest, prepare_uninformed),
    "compare": (CompareRequest, prepare_compare),
}
_NOT_FOUND = {**PROBLEM_RESPONSES[413], "description": "No such job"}
_JobId = Path(pattern="^[0-9a-f]{16}$", description="the job's id", examples=["3f2a9c0d1e4b5a6c"])


def job_limits(request: Request) -> Limits:
    cfg = request.app.state.settings
    return Limits(cfg, cfg.job_case_time_limit_s, early_stop=False, what="the job case time limit")


def _invalid(case: Case, field: str, reason: str) -> InvalidInput:
    where = "" if case.grid_fields is None else f" (case {case.index} of the grid)"
    return InvalidInput(case_field(case, field), reason + where)


def _prepare_case(op: str, case: Case, lim: Limits) -> tuple[str, dict, float, dict]:
    model, prepare = _OPERATIONS[op]
    try:
        body = model.model_validate(case.body)
    except ValidationError as err:
        first = err.errors()[0]
        raise _invalid(case, field_path(first), field_message(first)) from None
    try:
        prepared = prepare(body, lim)
    except InvalidInput as err:
        raise _invalid(case, err.field, err.reason) from None
    return prepared.job, prepared.payload, prepared.estimate_s, case.body


def _checked_cases(spec: dict, lim: Limits) -> tuple[str, list]:
    op, cases = expand(spec, max_cases=lim.settings.max_job_cases)
    return op, [_prepare_case(op, case, lim) for case in cases]


def _job_json(rec, store, runner) -> dict:
    now = time.time()
    elapsed = 0.0 if rec.started is None else (rec.finished or now) - rec.started
    eta = None
    if rec.state == "running" and rec.done:
        eta = elapsed * (rec.total - rec.done) / rec.done
    elif rec.state == "done":
        eta = 0.0
    best = store.best(rec.id)
    return {
        "id": rec.id,
        "operation": rec.operation,
        "state": rec.state,
        "progress": {
            "done": rec.done,
            "total": rec.total,
            "failed": rec.failed,
            "fraction": rec.done / rec.total if rec.total else 1.0,
        },
        "estimate_s": rec.estimate_s,
        "created": rec.created,
        "started": rec.started,
        "finished": rec.finished,
        "elapsed_s": elapsed,
        "eta_s": eta,
        "error": rec.error,
        "best": None if best is None else {"case": best[0], "efficiency": rational_json(best[1])},
        "live": runner.live(rec.id) if rec.state == "running" else None,
        "results_url": f"/v1/jobs/{rec.id}/results",
    }


def _record(request: Request, job_id: str):
    rec = request.app.state.store.get(job_id)
    if rec is None:
        raise HTTPException(404, f"id: no job {job_id} in this service's store")
    return rec


@router.post(
    "/jobs",
    operation_id="submitJob",
    status_code=202,
    response_model=JobResponse,
    summary="Submit long work: one operation over many cases, run in the background",
    responses={
        202: {
            "description": "Accepted: the job, queued; `Location` is its URL",
            "headers": {"Location": {"schema": {"type": "string"}}},
        },
        **PROBLEM_RESPONSES,
    },
)
async def post_job(body: JobRequest, request: Request, response: Response) -> dict:
    """Every case is checked first (422 naming `cases[i].field`, or `grid.field` and the
    case); the job is then stored and run on the Dask cluster, results kept as they come."""
    spec = body.model_dump(exclude_none=True)
    op, cases = await asyncio.to_thread(_checked_cases, spec, job_limits(request))
    store, runner = request.app.state.store, request.app.state.runner
    job_id = await asyncio.to_thread(store.create, op, spec, cases)
    runner.submit(job_id)
    response.headers["Location"] = f"/v1/jobs/{job_id}"
    return _job_json(store.get(job_id), store, runner)


@router.get(
    "/jobs",
    operation_id="listJobs",
    response_model=JobList,
    summary="The jobs, newest first",
    responses={200: {"description": "A page of jobs"}, **PROBLEM_RESPONSES},
)
def list_jobs(
    request: Request,
    offset: int = Query(0, ge=0, le=2**62, description="jobs to skip"),
    limit: int = Query(50, ge=1, le=500, description="page size"),
) -> dict:
    store, runner = request.app.state.store, request.app.state.runner
    jobs = [_job_json(r, store, runner) for r in store.list(limit=limit, offset=offset)]
    return {"jobs": jobs, "total": store.count(), "offset": offset, "limit": limit}


@router.get(
    "/jobs/{job_id}",
    operation_id="getJob",
    response_model=JobResponse,
    summary="A job's state, progress and timings",
    responses={200: {"description": "The job"}, 404: _NOT_FOUND, **PROBLEM_RESPONSES},
)
def get_job(request: Request, job_id: str = _JobId) -> dict:
    return _job_json(_record(request, job_id), request.app.state.store, request.app.state.runner)


@router.delete(
    "/jobs/{job_id}",
    operation_id="cancelJob",
    response_model=JobResponse,
    summary="Cancel a job: its running solves stop within 2 s; results so far are kept",
    responses={
        200: {"description": "The job, cancelled"},
        404: _NOT_FOUND,
        409: {**_NOT_FOUND, "description": "The job had already ended"},
        **PROBLEM_RESPONSES,
    },
)
async def cancel_job(request: Request, job_id: str = _JobId) -> dict:
    rec = _record(request, job_id)
    if not await asyncio.to_thread(request.app.state.runner.cancel, job_id):
        raise HTTPException(409, f"id: job {job_id} has already ended ({rec.state})")
    return _job_json(_record(request, job_id), request.app.state.store, request.app.state.runner)


@router.get(
    "/jobs/{job_id}/results",
    operation_id="getJobResults",
    response_model=JobResults,
    summary="A job's results so far, in case order (JSON, JSON Lines or CSV)",
    responses={
        200: {
            "description": "A page of results; CSV and JSON Lines have one line per case",
            "content": {"text/csv": {}, "application/x-ndjson": {}},
        },
        404: _NOT_FOUND,
        **PROBLEM_RESPONSES,
    },
)
async def get_results(
    request: Request,
    job_id: str = _JobId,
    format: Literal["json", "jsonl", "csv"] = Query("json", description="json (paginated), jsonl or csv"),
    offset: int = Query(0, ge=0, le=2**62, description="results to skip"),
    limit: int = Query(1000, ge=1, le=100_000, description="page size"),
):
    rec = _record(request, job_id)
    store = request.app.state.store
    results = await asyncio.to_thread(store.results, job_id, offset=offset, limit=limit)
    args = [(r.index, r.body, r.ok, r.result, r.error, r.seconds) for r in results]
    if format == "csv":
        return PlainTextResponse(rows_csv([flat_row(*a) for a in args]), media_type="text/csv")
    if format == "jsonl":
        return PlainTextResponse(rows_jsonl([json_record(*a) for a in args]), media_type="application/x-ndjson")
    more = offset + len(results) < rec.done
    return {
        "job": job_id,
        "state": rec.state,
        "offset": offset,
        "limit": limit,
        "total": rec.done,
        "next": f"/v1/jobs/{job_id}/results?offset={offset + limit}&limit={limit}" if more else None,
        "results": [json_record(*a) for a in args],
    }


@router.get(
    "/jobs/{job_id}/figure.{fmt}",
    operation_id="drawJobResults",
    response_class=Response,
    summary="A job's results plotted: one column against another, a line per value of a third (a compare "
    "job: one case's comparison figure)",
    responses={
        200: picture_response("The figure"),
        404: _NOT_FOUND,
        **PROBLEM_RESPONSES,
    },
)
async def get_job_figure(
    request: Request,
    job_id: str = _JobId,
    fmt: Literal["png", "svg", "pdf"] = Path(description="png, svg or pdf"),
    x: str | None = Query(
        None, max_length=200, description="the CSV column along x (required but for a compare job)", examples=["gamma"]
    ),
    y: str = Query("efficiency", max_length=200, description="the CSV column along y"),
    by: str | None = Query(None, max_length=200, description="one line per value of this column", examples=["model"]),
    case: int = Query(
        0, ge=0, description="a compare job: the case whose comparison is drawn (SI, DI, SU, DU against γ)"
    ),
):
    rec = _record(request, job_id)
    results = await asyncio.to_thread(request.app.state.store.results, job_id)
    if rec.operation == "compare":
        data = await asyncio.to_thread(_comparison_figure, results, case, fmt)
        return Response(data, media_type=FORMATS[fmt])
    if x is None:
        raise InvalidInput("x", "the column to draw along x is required (a compare job draws its cases instead)")
    rows = [flat_row(r.index, r.body, r.ok, r.result, r.error, r.seconds) for r in results]
    data = await asyncio.to_thread(plot_rows, rows, x=x, y=y, by=by, fmt=fmt, title=f"job {job_id}")
    return Response(data, media_type=FORMATS[fmt])


def _comparison_figure(results, case: int, fmt: str) -> bytes:
    """The stored comparison of case ``case`` drawn as ``compare-figure`` draws it."""
    from solvers.graph.comparison_report import comparison_from_json
    from solvers.graph.draw.comparison_figure import render_comparison

    found = [r for r in results if r.index == case]
    if not found or not found[0].ok:
        done = sorted(r.index for r in results if r.ok)
        raise InvalidInput("case", f"no finished case {case} in this job (finished: {done[:20]})")
    return render_comparison(comparison_from_json(found[0].result), fmt=fmt)
