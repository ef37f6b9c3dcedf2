"""Start-up of the ``advcoord`` command line (issue 21): wall time of whole commands, each a
fresh interpreter, median of R runs, beside two baselines in the same run: the bare
interpreter, and loading every solver up front (what ``import solvers`` did before the
lazy imports: Pyomo, numba kernels, HiGHS, networkx, matplotlib, Dask).

Run: .venv/bin/python bench/bench_cli.py [--runs R]   (a Markdown table).
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import subprocess
import sys
import time

EAGER = ("import solvers.api, solvers.ring.milp, solvers.ring.realize, solvers.ring.simulate, "
         "solvers.ring.stability, solvers.graph.api, solvers.graph.protect.api, solvers.sweep, solvers.ring.figure")

CASES = [
    ("baseline: python -c pass", [sys.executable, "-c", "pass"]),
    ("baseline: every solver loaded up front", [sys.executable, "-c", EAGER]),
    ("advcoord --help", [sys.executable, "-m", "solvers.cli", "--help"]),
    ("advcoord worst-case --help", [sys.executable, "-m", "solvers.cli", "worst-case", "--help"]),
    ("ring SI n = 10, γ = 1/2 (finite ILP)",
     [sys.executable, "-m", "solvers.cli", "worst-case", "--model", "SI", "--alpha", "3/10", "--n", "10",
      "--gamma", "1/2"]),
    ("ring SI n → ∞, γ = 1/2 (Pyomo MILP)",
     [sys.executable, "-m", "solvers.cli", "worst-case", "--model", "SI", "--alpha", "3/10", "--gamma", "1/2"]),
    ("saturation", [sys.executable, "-m", "solvers.cli", "saturation", "--alpha", "3/10"]),
    ("graph: Florentine, 3 adversaries",
     [sys.executable, "-m", "solvers.cli", "worst-case", "--model", "SI", "--alpha", "3/10", "--budget", "3",
      "--family", "florentine"]),
]


def _seconds(cmd: list[str]) -> float:
    start = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True, env={**os.environ, "PYTHONDONTWRITEBYTECODE": "0"})
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=7)
    args = parser.parse_args()
    print(f"# {platform.machine()}, Python {platform.python_version()}, {os.cpu_count()} cores, "
          f"median of {args.runs} runs (one warm-up run first)\n")
    print("| command | median s | min s | max s |\n|---|---:|---:|---:|")
    for name, cmd in CASES:
        _seconds(cmd)  # bytecode and numba caches written
        times = [_seconds(cmd) for _ in range(args.runs)]
        print(f"| {name} | {statistics.median(times):.3f} | {min(times):.3f} | {max(times):.3f} |")


if __name__ == "__main__":
    main()
