"""Liveness and readiness: both answer in-process, without waiting for a worker."""

from fastapi import APIRouter, Request
from pydantic import BaseModel, ConfigDict

from ..errors import PROBLEM, problem
from ..schemas.responses import Readiness

router = APIRouter(tags=["health"])


class Health(BaseModel):
    model_config = ConfigDict(extra="forbid")
    status: str


@router.get("/healthz", operation_id="getHealth", response_model=Health,
            responses={200: {"description": "The process is up"}})
def healthz() -> Health:
    return Health(status="ok")


@router.get("/readyz", operation_id="getReadiness", response_model=Readiness,
            responses={200: {"description": "Solver workers are running"},
                       503: {"description": "No solver worker is running yet",
                             "content": {PROBLEM: {"schema": {"$ref": "#/components/schemas/Problem"}}}}})
def readyz(request: Request):
    live = request.app.state.pool.live
    if live == 0:
        return problem(503, "Not ready", "no solver worker is running yet")
    return Readiness(status="ready", workers=live)
