"""Attacks on a ring or a graph: realize, validate (exact), simulate."""

from __future__ import annotations

from fractions import Fraction

from fastapi import APIRouter, Request

from solvers import InvalidInput
from solvers.cost import simulation_seconds, worst_case_seconds

from ..dispatch import (
    Limits,
    Prepared,
    alpha_text,
    check_ring,
    gamma_text,
    graph_spec,
    refuse_if_too_long,
    run_prepared,
    sync_limits,
)
from ..errors import PROBLEM_RESPONSES
from ..schemas.requests import PolicyIn, RealizeRequest, SimulateRequest, ValidateRequest
from ..schemas.responses import RingAttackResponse, SimulateResponse, ValidationResponse

router = APIRouter(prefix="/v1", tags=["attacks"])

__all__ = ["router", "prepare_realize", "prepare_validate", "prepare_simulate"]

_SIM_MARGIN_S = 1.0  # a simulation projected past (request time limit − this) is refused with 422


def prepare_realize(body: RealizeRequest, lim: Limits) -> Prepared:
    check_ring(lim, body.n)
    payload = body.model_dump()
    payload["alpha"], payload["gamma"] = alpha_text(lim, body.alpha), gamma_text(body.gamma)
    estimate = 2 * worst_case_seconds(body.model, Fraction(payload["alpha"]), body.n, "auto")
    refuse_if_too_long(lim, estimate, "n")
    return Prepared("realize", payload, estimate)


@router.post(
    "/realize",
    operation_id="realizeAttack",
    response_model=RingAttackResponse,
    summary="The worst-case attack on an n-ring, built explicitly",
    responses={
        200: {"description": "Target profile, adversary placement or dynamic policy, exact η"},
        **PROBLEM_RESPONSES,
    },
)
async def post_realize(body: RealizeRequest, request: Request) -> dict:
    """The profile the worst case describes, laid out from agent 0 in the order of its
    patterns, with the placement (static) or the policy (dynamic) that holds it."""
    return await run_prepared(request, prepare_realize(body, sync_limits(request)))


def _policy_payload(policy: PolicyIn, n: int) -> dict:
    """A ring policy for the worker (the table form is for graphs)."""
    if policy.kind == "table" or policy.table is not None:
        raise InvalidInput("policy.table", "a policy given state by state is evaluated on a graph (give graph)")
    return {**policy.model_dump(exclude={"table", "budget"}), "n": n}


def prepare_validate(body: ValidateRequest, lim: Limits) -> Prepared:
    estimate = 1e-6 * len(body.profile) + 0.01
    if body.policy.kind == "table":
        estimate += 2e-5 * 2 ** min(len(body.profile), 16)  # every state's resistances and the classes
    if body.graph is not None:
        return Prepared("validate_graph", _validate_graph_payload(body, lim), estimate)
    most = lim.settings.max_profile_n
    if len(body.profile) > most:
        raise InvalidInput("profile", f"at most {most} agents, got {len(body.profile)}")
    for field in ("x_adversaries", "y_adversaries"):
        if any(not isinstance(a, int) for a in getattr(body.policy, field)):
            raise InvalidInput(f"policy.{field}", "on a ring agents are indices 0..n−1 (labels are for graphs)")
    payload = {
        "alpha": alpha_text(lim, body.alpha),
        "profile": body.profile,
        "policy": _policy_payload(body.policy, len(body.profile)),
    }
    return Prepared("validate", payload, estimate)


@router.post(
    "/validate",
    operation_id="validateAttack",
    response_model=ValidationResponse,
    summary="Exact stochastic stability of a profile under a policy",
    responses={
        200: {"description": "Whether the profile is stochastically stable (and unique), and η"},
        **PROBLEM_RESPONSES,
    },
)
async def post_validate(body: ValidateRequest, request: Request) -> dict:
    """On a ring: static placements by the potential's dynamic program (any n), dynamic
    policies by resistance trees (n ≤ 14).  On a graph: a static placement by one minimum
    cut, a DI policy given state by state (`kind` table, at most 16 agents) by resistance
    trees over all 2ⁿ states."""
    return await run_prepared(request, prepare_validate(body, sync_limits(request)))


def _table_needs_kind_table(pol) -> None:
    if pol.table is not None and pol.kind != "table":
        raise InvalidInput(
            "policy.kind", f"a table is a DI policy state by state: kind 'table' (or no kind), got {pol.kind!r}"
        )


def _validate_graph_payload(body: ValidateRequest, lim: Limits) -> dict:
    pol = body.policy
    _table_needs_kind_table(pol)
    payload = {"alpha": alpha_text(lim, body.alpha), "profile": body.profile, "graph": graph_spec(lim, body.graph)}
    if pol.kind == "table":
        if pol.table is None:
            raise InvalidInput("policy.table", "kind table needs the table: profile → placements")
        table = {s: [p.model_dump() for p in support] for s, support in pol.table.items()}
        payload["policy"] = {"table": table, "budget": pol.budget}
    elif pol.kind != "static":
        raise InvalidInput("policy.kind", "on a graph a policy is static or given state by state (kind table)")
    else:
        payload["policy"] = {"x_adversaries": pol.x_adversaries, "y_adversaries": pol.y_adversaries}
    return payload


