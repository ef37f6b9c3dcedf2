"""Figure 1: the worst-case curves over γ for one α, as PNG, SVG or PDF."""

from __future__ import annotations

from fractions import Fraction
from typing import Literal

from fastapi import APIRouter, Path, Query, Request
from fastapi.responses import Response

from solvers import InvalidInput
from solvers.cost import figure_seconds
from solvers.ring.figure import FORMATS, MODEL_NAMES

from ..dispatch import alpha_text, check_ring, graph_spec, refuse_if_too_long, run_job, sync_limits
from ..errors import PROBLEM_RESPONSES
from ..schemas.requests import AttackFigureRequest

router = APIRouter(prefix="/v1", tags=["figures"])
_PARAMS = {"alpha", "models", "n", "k", "width", "height", "ties", "points"}


@router.get("/figure.{fmt}", operation_id="getFigure", response_class=Response,
            summary="Figure 1: worst-case efficiency against γ",
            responses={200: {"content": {media: {"schema": {"type": "string", "format": "binary"}}
                                         for media in FORMATS.values()},
                             "description": "The figure in the format of the path's suffix"}, **PROBLEM_RESPONSES})
async def get_figure(request: Request,
                     fmt: Literal["png", "svg", "pdf"] = Path(description="file format: png, svg or pdf",
                                                              examples=["png"]),
                     alpha: str = Query(..., max_length=64, examples=["1/2"], description="payoff bonus α ∈ [0, 1)"),
                     models: str = Query("SI,DI,SU,DU", max_length=64, pattern="^[A-Za-z,]+$", examples=["SI,DI"],
                                         description="comma-separated subset of SI, DI, SU, DU"),
                     n: int | None = Query(None, ge=3, le=2000, examples=[20],
                                           description="ring size: SI and DI drawn as steps of ⌊γn⌋ (omit: n → ∞)"),
                     k: int = Query(1, ge=1, le=1000, examples=[1], description="ring connectivity of SU and DU"),
                     width: int = Query(800, ge=200, le=4000, examples=[800], description="pixels at 100 dpi"),
                     height: int = Query(500, ge=150, le=4000, examples=[500], description="pixels at 100 dpi"),
                     ties: Literal["adversary", "strict"] = Query("adversary", examples=["adversary"],
                                                                  description="tie convention"),
                     points: int = Query(201, ge=2, le=2001, examples=[201],
                                         description="grid points of the n → ∞ curves (breakpoints are added)")
                     ) -> Response:
    """Jumps are drawn as jumps, finite-n curves as steps, γ_sat of Theorem 3.4 is marked
    (ties counted); unknown query parameters are refused."""
    unknown = sorted(set(request.query_params) - _PARAMS)
    if unknown:
        raise InvalidInput(unknown[0], f"unknown query parameter; accepted: {', '.join(sorted(_PARAMS))}")
    chosen = [m.strip().upper() for m in models.split(",") if m.strip()]
    if not chosen or any(m not in MODEL_NAMES for m in chosen) or len(set(chosen)) != len(chosen):
        raise InvalidInput("models", f"a comma-separated subset of {', '.join(MODEL_NAMES)} without repeats, "
                                     f"got {models!r}")
    lim = sync_limits(request)
    check_ring(lim, n)
    a = alpha_text(lim, alpha)
    refuse_if_too_long(lim, figure_seconds(chosen, Fraction(a), n, points), "points")
    payload = {"alpha": a, "models": chosen, "n": n, "k": k, "width": width, "height": height, "ties": ties,
               "points": points, "fmt": fmt}
    result = await run_job(request, "figure", payload)
    return Response(result["data"], media_type=FORMATS[fmt])


@router.post("/attack-figure.{fmt}", operation_id="drawAttack", response_class=Response,
             summary="A picture of a static attack on a graph",
             responses={200: {"content": {media: {"schema": {"type": "string", "format": "binary"}}
                                          for media in FORMATS.values()},
                              "description": "Agents coloured by action, adversaries drawn beside the agents they "
                                             "influence"}, **PROBLEM_RESPONSES})
async def post_attack_figure(body: AttackFigureRequest, request: Request,
                             fmt: Literal["png", "svg", "pdf"] = Path(description="file format: png, svg or pdf",
                                                                      examples=["png"])) -> Response:
    """Draw `profile` with its adversaries on `graph` (a networkx layout, seeded)."""
    payload = body.model_dump(exclude={"graph"})
    payload["graph"] = graph_spec(sync_limits(request), body.graph)
    payload["fmt"] = fmt
    result = await run_job(request, "attack_figure", payload)
    return Response(result["data"], media_type=FORMATS[fmt])
