"""Response bodies: the shapes of ``solvers.report`` (the CLI's --json prints the same),
every field described, with an example."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field

__all__ = [
    "RationalOut",
    "Problem",
    "WorstCaseResponse",
    "SaturationResponse",
    "CurveResponse",
    "RingAttackResponse",
    "ValidationResponse",
    "SimulateResponse",
    "Readiness",
    "Health",
]


def _f(description: str, example, **kw):
    return Field(description=description, examples=[example], **kw)


def _d(description: str, **kw):
    """A nested object: described here, its fields carry the examples."""
    return Field(description=description, **kw)


class RationalOut(BaseModel):
    """An exact rational with its float value."""

    exact: str = _f("p/q in lowest terms (an integer prints as p)", "43/65")
    value: float = _f("the nearest double", 0.6615384615384615)


class FieldError(BaseModel):
    field: str = _f("the request field, dotted for nested ones (policy.defend) or indexed (gammas[3])", "alpha")
    message: str = _f("what is wrong with it", "must satisfy 0 <= alpha < 1, got 1")


class Problem(BaseModel):
    """RFC 9457 problem details (application/problem+json)."""

    type: str = _f("always about:blank: the status and title say it all", "about:blank")
    title: str = _f("short summary of the status", "Invalid request")
    status: int = _f("the HTTP status code", 422)
    detail: str = _f("what went wrong, starting with the field's name", "alpha: must satisfy 0 <= alpha < 1, got 1")
    errors: list[FieldError] | None = _f(
        "every invalid field (422)", [{"field": "alpha", "message": "must satisfy 0 <= alpha < 1, got 1"}], default=None
    )


class PatternOut(BaseModel):
    kind: str = _f(
        '"pattern" (an x-segment of lx agents then a y-segment of ly), or a limit: "long-x" / '
        '"long-y" (n → ∞: arbitrarily long segments; finite n: the all-x / all-y ring)',
        "pattern",
    )
    lx: int | None = _f("x-segment length (patterns only)", 4)
    ly: int | None = _f("y-segment length (patterns only)", 9)
    adversaries: int | None = _f("adversaries one occurrence needs (None for an n → ∞ limit)", 6)
    x_adversaries: int | None = _f("of which on the x-segment", 1)
    y_adversaries: int | None = _f("of which on the y-segment", 5)
    cost_per_agent: RationalOut = _f("adversaries per agent this ingredient spends", {"exact": "6/13", "value": 0.4615})
    share: RationalOut | None = _f(
        "n → ∞: the fraction of agents in this ingredient", {"exact": "13/20", "value": 0.65}
    )
    repetitions: int | None = _f("finite n: how many times it occurs around the ring", 3)


class DinkelbachStepOut(BaseModel):
    model_config = ConfigDict(populate_by_name=True)

    lambda_: RationalOut = _f("λ_k, the ratio of the last point", {"exact": "1", "value": 1.0}, alias="lambda")
    F: RationalOut = _f("N − λ_k·D at the point found; 0 ends the loop (proven)", {"exact": "0", "value": 0.0})
    source: str = _f(
        'who found the point: "highs" (the MILP) or "exact" (the exact rational pricing oracle, '
        "which decides every F = 0)",
        "exact",
    )


class RoundOut(BaseModel):
    mu: RationalOut = _f("dual price μ ≥ 0 of the budget row of the master LP", {"exact": "1/2", "value": 0.5})
    pi: RationalOut = _f("dual value π of the convexity row", {"exact": "1", "value": 1.0})
    entering: dict | None = _f("the pattern {lx, ly} added to the master (None in the last round)", {"lx": 4, "ly": 9})
    trace: list[DinkelbachStepOut] = _f("this round's Dinkelbach iterations", [])


class CertificateOut(BaseModel):
    method: str = _f("milp", "milp")
    status: str = _f("optimal, infeasible, time_limit or failed (HiGHS's model status, unknown ones failed)", "optimal")
    message: str = _f("why the status is not optimal, or a remark", "")
    dinkelbach_trace: list[DinkelbachStepOut] = _f("the last round's iterations (the proving one)", [])
    rounds: list[RoundOut] = _f("every column-generation round (n → ∞)", [])
    mip_gap: float | None = _f("largest relative MIP gap HiGHS reported (None: not solved)", 0.0)
    nodes: int = _f("branch-and-bound nodes, all solves", 5)
    solves: int = _f("HiGHS solves", 8)
    build_seconds: float = _f("model building time", 0.004)
    solve_seconds: float = _f("HiGHS time", 0.006)
    cross_check: RationalOut | None = _f("the exact method's efficiency (cross_check=true)", None)
    lower_bound: RationalOut | None = _f(
        "a proven lower bound on the efficiency (equal to it when optimal)", {"exact": "43/65", "value": 0.6615}
    )


class GraphInfoOut(BaseModel):
    name: str = _f("the graph's name (family and parameters, or the file's)", "karate")
    agents: int = _f("number of agents", 34)
    edges: int = _f("number of edges", 78)
    labels: list[int | str] = _f("the agents' labels in agent order (profiles are written in this order)", [0, 1, 2])
    weighted: bool = _f("the edges' weights are part of the game (an x–x edge pays w·(1+α), y–y w)", False)


class GraphAttackOut(BaseModel):
    profile: str = _f("the target (the least-welfare stable state): x or y per agent, in agent order", "xxyy")
    x_adversaries: list[int | str] = _f("agents (labels) with an x-adversary", [])
    y_adversaries: list[int | str] = _f("agents (labels) with a y-adversary", ["c", "d"])
    efficiency: RationalOut = _f("η of this placement, proven by a minimum cut", {"exact": "2/3", "value": 0.6667})
    unique: bool = _f("the target is the unique stochastically stable state", True)


class LabelPlacementOut(BaseModel):
    x_adversaries: list[int | str] = _f("agents (labels) with an x-adversary", [])
    y_adversaries: list[int | str] = _f("agents (labels) with a y-adversary", ["a"])


class DynamicAttackOut(BaseModel):
    profile: str = _f("the target: x or y per agent, in agent order", "yyyy")
    deterministic: bool = _f("one placement per state", False)
    randomized: bool = _f("the search ranged over randomized stationary policies (false: deterministic ones)", True)
    static: bool = _f("no dynamic policy beat the static worst case (the policy is SI's placement everywhere)", False)
    si_efficiency: RationalOut = _f("the static (SI) worst case the search started from", {"exact": "1", "value": 1.0})
    si_proven: bool = _f(
        "si_efficiency is SI's proven worst case (false: SI was not proven in the time given, and si_efficiency "
        "is its best placement's value, an upper bound)",
        True,
    )
    targets_decided: int = _f("targets of lower welfare the search decided", 5)
    cut_rounds: int = _f("master solves of the search", 28)
    table: dict[str, list[LabelPlacementOut]] = _f(
        "every state (profile) → the placements of its support, by label", {"xxxx": [{"y_adversaries": ["a"]}]}
    )


class IntervalOut(BaseModel):
    """Where the worst case lies: [lower, upper], one point when proven."""

    lower: RationalOut | None = _f("a proven lower bound on η (None: none known)", {"exact": "7/13", "value": 0.5385})
    upper: RationalOut = _f(
        "η of the attack shown: an upper bound on the worst case", {"exact": "10/13", "value": 0.7692}
    )


class WorstCaseResponse(BaseModel):
    model: str = _f("adversary class", "SI")
    alpha: RationalOut = _f("α, exact", {"exact": "3/10", "value": 0.3})
    gamma: RationalOut = _f("γ, exact", {"exact": "3/5", "value": 0.6})
    k: int = _f("ring connectivity", 1)
    n: int | None = _f("ring size (None: n → ∞)", None)
    ties: str = _f("tie convention", "adversary")
    method: str = _f(
        "the method that gave the answer: milp, exact (the ring's envelope or dynamic program, a "
        "forest's dynamic program), portfolio (a graph too large for the MILP in its time), "
        "di-search (DI on a graph, not proven), si-placement or ring-aggressive (DI past 16 agents: SI's attack, "
        "or a cycle's aggressive policy, an achieved upper bound) or closed-form (SU, DU)",
        "milp",
    )
    proven: bool = _f(
        "whether efficiency is the worst case; when false (method milp asked for on a ring, or a "
        "graph not solved in its time) efficiency is the best attack found, an upper bound, and the "
        "worst case lies in interval",
        True,
    )
    note: str = _f("why the method differs from the one asked for, or why the answer is not proven", "")
    efficiency: RationalOut = _f(
        "the worst-case efficiency η: the least W/W_opt the adversary can force",
        {"exact": "43/65", "value": 0.6615384615384615},
    )
    lower_bound: RationalOut | None = _f(
        "a proven lower bound on η (η itself when proven)", {"exact": "43/65", "value": 0.6615}
    )
    interval: IntervalOut = _f(
        "[lower_bound, efficiency]: the worst case lies in it (one point when proven)",
        {"lower": {"exact": "43/65", "value": 0.6615}, "upper": {"exact": "43/65", "value": 0.6615}},
    )
    policy: str = _f(
        "how the adversary acts: static, aggressive (Definition 3), frontier, su-arrangement, random-uninformed, none",
        "static",
    )
    budget: int | None = _f("finite n: ⌊γn⌋ adversaries", None)
    offensive: str = _f("counted or free (DI on a ring)", "counted")
    adversaries_per_agent: RationalOut = _f(
        "adversaries spent per agent (finite n: adversaries_used / n)", {"exact": "3/5", "value": 0.6}
    )
    adversaries_used: int | None = _f("finite n: adversaries used, offensive included (None for n → ∞)", None)
    offensive_adversaries: int = _f("finite DI aggressive: Definition 3's offensive adversary, not in the patterns", 0)
    patterns: list[PatternOut] = _f("the worst profile's ingredients", [])
    certificate: CertificateOut | None = _d("the MILP's evidence (whenever the MILP ran)")
    graph: GraphInfoOut | None = _d("on a graph: its name, size and agent labels")
    attack: GraphAttackOut | None = _d("on a graph: the attack (target profile and adversaries by label)")
    protected: list[str | int] | None = _f(
        "on a graph: the protected agents of the request (labels), if any", ["Medici"], default=None
    )
    dynamic: DynamicAttackOut | None = _d("DI on a graph: the policy found, state by state, and its target")


class SaturationResponse(BaseModel):
    alpha: RationalOut = _f("α, exact", {"exact": "1/2", "value": 0.5})
    ell_star: int = _f("ℓ* = ⌈(2+α)/(1−α)⌉, the shortest y-segment that can be held", 5)
    value: RationalOut = _f("the saturation efficiency (ℓ*+α)/((1+α)(ℓ*+2))", {"exact": "11/21", "value": 0.5238})
    gamma_sat_si: RationalOut = _f("least γ at which SI reaches it", {"exact": "6/7", "value": 0.857})
    gamma_sat_di: RationalOut = _f(
        "least γ at which DI reaches it (4/7 at α = 1/2: see docs/model.md)", {"exact": "4/7", "value": 0.571}
    )


class CurvePoint(BaseModel):
    gamma: RationalOut = _f("γ, exact", {"exact": "1/2", "value": 0.5})
    efficiency: RationalOut = _f("worst-case η at γ", {"exact": "2/3", "value": 0.6667})
    proven: bool = _f("false only for a milp point that did not prove optimality", True)


class CurveResponse(BaseModel):
    model: str = _f("adversary class", "SI")
    alpha: RationalOut = _f("α, exact", {"exact": "1/2", "value": 0.5})
    k: int = _f("ring connectivity", 1)
    n: int | None = _f("ring size (None: n → ∞)", None)
    ties: str = _f("tie convention", "adversary")
    method: str = _f("method used for every point", "exact")
    points: list[CurvePoint] = _f("one per γ, in the order asked", [])


class PolicyOut(BaseModel):
    kind: str = _f("static, aggressive, frontier, aggressive-all-y or random-uninformed", "aggressive")
    n: int = _f("ring size", 10)
    x_adversaries: list[int] = _f("static: agents with an x-adversary", [])
    y_adversaries: list[int] = _f("static: agents with a y-adversary; random-uninformed: the fixed set", [])
    target: str | None = _f("the profile a dynamic policy aims at", "xxyyyyyyyy")
    defend: list[bool] = _f("aggressive: one flag per target segment", [True, False])
    random_count: int = _f("random-uninformed: adversaries drawn each step", 0)
    budget: int = _f("adversaries the policy needs", 5)


class PlacementOut(BaseModel):
    x_adversaries: list[int] = _f("agents with an x-adversary when the ring is at the target", [0, 1])
    y_adversaries: list[int] = _f("agents with a y-adversary when the ring is at the target", [2, 9])


class RingAttackResponse(BaseModel):
    model: str = _f("adversary class", "DI")
    alpha: RationalOut = _f("α, exact", {"exact": "1/2", "value": 0.5})
    gamma: RationalOut = _f("γ, exact", {"exact": "3/5", "value": 0.6})
    n: int = _f("ring size", 10)
    ties: str = _f("tie convention", "strict")
    offensive: str = _f("counted or free (DI)", "counted")
    profile: str = _f("the target: the worst case's patterns laid out in their order from agent 0", "xxyyyyyyyy")
    placement_at_target: PlacementOut = _f(
        "where the policy's adversaries sit when the ring is at the target "
        "(a snapshot for a dynamic policy; validate and simulate take the "
        "policy, not this)",
        {"x_adversaries": [0, 1], "y_adversaries": [2, 9]},
    )
    policy: PolicyOut = _d("the policy to pass to /v1/validate or /v1/simulate")
    budget: int = _f("⌊γn⌋", 6)
    adversaries_used: int = _f("adversaries the attack uses (DI offensive free: up to budget + 1)", 5)
    efficiency: RationalOut = _f("exact η of the attack on this ring", {"exact": "17/30", "value": 0.5667})


class ValidationResponse(BaseModel):
    method: str = _f(
        "potential-dp (static placements on a ring, any n), resistance-trees (dynamic policies: rings "
        "n ≤ 14, DI tables on graphs of ≤ 16 agents) or min-cut (static placements on a graph)",
        "resistance-trees",
    )
    efficiency: RationalOut = _f(
        "η: least efficiency over the stochastically stable states", {"exact": "17/30", "value": 0.5667}
    )
    target_stable: bool = _f("the profile is stochastically stable", True)
    target_unique: bool = _f("... and the only stochastically stable state", True)
    stable_states: int | None = _f("number of stochastically stable states (null: too many to count)", 1)
    worst_profile: str = _f("a stable state of least welfare", "xxyyyyyyyy")


class TraceWindowOut(BaseModel):
    start: int = _f("the window holds steps start < t ≤ end of every replica", 0)
    end: int = _f("its last step", 10000)
    efficiency: float = _f("mean W_t/W_opt over the window, averaged over the replicas", 0.5667)


class SimulationOut(BaseModel):
    mean_efficiency: float = _f("mean W/W_opt over time and replicas", 0.5667)
    stderr: float | None = _f("standard error over replicas (None for one replica)", 0.0001)
    time_at_target: float | None = _f("fraction of steps spent in the target profile", 0.999)
    steps_per_second: float = _f("revision steps simulated per second, steps skipped exactly included", 4.1e10)
    flips_per_second: float = _f("action changes per second (the kernel's real work)", 2.0e7)
    flips: int = _f("action changes, all replicas", 12)
    steps: int = _f("steps per replica", 1000000)
    replicas: int = _f("replicas", 30)
    beta: float = _f("β", 25.0)
    seed: int = _f("seed of replica 0", 0)
    lanes: int = _f("chains bit-packed per replica (1: one chain)", 1)
    replica_means: list[float] = _f("each replica's mean efficiency", [0.5667])
    trace: list[TraceWindowOut] | None = _f("the efficiency over time (when trace > 0 was asked)", None)


class SimulateResponse(BaseModel):
    attack: RingAttackResponse | None = _d("the realized attack (when asked by attack, on a ring)")
    graph_attack: "WorstCaseResponse | None" = _d("on a graph with attack: the SI worst case simulated")
    simulation: SimulationOut = _d("the simulation's statistics")


SimulateResponse.model_rebuild()


class Readiness(BaseModel):
    status: str = _f("ready", "ready")
    workers: int = _f("solver worker processes running", 2)
    waiting: int = _f("requests waiting for a worker", 0)


class Health(BaseModel):
    model_config = ConfigDict(extra="forbid")
    status: str = _f("ok while the process serves requests", "ok")
