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
from ..errors import PROBLEM_RESPONSES, picture_response
from ..schemas.figures import FigureDataResponse, LayoutRequest, LayoutResponse
from ..schemas.requests import AttackFigureRequest

router = APIRouter(prefix="/v1", tags=["figures"])
_PARAMS = {"alpha", "models", "n", "k", "width", "height", "ties", "points"}
_DATA_PARAMS = _PARAMS - {"width", "height"}
_ALPHA = Query(..., max_length=64, examples=["1/2"], description="payoff bonus α ∈ [0, 1)")
_MODELS = Query(
    "SI,DI,SU,DU",
    max_length=64,
    pattern="^[A-Za-z,]+$",
    examples=["SI,DI"],
    description="comma-separated subset of SI, DI, SU, DU",
)
_N = Query(None, ge=3, le=2000, examples=[20], description="ring size: SI and DI drawn as steps of ⌊γn⌋ (omit: n → ∞)")
_K = Query(1, ge=1, le=1000, examples=[1], description="ring connectivity of SU and DU")
_TIES = Query("adversary", examples=["adversary"], description="tie convention")
_POINTS = Query(
    201, ge=2, le=2001, examples=[201], description="grid points of the n → ∞ curves (breakpoints are added)"
)


def _figure_payload(
    request: Request, accepted: set, alpha: str, models: str, n, k: int, ties: str, points: int
) -> dict:
    """The curves' payload, checked: unknown parameters, models, α and the time estimate."""
    unknown = sorted(set(request.query_params) - accepted)
    if unknown:
        raise InvalidInput(unknown[0], f"unknown query parameter; accepted: {', '.join(sorted(accepted))}")
    chosen = [m.strip().upper() for m in models.split(",") if m.strip()]
    if not chosen or any(m not in MODEL_NAMES for m in chosen) or len(set(chosen)) != len(chosen):
        raise InvalidInput(
            "models", f"a comma-separated subset of {', '.join(MODEL_NAMES)} without repeats, got {models!r}"
        )
    lim = sync_limits(request)
    check_ring(lim, n)
    a = alpha_text(lim, alpha)
    refuse_if_too_long(lim, figure_seconds(chosen, Fraction(a), n, points), "points")
    return {"alpha": a, "models": chosen, "n": n, "k": k, "ties": ties, "points": points}


@router.get(
    "/figure.{fmt}",
    operation_id="getFigure",
    response_class=Response,
    summary="Figure 1: worst-case efficiency against γ",
    responses={
        200: picture_response("The figure in the format of the path's suffix"),
        **PROBLEM_RESPONSES,
    },
)
async def get_figure(
    request: Request,
    fmt: Literal["png", "svg", "pdf"] = Path(description="file format: png, svg or pdf", examples=["png"]),
    alpha: str = _ALPHA,
    models: str = _MODELS,
    n: int | None = _N,
    k: int = _K,
    width: int = Query(800, ge=200, le=4000, examples=[800], description="pixels at 100 dpi"),
    height: int = Query(500, ge=150, le=4000, examples=[500], description="pixels at 100 dpi"),
    ties: Literal["adversary", "strict"] = _TIES,
    points: int = _POINTS,
) -> Response:
    """Jumps are drawn as jumps, finite-n curves as steps, γ_sat of Theorem 3.4 is marked
    (ties counted); unknown query parameters are refused."""
    payload = _figure_payload(request, _PARAMS, alpha, models, n, k, ties, points)
    payload.update(width=width, height=height, fmt=fmt)
    result = await run_job(request, "figure", payload)
    return Response(result["data"], media_type=FORMATS[fmt])


@router.get(
    "/figure-data",
    operation_id="getFigureData",
    response_model=FigureDataResponse,
    summary="Figure 1's curves as exact data: breakpoints, jumps, γ_sat",
    responses={200: {"description": "One series per model"}, **PROBLEM_RESPONSES},
)
async def get_figure_data(
    request: Request,
    alpha: str = _ALPHA,
    models: str = _MODELS,
    n: int | None = _N,
    k: int = _K,
    ties: Literal["adversary", "strict"] = _TIES,
    points: int = _POINTS,
) -> dict:
    """What /v1/figure.{fmt} draws, as JSON: each model's exact (γ, η) samples (a grid plus
    every envelope breakpoint), its jump at γ = 0, finite-n steps, and γ_sat (ties counted)."""
    return await run_job(
        request, "figure_data", _figure_payload(request, _DATA_PARAMS, alpha, models, n, k, ties, points)
    )


@router.post(
    "/attack-figure.{fmt}",
    operation_id="drawAttack",
    response_class=Response,
    summary="A picture of a static attack on a graph",
    responses={
        200: picture_response("Agents coloured by action, adversaries drawn beside the agents they influence"),
        **PROBLEM_RESPONSES,
    },
)
async def post_attack_figure(
    body: AttackFigureRequest,
    request: Request,
    fmt: Literal["png", "svg", "pdf"] = Path(description="file format: png, svg or pdf", examples=["png"]),
) -> Response:
    """Draw `profile` with its adversaries on `graph` (a networkx layout, seeded)."""
    payload = body.model_dump(exclude={"graph"})
    payload["graph"] = graph_spec(sync_limits(request), body.graph)
    payload["fmt"] = fmt
    result = await run_job(request, "attack_figure", payload)
    return Response(result["data"], media_type=FORMATS[fmt])


@router.post(
    "/layout",
    operation_id="layoutGraph",
    response_model=LayoutResponse,
    summary="Positions of a graph's agents for drawing",
    responses={200: {"description": "Positions in agent order and the edges by index"}, **PROBLEM_RESPONSES},
)
async def post_layout(body: LayoutRequest, request: Request) -> dict:
    """The layout /v1/attack-figure draws with (a circle for a ring, a seeded force layout
    otherwise), so a client can draw an attack itself; at most 5000 agents."""
    return await run_job(request, "layout", {"graph": graph_spec(sync_limits(request), body.graph)})
