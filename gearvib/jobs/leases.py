"""Chunk leases: a running chunk is held by one worker process until its lease expires.

A process starting a chunk claims it in the store with a lease of ``GEARVIB_CHUNK_LEASE_S``
seconds, owned by ``"<host>:<node pid>/<process pid>"`` — the node being the process that
started the pool (the Celery worker's main process, or ``gearvib serve`` for the embedded
pool). The node, not the computing process, renews the leases of its live pool processes every
``GEARVIB_CHUNK_HEARTBEAT_S`` from a thread of its own: a chunk inside a long compiled (numba)
call holds its process's GIL, which would starve a heartbeat thread in that process, while the
node's thread keeps running. A lease whose process died is ended at once by its node; a lease
whose whole node died simply runs out. A node that took a chunk's message from the broker
reserves the chunk under a lease too, renewed only while the node still holds the message.

Every node (and the API) sweeps the store every few seconds: each chunk whose lease expired is
moved back to queued by one conditional UPDATE and dispatched again by the one sweeper that
moved it, whatever the time limits; if it has not started some leases later (its message went
to a node that stopped first), it is dispatched once more. A chunk queued at its job's
submission and held by no node is dispatched again too when the broker's queue has been empty
while it waited more than a lease: its message went to a node killed before it could record the
reservation, or the broker lost it. A new job whose chunks the broker did not take (it was down)
stays queued, and the first sweep after the broker's return dispatches them. A late finish of
the earlier attempt is harmless: a finished chunk is never counted again, and a second start of
a chunk held under a live lease is refused.
"""

import logging
import os
import socket
import threading
from collections.abc import Callable

from gearvib.config import get_settings
from gearvib.jobs.store import ChunkRef, JobStore
from gearvib.logs import log_event

log = logging.getLogger(__name__)

SWEEP_INTERVAL_S = 2.0
"""Longest time between two sweeps for expired leases (shorter when the heartbeat is)."""

Dispatch = Callable[[str, list[int]], None]
"""How a node hands a chunk to be run again: ``dispatch(job_id, [idx])``."""

Holds = Callable[[], set[ChunkRef]]
"""The chunks whose broker messages a node holds now (reserved or running)."""

Backlog = Callable[[], int]
"""How many chunk messages wait in the broker's queue, taken by no node yet."""


def node_id(pid: int | None = None) -> str:
    """This machine's node running as process ``pid`` (default: this process)."""
    return f"{socket.gethostname()}:{pid or os.getpid()}"


def process_owner() -> str:
    """The lease owner of chunks run by this process: its node (parent process) and its pid."""
    return f"{node_id(os.getppid())}/{os.getpid()}"


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def owner_is_dead_here(owner: str) -> bool:
    """True when ``owner`` is a process of this machine that no longer runs."""
    host, _, pids = owner.partition(":")
    node, _, pid = pids.partition("/")
    if host != socket.gethostname() or not pid.isdigit() or not node.isdigit():
        return False
    return not _pid_alive(int(pid)) or not _pid_alive(int(node))


