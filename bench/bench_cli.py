"""Start-up of the ``advcoord`` command line (issue 21): wall time of whole commands, each a
fresh interpreter, median of R runs, beside two baselines in the same run: the bare
interpreter, and loading every solver up front (what ``import solvers`` did before the
lazy imports: Pyomo, numba kernels, HiGHS, networkx, matplotlib, Dask).

Then the server: seconds from starting ``uvicorn app.main:app`` to the first answer of
/healthz (liveness) and of /readyz with 200 (a solver worker warm), median of 3 starts.

Run: .venv/bin/python bench/bench_cli.py [--runs R]   (two Markdown tables).
"""

from __future__ import annotations

import argparse
import os
import platform
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

EAGER = (
    "import solvers.api, solvers.ring.milp, solvers.ring.realize, solvers.ring.simulate, "
    "solvers.ring.stability, solvers.graph.api, solvers.graph.protect.api, solvers.sweep, solvers.ring.figure"
)


def _advcoord(args: str) -> list[str]:
    return [sys.executable, "-m", "solvers.cli", *args.split()]


CASES = [
    ("baseline: python -c pass", [sys.executable, "-c", "pass"]),
    ("baseline: every solver loaded up front", [sys.executable, "-c", EAGER]),
    ("advcoord --help", _advcoord("--help")),
    ("advcoord worst-case --help", _advcoord("worst-case --help")),
    ("ring SI n = 10, γ = 1/2 (finite ILP)", _advcoord("worst-case --model SI --alpha 3/10 --n 10 --gamma 1/2")),
    ("ring SI n → ∞, γ = 1/2 (Pyomo MILP)", _advcoord("worst-case --model SI --alpha 3/10 --gamma 1/2")),
    ("saturation", _advcoord("saturation --alpha 3/10")),
    (
        "graph: Florentine, 3 adversaries",
        _advcoord("worst-case --model SI --alpha 3/10 --budget 3 --family florentine"),
    ),
]


def _seconds(cmd: list[str]) -> float:
    start = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True, env={**os.environ, "PYTHONDONTWRITEBYTECODE": "0"})
    return time.perf_counter() - start


def _status(url: str) -> int | None:
    try:
        with urllib.request.urlopen(url, timeout=1) as r:
            return r.status
    except urllib.error.HTTPError as err:
        return err.code
    except OSError:
        return None


def _server_start() -> tuple[float, float]:
    """(seconds to /healthz, seconds to /readyz 200) of one fresh server."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    env = {**os.environ, "ADVCOORD_JOB_STORE": os.path.join(tempfile.mkdtemp(), "jobs.sqlite3")}
    start = time.perf_counter()
    proc = subprocess.Popen(
        [sys.executable, "-m", "uvicorn", "app.main:app", "--port", str(port)],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        live = ready = None
        while ready is None and time.perf_counter() - start < 120:
            health = _status(f"http://127.0.0.1:{port}/healthz")
            if live is None and health == 200:
                live = time.perf_counter() - start
            if live is not None and _status(f"http://127.0.0.1:{port}/readyz") == 200:
                ready = time.perf_counter() - start
            time.sleep(0.02)
        return live or float("nan"), ready or float("nan")
    finally:
        proc.terminate()
        proc.wait(30)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=7)
    args = parser.parse_args()
    print(
        f"# {platform.machine()}, Python {platform.python_version()}, {os.cpu_count()} cores, "
        f"median of {args.runs} runs (one warm-up run first)\n"
    )
    print("| command | median s | min s | max s |\n|---|---:|---:|---:|")
    for name, cmd in CASES:
        _seconds(cmd)  # bytecode and numba caches written
        times = [_seconds(cmd) for _ in range(args.runs)]
        print(f"| {name} | {statistics.median(times):.3f} | {min(times):.3f} | {max(times):.3f} |")
    starts = [_server_start() for _ in range(3)]
    print("\n| server (uvicorn app.main:app, 2 solver workers) | median s | min s | max s |\n|---|---:|---:|---:|")
    for name, values in (("first /healthz", [s[0] for s in starts]), ("first /readyz 200", [s[1] for s in starts])):
        print(f"| {name} | {statistics.median(values):.2f} | {min(values):.2f} | {max(values):.2f} |")


if __name__ == "__main__":
    main()
