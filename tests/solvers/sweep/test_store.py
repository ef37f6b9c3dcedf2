import sqlite3
from fractions import Fraction

import pytest

from solvers.sweep.store import SCHEMA_VERSION, JobStore, StoreError

CASES = [
    ("worst_case", {"model": "SI", "alpha": "1/2", "gamma": g}, 0.01, {"model": "SI", "alpha": "1/2", "gamma": g})
    for g in ("0", "1/5", "2/5")
]


@pytest.fixture
def store(tmp_path):
    s = JobStore(tmp_path / "jobs.sqlite3")
    yield s
    s.close()


def test_a_new_job_is_queued_with_every_case_pending(store):
    job = store.create("worst-case", {"operation": "worst-case"}, CASES)
    rec = store.get(job)
    assert (rec.state, rec.total, rec.done, rec.failed, rec.operation) == ("queued", 3, 0, 0, "worst-case")
    assert [c[0] for c in store.pending_cases(job)] == [0, 1, 2]
    assert store.unfinished() == [job]


def test_results_are_kept_once_and_progress_follows(store):
    job = store.create("worst-case", {}, CASES)
    eff = {"efficiency": {"exact": "3/4", "value": 0.75}, "proven": True}
    assert store.add_results(job, [(1, True, eff, "", 0.1)]) == 1
    assert store.add_results(job, [(1, True, {"other": 1}, "", 0.2), (2, False, None, "alpha: bad", 0.0)]) == 1
    rec = store.get(job)
    assert (rec.done, rec.failed) == (2, 1)
    assert [c[0] for c in store.pending_cases(job)] == [0]
    results = store.results(job)
    assert [(r.index, r.ok, r.result, r.error) for r in results] == [(1, True, eff, ""), (2, False, None, "alpha: bad")]
    assert results[0].body == CASES[1][3]
    assert store.best(job) == (1, Fraction(3, 4))


def test_an_unproven_efficiency_is_not_the_best(store):
    job = store.create("worst-case", {}, CASES)
    store.add_results(job, [(0, True, {"efficiency": {"exact": "1/2", "value": 0.5}, "proven": False}, "", 0.1)])
    assert store.best(job) is None


def test_states_move_only_from_the_states_allowed(store):
    job = store.create("worst-case", {}, CASES)
    assert store.set_state(job, "running", only_from=("queued",))
    assert store.get(job).started is not None
    assert store.set_state(job, "cancelled", only_from=("queued", "running"))
    assert not store.set_state(job, "done", only_from=("running",))
    rec = store.get(job)
    assert rec.state == "cancelled" and rec.finished is not None
    assert store.unfinished() == []


def test_jobs_are_listed_newest_first(store):
    ids = [store.create("worst-case", {}, CASES) for _ in range(3)]
    assert [r.id for r in store.list()] == ids[::-1]
    assert [r.id for r in store.list(limit=1, offset=1)] == [ids[1]]
    assert store.count() == 3


def test_a_store_written_by_this_version_reopens_with_its_jobs(tmp_path):
    first = JobStore(tmp_path / "s.sqlite3")
    job = first.create("worst-case", {"operation": "worst-case"}, CASES)
    first.add_results(job, [(0, True, {"x": 1}, "", 0.1)])
    first.close()
    again = JobStore(tmp_path / "s.sqlite3")
    assert again.schema_version == SCHEMA_VERSION
    assert again.get(job).done == 1 and [c[0] for c in again.pending_cases(job)] == [1, 2]
    assert sqlite3.connect(tmp_path / "s.sqlite3").execute("PRAGMA journal_mode").fetchone()[0] == "wal"


def test_a_store_from_a_newer_version_is_refused(tmp_path):
    path = tmp_path / "new.sqlite3"
    conn = sqlite3.connect(path)
    conn.execute(f"PRAGMA user_version = {SCHEMA_VERSION + 1}")
    conn.close()
    with pytest.raises(StoreError, match="newer than this advcoord"):
        JobStore(path)


def test_a_file_that_is_not_a_store_is_refused(tmp_path):
    path = tmp_path / "junk.sqlite3"
    path.write_bytes(b"not a database at all, just text" * 100)
    with pytest.raises(StoreError, match="is not a job store"):
        JobStore(path)


def test_the_best_is_decided_exactly_where_the_floats_tie(store):
    a, b = Fraction(10**17, 10**17 + 1), Fraction(10**17 - 1, 10**17)  # a > b, the same double
    assert float(a) == float(b) and a > b
    job = store.create("worst-case", {}, CASES)
    store.add_results(
        job,
        [
            (0, True, {"efficiency": {"exact": str(a), "value": float(a)}, "proven": True}, "", 0.1),
            (1, True, {"efficiency": {"exact": str(b), "value": float(b)}, "proven": True}, "", 0.1),
        ],
    )
    assert store.best(job) == (1, b)
