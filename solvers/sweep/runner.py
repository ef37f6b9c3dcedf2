"""Running a store's jobs on Dask distributed.

A job's unfinished cases are cut into batches of about ``batch_seconds`` of estimated work
(Dask spends about a millisecond per task, so thousands of millisecond cases must not be
thousands of tasks), each batch one Dask task (:func:`~.operations.run_batch`).  One thread
per job waits on its tasks and writes each batch's results to the store as it finishes, so
progress is durable batch by batch.  A job is resumed by running its cases that have no
result; the store keeps a result at most once, so a batch that finished just before a
crash and runs again adds nothing.

Cancelling marks the job, cancels its tasks and has the nannies of the workers running
them kill those worker processes (each nanny starts a fresh one): a thread running HiGHS
cannot be interrupted, a process can be killed, and that is what stops a long MILP
within the 2 s the service promises.  A task of another job that shared such a worker is
re-run elsewhere by Dask.
"""

from __future__ import annotations

import logging
import os
import signal
import threading
import time
import uuid
from concurrent.futures import CancelledError
from typing import TYPE_CHECKING

from .operations import PROGRESS_TOPIC, run_batch
from .warm import warm_up
from .store import JobStore

if TYPE_CHECKING:  # distributed loads with the first job
    from distributed import Client, LocalCluster

__all__ = ["SweepRunner", "make_batches"]

log = logging.getLogger("advcoord.sweep")

_KEY_PREFIX = "advcoord-"
# Dask's statistical profiler samples each running task's stack every 10 ms: measured, it
# slows millisecond solves by about a tenth; the local cluster's workers run without it.
_WORKER_CONFIG = {"distributed.worker.profile.enabled": False}


def _target(work: float, batch_seconds: float, workers: int) -> float:
    """Seconds of work per task: ``batch_seconds``, less when the work left is small (about
    four tasks per worker, so that every worker has some)."""
    return max(min(batch_seconds, work / (4 * max(workers, 1))), 0.02)


def _batch_end(cases, start: int, target: float, max_cases: int, scale: float = 1.0) -> int:
    """Where the batch from ``start`` ends: at least one case, then cases while their
    estimates (× ``scale``) fit in ``target`` seconds and there are at most ``max_cases``."""
    end, work = start + 1, scale * cases[start][3]
    while end < len(cases) and end - start < max_cases and work + scale * cases[end][3] <= target:
        work += scale * cases[end][3]
        end += 1
    return end


def make_batches(
    cases: list[tuple[int, str, dict, float]], *, batch_seconds: float, workers: int, max_cases: int = 1000
) -> list[list[tuple[int, str, dict, float]]]:
    """Consecutive cases grouped into tasks of about ``batch_seconds`` of estimated work,
    smaller when the job is small (at least about four tasks per worker, so that every
    worker has work), never more than ``max_cases`` cases."""
    target = _target(sum(c[3] for c in cases), batch_seconds, workers)
    batches, at = [], 0
    while at < len(cases):
        end = _batch_end(cases, at, target, max_cases)
        batches.append(cases[at:end])
        at = end
    return batches


def _kill_worker_process(dask_worker) -> int:
    """Run in a nanny: SIGKILL its worker process (a thread in HiGHS holds it; a graceful
    close would wait for the solve), which the nanny then restarts.  The worker's pid."""
    pid = dask_worker.process.process.pid
    os.kill(pid, signal.SIGKILL)
    return pid


