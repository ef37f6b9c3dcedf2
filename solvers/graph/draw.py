"""A picture of an attack on a graph: agents coloured by action at the target, each
adversary drawn as a small node attached to the agent it influences (as in the paper's
figures), with a networkx layout (circular for rings, spring otherwise; seeded)."""

from __future__ import annotations

import io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import networkx as nx  # noqa: E402
import numpy as np  # noqa: E402

from ..errors import InvalidInput  # noqa: E402
from ..ring.figure import FORMATS  # noqa: E402
from .graphs import Graph  # noqa: E402

__all__ = ["MAX_DRAW_AGENTS", "render_attack"]

MAX_DRAW_AGENTS = 5000
_X, _Y = "#1f77b4", "#ff7f0e"


def _layout(graph: Graph) -> np.ndarray:
    g = graph.to_networkx()
    if graph.m == graph.n and (graph.degrees == 2).all() and nx.is_connected(g):
        pos = nx.circular_layout(nx.cycle_graph(list(nx.cycle_basis(g)[0])))
    else:
        pos = nx.spring_layout(g, seed=0, iterations=100 if graph.n <= 500 else 30)
    return np.array([pos[i] for i in range(graph.n)])


def render_attack(graph: Graph, profile: str, x_adversaries, y_adversaries, *, title: str = "", fmt: str = "png",
                  width: int = 800, height: int = 800) -> bytes:
    """The attack as ``fmt`` bytes; adversaries by agent index, ``profile`` in agent order."""
    if graph.n > MAX_DRAW_AGENTS:
        raise InvalidInput("graph", f"pictures are drawn for at most {MAX_DRAW_AGENTS} agents, got {graph.n}")
    if fmt not in FORMATS:
        raise InvalidInput("format", f"must be one of {', '.join(FORMATS)}, got {fmt!r}")
    pos = _layout(graph)
    dpi = 100
    fig, ax = plt.subplots(figsize=(width / dpi, height / dpi), dpi=dpi)
    try:
        seg = pos[graph.edges]
        ax.add_collection(matplotlib.collections.LineCollection(seg, colors="#999999", linewidths=0.8, zorder=1))
        colors = [_X if c == "x" else _Y for c in profile]
        size = max(8, min(200, 40000 / max(graph.n, 1)))
        ax.scatter(pos[:, 0], pos[:, 1], s=size, c=colors, edgecolors="black", linewidths=0.5, zorder=3)
        _adversaries(ax, pos, list(x_adversaries), _X, size)
        _adversaries(ax, pos, list(y_adversaries), _Y, size)
        handles = [plt.Line2D([], [], marker="o", ls="", color=_X, label="agent playing x"),
                   plt.Line2D([], [], marker="o", ls="", color=_Y, label="agent playing y"),
                   plt.Line2D([], [], marker="D", ls="", color=_X, markeredgecolor="black", label="x-adversary"),
                   plt.Line2D([], [], marker="D", ls="", color=_Y, markeredgecolor="black", label="y-adversary")]
        ax.legend(handles=handles, loc="lower left", fontsize=8)
        ax.set_title(title, fontsize=10)
        ax.set_aspect("equal")
        ax.axis("off")
        buf = io.BytesIO()
        fig.savefig(buf, format=fmt, dpi=dpi)
    finally:
        plt.close(fig)
    return buf.getvalue()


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
