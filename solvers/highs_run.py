"""Run HiGHS within a time limit measured on the monotonic clock.

HiGHS times itself with ``std::chrono::high_resolution_clock``, which libstdc++ makes the
system clock: a clock step or a paused virtual machine moves it, and HiGHS then stops
"at its time limit" after a fraction of it (seen once in CI: a 1.2 s tree MILP stopped
after 1.25 s of a 60 s limit).  :func:`run_highs` measures the limit with
``time.perf_counter`` and runs HiGHS again, from its incumbent, for what is left.
"""

from __future__ import annotations

import time

import highspy

__all__ = ["run_highs"]

_FEASIBLE = 2  # HiGHS's primal_solution_status for a feasible point


def run_highs(h: highspy.Highs, time_limit: float, *, clock=time.perf_counter) -> float:
    """Run ``h`` for at most ``time_limit`` seconds of monotonic time; the seconds it took.

    HiGHS is run again (with its incumbent as the start) while it reports
    ``time limit`` with more than max(0.1 s, 2 %) of the limit left on ``clock``."""
    start = clock()
    slack = max(0.1, 0.02 * time_limit)
    while True:
        left = time_limit - (clock() - start)
        h.setOptionValue("time_limit", max(float(left), 1e-3))
        h.run()
        if h.getModelStatus() != highspy.HighsModelStatus.kTimeLimit:
            break
        if time_limit - (clock() - start) <= slack:
            break
        if h.getInfo().primal_solution_status == _FEASIBLE:
            h.setSolution(h.getSolution())
    return clock() - start
