"""Chunk leases in the store (claim, refusal, takeover, expiry swept once, hand-back, late
finish), messages lost before a node recorded them and jobs submitted while the broker was
down sent by the sweep, contradicting settings refused in one line, and the node's heartbeat
renewing a lease while its pool process sits in one long numba call (which holds that
process's GIL)."""

import time
from datetime import UTC, datetime
from pathlib import Path
from threading import Barrier, Thread
from typing import Any

import httpx
import pytest
from fault_injection import chunk_states, embedded_service, running_sweep_chunks, slow_sweep
from sqlalchemy import select
from support import load_example, refusal, service_env, wait_for

from gearvib.config import Settings, check_settings
from gearvib.jobs.execution import RunnerUnavailable
from gearvib.jobs.leases import Heartbeat, Sweeper
from gearvib.jobs.spec import parse_spec
from gearvib.jobs.store import REDISPATCH_LEASES, RESERVED, JobStore, chunks
from gearvib.jobs.submission import submit_job

OWNER_A, OWNER_B = "host-a:10/11", "host-b:20/21"


@pytest.fixture
def store(tmp_path: Path) -> JobStore:
    return JobStore(f"sqlite:///{tmp_path / 'jobs.sqlite3'}")


def two_chunk_job(store: JobStore) -> str:
    return store.create_job("geometry", {"analysis": "geometry"}, "h" * 64, [{}, {}]).id


def lease_of(store: JobStore, job_id: str, idx: int) -> tuple[str | None, datetime | None]:
    with store.engine.connect() as connection:
        row = connection.execute(
            select(chunks.c.lease_owner, chunks.c.lease_expires_at).where(
                chunks.c.job_id == job_id, chunks.c.idx == idx
            )
        ).one()
    return row.lease_owner, row.lease_expires_at


def test_a_chunk_under_a_live_lease_is_not_started_twice(store: JobStore) -> None:
    job_id = two_chunk_job(store)
    assert store.start_chunk(job_id, 0, OWNER_A, 60) == 1
    assert store.start_chunk(job_id, 0, OWNER_B, 60) is None, "held by A"
    assert store.lease_owner(job_id, 0) == OWNER_A
    assert store.start_chunk(job_id, 0, OWNER_B, 60, takeover=[OWNER_A]) == 2, "A is dead"
    assert store.lease_owner(job_id, 0) == OWNER_B


