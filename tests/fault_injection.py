"""Fault injection for the fault tests: worker processes found through /proc and killed, a
private redis-server to stop and restart, slow sweeps to interrupt, chunk attempts read from
the store."""

import os
import signal
import subprocess
import time
from pathlib import Path
from typing import Any

import redis
from sqlalchemy import select
from support import load_example, wait_for

from gearvib.jobs.store import JobStore, chunks


def slow_sweep(points_per_chunk: int, chunks_per_sweep: int = 1) -> dict[str, Any]:
    """A multiple-scales job whose numerical sweep bands each integrate ``points_per_chunk``
    frequencies for 1000 periods of 2048 RK4 steps (a tolerance never met: about 0.2 s per
    frequency on a free core), reporting progress after each. Chunks: one closed-form, then
    ``chunks_per_sweep`` per sweep (up, down)."""
    spec = load_example("multiple-scales--fig4.4")
    options = spec["options"]
    span = options["Omega_max"] - options["Omega_min"]
    total = points_per_chunk * chunks_per_sweep
    options.update(
        numerical=True, numerical_bands=chunks_per_sweep, numerical_Omega_step=span / total,
        numerical_overlap_Omega=0.0, steps_per_period=2048, max_periods=1000, settle_tolerance=1e-15,
    )
    spec["force"] = True
    return spec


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


class RedisServer:
    """A private redis-server on ``port`` with an append-only file in ``directory``, so that
    queued messages survive its restart (the machine's Redis is never touched)."""

    def __init__(self, port: int, directory: Path) -> None:
        self.port, self.directory = port, directory
        self.url = f"redis://127.0.0.1:{port}/0"
        self.process: subprocess.Popen[bytes] | None = None

    def start(self) -> "RedisServer":
        self.process = subprocess.Popen(
            ["redis-server", "--port", str(self.port), "--bind", "127.0.0.1", "--save", "",
             "--appendonly", "yes", "--appendfsync", "always", "--dir", str(self.directory)],
            stdout=(self.directory / "redis.log").open("ab"), stderr=subprocess.STDOUT,
        )
        wait_for(self.answers, 20, self.directory / "redis.log")
        return self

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
