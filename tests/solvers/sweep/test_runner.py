"""Sweeps on Dask: a local cluster that starts and stops cleanly, and an external
scheduler with a worker, started here as subprocesses on 127.0.0.1."""

import os
import socket
import subprocess
import sys
import time

import psutil
import pytest

from solvers import worst_case
from solvers.report import worst_case_json
from solvers.sweep import run_sweep, without_timings

SPEC = {
    "operation": "worst-case",
    "base": {"model": "SI"},
    "grid": {"alpha": ["1/10", "1/2"], "gamma": ["0", "1/5", "3/5"], "n": [None, 10]},
}


def _expected():
    return [
        worst_case_json(worst_case("SI", alpha=a, gamma=g, n=n))
        for a in ("1/10", "1/2")
        for g in ("0", "1/5", "3/5")
        for n in (None, 10)
    ]


def _children() -> set[int]:
    """Live child processes, less multiprocessing's resource tracker (one per interpreter,
    started by the first process pool and kept until the interpreter exits)."""
    return {
        p.pid
        for p in psutil.Process().children(recursive=True)
        if p.status() != psutil.STATUS_ZOMBIE and "resource_tracker" not in " ".join(p.cmdline())
    }


def test_a_local_cluster_sweep_matches_the_library_and_leaves_no_process(tmp_path):
    before = _children()
    out = run_sweep(SPEC, store_path=str(tmp_path / "s.sqlite3"), workers=2)
    assert out.state == "done" and out.total == 12
    assert [without_timings(r["result"]) for r in out.records] == [without_timings(e) for e in _expected()]
    deadline = time.monotonic() + 10
    while _children() - before and time.monotonic() < deadline:
        time.sleep(0.1)
    assert _children() - before == set()


def test_a_local_cluster_without_a_dashboard_takes_no_fixed_port(tmp_path):
    """The scheduler's HTTP routes get a free port, so a server's and a sweep's clusters (or
    anything else on 8787) never collide, and no "port 8787 is already in use" is printed."""
    import warnings

    holder = socket.socket()
    try:
        holder.bind(("", 8787))
        holder.listen()
    except OSError:
        pass  # 8787 is taken already: the same situation
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            spec = {"operation": "worst-case", "cases": [{"model": "SI", "alpha": "1/2", "gamma": "3/5"}]}
            out = run_sweep(spec, store_path=str(tmp_path / "s.sqlite3"), workers=1)
    finally:
        holder.close()
    assert out.state == "done" and not [w for w in caught if "8787" in str(w.message)]


def _port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def external_cluster():
    port = _port()
    dask = [sys.executable, "-m", "distributed.cli.dask_scheduler"]
    scheduler = subprocess.Popen(
        [*dask, "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    worker = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "distributed.cli.dask_worker",
            f"tcp://127.0.0.1:{port}",
            "--nthreads",
            "1",
            "--nworkers",
            "1",
            "--no-dashboard",
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        env={**os.environ},
    )
    try:
        yield f"tcp://127.0.0.1:{port}"
    finally:
        for proc in (worker, scheduler):
            proc.terminate()
        for proc in (worker, scheduler):
            try:
                proc.wait(20)
            except subprocess.TimeoutExpired:
                proc.kill()


def test_a_sweep_runs_on_an_external_scheduler_and_worker(external_cluster, tmp_path):
    from distributed import Client

    with Client(external_cluster, timeout=60) as c:
        c.wait_for_workers(1, timeout=60)
        workers = c.scheduler_info(n_workers=-1)["workers"]
        assert len(workers) == 1
    out = run_sweep(SPEC, store_path=str(tmp_path / "s.sqlite3"), scheduler=external_cluster)
    assert out.state == "done"
    assert [without_timings(r["result"]) for r in out.records] == [without_timings(e) for e in _expected()]
