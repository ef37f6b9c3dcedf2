"""A linear Pyomo model handed to HiGHS once, then re-solved with new objectives.

Pyomo states the model (variables, integer-coefficient constraints); :class:`HighsModel`
translates it to a ``highspy.Highs`` instance with ``generate_standard_repn`` and keeps
it, so a Dinkelbach iteration only changes objective coefficients.  HiGHS runs with one
thread and without presolve (the models are tiny: presolve costs more than it saves), and
with ``mip_rel_gap = 0``; objectives are integer-valued, so ``mip_abs_gap = 1/2`` makes
"optimal" mean exactly optimal.
"""

from __future__ import annotations

from dataclasses import dataclass

import highspy
import numpy as np
import pyomo.environ as pyo
from pyomo.repn import generate_standard_repn

from .certificate import Status, status_from_highs
from .highs_banner import silence_highs_banner
from .highs_run import run_highs

__all__ = ["MAX_EXACT_COEFFICIENT", "HighsSolve", "HighsModel", "silence_highs_banner"]

MAX_EXACT_COEFFICIENT = 2**53  # doubles hold every integer up to here

_OPTIONS: dict[str, bool | int | float | str] = {
    "output_flag": False,
    "threads": 1,
    "presolve": "off",
    "mip_rel_gap": 0.0,
    "mip_abs_gap": 0.5,
    "random_seed": 0,
    # the feasibility-jump heuristic costs ~8 ms a solve on these 4-variable models
    "mip_heuristic_run_feasibility_jump": False,
}


@dataclass(frozen=True)
class HighsSolve:
    status: Status
    values: dict[str, int]  # integer variable values by Pyomo name
    mip_gap: float
    nodes: int
    seconds: float


class HighsModel:
    """The HiGHS copy of a linear Pyomo model whose variables are all integer."""

    def __init__(self, model: pyo.ConcreteModel):
        silence_highs_banner()
        self.columns = list(model.component_data_objects(pyo.Var, descend_into=True))
        self.index = {id(v): i for i, v in enumerate(self.columns)}
        self.highs = highspy.Highs()
        for key, val in _OPTIONS.items():
            self.highs.setOptionValue(key, val)
        self._add_columns()
        for con in model.component_data_objects(pyo.Constraint, active=True, descend_into=True):
            self._add_row(con)

    def _add_columns(self) -> None:
        inf = highspy.kHighsInf
        lower = [inf * -1 if v.lb is None else float(v.lb) for v in self.columns]
        upper = [inf if v.ub is None else float(v.ub) for v in self.columns]
        count = len(self.columns)
        self.highs.addVars(count, np.array(lower), np.array(upper))
        kinds = [
            highspy.HighsVarType.kInteger if v.is_integer() or v.is_binary() else highspy.HighsVarType.kContinuous
            for v in self.columns
        ]
        self.highs.changeColsIntegrality(count, np.arange(count, dtype=np.int32), np.array(kinds))

    def _add_row(self, con) -> None:
        repn = generate_standard_repn(con.body, compute_values=True)
        if not repn.is_linear():
            raise TypeError(f"constraint {con.name} is not linear")
        inf = highspy.kHighsInf
        shift = float(repn.constant)
        lower = -inf if con.lower is None else float(pyo.value(con.lower)) - shift
        upper = inf if con.upper is None else float(pyo.value(con.upper)) - shift
        idx = np.array([self.index[id(v)] for v in repn.linear_vars], dtype=np.int32)
        coef = np.array([float(c) for c in repn.linear_coefs])
        self.highs.addRow(lower, upper, idx.size, idx, coef)

    def solve(self, costs: dict[str, int], *, time_limit: float) -> HighsSolve:
        """Minimize Σ costs[name]·var (integers, |c| ≤ 2^53) within ``time_limit`` s."""
        names = [v.name for v in self.columns]
        vec = np.array([float(costs.get(name, 0)) for name in names])
        self.highs.changeColsCost(len(names), np.arange(len(names), dtype=np.int32), vec)
        seconds = run_highs(self.highs, time_limit)
        status = status_from_highs(self.highs.getModelStatus())
        info = self.highs.getInfo()
        values = {}
        if status is Status.OPTIMAL:
            sol = self.highs.getSolution().col_value
            values = {name: int(round(x)) for name, x in zip(names, sol)}
        gap = float(info.mip_gap) if np.isfinite(info.mip_gap) else float("inf")
        return HighsSolve(status, values, gap, int(info.mip_node_count), seconds)
