"""Liveness and readiness: both answer in-process (GET and HEAD), without a worker: /healthz
as soon as the server is up, /readyz once a solver worker is warm."""

from fastapi import APIRouter, Request

from ..errors import PROBLEM, problem
from ..schemas.responses import Health, Readiness

router = APIRouter(tags=["health"])


@router.head("/healthz", include_in_schema=False)
@router.get(
    "/healthz",
    operation_id="getHealth",
    response_model=Health,
    summary="Liveness",
    responses={200: {"description": "The process is up"}},
)
def healthz() -> Health:
    """Answers while every solver worker is busy."""
    return Health(status="ok")


@router.head("/readyz", include_in_schema=False)
@router.get(
    "/readyz",
    operation_id="getReadiness",
    response_model=Readiness,
    summary="Readiness: solver workers are running",
    responses={
        200: {"description": "Solver workers are running"},
        503: {
            "description": "The solver workers are warming up, or none is running",
            "content": {PROBLEM: {"schema": {"$ref": "#/components/schemas/Problem"}}},
        },
    },
)
def readyz(request: Request):
    """How many solver workers run, and how many requests wait for one."""
    pool = request.app.state.pool
    if pool.live == 0:
        why = (
            "no solver worker is running"
            if pool.ready
            else "the solver workers are warming up; requests sent now wait for them"
        )
        return problem(503, "Not ready", why)
    return Readiness(status="ready", workers=pool.live, waiting=pool.waiting)
