"""``advcoord sweep`` (a sweep on a local or remote Dask cluster) and ``advcoord jobs``
(the durable jobs of a running service, over HTTP)."""

from __future__ import annotations

import json
import sys
import time
import tomllib
import urllib.error
import urllib.request
from pathlib import Path

from ..errors import InvalidInput
from .exits import EXIT_FAILED
from .progress import Progress

__all__ = ["add_sweep_parsers", "sweep_command", "jobs_command"]

_FINAL = ("done", "failed", "cancelled")


def add_sweep_parsers(sub, make_parser) -> None:
    p = make_parser(sub, "sweep", "run a sweep (one operation over many cases, or a grid) on a Dask cluster")
    p.add_argument(
        "spec",
        help="the sweep: a .toml or .json file with operation, and cases or base and grid (the body of POST /v1/jobs)",
    )
    p.add_argument(
        "--out",
        required=True,
        help="results file: .csv (one row per case, exact p/q beside floats), "
        ".jsonl (one JSON object per case) or .json",
    )
    p.add_argument("--scheduler", help="a Dask scheduler address, tcp://host:8786 (default: a local cluster)")
    p.add_argument("--workers", type=int, default=2, help="worker processes of the local cluster")
    p.add_argument("--store", help="keep the job in this SQLite store (default: a temporary one)")
    p.add_argument("--batch-seconds", type=float, default=1.0, help="estimated seconds of work per Dask task")
    p.add_argument("--figure", help="also plot the results (.png/.svg/.pdf), with --x, --y and --by")
    p.add_argument("--x", help="the results column along x (with --figure), e.g. gamma")
    p.add_argument("--y", default="efficiency", help="the results column along y (with --figure)")
    p.add_argument("--by", help="one line per value of this column (with --figure), e.g. model")

    j = make_parser(sub, "jobs", "the durable jobs of a running advcoord service")
    j.add_argument(
        "action",
        choices=["list", "show", "follow", "cancel", "results"],
        help="list; show, follow (until it ends), cancel or results of the job ID",
    )
    j.add_argument("id", nargs="?", help="the job's id (all but list)")
    j.add_argument("--url", default="http://127.0.0.1:8000", help="the service's base URL")
    j.add_argument("--format", default="csv", choices=["csv", "jsonl", "json"], help="results: format")
    j.add_argument("--out", help="results: write to this file (default: standard output)")


def _load_spec(path: str) -> dict:
    text = Path(path).read_text() if path != "-" else sys.stdin.read()
    try:
        return tomllib.loads(text) if path.endswith(".toml") else json.loads(text)
    except (tomllib.TOMLDecodeError, json.JSONDecodeError) as err:
        raise InvalidInput(
            "spec", f"{path} is not valid {'TOML' if path.endswith('.toml') else 'JSON'}: {err}"
        ) from None


_OUT_SUFFIXES = (".csv", ".jsonl", ".json")


def _write_results(out: str, outcome) -> None:
    """The results in the format of ``out``'s suffix (checked before the sweep ran)."""
    from ..sweep.rows import rows_csv, rows_jsonl

    if out.endswith(".csv"):
        Path(out).write_text(rows_csv(list(outcome.rows)))
    elif out.endswith(".jsonl"):
        Path(out).write_text(rows_jsonl(list(outcome.records)))
    else:
        Path(out).write_text(json.dumps(list(outcome.records), indent=1))


