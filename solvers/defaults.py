"""Limits and defaults shared by the solvers and their front-ends, in a module that imports
nothing, so the command line can show them without loading a solver."""

__all__ = ["DEFAULT_COMPARE_POINTS", "DEFAULT_TIME_LIMIT", "MAX_CURVE_POINTS", "MAX_TIME_LIMIT"]

DEFAULT_TIME_LIMIT = 10.0  # seconds for a ring MILP solve, or a graph's whole search
MAX_CURVE_POINTS = 10_001
MAX_TIME_LIMIT = 600.0
DEFAULT_COMPARE_POINTS = 11  # budgets of a comparison of the four classes when none are given