def _sim_time_limit(lim: Limits) -> float:
    if not lim.early_stop:
        return lim.timeout_s
    return max(lim.timeout_s - _SIM_MARGIN_S, 0.5 * lim.timeout_s)


def prepare_simulate(body: SimulateRequest, lim: Limits) -> Prepared:
    if (body.attack is None) == (body.policy is None):
        raise InvalidInput("attack", "give exactly one of 'attack' and 'policy'")
    estimate = min(simulation_seconds(body.steps, body.replicas), lim.timeout_s)
    if body.graph is not None:
        return Prepared("simulate_graph", _simulate_graph(body, lim), estimate, cacheable=False)
    cfg = lim.settings
    if body.n is None:
        raise InvalidInput("n", "required on a ring (omit it only with graph)")
    if body.n > cfg.max_sim_n:
        raise InvalidInput("n", f"at most {cfg.max_sim_n} agents in this service, got {body.n}")
    if body.attack is not None:
        check_ring(lim, body.n)
    payload = body.model_dump()
    payload["alpha"] = alpha_text(lim, body.alpha)
    payload["time_limit"] = _sim_time_limit(lim)
    if body.attack is not None:
        payload["attack"]["gamma"] = gamma_text(body.attack.gamma, "attack.gamma")
    else:
        assert body.policy is not None  # exactly one of attack and policy (prepare_simulate)
        payload["policy"] = _policy_payload(body.policy, body.n)
    return Prepared("simulate", payload, estimate, cacheable=False)


@router.post(
    "/simulate",
    operation_id="simulateAttack",
    response_model=SimulateResponse,
    summary="Log-linear learning simulated under an attack",
    responses={200: {"description": "Mean efficiency over time and replicas, and the speed"}, **PROBLEM_RESPONSES},
)
async def post_simulate(body: SimulateRequest, request: Request) -> dict:
    """Simulate a realized worst-case `attack`, or an explicit `policy` (exactly one).  A
    run whose measured pace projects past the time limit is stopped within the first
    twentieth of it and refused with 422 on `steps`, the estimate in the message."""
    return await run_prepared(request, prepare_simulate(body, sync_limits(request)))


def _simulate_graph(body: SimulateRequest, lim: Limits) -> dict:
    if body.n is not None:
        raise InvalidInput("n", "does not apply to a graph (the graph gives the agents)")
    payload = {
        "alpha": alpha_text(lim, body.alpha),
        "beta": body.beta,
        "steps": body.steps,
        "replicas": body.replicas,
        "seed": body.seed,
        "initial": body.initial,
        "trace": body.trace,
        "lanes": body.lanes,
        "graph": graph_spec(lim, body.graph, agents_limit="max_sim_n"),
        "time_limit": _sim_time_limit(lim),
    }
    if body.attack is not None:
        if body.attack.model != "SI":
            raise InvalidInput("attack.model", "on a graph only SI attacks are solved so far")
        graph_spec(lim, body.graph, agents_limit="max_graph_milp_agents")
        payload["attack"] = {"gamma": gamma_text(body.attack.gamma, "attack.gamma"), "ties": body.attack.ties}
    else:
        assert body.policy is not None  # exactly one of attack and policy (prepare_simulate)
        payload["policy"] = _graph_policy(body.policy)
    return payload


def _graph_policy(pol) -> dict:
    """The library's policy dict for a graph: a static placement, DU's policy, the DI
    frontier policy (its budget only) or a DI policy state by state (kind table)."""
    _table_needs_kind_table(pol)
    if pol.kind == "table":
        if pol.table is None:
            raise InvalidInput("policy.table", "kind table needs the table: profile → placements")
        table = {s: [p.model_dump() for p in support] for s, support in pol.table.items()}
        return {"table": table, "budget": pol.budget, **({"target": pol.target} if pol.target else {})}
    if pol.kind == "frontier":
        for field in ("x_adversaries", "y_adversaries"):
            if getattr(pol, field):
                raise InvalidInput(f"policy.{field}", "the frontier policy places all its adversaries itself")
        if pol.budget is None:
            raise InvalidInput("policy.budget", "the frontier policy needs its number of adversaries")
        return {"kind": "frontier", "budget": pol.budget, **({"target": pol.target} if pol.target else {})}
    if pol.kind not in ("static", "random-uninformed"):
        raise InvalidInput(
            "policy.kind",
            "on a graph static placements, random-uninformed (DU's policy), frontier and table (DI policies) "
            "are simulated",
        )
    placement: dict = {"x_adversaries": pol.x_adversaries, "y_adversaries": pol.y_adversaries}
    if pol.kind == "random-uninformed":
        placement["random_adversaries"] = pol.random_count
    return placement
