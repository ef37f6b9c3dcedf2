"""advcoord solvers: exact worst cases of adversarial influence on log-linear learning.

Pure mathematics: no web framework is imported here.  The public names are loaded on
first use (:mod:`solvers.lazy`), so ``import solvers`` does not start HiGHS, Pyomo or the
numba kernels.
"""

from .errors import AdvcoordError, InvalidInput, SolverFailure
from .lazy import lazy_exports

__all__ = [
    "AdvcoordError",
    "InvalidInput",
    "SolverFailure",
    "Pattern",
    "WorstCase",
    "Curve",
    "Saturation",
    "worst_case",
    "curve",
    "saturation",
    "Policy",
    "RingAttack",
    "realize",
    "Validation",
    "validate",
    "SimulationResult",
    "simulate",
    "Protection",
    "ProtectionCurve",
    "protect",
    "protection_curve",
    "SweepOutcome",
    "run_sweep",
    "Uninformed",
    "uninformed",
    "Comparison",
    "compare",
]

_EXPORTS = {
    **dict.fromkeys(["Curve", "Pattern", "WorstCase", "curve", "worst_case"], ".api"),
    **dict.fromkeys(["Saturation", "saturation"], ".ring.closed_form"),
    **dict.fromkeys(["Protection", "ProtectionCurve", "protect", "protection_curve"], ".graph.protect.api"),
    **dict.fromkeys(["Uninformed", "uninformed"], ".graph.uninformed.api"),
    **dict.fromkeys(["Comparison", "compare"], ".graph.comparison"),
    "Policy": ".ring.policies",
    **dict.fromkeys(["RingAttack", "realize"], ".ring.realize"),
    **dict.fromkeys(["SimulationResult", "simulate"], ".ring.simulate"),
    **dict.fromkeys(["Validation", "validate"], ".ring.stability"),
    **dict.fromkeys(["SweepOutcome", "run_sweep"], ".sweep"),
}
__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
