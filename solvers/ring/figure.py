"""Figure 1 of the paper, drawn from exact values: worst-case efficiency η against γ.

- n → ∞ curves are sampled on a grid plus every breakpoint of the exact envelopes (so the
  polyline is the exact piecewise-linear function between samples); a jump (DI and DU at
  γ = 0, where η(0) = 1 but η(0+) = 1/(1+α)) is drawn as a jump: a filled dot at the value
  taken, an open dot at the limit, no line between.
- finite-n curves (``n=``) are step functions of the budget ⌊γn⌋: each step is a
  horizontal segment on [b/n, (b+1)/n) with a filled dot at its left end.
- γ_sat of Theorem 3.4 (SI and DI, ties counted) is marked; the title notes α, n and the
  ties convention, the legend k for SU and DU.
"""

from __future__ import annotations

import io
from dataclasses import dataclass
from fractions import Fraction

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from ..api import curve  # noqa: E402
from .closed_form import saturation  # noqa: E402
from ..errors import InvalidInput  # noqa: E402
from .exact import asymptotic_envelope  # noqa: E402
from ..model import parse_alpha  # noqa: E402

__all__ = ["FORMATS", "MODEL_NAMES", "Series", "asymptotic_series", "figure_series", "finite_series", "render_figure"]

FORMATS = {"png": "image/png", "svg": "image/svg+xml", "pdf": "application/pdf"}
MODEL_NAMES = {
    "SI": "SI: static informed",
    "DI": "DI: dynamic informed",
    "SU": "SU: static uninformed",
    "DU": "DU: dynamic uninformed",
}
_COLORS = {"SI": "#1f77b4", "DI": "#d62728", "SU": "#2ca02c", "DU": "#9467bd"}
_TIES = {"adversary": "ties count (paper's η)", "strict": "unique SSS only"}


def _breakpoints(model: str, alpha: Fraction, ties: str) -> list[Fraction]:
    if model not in ("SI", "DI"):
        return [alpha] if model == "SU" else []
    families = ("SI",) if model == "SI" else ("SI", "DI")
    return [v.cost for f in families for v in asymptotic_envelope(f, alpha, ties).vertices if 0 < v.cost <= 1]


@dataclass(frozen=True)
class Series:
    """One model's curve as drawn: ``points`` (γ, η) exact; ``jump_from`` the value taken at
    γ = 0 when η jumps there (``points`` then start at the limit η(0+)); ``steps`` for
    finite n (each point holds until the next γ)."""

    model: str
    label: str
    points: tuple[tuple[Fraction, Fraction], ...]
    steps: bool = False
    jump_from: Fraction | None = None


def asymptotic_series(model: str, alpha: Fraction, ties: str, k: int, points: int, label: str) -> Series:
    """n → ∞: a grid plus every envelope breakpoint; a jump at γ = 0 found exactly."""
    grid = sorted({Fraction(i, points - 1) for i in range(points)} | set(_breakpoints(model, alpha, ties)))
    c = curve(model, alpha=alpha, gammas=[g for g in grid if 0 <= g <= 1], k=k, ties=ties)
    pts = tuple(zip(c.gammas, c.efficiencies))
    right = curve(model, alpha=alpha, gammas=[Fraction(1, 10**9)], k=k, ties=ties).efficiencies[0]
    zero = _limit_at_zero(model, alpha, k)
    if right < pts[0][1] and zero is not None:
        return Series(model, label, ((Fraction(0), zero),) + pts[1:], jump_from=pts[0][1])
    return Series(model, label, pts)


def _limit_at_zero(model: str, alpha: Fraction, k: int) -> Fraction | None:
    """η(0+) where η jumps at γ = 0: DI (long y-segments cost nothing per agent) and DU."""
    if model == "DI" or (model == "DU" and k * alpha < 1):
        return 1 / (1 + alpha)
    return None


def finite_series(model: str, alpha: Fraction, ties: str, n: int, label: str) -> Series:
    gammas = [Fraction(b, n) for b in range(n + 1)]
    c = curve(model, alpha=alpha, gammas=gammas, n=n, ties=ties)
    return Series(model, label, tuple(zip(c.gammas, c.efficiencies)), steps=True)


