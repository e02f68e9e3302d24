"""The embedded runner: chunks run in local worker processes against the job store.

Each of ``workers`` slots owns one spawned process and feeds it one chunk at a time over a pipe,
so the runner always knows which chunk a process is running. A process that dies mid-chunk
costs only that chunk: the slot starts a new process and the chunk is queued again, until it has
been lost ``GEARVIB_MAX_CHUNK_ATTEMPTS`` times and its job fails. (A ``ProcessPoolExecutor``
would instead break every pending future, of every job, when one process dies.) The soft time
limit is a ``SIGALRM`` timer in the process; at the hard limit the slot kills the process.
"""

import logging
import multiprocessing
import queue
import signal
import threading
import time
from collections import Counter
from itertools import count
from multiprocessing.connection import Connection
from multiprocessing.process import BaseProcess
from types import FrameType
from typing import Any

from gearvib.config import get_settings
from gearvib.jobs.execution import (
    ChunkTimeLimit,
    RunnerUnavailable,
    execute_chunk,
    hard_limit_error,
    lost_chunk_error,
)
from gearvib.jobs.status import TERMINAL
from gearvib.jobs.store import JobStore

log = logging.getLogger(__name__)
POLL_S = 0.1
"""How often a slot checks that its process is alive and within the hard time limit."""

Task = tuple[str, int]
RETRY, NEW = 0, 1
"""Queue priorities: a chunk that lost its process runs before chunks not yet started."""


def _soft_limit_reached(_signal: int, _frame: FrameType | None) -> None:
    raise ChunkTimeLimit


def _serve_chunks(connection: Connection, store_url: str, soft_limit_s: float) -> None:
    """A worker process: say it is ready, then run each ``(job_id, idx)`` received and answer
    with its index."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C stops the service, which stops us
    signal.signal(signal.SIGALRM, _soft_limit_reached)
    store = JobStore(store_url)
    connection.send(-1)
    while True:
        try:
            job_id, idx = connection.recv()
        except EOFError:  # the service has gone
            return
        signal.setitimer(signal.ITIMER_REAL, soft_limit_s)
        try:
            execute_chunk(store, job_id, idx)
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
        connection.send(idx)


class _Process:
    """One spawned worker process and the service's end of its pipe."""

    def __init__(self, store_url: str, soft_limit_s: float) -> None:
        # spawn, not fork: the service process runs threads (uvicorn) that fork would copy.
        context = multiprocessing.get_context("spawn")
        self.connection, child = context.Pipe()
        self.process: BaseProcess = context.Process(
            target=_serve_chunks, args=(child, store_url, soft_limit_s), name="gearvib-chunk"
        )
        self.process.start()
        child.close()

    def ready(self, stopping: threading.Event) -> bool:
        """Wait until the process has started up (imports, store); False if it died first."""
        try:
            while not self.connection.poll(POLL_S):
                if stopping.is_set() or not self.process.is_alive():
                    return False
            self.connection.recv()
            return True
        except (EOFError, OSError):
            return False

    def stop(self) -> None:
        """Kill the process (it may be in the middle of a chunk) and reap it."""
        if self.process.is_alive():
            self.process.kill()
        self.process.join(timeout=5)
        self.connection.close()


