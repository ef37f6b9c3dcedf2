"""Figure 1: the four worst-case curves over γ for one α, as a PNG."""

from __future__ import annotations

from fastapi import APIRouter, Query, Request
from fastapi.responses import Response

from solvers import InvalidInput

from ..dispatch import alpha_text, run_job
from ..errors import PROBLEM_RESPONSES

router = APIRouter(prefix="/v1", tags=["figures"])
_MODELS = ("SI", "DI", "SU", "DU")


@router.get("/figure.png", operation_id="getFigure", response_class=Response,
            responses={200: {"content": {"image/png": {"schema": {"type": "string", "format": "binary"}}},
                             "description": "PNG of the requested size"}, **PROBLEM_RESPONSES})
async def get_figure(request: Request,
                     alpha: str = Query(..., max_length=64, examples=["1/2"]),
                     models: str = Query("SI,DI,SU,DU", max_length=64, pattern="^[A-Za-z,]+$",
                                         description="comma-separated subset of SI, DI, SU, DU"),
                     width: int = Query(800, ge=200, le=4000), height: int = Query(500, ge=150, le=4000),
                     ties: str = Query("adversary", pattern="^(adversary|strict)$"),
                     points: int = Query(201, ge=2, le=2001)) -> Response:
    """Worst-case efficiency η(γ), n → ∞, for the chosen models (Figure 1 of the paper)."""
    chosen = [m.strip().upper() for m in models.split(",") if m.strip()]
    bad = [m for m in chosen if m not in _MODELS]
    if not chosen or bad or len(set(chosen)) != len(chosen):
        raise InvalidInput("models", f"a comma-separated subset of {', '.join(_MODELS)} without repeats, got {models!r}")
    payload = {"alpha": alpha_text(request, alpha), "models": chosen, "width": width, "height": height, "ties": ties,
               "points": points}
    result = await run_job(request, "figure", payload)
    return Response(result["png"], media_type="image/png")
