"""The defender's question: which agents to protect, V(K) and the price of protection."""

from __future__ import annotations

from typing import Literal

from fastapi import APIRouter, Path, Request, Response

from solvers.ring.figure import FORMATS

from ..dispatch import (
    graph_search_payload,
    RENDER_RESERVE_S,
    Limits,
    Prepared,
    run_job,
    run_prepared,
    sync_limits,
)
from ..errors import PROBLEM_RESPONSES, picture_response
from ..schemas.protect import ProtectionCurveRequest, ProtectionCurveResponse, ProtectionResponse, ProtectRequest

router = APIRouter(prefix="/v1", tags=["protection"])

__all__ = ["router", "prepare_protect", "prepare_protection_curve"]


def _payload(body, lim: Limits, reserve: float = 0.0) -> dict:
    return graph_search_payload(body, lim, agents_limit="max_graph_milp_agents", reserve=reserve)


def prepare_protect(body: ProtectRequest, lim: Limits) -> Prepared:
    payload = _payload(body, lim)
    return Prepared("protect", payload, payload["time_limit"], keep=lambda r: r["proven"])


def prepare_protection_curve(body: ProtectionCurveRequest, lim: Limits) -> Prepared:
    payload = _payload(body, lim)
    return Prepared(
        "protection_curve", payload, payload["time_limit"], keep=lambda r: all(s["proven"] for s in r["steps"])
    )


@router.post(
    "/protect",
    operation_id="protectAgents",
    response_model=ProtectionResponse,
    summary="Which K agents to protect, and the worst case left",
    responses={
        200: {
            "description": "The protected agents, V(K) with its bounds, V(0), the attack left and the search's rounds"
        },
        **PROBLEM_RESPONSES,
    },
)
async def post_protect(body: ProtectRequest, request: Request) -> dict:
    """The defender protects at most `protect` agents (no adversary can take them); the
    informed static adversary then attacks.  Solved exactly by column-and-constraint
    generation; on the time limit the best set found comes with both bounds."""
    return await run_prepared(request, prepare_protect(body, sync_limits(request)))


@router.post(
    "/protection-curve",
    operation_id="protectionCurve",
    response_model=ProtectionCurveResponse,
    summary="The price of protection: V(K) for K = 0..max_protect",
    responses={200: {"description": "One result per K, and the same as CSV"}, **PROBLEM_RESPONSES},
)
async def post_protection_curve(body: ProtectionCurveRequest, request: Request) -> dict:
    """V(K) for every K up to `max_protect` in one search (attacks found for one K are
    kept for the next)."""
    return await run_prepared(request, prepare_protection_curve(body, sync_limits(request)))


@router.post(
    "/protection-figure.{fmt}",
    operation_id="drawProtectionCurve",
    response_class=Response,
    summary="V(K) against K, drawn",
    responses={
        200: picture_response("The price of protection with V(0) and 1 marked; an unproven K as its interval"),
        **PROBLEM_RESPONSES,
    },
)
async def post_protection_figure(
    body: ProtectionCurveRequest,
    request: Request,
    fmt: Literal["png", "svg", "pdf"] = Path(description="file format: png, svg or pdf", examples=["png"]),
) -> Response:
    """The figure of `/v1/protection-curve` for the same request body."""
    payload = _payload(body, sync_limits(request), reserve=RENDER_RESERVE_S)
    payload["fmt"] = fmt
    result = await run_job(request, "protection_figure", payload)
    return Response(result["data"], media_type=FORMATS[fmt])