class Sweeper:
    """A thread dispatching again, every few seconds, the chunks whose lease expired anywhere
    (the API runs one; each worker node's :class:`Heartbeat` is one)."""

    def __init__(
        self, store: JobStore, dispatch: Dispatch, node: str = "", backlog: Backlog | None = None
    ) -> None:
        settings = get_settings()
        self.store, self.dispatch, self.node = store, dispatch, node or node_id()
        self.backlog = backlog
        self.lease_s, self.period_s = settings.chunk_lease_s, settings.heartbeat_s
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="gearvib-leases", daemon=True)

    def start(self) -> "Sweeper":
        """Sweep in the background."""
        self._thread.start()
        return self

    def sweep(self) -> list[ChunkRef]:
        """Dispatch again every chunk whose lease has expired or whose message was lost, and
        chunk 0 of every job left unassembled (its run assembles the job); returns them."""
        expired = self.store.requeue_expired(self.lease_s)
        for job_id, idx in expired:
            log_event(log, "chunk.lease_expired", job_id=job_id, chunk=idx, worker=self.node)
        expired += self.lost_messages()
        for job_id in self.store.orphaned_assemblies(self.lease_s):
            log_event(
                log, "job.assembly_orphaned", logging.WARNING, job_id=job_id, worker=self.node
            )
            expired.append((job_id, 0))
        for job_id, idx in expired:
            try:
                self.dispatch(job_id, [idx])
            except Exception as error:  # noqa: BLE001 - the broker is down: the next sweep retries
                self.store.release_chunk(job_id, idx)
                log_event(
                    log,
                    "chunk.dispatch_failed",
                    logging.WARNING,
                    job_id=job_id,
                    chunk=idx,
                    error=str(error),
                )
        return expired

    def lost_messages(self) -> list[ChunkRef]:
        """The chunks queued, held by no node, for more than a lease while the broker's queue is
        empty (module doc); none without a broker, or while it does not answer."""
        if self.backlog is None or not self.store.has_unheld_chunks(self.lease_s):
            return []
        try:
            waiting = self.backlog()
        except Exception:  # noqa: BLE001 - the broker is down: nothing can be dispatched now
            return []
        lost = self.store.claim_unheld_chunks(self.lease_s) if waiting == 0 else []
        for job_id, idx in lost:
            log_event(log, "chunk.message_lost", logging.WARNING, job_id=job_id, chunk=idx)
        return lost

    def beat(self) -> None:
        """What the thread does every heartbeat period besides sweeping (nothing here)."""

    def stop(self) -> list[ChunkRef]:
        """Stop the thread; returns the chunks handed back (none here)."""
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(timeout=self.period_s + 5)
        return []

    def _run(self) -> None:
        tick = min(self.period_s, SWEEP_INTERVAL_S)
        since_beat = 0.0
        while not self._stop.wait(tick):
            since_beat += tick
            try:
                if since_beat >= self.period_s:
                    since_beat = 0.0
                    self.beat()
                self.sweep()
            except Exception:  # a store or broker outage: try again next tick
                log.exception("lease thread of %s failed; retrying", self.node)


class Heartbeat(Sweeper):
    """A node's thread: records the node alive, renews its live processes' leases, ends those
    of its dead processes, and dispatches again chunks whose lease expired anywhere."""

    def __init__(
        self,
        store: JobStore,
        kind: str,
        processes: int,
        dispatch: Dispatch,
        node: str = "",
        holds: Holds | None = None,
        backlog: Backlog | None = None,
    ) -> None:
        super().__init__(store, dispatch, node, backlog)
        self.kind, self.processes, self.holds = kind, processes, holds

    def start(self) -> "Heartbeat":
        """Beat once now, then keep beating in the background."""
        self.beat()
        super().start()
        return self

    def beat(self) -> None:
        """Record the node alive and renew (or end) the leases of its processes."""
        self.store.beat(self.node, self.kind, self.processes)
        self.drop_lost_reservations()
        owners = self.store.lease_owners(self.node)
        dead = [owner for owner in owners if owner_is_dead_here(owner)]
        self.store.renew_leases([owner for owner in owners if owner not in dead], self.lease_s)
        self.store.expire_leases(dead)

    def drop_lost_reservations(self) -> None:
        """End the reservations of messages the node no longer holds: a broker connection lost
        makes Celery drop its prefetched messages, which the broker gives back only after its
        visibility timeout, while the live node would otherwise renew their leases forever."""
        if self.holds is None:
            return
        held = self.holds()
        lost = [ref for ref in self.store.reservations(self.node) if ref not in held]
        self.store.release_reservations(self.node, lost)
        for job_id, idx in lost:
            log_event(log, "chunk.reservation_dropped", job_id=job_id, chunk=idx, worker=self.node)

    def stop(self) -> list[ChunkRef]:
        """Stop beating, hand back the chunks still running on the node's processes (the next
        sweep of another node or of the API dispatches them — not this node, whose consumer
        could take them back while it stops) and remove the node; returns them."""
        super().stop()
        handed = self.store.release_leases(self.node)
        for job_id, idx in handed:
            log_event(log, "chunk.handed_back", job_id=job_id, chunk=idx, worker=self.node)
        self.store.forget_worker(self.node)
        return handed
