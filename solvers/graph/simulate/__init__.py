"""Log-linear learning on any graph under a static attack or a policy (compiled kernels),
and its exact stationary law at a finite β on small graphs."""

from ...lazy import lazy_exports

_EXPORTS = {
    "PER_STEP_RATE": ".engine",
    "simulate_on_graph": ".engine",
    "MAX_STATIONARY_AGENTS": ".stationary",
    "StationaryLaw": ".stationary",
    "stationary_law": ".stationary",
}
__all__ = sorted(_EXPORTS)
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
