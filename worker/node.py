"""The worker node's own duties, in the Celery main process (not in its pool processes): the
heartbeat that renews its pool processes' chunk leases and dispatches again chunks whose lease
expired anywhere, and handing back running chunks when the node is stopped cold.

Stopping a node:
- SIGTERM (warm shutdown): the node takes no new chunk and lets its running chunks finish —
  each within the soft time limit, which ends it otherwise — while its heartbeat keeps their
  leases; then it leaves.
- SIGQUIT, or SIGTERM a second time after SIGINT (cold shutdown): its running chunks are handed
  back at once — their leases end — and its pool is stopped; the API's or another node's next
  sweep (within ``SWEEP_INTERVAL_S``) sends them to the broker again.
"""

import logging
import time
from typing import Any

from celery import signals
from celery.worker import state as worker_state

from gearvib.config import get_settings
from gearvib.jobs.leases import Heartbeat
from gearvib.jobs.store import RESERVED, ChunkRef, JobStore
from gearvib.logs import configure_logging, log_event
from worker.celery_app import TASK_RUN_CHUNK, broker_backlog, celery_app

log = logging.getLogger(__name__)

_heartbeat: list[Heartbeat] = []
_received: dict[ChunkRef, float] = {}

RECEIVED_GRACE_HEARTBEATS = 2
"""A message just received is held even before Celery lists it among its requests."""


def dispatch(job_id: str, chunk_indices: list[int]) -> None:
    """Send the chunks to the broker, for any worker to run."""
    for idx in chunk_indices:
        celery_app.send_task(TASK_RUN_CHUNK, args=[job_id, idx])


@signals.setup_logging.connect
def _logging(**_: Any) -> None:
    """The node and its pool log in the gearvib format (Celery leaves the root logger alone)."""
    configure_logging()


@signals.worker_ready.connect
def _start_heartbeat(sender: Any = None, **_: Any) -> None:
    """Once the pool runs: beat for the node (its own store connection, never forked)."""
    processes = int(getattr(sender.controller, "concurrency", 1) or 1)
    store = JobStore(get_settings().job_store_url)
    beat = Heartbeat(
        store, "celery", processes, dispatch, holds=held_chunks, backlog=broker_backlog
    )
    _heartbeat.append(beat.start())
    log_event(log, "worker.ready", worker=_heartbeat[0].node, processes=processes)


def held_chunks() -> set[ChunkRef]:
    """The chunks whose messages this node holds: Celery's reserved and active requests, and
    messages received within the last heartbeat periods (not yet in Celery's state)."""
    recent = time.monotonic() - RECEIVED_GRACE_HEARTBEATS * get_settings().heartbeat_s
    for ref, at in list(_received.items()):
        if at < recent:
            del _received[ref]
    requests = tuple(worker_state.requests.values())
    held = {_chunk_of(request) for request in requests if request.name == TASK_RUN_CHUNK}
    return held | set(_received)


def _chunk_of(request: Any) -> ChunkRef:
    job_id, idx = request.args
    return str(job_id), int(idx)


def _stop_heartbeat() -> None:
    while _heartbeat:
        node = _heartbeat.pop()
        handed = node.stop()
        log_event(log, "worker.stopped", worker=node.node, handed_back=len(handed))


@signals.task_received.connect
def _reserve(request: Any = None, **_: Any) -> None:
    """A chunk's message reached this node: lease it to the node until a process starts it."""
    if _heartbeat and request is not None and request.name == TASK_RUN_CHUNK:
        job_id, idx = request.args
        node = _heartbeat[0]
        _received[(str(job_id), int(idx))] = time.monotonic()
        node.store.reserve_chunk(job_id, int(idx), node.node + RESERVED, node.lease_s)


@signals.worker_shutting_down.connect
def _cold_shutdown(how: str = "", **_: Any) -> None:
    """A cold shutdown hands the running chunks back at once."""
    if how == "Cold":
        _stop_heartbeat()


@signals.worker_shutdown.connect
def _warm_shutdown(**_: Any) -> None:
    """After a warm shutdown nothing runs any more: the node leaves the store."""
    _stop_heartbeat()
