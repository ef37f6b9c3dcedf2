"""A sweep run by the library itself: a store (a temporary one unless given), a Dask
cluster (local, or the scheduler given), progress reported as results arrive."""

from __future__ import annotations

import os
import tempfile
import time
from dataclasses import dataclass
from typing import Callable

from ..errors import InvalidInput
from .rows import flat_row, json_record
from .runner import SweepRunner
from .spec import case_field, expand, library_case
from .store import JobStore

__all__ = ["SweepOutcome", "prepare_sweep", "run_sweep"]


@dataclass(frozen=True)
class SweepOutcome:
    """A finished (or interrupted) sweep: its job in ``store_path``, state and rows."""

    job_id: str
    store_path: str
    state: str
    total: int
    rows: tuple[dict, ...]  # flat rows (CSV), in case order
    records: tuple[dict, ...]  # JSON Lines records, in case order
    seconds: float


def prepare_sweep(spec, *, time_limit: float = 600.0) -> tuple[str, list[tuple[str, dict, float, dict]]]:
    """The operation and the cases (worker job, payload, estimate, body) of ``spec``;
    InvalidInput naming the field as the spec wrote it."""
    op, cases = expand(spec)
    prepared = []
    for case in cases:
        try:
            job, payload, estimate = library_case(op, case.body, time_limit=time_limit)
        except InvalidInput as err:
            raise InvalidInput(case_field(case, err.field), err.reason) from None
        prepared.append((job, payload, estimate, case.body))
    return op, prepared


def run_sweep(
    spec,
    *,
    store_path: str | None = None,
    scheduler: str | None = None,
    workers: int = 2,
    batch_seconds: float = 1.0,
    on_progress: Callable[[int, int], None] | None = None,
    poll_s: float = 0.2,
) -> SweepOutcome:
    """Run every case of ``spec`` on Dask and return the results (see :mod:`.spec`)."""
    op, cases = prepare_sweep(spec)
    if store_path is None:
        store_path = os.path.join(tempfile.mkdtemp(prefix="advcoord-sweep-"), "jobs.sqlite3")
    store = JobStore(store_path)
    job_id = store.create(op, spec, cases)
    runner = SweepRunner(
        store,
        scheduler=scheduler,
        workers=workers,
        batch_seconds=batch_seconds,
        dashboard=os.environ.get("ADVCOORD_DASK_DASHBOARD"),
    )
    start = time.perf_counter()
    try:
        runner.submit(job_id)
        while not runner.wait(job_id, poll_s):
            rec = store.get(job_id)
            assert rec is not None  # created above
            if on_progress is not None:
                on_progress(rec.done, rec.total)
    except KeyboardInterrupt:
        runner.cancel(job_id)
        raise
    finally:
        runner.close()
    rec = store.get(job_id)
    assert rec is not None  # created above
    if on_progress is not None:
        on_progress(rec.done, rec.total)
    results = store.results(job_id)
    args = [(r.index, r.body, r.ok, r.result, r.error, r.seconds) for r in results]
    store.close()
    return SweepOutcome(
        job_id,
        store_path,
        rec.state,
        rec.total,
        tuple(flat_row(*a) for a in args),
        tuple(json_record(*a) for a in args),
        time.perf_counter() - start,
    )
