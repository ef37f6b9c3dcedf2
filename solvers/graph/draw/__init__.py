"""Drawing graphs: positions (layout) and pictures of attacks and of the price of protection."""

from ...lazy import lazy_exports

_EXPORTS = {
    "MAX_DRAW_AGENTS": ".layout",
    "SMALL_GRAPH": ".layout",
    "layout": ".layout",
    "render_attack": ".pictures",
    "render_protection_curve": ".pictures",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
