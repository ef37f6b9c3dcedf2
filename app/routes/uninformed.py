"""The uninformed adversaries on a graph: the law of η over their random placements."""

from __future__ import annotations

from fastapi import APIRouter, Request

from ..dispatch import (
    Limits,
    Prepared,
    alpha_text,
    cap_time_limit,
    gamma_text,
    graph_spec,
    run_prepared,
    search_seconds,
    sync_limits,
)
from ..errors import PROBLEM_RESPONSES
from ..schemas.uninformed import UninformedRequest, UninformedResponse

router = APIRouter(prefix="/v1", tags=["uninformed"])

__all__ = ["router", "prepare_uninformed"]


def prepare_uninformed(body: UninformedRequest, lim: Limits) -> Prepared:
    cap_time_limit(body, lim)
    payload = body.model_dump(exclude={"graph"})
    payload["alpha"] = alpha_text(lim, body.alpha)
    payload["gamma"] = None if body.gamma is None else gamma_text(body.gamma)
    payload["confidence"] = str(body.confidence)
    payload["graph"] = graph_spec(lim, body.graph)
    payload["time_limit"] = search_seconds(lim, body.time_limit)
    return Prepared("uninformed", payload, payload["time_limit"], keep=lambda r: r["complete"])


@router.post(
    "/uninformed",
    operation_id="uninformedLaw",
    response_model=UninformedResponse,
    summary="SU or DU on a graph: the law of η over the adversary's random placements",
    responses={
        200: {"description": "Mean with its confidence interval, quantiles, the worst and best draws, all exact"},
        **PROBLEM_RESPONSES,
    },
)
async def post_uninformed(body: UninformedRequest, request: Request) -> dict:
    """An uninformed adversary does not know the graph, so where its adversaries land is
    random: each seeded draw is evaluated exactly (SU: one minimum cut; DU: resistance
    trees, graphs of up to 16 agents), and the answer is the law of those values."""
    return await run_prepared(request, prepare_uninformed(body, sync_limits(request)))
