"""The paper's Table 1, recomputed: simulated mean ± stderr beside the exact values.

For each model (SI, DI, SU, DU), α ∈ {0.3, 0.5, 0.7} and n ∈ {10, 20, 30}: the attack is
realized on the n-ring (:func:`solvers.ring.realize`), simulated from its target (DU: from a
random profile, as in the paper), and shown with its exact η on that ring and the n → ∞
bound of ``worst_case``.  ``PAPER`` holds the paper's printed values (γ = 0.6) for
comparison.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction

from ..api import worst_case
from ..model import parse_gamma
from .realize import realize
from .simulate import SimulationResult, simulate

__all__ = ["MODELS", "ALPHAS", "SIZES", "PAPER", "Cell", "table1", "render_table1"]

MODELS = ("SI", "DI", "SU", "DU")
ALPHAS = (Fraction(3, 10), Fraction(1, 2), Fraction(7, 10))
SIZES = (10, 20, 30)
# Table 1 of the paper (γ = 0.6, β = 25, 30 repetitions of 10^6 steps): rows n = 10, 20, 30, bound.
PAPER = {
    "SI": ((0.6846, 0.6667, 1), (0.6730, 0.6500, 0.6529), (0.6692, 0.6444, 0.6588), (0.6615, 0.6400, 0.6470)),
    "DI": ((0.6384, 0.5666, 0.5882), (0.5730, 0.5666, 0.5500), (0.5948, 0.5666, 0.5373), (0.5692, 0.5416, 0.5245)),
    "SU": ((0.7751, 0.6744, 1), (0.7993, 0.8121, 1), (0.8371, 0.8503, 1), (0.6615, 0.6400, 0.6470)),
    "DU": ((0.7999, 0.7222, 0.6294), (0.7769, 0.6777, 0.5882), (0.7692, 0.6777, 0.5883), (0.7692, 0.6666, 0.5882)),
}


PAPER_TOLERANCE = 1e-4  # the paper prints 4 decimals (truncated or rounded)


@dataclass(frozen=True)
class Cell:
    model: str
    alpha: Fraction
    n: int
    simulated: SimulationResult
    exact: Fraction  # η of the realized attack on this ring (= finite worst case for SI, DI)
    bound: Fraction  # n → ∞ worst case
    paper: float | None
    exact_free: Fraction | None = None  # DI: η with the offensive adversary not counted

    @property
    def reproduces(self) -> tuple[str, ...]:
        """The budget conventions whose exact value equals the paper's cell to 4 decimals:
        "counted" (⌊γn⌋ adversaries in all) and, for DI, "free" (one more, offensive)."""
        if self.paper is None:
            return ()
        out = [
            name
            for name, value in (("counted", self.exact), ("free", self.exact_free))
            if value is not None and abs(float(value) - self.paper) < PAPER_TOLERANCE
        ]
        return tuple(out)


def table1(
    *,
    gamma: object = "0.6",
    replicas: int = 30,
    steps: int = 10**6,
    beta: float = 25,
    ties: str = "strict",
    seed: int = 0,
    progress: Callable[[int, int, str], None] | None = None,
) -> list[Cell]:
    """All 36 cells, in the order model, α, n."""
    cells: list[Cell] = []
    total = len(MODELS) * len(ALPHAS) * len(SIZES)
    gamma = parse_gamma(gamma)
    paper_gamma = gamma == Fraction(3, 5)
    for model in MODELS:
        for ai, alpha in enumerate(ALPHAS):
            bound = worst_case(model, alpha=alpha, gamma=gamma, ties=ties).efficiency
            for ni, n in enumerate(SIZES):
                if progress:
                    progress(len(cells), total, f"{model} α={alpha} n={n}")
                attack = realize(model, alpha=alpha, gamma=gamma, n=n, ties=ties)
                sim = simulate(
                    alpha=alpha,
                    beta=beta,
                    n=n,
                    policy=attack,
                    steps=steps,
                    replicas=replicas,
                    seed=seed,
                    initial="random" if model == "DU" else "target",
                )
                paper = PAPER[model][ni][ai] if paper_gamma else None
                free = (
                    worst_case(
                        "DI", alpha=alpha, gamma=gamma, n=n, ties=ties, offensive="free", method="exact"
                    ).efficiency
                    if model == "DI"
                    else None
                )
                cells.append(Cell(model, alpha, n, sim, attack.efficiency, bound, paper, free))
    if progress:
        progress(total, total, "done")
    return cells


def render_table1(cells: list[Cell], args) -> str:
    """Text layout: one block per model, rows n, columns α: simulated ± se | exact [paper]."""
    lines = [
        f"Table 1: γ = {args.gamma}, β = {args.beta:g}, {args.replicas} × {args.steps} steps, ties = {args.ties}",
        "cell: simulated mean ± stderr | exact η on the ring [paper, = the convention that reproduces it:",
        "      c = offensive adversary counted in ⌊γn⌋, f = not counted (DI); ≠ neither]",
    ]
    for model in MODELS:
        lines.append(f"\n{model:<4}" + "".join(f"{'α = ' + str(float(a)):^38}" for a in ALPHAS))
        rows = [c for c in cells if c.model == model]
        for n in SIZES:
            row = [c for c in rows if c.n == n]
            lines.append(f"n={n:<3}" + "".join(_cell_text(c) for c in row))
        bounds = [next(c for c in rows if c.alpha == a) for a in ALPHAS]
        lines.append("bound" + "".join(f"{float(c.bound):^38.4f}" for c in bounds))
    return "\n".join(lines)


def _cell_text(c: Cell) -> str:
    se = c.simulated.stderr or 0.0
    mark = "".join(name[0] for name in c.reproduces) or "≠"
    paper = "" if c.paper is None else f" [{c.paper:.4f} ={mark}]" if c.reproduces else f" [{c.paper:.4f} ≠]"
    return f"{c.simulated.mean_efficiency:.4f}±{se:.4f} | {float(c.exact):.4f}{paper}".center(38)
