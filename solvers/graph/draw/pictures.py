"""A picture of an attack on a graph: agents coloured by action at the target, each
adversary drawn as a small node attached to the agent it influences (as in the paper's
figures), at :func:`solvers.graph.draw.layout.layout`'s positions (a circle for a ring,
Fruchterman–Reingold otherwise; seeded)."""

from __future__ import annotations

import io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ...errors import InvalidInput  # noqa: E402
from ...ring.figure import FORMATS  # noqa: E402
from ..read.graphs import Graph  # noqa: E402
from .layout import MAX_DRAW_AGENTS, layout  # noqa: E402

__all__ = [
    "MAX_DRAW_AGENTS",
    "MAX_LABELLED_AGENTS",
    "edge_widths",
    "layout",
    "render_attack",
    "render_protection_curve",
]
_X, _Y, _PROTECTED = "#1f77b4", "#ff7f0e", "#2ca02c"


def edge_widths(graph: Graph) -> np.ndarray | float:
    """Line widths: 0.8 unweighted; weighted, 0.8 × w_e / (mean weight), within [0.3, 5]."""
    if not graph.weighted:
        return 0.8
    r = graph.edge_weights.astype(float)
    return np.clip(0.8 * r / r.mean(), 0.3, 5.0)


MAX_LABELLED_AGENTS = 500  # more labels than this would cover the drawing