def sweep_command(args) -> int:
    from ..sweep import plot_rows, run_sweep

    if not args.out.endswith(_OUT_SUFFIXES):
        raise InvalidInput("out", f"the file name must end in .csv, .jsonl or .json, got {args.out!r}")
    if args.figure and not args.x:
        raise InvalidInput("x", "--figure needs --x (the column along x)")
    spec = _load_spec(args.spec)
    bar = Progress("sweep", unit="case")
    try:
        outcome = run_sweep(
            spec,
            store_path=args.store,
            scheduler=args.scheduler,
            workers=args.workers,
            batch_seconds=args.batch_seconds,
            on_progress=lambda d, t: bar.update(d, t),
        )
    finally:
        bar.close()
    _write_results(args.out, outcome)
    errors = sum(r["status"] == "error" for r in outcome.rows)
    print(
        f"{outcome.state}: {len(outcome.rows)} of {outcome.total} cases ({errors} errors) in "
        f"{outcome.seconds:.1f} s; results in {args.out}",
        file=sys.stderr,
    )
    if args.figure:
        fmt = Path(args.figure).suffix.lstrip(".").lower()
        Path(args.figure).write_bytes(plot_rows(list(outcome.rows), x=args.x, y=args.y, by=args.by, fmt=fmt))
    return 0 if outcome.state == "done" else EXIT_FAILED


def _http(method: str, url: str) -> tuple[int, bytes]:
    req = urllib.request.Request(url, method=method, headers={"accept": "application/json"})
    try:
        with urllib.request.urlopen(req, timeout=60) as resp:
            return resp.status, resp.read()
    except urllib.error.HTTPError as err:
        body = err.read()
        try:
            detail = json.loads(body)["detail"]
        except (ValueError, KeyError):
            detail = body.decode(errors="replace")
        if err.code in (404, 409):  # the server's detail already reads "id: job … has already ended (done)"
            field, _, reason = str(detail).partition(": ")
            raise InvalidInput("id", reason if field == "id" and reason else str(detail)) from None
        raise InvalidInput("url", f"{err.code}: {detail}") from None
    except urllib.error.URLError as err:
        raise InvalidInput("url", f"cannot reach {url}: {err.reason}") from None


def _line(job: dict) -> str:
    """One job as a line: id, state, operation, cases done, errors, time run, and the ETA
    while it runs and one is known."""
    p = job["progress"]
    eta = f", ETA {job['eta_s']:.0f} s" if job["state"] == "running" and job.get("eta_s") is not None else ""
    ran = f", {job['elapsed_s']:.1f} s" if job.get("started") is not None else ""
    return (
        f"{job['id']}  {job['state']:<9} {job['operation']:<16} {p['done']}/{p['total']} "
        f"({p['failed']} errors){ran}{eta}"
    )


def _follow(base: str, job_id: str) -> int:
    bar = Progress(f"job {job_id}", unit="case")
    try:
        while True:
            job = json.loads(_http("GET", f"{base}/v1/jobs/{job_id}")[1])
            bar.update(
                job["progress"]["done"],
                job["progress"]["total"],
                elapsed=job["elapsed_s"] if job.get("started") is not None else None,
            )
            if job["state"] in _FINAL:
                break
            time.sleep(0.5)
    finally:
        bar.close()
    print(_line(job))
    return 0 if job["state"] == "done" else EXIT_FAILED


def jobs_command(args) -> int:
    base = args.url.rstrip("/")
    if args.action != "list" and not args.id:
        raise InvalidInput("id", f"`jobs {args.action}` needs the job's id")
    if args.action == "list":
        jobs = json.loads(_http("GET", f"{base}/v1/jobs")[1])["jobs"]
        for job in jobs:
            print(_line(job))
        if not jobs:
            print(f"no jobs on {base}")
    elif args.action == "show":
        print(json.dumps(json.loads(_http("GET", f"{base}/v1/jobs/{args.id}")[1]), indent=2))
    elif args.action == "follow":
        return _follow(base, args.id)
    elif args.action == "cancel":
        print(_line(json.loads(_http("DELETE", f"{base}/v1/jobs/{args.id}")[1])))
    else:
        data = _http("GET", f"{base}/v1/jobs/{args.id}/results?format={args.format}&limit=100000")[1]
        if args.out:
            Path(args.out).write_bytes(data)
        else:
            sys.stdout.write(data.decode())
    return 0
