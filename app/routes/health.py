"""Liveness: answers without touching the solvers."""

from fastapi import APIRouter
from pydantic import BaseModel, ConfigDict

router = APIRouter(tags=["health"])


class Health(BaseModel):
    model_config = ConfigDict(extra="forbid")
    status: str


@router.get("/healthz", operation_id="getHealth", response_model=Health,
            responses={200: {"description": "The process is up"}})
def healthz() -> Health:
    return Health(status="ok")
