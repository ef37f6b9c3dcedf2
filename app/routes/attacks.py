"""Attacks on a ring: realize, validate (exact), simulate."""

from __future__ import annotations

from fastapi import APIRouter, Request

from solvers import InvalidInput

from ..dispatch import alpha_text, gamma_text, limits, run_job
from ..errors import PROBLEM_RESPONSES
from ..schemas.requests import PolicyIn, RealizeRequest, SimulateRequest, ValidateRequest
from ..schemas.responses import RingAttackResponse, SimulateResponse, ValidationResponse

router = APIRouter(prefix="/v1", tags=["attacks"])


@router.post("/realize", operation_id="realizeAttack", response_model=RingAttackResponse,
             responses={200: {"description": "The worst-case attack on the n-ring and its exact η"},
                        **PROBLEM_RESPONSES})
async def post_realize(body: RealizeRequest, request: Request) -> dict:
    """Target profile, adversary placement or dynamic policy, exact efficiency."""
    payload = body.model_dump()
    payload["alpha"], payload["gamma"] = alpha_text(request, body.alpha), gamma_text(body.gamma)
    return await run_job(request, "realize", payload)


def _policy_payload(policy: PolicyIn, n: int) -> dict:
    return {**policy.model_dump(), "n": n}


@router.post("/validate", operation_id="validateAttack", response_model=ValidationResponse,
             responses={200: {"description": "Exact stochastic stability of the profile"}, **PROBLEM_RESPONSES})
async def post_validate(body: ValidateRequest, request: Request) -> dict:
    """Is `profile` stochastically stable under `policy` (unique?), and what is η."""
    most = limits(request).max_profile_n
    if len(body.profile) > most:
        raise InvalidInput("profile", f"at most {most} agents, got {len(body.profile)}")
    payload = {"alpha": alpha_text(request, body.alpha), "profile": body.profile,
               "policy": _policy_payload(body.policy, len(body.profile))}
    return await run_job(request, "validate", payload)


@router.post("/simulate", operation_id="simulateAttack", response_model=SimulateResponse,
             responses={200: {"description": "Log-linear learning simulated under the attack"},
                        **PROBLEM_RESPONSES})
async def post_simulate(body: SimulateRequest, request: Request) -> dict:
    """Simulate a realized worst-case `attack`, or an explicit `policy` (exactly one)."""
    if (body.attack is None) == (body.policy is None):
        raise InvalidInput("attack", "give exactly one of 'attack' and 'policy'")
    cfg = limits(request)
    if body.n > cfg.max_sim_n:
        raise InvalidInput("n", f"at most {cfg.max_sim_n} agents in this service, got {body.n}")
    if body.attack is not None and body.n > 2000:
        raise InvalidInput("n", f"an attack is realized on rings of at most 2000 agents, got {body.n}")
    work = body.steps * body.replicas
    if work > cfg.max_sim_work:
        raise InvalidInput("steps", f"steps × replicas at most {cfg.max_sim_work}, got {work}")
    payload = body.model_dump()
    payload["alpha"] = alpha_text(request, body.alpha)
    if body.attack is not None:
        payload["attack"]["gamma"] = gamma_text(body.attack.gamma, "attack.gamma")
    else:
        payload["policy"] = _policy_payload(body.policy, body.n)
    return await run_job(request, "simulate", payload, cacheable=False)
