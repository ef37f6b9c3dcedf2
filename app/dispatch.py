"""Shared route plumbing: input normalization, time estimates, the cache, merging of
identical in-flight requests, and the worker pool."""

from __future__ import annotations

import asyncio

from fastapi import Request

from solvers import InvalidInput
from solvers.cost import check_time
from solvers.model import parse_alpha, parse_gamma

from .config import Settings

__all__ = ["limits", "alpha_text", "gamma_text", "refuse_if_too_long", "run_job"]

_JOB_HINT = "use method exact, fewer points or a smaller input"


def limits(request: Request) -> Settings:
    """The settings of the app serving ``request``."""
    return request.app.state.settings


def alpha_text(request: Request, value, field: str = "alpha") -> str:
    """α checked (also against the service's denominator limit) and written exactly."""
    try:
        a = parse_alpha(value)
    except InvalidInput as err:
        raise InvalidInput(field, err.reason) from None
    limit = limits(request).max_alpha_denominator
    if a.denominator > limit:
        raise InvalidInput(field, f"denominator at most {limit} in this service, got {a}")
    return str(a)


def gamma_text(value, field: str = "gamma") -> str:
    try:
        return str(parse_gamma(value))
    except InvalidInput as err:
        raise InvalidInput(field, err.reason) from None


def cap_time_limit(body, request: Request) -> None:
    """A body's ``time_limit``: left out, the service's request time limit caps the default;
    given above that limit, 422 on ``time_limit``."""
    cfg = limits(request)
    if "time_limit" not in body.model_fields_set:
        body.time_limit = min(body.time_limit, cfg.request_timeout_s)
    if body.time_limit > cfg.request_timeout_s:
        raise InvalidInput("time_limit", f"at most {cfg.request_timeout_s:g} s in this service (its request "
                                         f"time limit), got {body.time_limit:g}")


def search_seconds(request: Request, time_limit: float) -> float:
    """The time a graph search (MILP, protection) is given: the request's limit, ended
    max(1 s, a quarter of the service's request time limit) early so that its answer comes
    back before the worker is stopped (never below half the limit asked)."""
    timeout = limits(request).request_timeout_s
    margin = max(1.0, 0.25 * timeout)
    return max(min(time_limit, timeout - margin), 0.5 * time_limit)


def check_ring(request: Request, n: int | None, field: str = "n") -> None:
    most = limits(request).max_ring_n
    if n is not None and n > most:
        raise InvalidInput(field, f"at most {most} agents in this service, got {n}")


def graph_spec(request: Request, graph, *, agents_limit: str = "max_graph_agents") -> dict:
    """The solver's specification of a request's graph, refused (422 on graph) over the
    service's agents and edges limits before any work."""
    from solvers.graph.families import size_bound

    spec = graph.spec()
    if ("family" in spec) == ("edges" in spec):
        raise InvalidInput("graph", "give either edges (and nodes) or a family with its parameters")
    cfg = limits(request)
    agents, edges = size_bound(spec)
    most_agents = getattr(cfg, agents_limit)
    if agents > most_agents:
        raise InvalidInput("graph", f"at most {most_agents} agents for this operation in this service, got up to "
                                    f"{agents}")
    if edges > cfg.max_graph_edges:
        raise InvalidInput("graph", f"at most {cfg.max_graph_edges} edges in this service, got up to {edges}")
    return spec


def refuse_if_too_long(request: Request, estimate: float, field: str, hint: str = _JOB_HINT) -> None:
    """422 on ``field`` when the estimated solve time exceeds the request time limit."""
    check_time(estimate, limits(request).request_timeout_s, field, hint)


async def _solve(request: Request, job: str, payload: dict, key: str | None, keep):
    cache = request.app.state.cache
    result = await request.app.state.pool.run(job, dict(payload))
    if key is not None and keep(result):
        cache.put(key, result)
    return result


async def run_job(request: Request, job: str, payload: dict, *, cacheable: bool = True, keep=lambda r: True):
    """The job's result from the cache, from an identical request already in flight (one
    solve serves all of them), or from a worker; cached when ``keep(result)``."""
    cache = request.app.state.cache
    key = cache.key(job, payload) if cacheable else None
    if key is None:
        return await _solve(request, job, payload, None, keep)
    hit = cache.get(key)
    if hit is not None:
        return hit
    inflight: dict = request.app.state.inflight
    task = inflight.get(key)
    if task is None:
        task = asyncio.ensure_future(_solve(request, job, payload, key, keep))
        inflight[key] = task
        task.add_done_callback(lambda t: (inflight.pop(key, None), t.cancelled() or t.exception()))
    return await asyncio.shield(task)
