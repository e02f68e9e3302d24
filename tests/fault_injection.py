"""Fault injection for the fault tests: worker processes found through /proc and killed, a
private redis-server to stop and restart, a service with Celery workers on it, slow sweeps to
interrupt, chunk attempts read from the store."""

import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Self

import httpx
import redis
from sqlalchemy import select
from support import REPO, Service, free_port, load_example, service_env, wait_for, wait_for_job

from gearvib.jobs.store import JobStore, chunks


def slow_sweep(
    points_per_chunk: int, chunks_per_sweep: int = 1, periods: int = 1000
) -> dict[str, Any]:
    """A multiple-scales job whose numerical sweep bands each integrate ``points_per_chunk``
    frequencies for ``periods`` periods of 2048 RK4 steps, reporting progress after each
    frequency. The oscillator is so lightly damped (μ = 1e-6) and the tolerance so tight that
    no frequency settles: each takes all its periods, about 0.2 s per 1000 on a free core, in
    one call of compiled code.
    Chunks: one closed-form, then ``chunks_per_sweep`` per sweep (up, down)."""
    spec = load_example("multiple-scales--fig4.4")
    spec["design"]["mu"] = 1e-6
    options = spec["options"]
    span = options["Omega_max"] - options["Omega_min"]
    options.update(
        points=50,
        numerical=True,
        numerical_bands=chunks_per_sweep,
        numerical_Omega_step=span / (points_per_chunk * chunks_per_sweep),
        numerical_overlap_Omega=0.0,
        steps_per_period=2048,
        max_periods=periods,
        settle_tolerance=1e-15,
    )
    spec["force"] = True
    return spec


def finished_job(client: httpx.Client) -> tuple[str, str]:
    """A geometry job run to success before a fault: its id and its result as served."""
    job = client.post(
        "/api/v1/jobs", json=load_example("geometry--table2.1-modified-helical")
    ).json()
    assert wait_for_job(client, job["id"])["status"] == "succeeded"
    return job["id"], client.get(f"/api/v1/jobs/{job['id']}/result").text


def children(parent: int) -> list[int]:
    """PIDs of the live child processes of ``parent``."""
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        fields = stat.rsplit(")", 1)[1].split()
        if int(fields[1]) == parent and fields[0] != "Z":
            found.append(int(entry.name))
    return found


def command_line(pid: int) -> str:
    """The command line of ``pid`` ('' once it has gone)."""
    try:
        return (Path("/proc") / str(pid) / "cmdline").read_bytes().replace(b"\0", b" ").decode()
    except OSError:
        return ""


def chunk_processes(service_pid: int) -> list[int]:
    """The embedded runner's worker processes of a ``gearvib serve`` process."""
    return [pid for pid in children(service_pid) if "spawn_main" in command_line(pid)]


