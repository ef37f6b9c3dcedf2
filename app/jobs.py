"""The work a solver worker process does: validated primitives in, JSON-ready dicts out.

Routes validate and normalize requests, then send (job name, payload) to a worker
(:mod:`app.pool`); nothing here touches HTTP.
"""

from __future__ import annotations

from solvers import Policy, curve, realize, simulate, validate, worst_case
from solvers.report import curve_json, ring_attack_json, simulation_json, validation_json, worst_case_json

__all__ = ["JOBS", "warm_up"]


def _worst_case(p: dict) -> dict:
    return worst_case_json(worst_case(p.pop("model"), **p))


def _curve(p: dict) -> dict:
    return curve_json(curve(p.pop("model"), **p))


def _realize(p: dict) -> dict:
    return ring_attack_json(realize(p.pop("model"), **p))


def _policy(p: dict) -> Policy:
    return Policy(p["kind"], p["n"], tuple(p["x_adversaries"]), tuple(p["y_adversaries"]), p.get("target"),
                  tuple(p["defend"]), p["random_count"], p.get("budget", 0))


def _validate_graph(p: dict) -> dict:
    return validation_json(validate(alpha=p["alpha"], profile=p["profile"], policy=p["policy"], graph=p["graph"]))


def _attack_figure(p: dict) -> dict:
    from solvers.graph.draw import render_attack
    from solvers.graph.graphs import parse_graph

    g = parse_graph(p["graph"])
    if len(p["profile"]) != g.n:
        from solvers import InvalidInput

        raise InvalidInput("profile", f"expected {g.n} letters x or y (one per agent), got {len(p['profile'])}")
    xs = [g.index(a) for a in p["x_adversaries"]]
    ys = [g.index(a) for a in p["y_adversaries"]]
    return {"data": render_attack(g, p["profile"], xs, ys, title=p["title"], fmt=p["fmt"], width=p["width"],
                                  height=p["height"], protected=[g.index(a) for a in p["protected"]])}


def _simulate_graph(p: dict) -> dict:
    """SI worst case on the graph (half the time) then its simulation, or a given placement."""
    wc = None
    limit = p["time_limit"]
    if "attack" in p:
        wc = worst_case("SI", alpha=p["alpha"], gamma=p["attack"]["gamma"], ties=p["attack"]["ties"],
                        graph=p["graph"], time_limit=max(limit / 2, 0.5))
        policy, limit = wc, limit / 2
    else:
        policy = p["policy"]
    res = simulate(alpha=p["alpha"], beta=p["beta"], graph=p["graph"], policy=policy, steps=p["steps"],
                   replicas=p["replicas"], seed=p["seed"], initial=p["initial"] or "target", time_limit=limit)
    return {"attack": None, "graph_attack": None if wc is None else worst_case_json(wc),
            "simulation": simulation_json(res)}


def _validate(p: dict) -> dict:
    return validation_json(validate(alpha=p["alpha"], profile=p["profile"], policy=_policy(p["policy"])))


def _simulate(p: dict) -> dict:
    attack = None
    if p.get("attack") is not None:
        spec = p["attack"]
        attack = realize(spec["model"], alpha=p["alpha"], gamma=spec["gamma"], n=p["n"], ties=spec["ties"],
                         offensive=spec["offensive"])
        policy = attack
    else:
        policy = _policy(p["policy"])
    initial = p["initial"] or ("random" if attack is not None and attack.model == "DU" else "target")
    res = simulate(alpha=p["alpha"], beta=p["beta"], n=p["n"], policy=policy, steps=p["steps"],
                   replicas=p["replicas"], seed=p["seed"], initial=initial, time_limit=p["time_limit"])
    return {"attack": None if attack is None else ring_attack_json(attack), "graph_attack": None,
            "simulation": simulation_json(res)}


def _protect(p: dict) -> dict:
    from solvers import protect
    from solvers.report import protection_json

    return protection_json(protect(**p))


def _protection_curve(p: dict) -> dict:
    from solvers import protection_curve
    from solvers.report import protection_curve_json

    return protection_curve_json(protection_curve(**p))


def _protection_figure(p: dict) -> dict:
    from solvers import protection_curve
    from solvers.graph.draw import render_protection_curve

    fmt = p.pop("fmt")
    return {"data": render_protection_curve(protection_curve(**p), fmt=fmt)}


def _figure(p: dict) -> dict:
    from solvers.ring.figure import render_figure

    return {"data": render_figure(**p)}


JOBS = {"worst_case": _worst_case, "curve": _curve, "realize": _realize, "validate": _validate,
        "validate_graph": _validate_graph, "simulate": _simulate, "simulate_graph": _simulate_graph, "figure": _figure, "attack_figure": _attack_figure,
        "protect": _protect, "protection_curve": _protection_curve, "protection_figure": _protection_figure}


def warm_up() -> None:
    """Load the compiled kernels and solvers once, so the first request is not the slow one."""
    _worst_case({"model": "SI", "alpha": "3/10", "gamma": "3/5"})
    _worst_case({"model": "DI", "alpha": "3/10", "gamma": "3/5", "n": 10})
    at = realize("DI", alpha="1/2", gamma="3/5", n=6, ties="strict")
    validate(alpha="1/2", profile=at.profile, policy=at.policy)
    simulate(alpha="1/2", beta=1, n=6, policy=at, steps=100)
