"""Worst cases, saturation and curves (thin: validate → worker → response)."""

from __future__ import annotations

from fastapi import APIRouter, Query, Request

from solvers import InvalidInput, saturation
from solvers.report import saturation_json

from ..dispatch import alpha_text, gamma_text, limits, run_job
from ..errors import PROBLEM_RESPONSES
from ..schemas.requests import CurveRequest, WorstCaseRequest
from ..schemas.responses import CurveResponse, SaturationResponse, WorstCaseResponse

router = APIRouter(prefix="/v1", tags=["worst cases"])


def _proven(result: dict) -> bool:
    return result["certificate"] is None or result["certificate"]["status"] == "optimal"


@router.post("/worst-case", operation_id="computeWorstCase", response_model=WorstCaseResponse,
             responses={200: {"description": "The exact worst case, its patterns and (milp) certificate"},
                        **PROBLEM_RESPONSES})
async def post_worst_case(body: WorstCaseRequest, request: Request) -> dict:
    """The least efficiency an adversary of `model` can force (n → ∞, or on an n-ring)."""
    payload = body.model_dump()
    payload["alpha"], payload["gamma"] = alpha_text(request, body.alpha), gamma_text(body.gamma)
    return await run_job(request, "worst_case", payload, keep=_proven)


@router.get("/saturation", operation_id="getSaturation", response_model=SaturationResponse,
            responses={200: {"description": "Theorem 3.4"}, **PROBLEM_RESPONSES})
def get_saturation(request: Request,
                   alpha: str = Query(..., max_length=64, examples=["1/2"], description="α ∈ [0, 1)")) -> dict:
    """ℓ*, the saturation value and γ_sat for SI and DI (Theorem 3.4); computed in-process."""
    return saturation_json(saturation(alpha_text(request, alpha)))


@router.post("/curve", operation_id="computeCurve", response_model=CurveResponse,
             responses={200: {"description": "Worst-case efficiency at every γ of the grid"}, **PROBLEM_RESPONSES})
async def post_curve(body: CurveRequest, request: Request) -> dict:
    """Figure 1's data for one model: `worst_case(...).efficiency` along `gammas`."""
    cfg = limits(request)
    limit = cfg.max_curve_points if body.method == "exact" else cfg.max_curve_points_milp
    if len(body.gammas) > limit:
        raise InvalidInput("gammas", f"at most {limit} points with method={body.method}, got {len(body.gammas)}")
    payload = body.model_dump()
    payload["alpha"] = alpha_text(request, body.alpha)
    payload["gammas"] = [gamma_text(g, f"gammas[{i}]") for i, g in enumerate(body.gammas)]
    return await run_job(request, "curve", payload)