class LocalRunner:
    """Runs chunks in ``workers`` local processes; resumes unfinished jobs on start."""

    name = "embedded"

    def __init__(self, store: JobStore, workers: int) -> None:
        settings = get_settings()
        self.store = store
        self.workers = workers
        self.soft_limit_s = float(settings.task_soft_time_limit_s)
        self.hard_limit_s = float(settings.task_hard_time_limit_s)
        self.max_attempts = settings.max_chunk_attempts
        self._tasks: queue.PriorityQueue[tuple[int, int, Task | None]] = queue.PriorityQueue()
        self._order = count()
        self._stopping = threading.Event()
        self._lock = threading.Lock()
        self._losses: Counter[Task] = Counter()
        self._processes: dict[int, _Process] = {}
        self._slots = [
            threading.Thread(target=self._run_slot, args=(n,), name=f"gearvib-slot-{n}", daemon=True)
            for n in range(workers)
        ]
        for slot in self._slots:
            slot.start()

    def submit(self, job_id: str, chunk_indices: list[int]) -> None:
        """Queue the chunks for the next free slot."""
        if self._stopping.is_set():
            raise RunnerUnavailable(job_id, "the embedded runner is shutting down")
        for idx in chunk_indices:
            self._put(NEW, (job_id, idx))

    def resume(self) -> None:
        """Restart the pending chunks of jobs left queued or running by an earlier process."""
        for job_id in self.store.unfinished_jobs():
            self.submit(job_id, self.store.pending_chunks(job_id))

    def health(self) -> dict[str, Any]:
        """Healthy while every slot is serving (a slot replaces a dead process itself)."""
        ok = not self._stopping.is_set() and all(slot.is_alive() for slot in self._slots)
        return {"mode": self.name, "ok": ok, "workers": self.workers}

    def shutdown(self) -> None:
        """Stop the slots and kill their processes; unfinished chunks resume on the next start."""
        self._stopping.set()
        for _ in self._slots:
            self._put(-1, None)
        with self._lock:
            processes = list(self._processes.values())
        for process in processes:
            process.stop()

    # one thread per slot -----------------------------------------------------------------
    def _run_slot(self, slot: int) -> None:
        worker = self._start_process(slot)
        while not self._stopping.is_set():
            task = self._tasks.get()[2]
            if task is None or self._stopping.is_set():
                break
            if worker is None or not worker.process.is_alive():
                worker = self._start_process(slot)
            if worker is None:
                if not self._stopping.is_set():
                    self._lost(task, None)
                continue
            if not self._carry(worker, task):
                worker.stop()
                worker = None

    def _start_process(self, slot: int) -> _Process | None:
        with self._lock:
            if self._stopping.is_set():
                return None
            worker = _Process(self.store.url, self.soft_limit_s)
            self._processes[slot] = worker
        if worker.ready(self._stopping):
            return worker
        log.error("a worker process died while starting (exit code %s)", worker.process.exitcode)
        worker.stop()
        return None

    def _carry(self, worker: _Process, task: Task) -> bool:
        """Run ``task`` in ``worker``; False when the process died or was killed."""
        job_id, idx = task
        deadline = time.monotonic() + self.hard_limit_s
        try:
            worker.connection.send(task)
            while not worker.connection.poll(POLL_S):
                if self._stopping.is_set():
                    return False
                if not worker.process.is_alive():
                    raise EOFError
                if time.monotonic() > deadline:
                    log.error("job %s chunk %d passed the hard time limit: killing its process", job_id, idx)
                    self.store.fail_job(job_id, hard_limit_error(idx))
                    return False
            worker.connection.recv()
            with self._lock:
                self._losses.pop(task, None)
            return True
        except (EOFError, OSError):
            if not self._stopping.is_set():
                self._lost(task, worker.process.exitcode)
            return False

    def _lost(self, task: Task, exitcode: int | None) -> None:
        """A process died running ``task``: queue it again, or fail its job past the limit."""
        job_id, idx = task
        with self._lock:
            self._losses[task] += 1
            losses = self._losses[task]
        log.error("job %s chunk %d: its worker process died (exit code %s, loss %d)", job_id, idx, exitcode, losses)
        job = self.store.get_job(job_id)
        if job is None or job.status in TERMINAL:
            return
        if losses >= self.max_attempts:
            self.store.fail_job(job_id, lost_chunk_error(idx, losses))
        else:
            self._put(RETRY, task)

    def _put(self, priority: int, task: Task | None) -> None:
        self._tasks.put((priority, next(self._order), task))