class _Feed:
    """A job's pending cases, handed out in batches of about ``batch_seconds`` of work.
    The estimates err long (they are reasons to refuse), so the batches are sized by the
    estimates scaled by the measured ratio of seconds taken to seconds estimated."""

    def __init__(self, cases, batch_seconds: float, workers: int):
        self.cases, self.at, self.workers, self.batch_seconds = cases, 0, workers, batch_seconds
        self.ratio, self.spent, self.estimated = 1.0, 0.0, 0.0
        self.left = sum(c[3] for c in cases)  # estimated seconds not handed out yet

    def next(self) -> list:
        if self.at >= len(self.cases):
            return []
        target = _target(self.ratio * self.left, self.batch_seconds, self.workers)
        end = _batch_end(self.cases, self.at, target, 1000, self.ratio)
        batch = self.cases[self.at : end]
        self.at, self.left = end, self.left - sum(c[3] for c in batch)
        return batch

    def learn(self, batch, rows) -> None:
        self.estimated += sum(c[3] for c in batch)
        self.spent += sum(r[4] for r in rows)
        if self.estimated > 0 and self.spent > 0:
            self.ratio = max(self.spent / self.estimated, 1e-3)


class SweepRunner:
    """Runs the jobs of ``store`` on a Dask cluster: a ``LocalCluster`` of ``workers``
    processes (one thread each) started on first use, or the scheduler at ``scheduler``.
    The local cluster has no dashboard unless ``dashboard`` gives its address (``:8787``)."""

    def __init__(
        self,
        store: JobStore,
        *,
        scheduler: str | None = None,
        workers: int = 2,
        batch_seconds: float = 1.0,
        dashboard: str | None = None,
    ):
        self.store, self.scheduler, self.workers, self.batch_seconds = store, scheduler, workers, batch_seconds
        self.dashboard = dashboard or None
        self._cluster: LocalCluster | None = None
        self._client: Client | None = None
        self._lock = threading.Lock()
        self._threads: dict[str, threading.Thread] = {}
        self._futures: dict[str, list] = {}
        self._cancelled: set[str] = set()
        self._live: dict[str, dict] = {}
        self._closed = False

    @property
    def client(self):
        """The Dask client, connected on first use."""
        with self._lock:
            if self._client is None:
                self._client = self._connect()
            return self._client

    def _connect(self):
        import dask
        from distributed import Client, LocalCluster

        if self.scheduler:
            client = Client(self.scheduler, timeout=30)
        else:
            with dask.config.set(_WORKER_CONFIG):
                self._cluster = LocalCluster(
                    n_workers=self.workers,
                    threads_per_worker=1,
                    processes=True,
                    dashboard_address=self.dashboard,
                    silence_logs=logging.ERROR,
                    scheduler_port=0,
                    # without a dashboard the scheduler still serves its health routes, on 8787 unless told
                    # otherwise: a free port, so two clusters (or a server's and a sweep's) never collide
                    scheduler_kwargs=None if self.dashboard else {"dashboard_address": ":0"},
                )
            client = Client(self._cluster)
            client.run(warm_up)
        client.subscribe_topic(PROGRESS_TOPIC, self._on_progress)
        return client

    def _on_progress(self, event) -> None:
        _, msg = event
        job_id = msg.get("tag")
        if job_id in self._threads:
            self._live[job_id] = {**msg, "received": time.time()}

    def live(self, job_id: str) -> dict | None:
        """The latest progress a running graph MILP of the job reported (floats, not
        proven): case, incumbent, bound, seconds, received (Unix time)."""
        entry = self._live.get(job_id)
        return None if entry is None else {k: v for k, v in entry.items() if k != "tag"}

    def worker_count(self) -> int:
        return len(self.client.scheduler_info(n_workers=-1)["workers"])

    def submit(self, job_id: str) -> None:
        """Run ``job_id`` (queued or running) in the background."""
        with self._lock:
            if self._closed or job_id in self._threads:
                return
            thread = threading.Thread(target=self._run, args=(job_id,), name=f"job-{job_id}", daemon=True)
            self._threads[job_id] = thread
        thread.start()

    def resume(self) -> list[str]:
        """Run every job the store has queued or running (after a restart); their ids."""
        jobs = self.store.unfinished()
        for job_id in jobs:
            self.submit(job_id)
        return jobs

    def wait(self, job_id: str, timeout: float | None = None) -> bool:
        """Wait for the job's thread; whether it ended."""
        thread = self._threads.get(job_id)
        if thread is None:
            return True
        thread.join(timeout)
        return not thread.is_alive()

    def _run(self, job_id: str) -> None:
        try:
            self._run_job(job_id)
        except CancelledError:
            pass  # cancelled, or the runner closed: the store says which
        except Exception as err:  # noqa: BLE001 - the job fails, the service goes on
            if self._closed or job_id in self._cancelled:
                return
            log.exception("job %s failed", job_id)
            self.store.set_state(
                job_id, "failed", error=f"{type(err).__name__}: {err}", only_from=("queued", "running")
            )
        finally:
            with self._lock:
                self._threads.pop(job_id, None)
                self._futures.pop(job_id, None)
                self._live.pop(job_id, None)

    def _run_job(self, job_id: str) -> None:
        from distributed import as_completed

        if not self.store.set_state(job_id, "running", only_from=("queued", "running")):
            return
        client = self.client
        feed = _Feed(self.store.pending_cases(job_id), self.batch_seconds, max(self.worker_count(), 1))
        running = as_completed()
        with self._lock:
            self._futures[job_id] = futures = []
        submitted: dict = {}

        def submit_more():
            while job_id not in self._cancelled and len(running.futures) < 2 * feed.workers and (batch := feed.next()):
                key = f"{_KEY_PREFIX}{job_id}-{batch[0][0]}-{uuid.uuid4().hex[:8]}"
                fut = client.submit(run_batch, [(i, kind, p) for i, kind, p, _ in batch], job_id, key=key, pure=False)
                submitted[fut.key] = batch
                futures.append(fut)
                running.add(fut)

        submit_more()
        for fut in running:
            if job_id in self._cancelled or self._closed:
                return
            batch = submitted.pop(fut.key)
            rows = self._rows(fut, batch)
            if self._live.get(job_id, {}).get("case") in {r[0] for r in rows}:
                self._live.pop(job_id, None)
            feed.learn(batch, rows)
            self.store.add_results(job_id, rows)
            futures.remove(fut)
            submit_more()
        self.store.set_state(job_id, "done", only_from=("running",))

    @staticmethod
    def _rows(fut, batch) -> list:
        try:
            return fut.result()
        except CancelledError:
            raise
        except Exception as err:  # noqa: BLE001 - a lost worker fails its batch's cases, not the job
            return [(i, False, None, f"task failed: {type(err).__name__}: {err}", 0.0) for i, *_ in batch]

    def cancel(self, job_id: str) -> bool:
        """Cancel a queued or running job: its tasks are cancelled, and the workers running
        them are killed by their nannies, which start fresh ones (a running solve stops at
        once).  Whether the job was cancelled."""
        if not self.store.set_state(job_id, "cancelled", only_from=("queued", "running")):
            return False
        self._cancelled.add(job_id)
        with self._lock:
            futures = list(self._futures.get(job_id, ()))
        if futures and self._client is not None:
            self._stop(self._client, futures)
        return True

    def _stop(self, client: Client, futures: list) -> None:
        keys = {f.key for f in futures}
        busy = [addr for addr, running in client.processing().items() if keys & set(running)]
        client.cancel(futures)
        if busy:
            try:  # the nanny kills its worker process and starts a fresh one
                client.run(_kill_worker_process, workers=busy, nanny=True)
            except Exception:  # noqa: BLE001 - a worker without a nanny cannot be stopped this way
                log.warning("could not stop workers %s after a cancel; their tasks run to the end", busy, exc_info=True)

    def close(self) -> None:
        """Stop waiting on jobs (they stay queued or running in the store) and the cluster."""
        self._closed = True
        with self._lock:
            futures = [f for fs in self._futures.values() for f in fs]
            client, cluster = self._client, self._cluster
            self._client = self._cluster = None
        if client is not None:
            if futures:
                client.cancel(futures)
            client.close()
        if cluster is not None:
            cluster.close()