def _draw(ax, s: Series) -> None:
    color = _COLORS[s.model]
    xs, ys = [float(g) for g, _ in s.points], [float(e) for _, e in s.points]
    if s.steps:
        ax.hlines(ys, xs, xs[1:] + [1.0], colors=color, label=s.label)
        ax.plot(xs, ys, "o", color=color, markersize=2.5 if len(xs) > 40 else 4)
        return
    ax.plot(xs, ys, color=color, label=s.label)
    if s.jump_from is not None:
        ax.plot([0], [float(s.jump_from)], "o", color=color, markersize=5)
        ax.plot([0], [ys[0]], "o", color=color, markersize=5, markerfacecolor="white")


def _check_models(models) -> list[str]:
    chosen = [str(m).strip().upper() for m in models]
    if not chosen or any(m not in MODEL_NAMES for m in chosen) or len(set(chosen)) != len(chosen):
        raise InvalidInput("models", f"a non-empty subset of {', '.join(MODEL_NAMES)} without repeats, got {models!r}")
    return chosen


def _check_int(field, value, low, high):
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        raise InvalidInput(field, f"must be an integer between {low} and {high}, got {value!r}")


def figure_series(
    *,
    alpha: object,
    models=("SI", "DI", "SU", "DU"),
    n: int | None = None,
    k: int = 1,
    ties: str = "adversary",
    points: int = 201,
) -> list[Series]:
    """Figure 1's data: one exact series per model (SU and DU stay n → ∞ when ``n`` is given)."""
    a = parse_alpha(alpha)
    chosen = _check_models(models)
    _check_int("points", points, 2, 2001)
    out = []
    for model in chosen:
        uninformed = model in ("SU", "DU")
        kk = k if uninformed else 1
        suffix = f", k = {kk}" if uninformed else ""
        if n is not None and not uninformed:
            out.append(finite_series(model, a, ties, n, f"{MODEL_NAMES[model]} (n = {n})"))
        else:
            where = " (n → ∞)" if n is not None else ""
            out.append(asymptotic_series(model, a, ties, kk, points, f"{MODEL_NAMES[model]}{suffix}{where}"))
    return out


def render_figure(
    *,
    alpha: object,
    models=("SI", "DI", "SU", "DU"),
    n: int | None = None,
    k: int = 1,
    ties: str = "adversary",
    points: int = 201,
    width: int = 800,
    height: int = 500,
    fmt: str = "png",
) -> bytes:
    """The figure as ``fmt`` bytes (png, svg or pdf); SU and DU stay n → ∞ when ``n`` is given."""
    a = parse_alpha(alpha)
    chosen = _check_models(models)
    if fmt not in FORMATS:
        raise InvalidInput("format", f"must be one of {', '.join(FORMATS)}, got {fmt!r}")
    _check_int("width", width, 200, 4000)
    _check_int("height", height, 150, 4000)
    series = figure_series(alpha=a, models=chosen, n=n, k=k, ties=ties, points=points)
    dpi = 100
    fig, ax = plt.subplots(figsize=(width / dpi, height / dpi), dpi=dpi)
    try:
        for s in series:
            _draw(ax, s)
        if ties == "adversary":  # Theorem 3.4 is stated with ties counted
            _mark_saturation(ax, a, [m for m in chosen if m in ("SI", "DI")])
        where = "n → ∞" if n is None else f"n = {n}"
        ax.set_title(f"Worst-case efficiency, α = {a} ({where}; ties: {_TIES[ties]})", fontsize=10)
        ax.set_xlabel("γ (fraction of agents influenced)")
        ax.set_ylabel("worst-case efficiency η")
        ax.set_xlim(-0.02, 1.02)
        ax.set_ylim(0, 1.05)
        ax.legend(fontsize=8, loc="lower left")
        buf = io.BytesIO()
        fig.savefig(buf, format=fmt, dpi=dpi)
    finally:
        plt.close(fig)
    return buf.getvalue()


def _mark_saturation(ax, alpha: Fraction, informed: list[str]) -> None:
    if not informed:
        return
    sat = saturation(alpha)
    for model in informed:
        g = sat.gamma_sat_si if model == "SI" else sat.gamma_sat_di
        if g <= 1:
            ax.axvline(float(g), color=_COLORS[model], linestyle=":", linewidth=1)
            ax.annotate(
                f"γ_sat {model} = {g} (Thm 3.4)",
                (float(g), 0.04 if model == "SI" else 0.12),
                fontsize=7,
                color=_COLORS[model],
                xytext=(3, 0),
                textcoords="offset points",
            )
