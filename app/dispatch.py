"""Shared route plumbing: input normalization, time estimates, the cache, merging of
identical in-flight requests, and the worker pool."""

from __future__ import annotations

import asyncio
from dataclasses import dataclass, field
from typing import Callable

from fastapi import Request

from solvers import InvalidInput
from solvers.cost import check_time
from solvers.model import parse_alpha, parse_gamma

from .config import Settings

__all__ = [
    "Limits",
    "Prepared",
    "limits",
    "sync_limits",
    "alpha_text",
    "gamma_text",
    "refuse_if_too_long",
    "run_job",
    "run_prepared",
]

_JOB_HINT = "use method exact, fewer points or a smaller input"
_AS_JOB = "; or submit it as a job (POST /v1/jobs), which has no request time limit"


@dataclass(frozen=True)
class Limits:
    """What one solve may take: the service's settings, the hard limit on one solve
    (the request time limit, or a job case's limit) and whether graph searches end early
    so that their answer beats the worker's kill (synchronous requests)."""

    settings: Settings
    timeout_s: float
    early_stop: bool = True
    what: str = "the service's request time limit"


@dataclass(frozen=True)
class Prepared:
    """A request checked and normalized: the worker job, its payload, the estimated seconds."""

    job: str
    payload: dict
    estimate_s: float
    cacheable: bool = True
    keep: Callable[[dict], bool] = field(default=lambda r: True)


def limits(request: Request) -> Settings:
    """The settings of the app serving ``request``."""
    return request.app.state.settings


def sync_limits(request: Request) -> Limits:
    """The limits of a synchronous request."""
    cfg = limits(request)
    return Limits(cfg, cfg.request_timeout_s)


def alpha_text(lim: Limits, value, field: str = "alpha") -> str:
    """α checked (also against the service's denominator limit) and written exactly."""
    try:
        a = parse_alpha(value)
    except InvalidInput as err:
        raise InvalidInput(field, err.reason) from None
    limit = lim.settings.max_alpha_denominator
    if a.denominator > limit:
        raise InvalidInput(field, f"denominator at most {limit} in this service, got {a}")
    return str(a)


def gamma_text(value, field: str = "gamma") -> str:
    try:
        return str(parse_gamma(value))
    except InvalidInput as err:
        raise InvalidInput(field, err.reason) from None


def cap_time_limit(body, lim: Limits) -> None:
    """A body's ``time_limit``: left out, the limit on one solve caps the default; given
    above that limit, 422 on ``time_limit``."""
    if "time_limit" not in body.model_fields_set:
        body.time_limit = min(body.time_limit, lim.timeout_s)
    if body.time_limit > lim.timeout_s:
        raise InvalidInput(
            "time_limit", f"at most {lim.timeout_s:g} s in this service ({lim.what}), got {body.time_limit:g}"
        )


RENDER_RESERVE_S = 0.5
"""Seconds a figure route keeps after its search for drawing the picture."""


def search_seconds(lim: Limits, time_limit: float, *, reserve: float = 0.0) -> float:
    """The time a graph search (MILP, protection) is given: the request's limit, ended
    max(1 s, a quarter of the service's request time limit) early so that its answer comes
    back before the worker is stopped, less ``reserve`` for what follows the search (a
    figure's drawing); never below a quarter of the limit asked.  A job's case keeps its
    own limit, less the reserve."""
    if not lim.early_stop:
        return max(time_limit - reserve, 0.5 * time_limit)
    margin = max(1.0, 0.25 * lim.timeout_s)
    return max(min(time_limit, lim.timeout_s - margin) - reserve, 0.25 * time_limit)


def graph_search_payload(body, lim: Limits, *, agents_limit: str = "max_graph_agents", reserve: float = 0.0) -> dict:
    """The worker payload of a search on a graph (protection, the uninformed law, the
    comparison): the body's fields with α and γ normalized, the graph checked against
    ``agents_limit`` and the time limit capped and ended early (:func:`search_seconds`)."""
    cap_time_limit(body, lim)
    payload = body.model_dump(exclude={"graph"})
    payload["alpha"] = alpha_text(lim, body.alpha)
    if "gamma" in payload:
        payload["gamma"] = None if body.gamma is None else gamma_text(body.gamma)
    payload["graph"] = graph_spec(lim, body.graph, agents_limit=agents_limit)
    payload["time_limit"] = search_seconds(lim, body.time_limit, reserve=reserve)
    return payload


def check_ring(lim: Limits, n: int | None, field: str = "n") -> None:
    most = lim.settings.max_ring_n
    if n is not None and n > most:
        raise InvalidInput(field, f"at most {most} agents in this service, got {n}")


_LARGER = (
    "the server's operator raises it with %s, and the command line and the Python library take graphs "
    "up to 10^6 agents (docs/limits.md)"
)


def graph_spec(lim: Limits, graph, *, agents_limit: str = "max_graph_agents", unless=None) -> dict:
    """The solver's specification of a request's graph, refused (422 on graph) over the
    service's agents and edges limits before any work; over ``agents_limit`` but within
    the service's graph limit, ``unless(spec)`` true accepts it (a forest the dynamic
    program answers in time needs no MILP)."""
    from solvers.graph.read.families import size_bound

    spec = graph.spec()
    if sum(key in spec for key in ("family", "edges", "text")) != 1:
        raise InvalidInput(
            "graph", "give one of edges (and nodes), text (an edge list) or a family with its parameters"
        )
    cfg = lim.settings
    agents, edges = size_bound(spec)
    most_agents = getattr(cfg, agents_limit)
    if agents > most_agents and not (
        unless is not None and agents <= cfg.max_graph_agents and edges <= cfg.max_graph_edges and unless(spec)
    ):
        forests = (
            f" (a forest the dynamic program answers within the time limit: up to {cfg.max_graph_agents})"
            if unless is not None
            else ""
        )
        raise InvalidInput(
            "graph",
            f"at most {most_agents} agents for this operation in this service{forests}, got up to "
            f"{agents}; {_LARGER % ('ADVCOORD_' + agents_limit.upper())}",
        )
    if edges > cfg.max_graph_edges:
        raise InvalidInput(
            "graph",
            f"at most {cfg.max_graph_edges} edges in this service, got up to {edges}; "
            f"{_LARGER % 'ADVCOORD_MAX_GRAPH_EDGES'}",
        )
    return spec


def refuse_if_too_long(lim: Limits, estimate: float, field: str, hint: str = _JOB_HINT) -> None:
    """422 on ``field`` when the estimated solve time exceeds the limit on one solve."""
    check_time(estimate, lim.timeout_s, field, hint + _AS_JOB if lim.early_stop else "use a smaller input")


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


async def run_prepared(request: Request, prepared: Prepared):
    """The result of a prepared request (cache, merging, worker: see :func:`run_job`)."""
    return await run_job(request, prepared.job, prepared.payload, cacheable=prepared.cacheable, keep=prepared.keep)
