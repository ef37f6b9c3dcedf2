"""Log-linear learning on any graph under a static attack (compiled kernels)."""

from ...lazy import lazy_exports

_EXPORTS = {
    "PER_STEP_RATE": ".engine",
    "simulate_on_graph": ".engine",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
