"""Helpers for the test suite: examples, ports, service subprocesses, polling."""

import json
import os
import socket
import subprocess
import sys
import time
import uuid
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import httpx

REPO = Path(__file__).resolve().parent.parent
EXAMPLES = REPO / "examples"
SHARED_REFERENCE = REPO.parent / "shared" / "reference"
"""Reference data shared by the sessions (not tracked); tests skip when it is absent."""
POSTGRES_ADMIN_URL = "postgresql+psycopg://postgres@127.0.0.1:5432/postgres"
START_S = 180
"""Deadline for a service subprocess to answer /health: imports and a pool of spawned worker
processes take seconds on a free machine and minutes when every core is busy."""


def load_example(name: str) -> dict[str, Any]:
    """The job spec ``examples/<name>.json``."""
    return json.loads((EXAMPLES / f"{name}.json").read_text())


def free_port() -> int:
    """An unused TCP port on the loopback interface."""
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


class Service:
    """A ``gearvib serve`` subprocess."""

    def __init__(self, env: dict[str, str], log: Path) -> None:
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.env, self.log = env, log
        self.process: subprocess.Popen[bytes] | None = None

    def start(self) -> "Service":
        handle = self.log.open("ab")
        self.process = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "gearvib",
                "serve",
                "--port",
                str(self.port),
                "--log-level",
                "warning",
            ],
            env=self.env,
            stdout=handle,
            stderr=subprocess.STDOUT,
            cwd=REPO,
        )
        wait_for(
            lambda: httpx.get(f"{self.url}/health", timeout=1).status_code == 200,
            START_S,
            self.log,
        )
        return self

    def stop(self) -> None:
        if self.process is not None:
            self.process.terminate()
            try:
                self.process.wait(timeout=15)
            except subprocess.TimeoutExpired:
                self.process.kill()
            self.process = None


def wait_for(condition: Any, timeout_s: float, log: Path | None = None) -> None:
    """Poll ``condition`` until it is true; fail with the log tail after ``timeout_s``."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        try:
            if condition():
                return
        except (httpx.HTTPError, OSError):
            pass
        time.sleep(0.2)
    tail = log.read_text()[-3000:] if log is not None and log.exists() else ""
    raise AssertionError(f"condition not met within {timeout_s} s\n{tail}")


def service_env(data_dir: Path, **extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("GEARVIB_")}
    env.update(
        {
            "GEARVIB_DATA_DIR": str(data_dir),
            "GEARVIB_LOCAL_WORKERS": "2",
            "GEARVIB_PROGRESS_INTERVAL_S": "0.05",
        }
    )
    env.update(extra)
    return env


def wait_for_job(http: httpx.Client, job_id: str, timeout_s: float = 120) -> dict[str, Any]:
    """Poll a job until it ends; returns its final status."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        job: dict[str, Any] = http.get(f"/api/v1/jobs/{job_id}").json()
        if job["status"] in ("succeeded", "failed", "cancelled"):
            return job
        time.sleep(0.2)
    raise AssertionError(f"job {job_id} did not end within {timeout_s} s")


@contextmanager
def fresh_database(prefix: str = "gearvib_test") -> Iterator[str]:
    """The URL of a new PostgreSQL database on the machine's server, dropped on exit."""
    from sqlalchemy import create_engine, text

    name = f"{prefix}_{uuid.uuid4().hex[:12]}"
    admin = create_engine(POSTGRES_ADMIN_URL, isolation_level="AUTOCOMMIT")
    with admin.connect() as connection:
        connection.execute(text(f'CREATE DATABASE "{name}"'))
    try:
        yield f"postgresql+psycopg://postgres@127.0.0.1:5432/{name}"
    finally:
        with admin.connect() as connection:
            connection.execute(text(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)'))
        admin.dispose()


def gearvib(
    *args: str, stdin: str | None = "", env: dict[str, str] | None = None, timeout: float = 600
) -> subprocess.CompletedProcess[str]:
    """``gearvib <args>`` in a subprocess from the repository (``python -m gearvib``), its
    output captured as text (stdin an empty pipe unless given); never raises on a non-zero
    exit."""
    return subprocess.run(
        [sys.executable, "-m", "gearvib", *args],
        check=False,
        input=stdin,
        env=env,
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=timeout,
    )


def refusal(command: str, env: dict[str, str]) -> list[str]:
    """The stderr lines of ``gearvib <command>``, which must refuse to start (exit 2)."""
    done = gearvib(command, env=env, timeout=120)
    assert done.returncode == 2, done.stderr
    return done.stderr.strip().splitlines()