def render_attack(
    graph: Graph,
    profile: str,
    x_adversaries,
    y_adversaries,
    *,
    title: str = "",
    fmt: str = "png",
    width: int = 800,
    height: int = 800,
    protected=(),
    labels: bool = False,
) -> bytes:
    """The attack as ``fmt`` bytes; adversaries and ``protected`` agents by agent index (the
    protected ones ringed in green), ``profile`` in agent order; ``labels`` writes each
    agent's label beside it (at most 500 agents).  The legend sits in a strip below the
    drawing, so it covers no agent."""
    if fmt not in FORMATS:
        raise InvalidInput("format", f"must be one of {', '.join(FORMATS)}, got {fmt!r}")
    if labels and graph.n > MAX_LABELLED_AGENTS:
        raise InvalidInput(
            "labels", f"labels are drawn for at most {MAX_LABELLED_AGENTS} agents, the graph has {graph.n}"
        )
    pos = layout(graph)
    dpi = 100
    fig = plt.figure(figsize=(width / dpi, height / dpi), dpi=dpi)
    entries = 5 if len(protected) else 4
    columns = max(1, min(entries, width // 140))
    strip = min(0.3, (16 + 18 * -(-entries // columns)) / height)  # the legend's rows, in figure height
    ax = fig.add_axes((0.02, strip, 0.96, 0.94 - strip))
    try:
        seg = pos[graph.edges]
        ax.add_collection(
            matplotlib.collections.LineCollection(seg, colors="#999999", linewidths=edge_widths(graph), zorder=1)
        )
        colors = [_X if c == "x" else _Y for c in profile]
        size = max(8, min(200, 40000 / max(graph.n, 1)))
        ax.scatter(pos[:, 0], pos[:, 1], s=size, c=colors, edgecolors="black", linewidths=0.5, zorder=3)
        _adversaries(ax, pos, list(x_adversaries), _X, size)
        _adversaries(ax, pos, list(y_adversaries), _Y, size)
        if len(protected):
            pts = pos[list(protected)]
            ax.scatter(
                pts[:, 0], pts[:, 1], s=size * 3.2, facecolors="none", edgecolors=_PROTECTED, linewidths=2.2, zorder=2
            )
        if labels:
            _labels(ax, graph, pos)
        fig.legend(
            handles=_legend_handles(bool(len(protected))),
            loc="lower center",
            ncol=columns,
            fontsize=8,
            frameon=False,
            bbox_to_anchor=(0.5, 0.0),
            handletextpad=0.3,
            columnspacing=1.2,
        )
        ax.set_title(title, fontsize=10)
        ax.set_aspect("equal")
        ax.axis("off")
        buf = io.BytesIO()
        with matplotlib.rc_context({"svg.fonttype": "none"}):  # SVG text stays text (searchable, smaller)
            fig.savefig(buf, format=fmt, dpi=dpi)
    finally:
        plt.close(fig)
    return buf.getvalue()


def _legend_handles(protected: bool) -> list:
    """The legend's entries: the two actions, the two kinds of adversary and (``protected``)
    the ring of a protected agent."""
    handles = [
        plt.Line2D([], [], marker="o", ls="", color=_X, label="agent playing x"),
        plt.Line2D([], [], marker="o", ls="", color=_Y, label="agent playing y"),
        plt.Line2D([], [], marker="D", ls="", color=_X, markeredgecolor="black", label="x-adversary"),
        plt.Line2D([], [], marker="D", ls="", color=_Y, markeredgecolor="black", label="y-adversary"),
    ]
    if protected:
        handles.append(
            plt.Line2D(
                [],
                [],
                marker="o",
                ls="",
                markerfacecolor="none",
                markeredgecolor=_PROTECTED,
                markeredgewidth=2,
                label="protected agent",
            )
        )
    return handles


def _labels(ax, graph: Graph, pos: np.ndarray) -> None:
    """Each agent's label (its text form), just above and right of it."""
    from ..read.graphs import label_text

    spread = np.ptp(pos, axis=0).max() or 1.0
    size = max(5, min(9, 900 / max(graph.n, 1)))
    texts = [str(label_text(lab)) for lab in graph.labels]
    # room on the right for the labels of the rightmost agents (about 0.6 em a character,
    # in a drawing about 600 points wide): they were cut at the edge
    longest = max((len(t) for t, x in zip(texts, pos[:, 0]) if x > pos[:, 0].max() - 0.3 * spread), default=0)
    right = min(0.4, 0.6 * size * longest / 600 + 0.03)
    left, now = ax.get_xlim()  # what the agents and the adversaries' markers need
    ax.set_xlim(left, max(now, pos[:, 0].max() + right * spread))
    for (x, y), text in zip(pos, texts):
        ax.annotate(
            text,
            (x, y),
            xytext=(x + 0.022 * spread, y + 0.022 * spread),
            fontsize=size,
            zorder=5,
            color="#222222",
        )


def _adversaries(ax, pos, agents, color, size):
    if not agents:
        return
    centre = pos.mean(axis=0)
    spread = np.ptp(pos, axis=0).max() or 1.0
    out = pos[agents] - centre
    norm = np.linalg.norm(out, axis=1, keepdims=True)
    out = np.where(norm > 1e-9, out / np.maximum(norm, 1e-9), np.array([[0.0, 1.0]]))
    tip = pos[agents] + 0.045 * spread * out
    for a, b in zip(pos[agents], tip):
        ax.plot([a[0], b[0]], [a[1], b[1]], color="black", linewidth=0.8, zorder=2)
    ax.scatter(tip[:, 0], tip[:, 1], s=size * 0.6, marker="D", c=color, edgecolors="black", linewidths=0.8, zorder=4)


def render_protection_curve(curve, *, fmt: str = "png", width: int = 800, height: int = 500) -> bytes:
    """V(K) against K (a :class:`~solvers.graph.protect.api.ProtectionCurve`), with V(0) and
    1 marked; an unproven K is drawn as its interval [lower, upper] bound."""
    if fmt not in FORMATS:
        raise InvalidInput("format", f"must be one of {', '.join(FORMATS)}, got {fmt!r}")
    steps = curve.steps
    ks = [s.protect for s in steps]
    dpi = 100
    fig, ax = plt.subplots(figsize=(width / dpi, height / dpi), dpi=dpi)
    try:
        ax.axhline(1.0, color="#999999", ls="--", lw=1, label="η = 1 (no attack succeeds)")
        ax.axhline(
            float(steps[0].unprotected),
            color=_Y,
            ls=":",
            lw=1.2,
            label=f"V(0) = {steps[0].unprotected} (nobody protected)",
        )
        ax.step(ks, [float(s.efficiency) for s in steps], where="post", color=_X, lw=1.5)
        proven = [s for s in steps if s.proven]
        ax.plot([s.protect for s in proven], [float(s.efficiency) for s in proven], "o", color=_X, label="V(K), proven")
        for s in steps:
            if not s.proven:
                ax.vlines(s.protect, float(s.efficiency), float(s.upper_bound), color="red", lw=2)
                ax.plot([s.protect], [float(s.efficiency)], "v", color="red")
        if any(not s.proven for s in steps):
            ax.plot([], [], "v", color="red", label="not proven: [lower, upper] bound")
        first = steps[0]
        ax.set_title(
            f"{first.graph.name}: α = {first.alpha}, {first.budget} adversaries, ties = {first.ties}", fontsize=10
        )
        ax.set_xlabel("K, agents protected")
        ax.set_ylabel("worst-case efficiency V(K)")
        ax.set_xticks(ks)
        low = min(float(s.efficiency) for s in steps)
        ax.set_ylim(low - 0.25 * (1.0 - low) - 0.01, 1.0 + 0.05 * (1.0 - low) + 0.005)
        ax.legend(loc="center right", fontsize=8)
        ax.grid(alpha=0.3)
        buf = io.BytesIO()
        fig.savefig(buf, format=fmt, dpi=dpi)
    finally:
        plt.close(fig)
    return buf.getvalue()
