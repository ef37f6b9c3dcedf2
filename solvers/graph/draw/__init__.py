"""Drawing graphs: positions (layout), pictures of attacks, of the price of
protection and of the four adversary classes compared."""

from ...lazy import lazy_exports

_EXPORTS = {
    "MAX_DRAW_AGENTS": ".layout",
    "SMALL_GRAPH": ".layout",
    "layout": ".layout",
    "render_attack": ".pictures",
    "render_comparison": ".comparison_figure",
    "render_protection_curve": ".pictures",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
