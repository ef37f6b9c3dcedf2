"""advcoord solvers: exact worst cases of adversarial influence on log-linear learning.

Pure mathematics: no web framework is imported here.
"""

from .api import Curve, Pattern, WorstCase, curve, worst_case
from .ring.closed_form import Saturation, saturation
from .errors import AdvcoordError, InvalidInput, SolverFailure
from .graph.protect.api import Protection, ProtectionCurve, protect, protection_curve
from .ring.policies import Policy
from .ring.realize import RingAttack, realize
from .ring.simulate import SimulationResult, simulate
from .ring.stability import Validation, validate
from .sweep import SweepOutcome, run_sweep

__all__ = ["SweepOutcome", "run_sweep", 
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
]
