"""The durable job store: SQLite (stdlib ``sqlite3``) in WAL mode.

One row per job (its spec, state, progress, timestamps, error), one row per case (the
payload a worker runs) and one row per finished case (its result, exactly once: the
primary key ``(job, case)`` and ``INSERT OR IGNORE`` make a re-run task after a restart
harmless).  Each write is one transaction, so a server killed with SIGKILL loses at most
the results of the tasks that were running, which are re-run on restart.

The schema is versioned with ``PRAGMA user_version``; :data:`MIGRATIONS` lists the steps
from an empty file, and a store written by a newer version is refused instead of being
misread.
"""

from __future__ import annotations

import builtins
import json
import os
import sqlite3
import threading
import time
import uuid
from dataclasses import dataclass
from fractions import Fraction

from ..errors import AdvcoordError

__all__ = [
    "JobStore",
    "JobRecord",
    "ResultRecord",
    "StoreError",
    "STATES",
    "FINAL_STATES",
    "SCHEMA_VERSION",
    "MIGRATIONS",
]

STATES = ("queued", "running", "done", "failed", "cancelled")
FINAL_STATES = ("done", "failed", "cancelled")

MIGRATIONS: tuple[str, ...] = (
    """
    CREATE TABLE jobs (
        id TEXT PRIMARY KEY, operation TEXT NOT NULL, spec TEXT NOT NULL, state TEXT NOT NULL,
        total INTEGER NOT NULL, done INTEGER NOT NULL DEFAULT 0, failed INTEGER NOT NULL DEFAULT 0,
        estimate_s REAL NOT NULL DEFAULT 0, created REAL NOT NULL, started REAL, finished REAL,
        error TEXT NOT NULL DEFAULT '');
    CREATE INDEX jobs_by_created ON jobs (created DESC);
    CREATE TABLE cases (
        job TEXT NOT NULL REFERENCES jobs (id) ON DELETE CASCADE, idx INTEGER NOT NULL,
        kind TEXT NOT NULL, payload TEXT NOT NULL, estimate_s REAL NOT NULL, body TEXT NOT NULL,
        PRIMARY KEY (job, idx));
    CREATE TABLE results (
        job TEXT NOT NULL REFERENCES jobs (id) ON DELETE CASCADE, idx INTEGER NOT NULL,
        ok INTEGER NOT NULL, result TEXT, error TEXT NOT NULL DEFAULT '', seconds REAL NOT NULL,
        finished REAL NOT NULL, efficiency TEXT, efficiency_float REAL, PRIMARY KEY (job, idx));
    """,
)
SCHEMA_VERSION = len(MIGRATIONS)


class StoreError(AdvcoordError):
    """The store file cannot be used (written by a newer version, or not a job store)."""


@dataclass(frozen=True)
class JobRecord:
    id: str
    operation: str
    spec: dict
    state: str
    total: int
    done: int
    failed: int
    estimate_s: float
    created: float
    started: float | None
    finished: float | None
    error: str


@dataclass(frozen=True)
class ResultRecord:
    index: int
    ok: bool
    result: dict | None
    error: str
    seconds: float
    body: dict


