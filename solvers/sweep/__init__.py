"""Sweeps and durable jobs: many cases of one operation, run on Dask, kept in SQLite.

- :mod:`.spec`: a sweep's specification (cases, or base and grid) and its checks;
- :mod:`.operations`: what a worker runs for each operation;
- :mod:`.store`: the SQLite job store (WAL, versioned schema, each result once);
- :mod:`.runner`: batches on a Dask cluster, resume, cancel;
- :mod:`.rows`: results as CSV / JSON Lines rows, and their figure;
- :mod:`.local`: :func:`run_sweep`, the whole of it from Python or the CLI.
"""

from .local import SweepOutcome, prepare_sweep, run_sweep
from .rows import flat_row, json_record, plot_rows, rows_csv, rows_jsonl, without_timings
from .runner import SweepRunner, make_batches
from .spec import OPERATIONS, case_count, expand
from .store import SCHEMA_VERSION, JobStore, StoreError

__all__ = [
    "SweepOutcome",
    "prepare_sweep",
    "run_sweep",
    "flat_row",
    "json_record",
    "plot_rows",
    "rows_csv",
    "rows_jsonl",
    "without_timings",
    "SweepRunner",
    "make_batches",
    "OPERATIONS",
    "case_count",
    "expand",
    "SCHEMA_VERSION",
    "JobStore",
    "StoreError",
]