def test_an_expired_lease_is_requeued_once_and_counted_lost(store: JobStore) -> None:
    job_id = two_chunk_job(store)
    store.start_chunk(job_id, 0, OWNER_A, 0.2)
    store.start_chunk(job_id, 1, OWNER_B, 60)
    assert store.requeue_expired(60) == []
    time.sleep(0.3)
    barrier, found = Barrier(4), []

    def sweep() -> None:
        barrier.wait()
        found.extend(store.requeue_expired(60))

    threads = [Thread(target=sweep) for _ in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert found == [(job_id, 0)], "exactly one sweeper dispatches the expired chunk"
    assert chunk_states(store, job_id) == ["queued", "running"]
    with store.engine.connect() as connection:
        lost = connection.execute(select(chunks.c.lost).order_by(chunks.c.idx)).scalars().all()
    assert lost == [1, 0]
    assert store.start_chunk(job_id, 0, OWNER_B, 60) == 2


def test_renewal_keeps_a_lease_and_a_late_finish_is_harmless(store: JobStore) -> None:
    job_id = two_chunk_job(store)
    store.start_chunk(job_id, 0, OWNER_A, 0.5)
    _, first = lease_of(store, job_id, 0)
    assert store.renew_leases([OWNER_A], 60) == 1
    _, renewed = lease_of(store, job_id, 0)
    assert first is not None and renewed is not None and renewed > first
    assert store.expire_leases([OWNER_A]) == 1
    assert store.requeue_expired(60) == [(job_id, 0)]
    assert store.start_chunk(job_id, 0, OWNER_B, 60) == 2
    assert not store.complete_chunk(job_id, 0, {"attempt": 2})
    assert not store.complete_chunk(job_id, 0, {"attempt": 1}), "the late first attempt"
    assert store.start_chunk(job_id, 0, OWNER_A, 60) is None, "a finished chunk is not restarted"
    assert store.complete_chunk(job_id, 1, {"attempt": 1})
    assert store.chunk_results(job_id)[0] == {"attempt": 2}, "the first finish is kept"
    assert lease_of(store, job_id, 0) == (None, None)


def test_a_node_hands_back_its_running_chunks(store: JobStore) -> None:
    job_id = two_chunk_job(store)
    store.start_chunk(job_id, 0, "host-a:10/11", 60)
    store.start_chunk(job_id, 1, "host-a:100/101", 60)
    assert store.release_leases("host-a:10") == [(job_id, 0)]
    assert lease_of(store, job_id, 0)[0] is None
    assert store.requeue_expired(60) == [(job_id, 0)], "the next sweep dispatches it"
    assert chunk_states(store, job_id) == ["queued", "running"]
    assert store.start_chunk(job_id, 0, OWNER_B, 60) == 2
    with store.engine.connect() as connection:
        assert connection.execute(select(chunks.c.lost)).scalars().all() == [0, 0], "not lost"


@pytest.mark.parametrize(
    ("settings", "named"),
    [
        ({"chunk_lease_s": 10, "chunk_heartbeat_s": 10}, "GEARVIB_CHUNK_LEASE_S (10)"),
        ({"task_soft_time_limit_s": 9, "task_hard_time_limit_s": 9}, "GEARVIB_TASK_HARD"),
        ({"broker_visibility_timeout_s": 100}, "GEARVIB_TASK_HARD_TIME_LIMIT_S (3900)"),
    ],
)
def test_contradicting_settings_are_refused_naming_both(
    settings: dict[str, float], named: str
) -> None:
    with pytest.raises(ValueError) as refused:
        check_settings(Settings(**settings))  # type: ignore[arg-type]
    assert named in str(refused.value) and "\n" not in str(refused.value)
    assert str(refused.value).count("GEARVIB_") == 2


@pytest.mark.parametrize("command", ["worker", "serve"])
def test_processes_refuse_to_start_with_a_lease_shorter_than_the_heartbeat(
    tmp_path: Path, command: str
) -> None:
    env = service_env(
        tmp_path,
        GEARVIB_BROKER_URL="redis://127.0.0.1:1/0",
        GEARVIB_CHUNK_LEASE_S="20",
        GEARVIB_CHUNK_HEARTBEAT_S="30",
    )
    assert refusal(command, env) == [
        (
            "gearvib: GEARVIB_CHUNK_HEARTBEAT_S (30) must be below GEARVIB_CHUNK_LEASE_S (20): "
            "leases would run out between renewals"
        )
    ]


def test_the_lease_is_renewed_while_the_chunk_sits_in_one_numba_call(tmp_path: Path) -> None:
    """One sweep frequency of 24 000 periods is one compiled call of 4.8 s or more; over 8 s of
    such calls the lease (3 s, renewed every 0.3 s by the service, not by the computing
    process, whose own thread would wait out each call) never runs out and the chunk is never
    dispatched again; then the job is cancelled. (With a 1.5 s lease and three suites on the
    two cores, one renewal came 0.2 s late.)"""
    with embedded_service(
        tmp_path, 1, GEARVIB_CHUNK_LEASE_S="3.0", GEARVIB_CHUNK_HEARTBEAT_S="0.3"
    ) as (service, store):
        with httpx.Client(base_url=service.url, timeout=30) as client:
            job = client.post("/api/v1/jobs", json=slow_sweep(4, periods=24000)).json()
            wait_for(lambda: running_sweep_chunks(store, job["id"]), 120, service.log)
            (idx,) = running_sweep_chunks(store, job["id"])
            seen, late = [], []
            watch_until = time.monotonic() + 8
            while time.monotonic() < watch_until:
                _, expires = lease_of(store, job["id"], idx)
                assert expires is not None
                seen.append(expires)
                late.append((datetime.now(UTC) - expires).total_seconds())
                time.sleep(0.1)
            assert running_sweep_chunks(store, job["id"]) == [idx], "still the same chunk"
            client.post(f"/api/v1/jobs/{job['id']}/cancel")
        with store.engine.connect() as connection:
            row = connection.execute(
                select(chunks.c.attempts, chunks.c.lost).where(
                    chunks.c.job_id == job["id"], chunks.c.idx == idx
                )
            ).one()
    print(f"lease renewals seen: {len(set(seen))}, latest check {max(late):+.2f} s past expiry")
    assert len(set(seen)) >= 10, "the lease was renewed during the compiled calls"
    assert max(late) < 0, "the lease never ran out"
    assert tuple(row) == (1, 0), "the chunk was not dispatched again"


def test_a_chunk_dispatched_again_but_not_started_is_dispatched_once_more(store: JobStore) -> None:
    job_id = two_chunk_job(store)
    store.start_chunk(job_id, 0, OWNER_A, 0.1)
    time.sleep(0.2)
    assert store.requeue_expired(2.0 / REDISPATCH_LEASES) == [(job_id, 0)]
    assert store.requeue_expired(2.0 / REDISPATCH_LEASES) == [], "it has a while to start"
    time.sleep(2.2)
    assert store.requeue_expired(60) == [(job_id, 0)], "its message was lost: again"
    assert store.requeue_expired(60) == [] and chunk_states(store, job_id) == ["queued", "queued"]
    with store.engine.connect() as connection:
        assert connection.execute(select(chunks.c.lost)).scalars().all() == [1, 0], "lost once"
    assert store.start_chunk(job_id, 0, OWNER_B, 60) == 2


def test_a_message_reserved_by_a_node_that_died_is_dispatched_again(store: JobStore) -> None:
    job_id = two_chunk_job(store)
    store.reserve_chunk(job_id, 0, "host-a:10/reserved", 0.2)
    assert store.lease_owners("host-a:10") == ["host-a:10/reserved"]
    assert store.requeue_expired(60) == [], "reserved and not yet expired"
    time.sleep(0.3)
    assert store.requeue_expired(60) == [(job_id, 0)], "the node died holding the message"
    assert store.start_chunk(job_id, 0, OWNER_B, 60) == 1


def test_a_reservation_whose_message_the_live_node_dropped_is_dispatched_again(
    store: JobStore,
) -> None:
    """A broker connection lost makes Celery drop the node's prefetched messages: the node's
    heartbeat must stop renewing their reservations, so that a sweep sends them again."""
    job_id = two_chunk_job(store)
    node = "host-a:10"
    for idx in (0, 1):
        store.reserve_chunk(job_id, idx, node + RESERVED, 60)
    sent: list[tuple[str, list[int]]] = []
    heartbeat = Heartbeat(
        store, "celery", 2, lambda job, idx: sent.append((job, idx)), node, lambda: {(job_id, 1)}
    )
    heartbeat.beat()
    assert store.reservations(node) == [(job_id, 1)], "the held message keeps its reservation"
    assert heartbeat.sweep() == [(job_id, 0)] and sent == [(job_id, [0])]
    with store.engine.connect() as connection:
        assert connection.execute(select(chunks.c.lost)).scalars().all() == [0, 0], "not lost"


def sweeper_with_backlog(
    store: JobStore, waiting: list[int | Exception], lease_s: float
) -> tuple[Sweeper, list[tuple[str, list[int]]]]:
    """A sweeper whose broker queue holds ``waiting[0]`` messages (or fails with it)."""
    sent: list[tuple[str, list[int]]] = []

    def backlog() -> int:
        if isinstance(waiting[0], Exception):
            raise waiting[0]
        return waiting[0]

    sweeper = Sweeper(store, lambda job, idx: sent.append((job, idx)), "host-a:10", backlog)
    sweeper.lease_s = lease_s
    return sweeper, sent


def test_a_message_lost_before_a_node_recorded_it_is_sent_again_once_the_queue_is_empty(
    store: JobStore,
) -> None:
    """A node killed just after taking a chunk's message from the broker, before its
    reservation reached the store: the chunk stays queued, held by nobody, while the message
    waits for the broker's visibility timeout (over an hour by default)."""
    job_id, other = two_chunk_job(store), two_chunk_job(store)
    store.reserve_chunk(job_id, 1, "host-b:20" + RESERVED, 60)
    store.cancel_job(other)
    waiting: list[int | Exception] = [0]
    sweeper, sent = sweeper_with_backlog(store, waiting, 0.3)
    assert sweeper.sweep() == [], "queued less than a lease ago"
    time.sleep(0.4)
    waiting[0] = 3
    assert sweeper.sweep() == [] and sent == [], "its message may still wait in the queue"
    waiting[0] = ConnectionError("broker down")
    assert sweeper.sweep() == [], "the broker does not answer: nothing to dispatch to"
    waiting[0] = 0
    assert sweeper.sweep() == [(job_id, 0)] and sent == [(job_id, [0])], "lost: sent again"
    assert sweeper.sweep() == [], "once: it has REDISPATCH_LEASES leases to start"
    assert store.start_chunk(job_id, 0, OWNER_A, 60) == 1
    with store.engine.connect() as connection:
        assert connection.execute(select(chunks.c.lost)).scalars().all() == [0] * 4


def test_a_job_submitted_while_the_broker_is_down_is_queued_and_sent_when_it_is_back(
    store: JobStore,
) -> None:
    class BrokerDown:
        name = "celery"

        def submit(self, job_id: str, chunk_indices: list[int]) -> None:
            raise RunnerUnavailable(job_id, "the broker is unavailable: connection refused")

        def health(self) -> dict[str, Any]:
            return {"mode": self.name, "ok": False}

    spec = parse_spec(load_example("geometry--table2.1-unmodified-spur"))
    job, created = submit_job(store, BrokerDown(), spec)
    assert created and job.status == "queued"
    assert job.message == (
        "queued; not dispatched yet: the broker is unavailable: connection refused"
    )
    sweeper, sent = sweeper_with_backlog(store, [0], 60)
    assert sweeper.sweep() == [(job.id, 0)] and sent == [(job.id, [0])], "sent at the next sweep"
    assert sweeper.sweep() == []
    with store.engine.connect() as connection:
        assert connection.execute(select(chunks.c.lost)).scalars().all() == [0], "not lost"