class JobStore:
    """Jobs, their cases and their results in one SQLite file (thread-safe: one connection
    per thread)."""

    def __init__(self, path: str | os.PathLike):
        self.path = os.fspath(path)
        if os.path.dirname(self.path):
            os.makedirs(os.path.dirname(self.path), exist_ok=True)
        self._local = threading.local()
        self._migrate()

    def _db(self) -> sqlite3.Connection:
        conn = getattr(self._local, "conn", None)
        if conn is None:
            conn = sqlite3.connect(self.path, timeout=30, isolation_level=None)
            conn.execute("PRAGMA journal_mode=WAL")
            conn.execute("PRAGMA synchronous=NORMAL")
            conn.execute("PRAGMA foreign_keys=ON")
            self._local.conn = conn
        return conn

    def _migrate(self) -> None:
        try:
            db = self._db()
            found = db.execute("PRAGMA user_version").fetchone()[0]
        except sqlite3.DatabaseError as err:
            raise StoreError(f"{self.path} is not a job store: {err}") from None
        if found > SCHEMA_VERSION:
            raise StoreError(
                f"{self.path} has schema version {found}, newer than this advcoord's "
                f"{SCHEMA_VERSION}; upgrade advcoord or use another store"
            )
        for version in range(found, SCHEMA_VERSION):
            db.executescript(f"BEGIN; {MIGRATIONS[version]} PRAGMA user_version = {version + 1}; COMMIT;")

    @property
    def schema_version(self) -> int:
        return self._db().execute("PRAGMA user_version").fetchone()[0]

    def create(self, operation: str, spec: dict, cases: list[tuple[str, dict, float, dict]]) -> str:
        """A new queued job of ``cases`` (worker job name, payload, estimated seconds, the
        case's body as submitted); its id."""
        job_id = uuid.uuid4().hex[:16]
        db = self._db()
        db.execute("BEGIN IMMEDIATE")
        try:
            db.execute(
                "INSERT INTO jobs (id, operation, spec, state, total, estimate_s, created) "
                "VALUES (?, ?, ?, 'queued', ?, ?, ?)",
                (job_id, operation, json.dumps(spec), len(cases), sum(c[2] for c in cases), time.time()),
            )
            db.executemany(
                "INSERT INTO cases (job, idx, kind, payload, estimate_s, body) VALUES (?, ?, ?, ?, ?, ?)",
                [
                    (job_id, i, kind, json.dumps(p), est, json.dumps(body))
                    for i, (kind, p, est, body) in enumerate(cases)
                ],
            )
            db.execute("COMMIT")
        except BaseException:
            db.execute("ROLLBACK")
            raise
        return job_id

    def get(self, job_id: str) -> JobRecord | None:
        row = self._db().execute("SELECT * FROM jobs WHERE id = ?", (job_id,)).fetchone()
        return None if row is None else _job(row)

    def list(self, *, limit: int = 100, offset: int = 0) -> list[JobRecord]:
        rows = (
            self._db()
            .execute("SELECT * FROM jobs ORDER BY created DESC, rowid DESC LIMIT ? OFFSET ?", (limit, offset))
            .fetchall()
        )
        return [_job(r) for r in rows]

    def count(self) -> int:
        return self._db().execute("SELECT COUNT(*) FROM jobs").fetchone()[0]

    def unfinished(self) -> builtins.list[str]:
        """Jobs queued or running, oldest first (to resume after a restart)."""
        rows = (
            self._db()
            .execute("SELECT id FROM jobs WHERE state IN ('queued', 'running') ORDER BY created, rowid")
            .fetchall()
        )
        return [r[0] for r in rows]

    def pending_cases(self, job_id: str) -> builtins.list[tuple[int, str, dict, float]]:
        """The cases of a job without a result: (index, worker job name, payload, estimate)."""
        rows = (
            self._db()
            .execute(
                "SELECT idx, kind, payload, estimate_s FROM cases WHERE job = ? AND idx NOT IN "
                "(SELECT idx FROM results WHERE job = ?) ORDER BY idx",
                (job_id, job_id),
            )
            .fetchall()
        )
        return [(i, kind, json.loads(p), est) for i, kind, p, est in rows]

    def set_state(self, job_id: str, state: str, *, error: str = "", only_from: tuple[str, ...] = STATES) -> bool:
        """Move a job to ``state`` if it is in one of ``only_from``; whether it moved."""
        now = time.time()
        marks = {"running": ", started = COALESCE(started, ?)", **{s: ", finished = ?" for s in FINAL_STATES}}
        mark = marks.get(state, "")
        params = [state, error, *([now] if mark else []), job_id, *only_from]
        cur = self._db().execute(
            f"UPDATE jobs SET state = ?, error = ?{mark} WHERE id = ? AND state IN ({', '.join('?' * len(only_from))})",
            params,
        )
        return cur.rowcount == 1

    def add_results(self, job_id: str, rows: builtins.list[tuple[int, bool, dict | None, str, float]]) -> int:
        """Record finished cases (index, ok, result, error, seconds), each at most once;
        the job's progress counters follow.  How many were new."""
        db = self._db()
        now = time.time()
        db.execute("BEGIN IMMEDIATE")
        try:
            before = db.total_changes
            db.executemany(
                "INSERT OR IGNORE INTO results (job, idx, ok, result, error, seconds, finished, "
                "efficiency, efficiency_float) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
                [
                    (job_id, i, int(ok), None if r is None else json.dumps(r), err, s, now, *_proven(r))
                    for i, ok, r, err, s in rows
                ],
            )
            added = db.total_changes - before
            db.execute(
                "UPDATE jobs SET done = (SELECT COUNT(*) FROM results WHERE job = :id), "
                "failed = (SELECT COUNT(*) FROM results WHERE job = :id AND ok = 0) WHERE id = :id",
                {"id": job_id},
            )
            db.execute("COMMIT")
        except BaseException:
            db.execute("ROLLBACK")
            raise
        return added

    def results(self, job_id: str, *, offset: int = 0, limit: int | None = None) -> builtins.list[ResultRecord]:
        """The job's results in case order, each with its case's body as submitted."""
        rows = (
            self._db()
            .execute(
                "SELECT r.idx, r.ok, r.result, r.error, r.seconds, c.body FROM results r JOIN cases c "
                "ON c.job = r.job AND c.idx = r.idx WHERE r.job = ? ORDER BY r.idx LIMIT ? OFFSET ?",
                (job_id, -1 if limit is None else limit, offset),
            )
            .fetchall()
        )
        return [
            ResultRecord(i, bool(ok), None if r is None else json.loads(r), err, s, json.loads(body))
            for i, ok, r, err, s, body in rows
        ]

    def best(self, job_id: str) -> tuple[int, Fraction] | None:
        """(case, efficiency) of the least proven efficiency among the job's results: the
        floats find the candidates, the exact values decide between them."""
        db = self._db()
        low = db.execute("SELECT MIN(efficiency_float) FROM results WHERE job = ?", (job_id,)).fetchone()[0]
        if low is None:
            return None
        rows = db.execute(
            "SELECT idx, efficiency FROM results WHERE job = ? AND efficiency_float <= ?", (job_id, low + 1e-9)
        ).fetchall()
        return min(((i, Fraction(e)) for i, e in rows), key=lambda r: (r[1], r[0]))

    def close(self) -> None:
        conn = getattr(self._local, "conn", None)
        if conn is not None:
            conn.close()
            self._local.conn = None


def _proven(result: dict | None) -> tuple[str | None, float | None]:
    """The proven efficiency of a worst-case or protection result (None otherwise)."""
    if result is None:
        return None, None
    eff = result.get("efficiency")
    if not isinstance(eff, dict) or "exact" not in eff or result.get("proven") is not True:
        return None, None
    return eff["exact"], eff["value"]


def _job(row) -> JobRecord:
    (job_id, operation, spec, state, total, done, failed, estimate_s, created, started, finished, error) = row
    return JobRecord(
        job_id, operation, json.loads(spec), state, total, done, failed, estimate_s, created, started, finished, error
    )
