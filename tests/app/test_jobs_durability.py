"""A job survives its server being killed with SIGKILL: restarted on the same store, it
completes with every result present exactly once."""

import json
import os
import signal
import socket
import sqlite3
import subprocess
import sys
import time
import urllib.request


CASES = 12


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _server(store, port):
    env = {
        **os.environ,
        "ADVCOORD_JOB_STORE": str(store),
        "ADVCOORD_WORKERS": "1",
        "ADVCOORD_DASK_WORKERS": "2",
        "ADVCOORD_JOB_BATCH_S": "0.01",
    }
    return subprocess.Popen(
        [sys.executable, "-m", "uvicorn", "app.main:app", "--host", "127.0.0.1", "--port", str(port)],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )


def _call(method, url, body=None):
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(url, data=data, method=method, headers={"content-type": "application/json"})
    with urllib.request.urlopen(req, timeout=30) as r:
        return json.loads(r.read())


def _wait_up(base, proc, timeout=120):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        assert proc.poll() is None, "the server exited"
        try:
            return _call("GET", f"{base}/healthz")
        except OSError:
            time.sleep(0.2)
    raise AssertionError("the server did not start")


def _kill_group(proc):
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait(10)


def test_a_job_survives_sigkill_of_its_server(tmp_path):
    store, port = tmp_path / "jobs.sqlite3", _free_port()
    base = f"http://127.0.0.1:{port}"
    spec = {
        "operation": "simulate",
        "base": {"alpha": "1/2", "n": 100, "beta": 2, "steps": 20_000_000, "attack": {"model": "SI", "gamma": "3/5"}},
        "grid": {"seed": list(range(CASES))},
    }
    proc = _server(store, port)
    try:
        _wait_up(base, proc)
        job_id = _call("POST", f"{base}/v1/jobs", spec)["id"]
        deadline = time.monotonic() + 120
        while (done := _call("GET", f"{base}/v1/jobs/{job_id}")["progress"]["done"]) < 3:
            assert time.monotonic() < deadline, "no progress"
            time.sleep(0.05)
        _kill_group(proc)
    finally:
        if proc.poll() is None:
            _kill_group(proc)
    assert done < CASES, "the job finished before the kill; make its cases longer"
    kept = sqlite3.connect(store).execute("SELECT idx, result FROM results WHERE job = ?", (job_id,)).fetchall()
    assert len(kept) >= 3
    proc = _server(store, port)
    try:
        _wait_up(base, proc)
        deadline = time.monotonic() + 240
        while (job := _call("GET", f"{base}/v1/jobs/{job_id}"))["state"] != "done":
            assert job["state"] in ("queued", "running") and time.monotonic() < deadline, job
            time.sleep(0.2)
        results = _call("GET", f"{base}/v1/jobs/{job_id}/results?limit=1000")["results"]
    finally:
        _kill_group(proc)
    assert [r["case"] for r in results] == list(range(CASES))
    assert all(r["status"] == "ok" for r in results)
    by_case = {r["case"]: r["result"] for r in results}
    for idx, before in kept:  # the results from before the kill were kept, not recomputed differently
        assert json.loads(before) == by_case[idx]
    rows = (
        sqlite3.connect(store)
        .execute("SELECT COUNT(*), COUNT(DISTINCT idx) FROM results WHERE job = ?", (job_id,))
        .fetchone()
    )
    assert rows == (CASES, CASES)
