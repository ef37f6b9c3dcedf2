"""A pool of solver worker processes with a hard per-request time limit.

A thread cannot be killed, a process can: each solve runs in a worker process; if it is
not done within the time limit the worker is killed (SIGKILL), a fresh one is started in
the background, and the request gets 504.  When every worker is busy a request waits in a
short bounded queue (``queue_length`` waiting requests, each at most ``queue_wait_s``
seconds); past either bound it is refused with 503 (admission control) instead of
queueing behind long solves.  The event loop only awaits a thread that polls the worker's
pipe, so /healthz keeps answering.

The server starts the workers in the background (:meth:`WorkerPool.start_in_background`):
/healthz answers at once, /readyz once a worker is warm, and a request that arrives during
the warm-up waits for it (up to ``start_timeout``) before it joins the queue.
"""

from __future__ import annotations

import asyncio
import logging
import multiprocessing as mp
import threading
import time
from collections import deque

from solvers import InvalidInput

from .errors import ServiceBusy, SolveTimeout

__all__ = ["WorkerPool", "worker_main"]

log = logging.getLogger("advcoord.pool")


def worker_main(conn) -> None:
    """Entry point of a worker process: run jobs until the pipe closes."""
    from solvers.sweep.operations import JOBS
    from solvers.sweep.warm import warm_up

    warm_up()
    conn.send(("ready", None))
    while True:
        try:
            job, payload = conn.recv()
        except (EOFError, OSError):
            return
        try:
            conn.send(("ok", JOBS[job](payload)))
        except InvalidInput as err:
            conn.send(("invalid", (err.field, err.reason)))
        except Exception as err:  # noqa: BLE001 - reported to the caller as a 500
            conn.send(("error", f"{type(err).__name__}: {err}"))


class _Worker:
    def __init__(self, ctx):
        self.conn, child = ctx.Pipe()
        self.process = ctx.Process(target=worker_main, args=(child,), daemon=True)
        self.process.start()
        child.close()

    def wait_ready(self, timeout: float) -> bool:
        return self.conn.poll(timeout) and self.conn.recv()[0] == "ready"

    def call(self, job: str, payload: dict, timeout: float):
        self.conn.send((job, payload))
        if not self.conn.poll(timeout):
            raise TimeoutError
        return self.conn.recv()

    def kill(self) -> None:
        self.process.kill()
        self.process.join(5)
        self.conn.close()


class WorkerPool:
    def __init__(
        self,
        size: int,
        timeout: float,
        start_timeout: float = 120.0,
        *,
        queue_length: int = 0,
        queue_wait_s: float = 0.0,
    ):
        self.size, self.timeout, self.start_timeout = size, timeout, start_timeout
        self.queue_length, self.queue_wait_s = queue_length, queue_wait_s
        self._ctx = mp.get_context("spawn")
        self._idle: deque[_Worker] = deque()
        self._live = 0
        self._waiting = 0
        self.solves = 0  # jobs sent to a worker (for tests and /readyz)
        self._lock = threading.Lock()
        self._started = False
        self._ready = threading.Event()  # set when the first workers have started (or failed to)
        self._generation = 0  # one per start; a stop moves it on

    @property
    def waiting(self) -> int:
        return self._waiting

    @property
    def live(self) -> int:
        return self._live

    @property
    def ready(self) -> bool:
        """Has the warm-up ended (every first worker ready, or given up on)?"""
        return self._ready.is_set()

    def start(self) -> None:
        """Start the workers and wait until they are warm; a second caller waits for the first."""
        with self._lock:
            first, self._started, generation = not self._started, True, self._generation
        if not first:
            self._ready.wait(self.start_timeout)
            return
        workers = [_Worker(self._ctx) for _ in range(self.size)]
        for w in workers:
            self._adopt(w, generation)
        with self._lock:
            if generation == self._generation:
                self._ready.set()

    def start_in_background(self) -> None:
        """:meth:`start` in a thread: the server answers while the workers warm up."""
        threading.Thread(target=self.start, name="advcoord-pool-start", daemon=True).start()

    async def _warm(self) -> None:
        """Wait (without holding a thread) until the warm-up has ended."""
        if not self._started:
            await asyncio.to_thread(self.start)
            return
        deadline = time.monotonic() + self.start_timeout
        while not self._ready.is_set() and time.monotonic() < deadline:
            await asyncio.sleep(0.02)

    def _adopt(self, w: _Worker, generation: int) -> None:
        """Put a started worker to use once it is warm, unless the pool stopped meanwhile."""
        try:
            warm = w.wait_ready(self.start_timeout)
        except (EOFError, OSError):
            warm = False
        with self._lock:
            if warm and generation == self._generation:
                self._idle.append(w)
                self._live += 1
                return
        if not warm and generation == self._generation:
            log.error("a solver worker failed to start")
        w.kill()

    def _replace(self, w: _Worker) -> None:
        with self._lock:
            self._live -= 1
            generation = self._generation
        w.kill()
        threading.Thread(target=lambda: self._adopt(_Worker(self._ctx), generation), daemon=True).start()

    def stop(self) -> None:
        with self._lock:
            workers, self._idle = list(self._idle), deque()
            self._generation += 1  # workers still starting are killed when they report
            self._live = 0
            self._started = False
            self._ready.clear()
        for w in workers:
            w.kill()

    def _take(self) -> _Worker | None:
        with self._lock:
            return self._idle.popleft() if self._idle else None

    async def _acquire(self) -> _Worker:
        """An idle worker, after waiting in the bounded queue if need be (else 503)."""
        w = self._take()
        if w is not None:
            return w
        with self._lock:
            if self._waiting >= self.queue_length:
                raise ServiceBusy(
                    f"every solver worker is busy and {self._waiting} requests are waiting "
                    f"(at most {self.queue_length}); retry shortly"
                )
            self._waiting += 1
        try:
            deadline = time.monotonic() + self.queue_wait_s
            while (w := self._take()) is None:
                if time.monotonic() >= deadline:
                    raise ServiceBusy(f"no solver worker became free within {self.queue_wait_s:g} s; retry shortly")
                await asyncio.sleep(0.005)
            return w
        finally:
            with self._lock:
                self._waiting -= 1

    async def run(self, job: str, payload: dict, timeout: float | None = None):
        """The job's result; InvalidInput, ServiceBusy (503) or SolveTimeout (504) otherwise."""
        if not self._ready.is_set():
            await self._warm()
        w = await self._acquire()
        self.solves += 1
        limit = self.timeout if timeout is None else timeout
        try:
            status, value = await asyncio.to_thread(w.call, job, payload, limit)
        except TimeoutError:
            self._replace(w)
            raise SolveTimeout(
                f"the solve took longer than {limit:g} s and was stopped; submit long work as a job (POST /v1/jobs)"
            ) from None
        except (EOFError, OSError, BrokenPipeError):
            self._replace(w)
            raise RuntimeError("a solver worker died") from None
        with self._lock:
            self._idle.append(w)
        if status == "invalid":
            raise InvalidInput(*value)
        if status == "error":
            raise RuntimeError(value)
        return value
