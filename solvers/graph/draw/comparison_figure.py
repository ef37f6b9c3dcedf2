"""The four adversary classes on one graph against γ (a :class:`~solvers.graph.comparison.Comparison`)."""

from __future__ import annotations

import io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from ...errors import InvalidInput  # noqa: E402
from ...ring.figure import FORMATS  # noqa: E402

__all__ = ["render_comparison"]

# (field, label, colour, line style, marker): informed green and blue, uninformed red and orange
_CLASSES = [
    ("di", "DI: informed, dynamic (worst case)", "#1f77b4", "--", "s"),
    ("si", "SI: informed, static (worst case)", "#2ca02c", "-", "o"),
    ("su", "SU: uninformed, static (mean over draws)", "#d62728", ":", "^"),
    ("du", "DU: uninformed, dynamic (mean over draws)", "#ff7f0e", "-.", "v"),
]
_OFFSET = {"di": 0.006, "si": 0.0, "su": -0.006, "du": 0.003}  # γ shift of a class's interval bars


def _draw_class(ax, points, field: str, label: str, colour: str, style: str, marker: str) -> bool:
    """The class's line, its confidence intervals and, for a worst case not proven, its
    interval [lower, found] in red; whether any such interval was drawn."""
    shown = [(p, getattr(p, field)) for p in points if getattr(p, field).efficiency is not None]
    if not shown:
        return False
    xs = [float(p.gamma) for p, _ in shown]
    ys = [float(v.efficiency) for _, v in shown]
    if field in ("si", "di") and not all(v.proven for _, v in shown):
        label = label.replace("(worst case)", "(worst case; the value found where not proven)")
    ax.plot(
        xs, ys, style, color=colour, lw=1.5, marker=marker, ms=5, mfc="none" if field == "di" else colour, label=label
    )
    unproven = False
    for (p, v), y in zip(shown, ys):
        x = float(p.gamma) + _OFFSET[field]
        if v.interval is not None and not v.proven:
            ax.vlines(x, v.interval[0], v.interval[1], color=colour, lw=4, alpha=0.35)
        if field in ("si", "di") and not v.proven and v.lower is not None:
            ax.vlines(x, float(v.lower), y, color="red", lw=1.5, alpha=0.7)
            unproven = True
    return unproven


def render_comparison(c, *, fmt: str = "png", width: int = 900, height: int = 540) -> bytes:
    """SI, DI, SU and DU against γ; an unproven worst case as its interval [lower, found]
    (red), the uninformed means with their confidence intervals (thick, pale), and each
    crossing of SI and DU shaded."""
    if fmt not in FORMATS:
        raise InvalidInput("format", f"must be one of {', '.join(FORMATS)}, got {fmt!r}")
    dpi = 100
    fig, ax = plt.subplots(figsize=(width / dpi, height / dpi), dpi=dpi)
    try:
        unproven = [_draw_class(ax, c.points, *cls) for cls in _CLASSES]
        if any(unproven):
            ax.plot([], [], "|", color="red", ms=10, label="a worst case not proven: [lower bound, found]")
        for before, after in c.crossings:
            ax.axvspan(float(before), float(after), color="#999999", alpha=0.2)
        if c.crossings:
            ax.plot([], [], "s", color="#999999", alpha=0.4, label="SI and DU cross (the order changes)")
        ax.set_title(f"{c.graph.name}: α = {c.alpha}, ties = {c.ties} — information or sophistication?", fontsize=10)
        ax.set_xlabel("γ, the fraction of agents the adversary controls")
        ax.set_ylabel("efficiency η")
        ax.set_xlim(-0.02, 1.02)
        ax.legend(loc="best", fontsize=8, framealpha=0.85)
        ax.grid(alpha=0.3)
        buf = io.BytesIO()
        fig.savefig(buf, format=fmt, dpi=dpi)
    finally:
        plt.close(fig)
    return buf.getvalue()
