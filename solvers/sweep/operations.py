"""The work a solver worker does: normalized payloads in, JSON-ready dicts out.

The service's worker pool and the Dask workers of a sweep both run ``JOBS[name](payload)``;
the dict is what the HTTP endpoint of that operation answers.  :func:`run_batch` runs a
batch of a sweep's cases, each caught on its own.
"""

from __future__ import annotations

import time

from ..api import curve, worst_case
from ..errors import InvalidInput
from ..ring.policies import Policy
from ..ring.realize import RingAttack, realize
from ..ring.simulate import simulate
from ..ring.stability import validate
from ..report import curve_json, ring_attack_json, simulation_json, validation_json, worst_case_json

__all__ = ["JOBS", "PROGRESS_TOPIC", "run_case", "run_batch"]


def _worst_case(p: dict) -> dict:
    return worst_case_json(worst_case(p.pop("model"), **p))


def _curve(p: dict) -> dict:
    return curve_json(curve(p.pop("model"), **p))


def _realize(p: dict) -> dict:
    return ring_attack_json(realize(p.pop("model"), **p))


def _policy(p: dict) -> Policy:
    return Policy(
        p["kind"],
        p["n"],
        tuple(p["x_adversaries"]),
        tuple(p["y_adversaries"]),
        p.get("target"),
        tuple(p["defend"]),
        p["random_count"],
        p.get("budget", 0),
    )


def _validate_graph(p: dict) -> dict:
    return validation_json(validate(alpha=p["alpha"], profile=p["profile"], policy=p["policy"], graph=p["graph"]))


def _attack_figure(p: dict) -> dict:
    from ..graph.draw.pictures import render_attack
    from ..graph.read.graphs import parse_graph

    g = parse_graph(p["graph"])
    if len(p["profile"]) != g.n:
        raise InvalidInput("profile", f"expected {g.n} letters x or y (one per agent), got {len(p['profile'])}")
    xs = [g.index(a) for a in p["x_adversaries"]]
    ys = [g.index(a) for a in p["y_adversaries"]]
    return {
        "data": render_attack(
            g,
            p["profile"],
            xs,
            ys,
            title=p["title"],
            fmt=p["fmt"],
            width=p["width"],
            height=p["height"],
            protected=[g.index(a) for a in p["protected"]],
            labels=p.get("labels", False),
        )
    }


def _simulate_graph(p: dict) -> dict:
    """SI worst case on the graph (half the time) then its simulation, or a given placement."""
    wc = None
    limit = p["time_limit"]
    if "attack" in p:
        wc = worst_case(
            "SI",
            alpha=p["alpha"],
            gamma=p["attack"]["gamma"],
            ties=p["attack"]["ties"],
            graph=p["graph"],
            time_limit=max(limit / 2, 0.5),
        )
        policy, limit = wc, limit / 2
    else:
        policy = p["policy"]
    res = simulate(
        alpha=p["alpha"],
        beta=p["beta"],
        graph=p["graph"],
        policy=policy,
        steps=p["steps"],
        replicas=p["replicas"],
        seed=p["seed"],
        initial=p["initial"] or "target",
        time_limit=limit,
        trace=p.get("trace", 0),
        lanes=p.get("lanes", 1),
    )
    return {
        "attack": None,
        "graph_attack": None if wc is None else worst_case_json(wc),
        "simulation": simulation_json(res),
    }


def _validate(p: dict) -> dict:
    return validation_json(validate(alpha=p["alpha"], profile=p["profile"], policy=_policy(p["policy"])))


def _simulate(p: dict) -> dict:
    attack = None
    if p.get("attack") is not None:
        spec = p["attack"]
        attack = realize(
            spec["model"],
            alpha=p["alpha"],
            gamma=spec["gamma"],
            n=p["n"],
            ties=spec["ties"],
            offensive=spec["offensive"],
        )
        policy: RingAttack | Policy = attack
    else:
        policy = _policy(p["policy"])
    initial = p["initial"] or ("random" if attack is not None and attack.model == "DU" else "target")
    res = simulate(
        alpha=p["alpha"],
        beta=p["beta"],
        n=p["n"],
        policy=policy,
        steps=p["steps"],
        replicas=p["replicas"],
        seed=p["seed"],
        initial=initial,
        time_limit=p["time_limit"],
        trace=p.get("trace", 0),
        lanes=p.get("lanes", 1),
    )
    return {
        "attack": None if attack is None else ring_attack_json(attack),
        "graph_attack": None,
        "simulation": simulation_json(res),
    }