def cpu_ticks(pid: int) -> int:
    """User plus system CPU time of ``pid`` in clock ticks (0 once it has gone)."""
    try:
        fields = (Path("/proc") / str(pid) / "stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return 0
    return int(fields[11]) + int(fields[12])


def niceness(pid: int) -> int:
    """The niceness of ``pid``."""
    return os.getpriority(os.PRIO_PROCESS, pid)


def busiest(pids: list[int], window_s: float = 0.5) -> int:
    """The process of ``pids`` that used the most CPU over ``window_s``."""
    before = {pid: cpu_ticks(pid) for pid in pids}
    time.sleep(window_s)
    return max(pids, key=lambda pid: cpu_ticks(pid) - before[pid])


def kill(pid: int) -> None:
    """SIGKILL ``pid`` (no-op if it has gone)."""
    try:
        os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


def attempts(store: JobStore, job_id: str) -> list[int]:
    """How many times each chunk of ``job_id`` was started, in chunk order."""
    with store.engine.connect() as connection:
        rows = connection.execute(
            select(chunks.c.attempts).where(chunks.c.job_id == job_id).order_by(chunks.c.idx)
        )
        return [int(row.attempts) for row in rows]


def chunk_states(store: JobStore, job_id: str) -> list[str]:
    """The status of each chunk of ``job_id``, in chunk order."""
    with store.engine.connect() as connection:
        rows = connection.execute(
            select(chunks.c.status).where(chunks.c.job_id == job_id).order_by(chunks.c.idx)
        )
        return [str(row.status) for row in rows]


def running_sweep_chunks(store: JobStore, job_id: str) -> list[int]:
    """Indices of the running chunks of ``job_id`` that are numerical sweep bands."""
    return [
        i for i, state in enumerate(chunk_states(store, job_id)) if state == "running" and i > 0
    ]


@contextmanager
def embedded_service(
    data: Path, workers: int, **settings: str
) -> Iterator[tuple[Service, JobStore]]:
    """An embedded service with ``workers`` processes (``settings`` added to its environment),
    and its SQLite store opened directly; stopped on exit."""
    env = service_env(data, GEARVIB_LOCAL_WORKERS=str(workers), **settings)
    service = Service(env, data / "serve.log").start()
    try:
        assert service.process is not None
        pid = service.process.pid
        wait_for(lambda: len(chunk_processes(pid)) == workers, 60, service.log)
        yield service, JobStore(f"sqlite:///{data / 'gearvib.sqlite3'}")
    finally:
        service.stop()


class RedisServer:
    """A private redis-server on ``port`` with an append-only file in ``directory``, so that
    queued messages survive its restart (the machine's Redis is never touched)."""

    def __init__(self, port: int, directory: Path) -> None:
        self.port, self.directory = port, directory
        self.url = f"redis://127.0.0.1:{port}/0"
        self.process: subprocess.Popen[bytes] | None = None

    def start(self) -> "RedisServer":
        self.process = subprocess.Popen(
            [
                "redis-server",
                "--port",
                str(self.port),
                "--bind",
                "127.0.0.1",
                "--save",
                "",
                "--appendonly",
                "yes",
                "--appendfsync",
                "always",
                "--dir",
                str(self.directory),
            ],
            stdout=(self.directory / "redis.log").open("ab"),
            stderr=subprocess.STDOUT,
        )
        try:
            wait_for(self.answers, 20, self.directory / "redis.log")
        except AssertionError:
            self.stop()
            raise
        return self

    def queued(self, queue: str = "celery") -> int:
        """Messages waiting in ``queue``."""
        return int(redis.Redis.from_url(self.url).llen(queue))

    def answers(self) -> bool:
        """True when the server answers a PING."""
        try:
            return bool(redis.Redis.from_url(self.url, socket_connect_timeout=1).ping())
        except redis.RedisError:
            return False

    def stop(self) -> None:
        """SIGTERM: Redis shuts down cleanly, its append-only file complete."""
        if self.process is not None:
            self.process.terminate()
            self.process.wait(timeout=20)
            self.process = None


class Worker:
    """A ``gearvib worker`` in its own process group: the supervisor (``process``), its Celery
    node (a child, started again when it exits on its own) and the node's pool processes."""

    def __init__(self, env: dict[str, str], log: Path, name: str, concurrency: int) -> None:
        self.name = name
        self.process = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "gearvib",
                "worker",
                "--concurrency",
                str(concurrency),
                "--hostname",
                f"{name}@%h",
            ],
            env=env,
            stdout=log.open("ab"),
            stderr=subprocess.STDOUT,
            cwd=REPO,
            start_new_session=True,
        )

    def node_pid(self) -> int | None:
        """PID of the Celery node now running (None between two of its runs)."""
        nodes = children(self.process.pid)
        return nodes[0] if nodes else None

    def pool(self) -> list[int]:
        """PIDs of the node's pool processes."""
        node = self.node_pid()
        return children(node) if node is not None else []

    def kill_node(self) -> None:
        """SIGKILL the node and its pool at once, as a machine failure would."""
        try:
            os.killpg(self.process.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.process.wait(timeout=10)

    def stop(self) -> None:
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.kill_node()


class Cluster:
    """A private redis-server, a PostgreSQL store, one service and the workers started on it."""

    def __init__(self, data: Path, database_url: str, settings: dict[str, str]) -> None:
        self.data = data
        self.redis = RedisServer(free_port(), data).start()
        self.env = service_env(
            data, GEARVIB_BROKER_URL=self.redis.url, GEARVIB_DATABASE_URL=database_url, **settings
        )
        self.log = data / "workers.log"
        try:
            self.service = Service(self.env, data / "serve.log").start()
        except AssertionError:
            self.redis.stop()
            raise
        self.store = JobStore(database_url)
        self.workers: list[Worker] = []

    def worker(self, name: str, concurrency: int = 1, **settings: str) -> Worker:
        """Start a worker node (``settings`` added to its environment) and wait until the
        service sees it with the others."""
        node = Worker(self.env | settings, self.log, name, concurrency)
        self.workers.append(node)
        wanted = sum(w.process.poll() is None for w in self.workers)
        wait_for(lambda: self.health()["broker"].get("workers", 0) >= wanted, 60, self.log)
        wait_for(lambda: len(node.pool()) == concurrency, 30, self.log)
        return node

    def health(self) -> dict[str, Any]:
        return httpx.get(f"{self.service.url}/health", timeout=10).json()  # type: ignore[no-any-return]

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *_: object) -> None:
        for node in self.workers:
            node.kill_node()
        self.service.stop()
        self.redis.stop()
        self.store.engine.dispose()