def _protect(p: dict) -> dict:
    from ..graph.protect.api import protect
    from ..report import protection_json

    return protection_json(protect(**p))


def _protection_curve(p: dict) -> dict:
    from ..graph.protect.api import protection_curve
    from ..report import protection_curve_json

    return protection_curve_json(protection_curve(**p))


def _protection_figure(p: dict) -> dict:
    from ..graph.protect.api import protection_curve
    from ..graph.draw.pictures import render_protection_curve

    fmt = p.pop("fmt")
    return {"data": render_protection_curve(protection_curve(**p), fmt=fmt)}


def _uninformed(p: dict) -> dict:
    from ..graph.uninformed.api import uninformed
    from ..graph.uninformed.report import uninformed_json

    return uninformed_json(uninformed(p.pop("model"), **p))


def _compare(p: dict) -> dict:
    from ..graph.comparison import compare
    from ..graph.comparison_report import comparison_json

    return comparison_json(compare(**p))


def _compare_figure(p: dict) -> dict:
    from ..graph.comparison import compare
    from ..graph.draw.comparison_figure import render_comparison

    fmt = p.pop("fmt")
    return {"data": render_comparison(compare(**p), fmt=fmt)}


def _figure(p: dict) -> dict:
    from ..ring.figure import render_figure

    return {"data": render_figure(**p)}


def _figure_data(p: dict) -> dict:
    from ..model import parse_alpha
    from ..report import figure_data_json
    from ..ring.figure import figure_series

    return figure_data_json(figure_series(**p), alpha=parse_alpha(p["alpha"]), n=p["n"], k=p["k"], ties=p["ties"])


def _layout(p: dict) -> dict:
    from ..graph.draw.layout import layout
    from ..graph.read.graphs import parse_graph
    from ..report import layout_json

    g = parse_graph(p["graph"])
    return layout_json(g, layout(g))


JOBS = {
    "worst_case": _worst_case,
    "curve": _curve,
    "realize": _realize,
    "validate": _validate,
    "validate_graph": _validate_graph,
    "simulate": _simulate,
    "simulate_graph": _simulate_graph,
    "figure": _figure,
    "attack_figure": _attack_figure,
    "figure_data": _figure_data,
    "layout": _layout,
    "protect": _protect,
    "protection_curve": _protection_curve,
    "protection_figure": _protection_figure,
    "uninformed": _uninformed,
    "compare": _compare,
    "compare_figure": _compare_figure,
}


def run_case(job: str, payload: dict) -> tuple[bool, dict | None, str, float]:
    """(ok, result, error, seconds) of one case; bad input and solver errors are the case's
    error ("field: reason" for bad input), never an exception."""
    start = time.perf_counter()
    try:
        return True, JOBS[job](dict(payload)), "", time.perf_counter() - start
    except InvalidInput as err:
        return False, None, str(err), time.perf_counter() - start
    except Exception as err:  # noqa: BLE001 - recorded as that case's error
        return False, None, f"{type(err).__name__}: {err}", time.perf_counter() - start


PROGRESS_TOPIC = "advcoord-milp-progress"


def _publisher(tag: str, index: int):
    """Report a graph MILP's progress as a Dask event on ``PROGRESS_TOPIC``."""
    from distributed import get_worker

    worker = get_worker()
    return lambda **values: worker.log_event(PROGRESS_TOPIC, {"tag": tag, "case": index, **values})


def _run_watched(tag: str | None, index: int, job: str, payload: dict):
    if tag is None or job != "worst_case" or payload.get("graph") is None:
        return run_case(job, payload)
    from ..graph.exact.milp import MILP_PROGRESS

    token = MILP_PROGRESS.set(_publisher(tag, index))
    try:
        return run_case(job, payload)
    finally:
        MILP_PROGRESS.reset(token)


def run_batch(
    cases: list[tuple[int, str, dict]], tag: str | None = None
) -> list[tuple[int, bool, dict | None, str, float]]:
    """A sweep task: every (index, job, payload) of the batch, in order.  With ``tag`` (run
    on a Dask worker) a graph worst case reports its MILP's incumbent and bound as it goes
    (events on ``PROGRESS_TOPIC``, tagged)."""
    return [(i, *_run_watched(tag, i, job, payload)) for i, job, payload in cases]
