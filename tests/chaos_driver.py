"""A chaos run on the distributed path: the API and two Celery nodes on a private append-only
redis-server and a fresh PostgreSQL database; client threads submit distinct jobs (geometry,
planetary modes, short nonlinear sweeps; some cancelled) and follow them, retrying refused or
failed requests, while a driver kills a random pool process every few seconds, kills a whole
node and starts a new one, restarts Redis and restarts the API.

Shared by tests/worker/test_chaos_soak.py (assertions) and bench/bench_chaos.py (figures).
"""

import random
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import httpx
from fault_injection import Cluster, Worker, kill
from load_driver import percentiles
from support import load_example, wait_for

JOBS = "/api/v1/jobs"
CHAOS_SETTINGS = {
    "GEARVIB_CHUNK_LEASE_S": "6",
    "GEARVIB_CHUNK_HEARTBEAT_S": "1.5",
    "GEARVIB_MAX_CHUNK_ATTEMPTS": "12",
}
"""Short leases so that a lost node's chunks come back within seconds; default time limits; a
pool process killed every few seconds can hit one chunk more often than a real failure rate
would, so more attempts than the default 3 are allowed."""
TERMINAL = ("succeeded", "failed", "cancelled")


def chaos_specs(
    count: int, cancel_every: int = 20, numerical_every: int = 15
) -> list[dict[str, Any]]:
    """``count`` distinct job specs cycling geometry, planetary modes and a short nonlinear
    multiple-scales sweep (closed form, one chunk; every ``numerical_every``-th with a
    numerical sweep of 2 bands each way, five chunks); every ``cancel_every``-th is marked to
    be cancelled by its client (key ``_cancel``, not sent)."""
    geometry = load_example("geometry--table2.1-unmodified-spur")
    modes = load_example("planetary-modes--table5.1-p4")
    sweep = load_example("multiple-scales--fig4.4")
    sweep["options"].update(
        points=50, numerical_Omega_step=0.1, max_periods=30, steps_per_period=32
    )
    specs = []
    for i in range(count):
        kind = i % 3
        if kind == 0:
            spec = {**geometry, "design": {**geometry["design"], "torque_Nm": 100.0 + 0.5 * i}}
        elif kind == 1:
            spec = {**modes, "design": {**modes["design"], "face_width_mm": 15.0 + 0.01 * i}}
        else:
            numerical = i % numerical_every == numerical_every - 1
            options = {**sweep["options"], "numerical": numerical}
            design = {**sweep["design"], "mu": 0.008 + 1e-6 * i}
            spec = {**sweep, "design": design, "options": options}
        specs.append({**spec, "_cancel": i % cancel_every == cancel_every - 1})
    return specs


@dataclass
class ChaosReport:
    """What the clients and the driver saw."""

    ids: dict[int, str] = field(default_factory=dict)
    finals: dict[str, str] = field(default_factory=dict)
    results: dict[str, Any] = field(default_factory=dict)
    cancelled: set[str] = field(default_factory=set)
    refused: int = 0
    retried: int = 0
    status_s: list[float] = field(default_factory=list)
    faults: list[str] = field(default_factory=list)
    recoveries: dict[str, list[float]] = field(default_factory=dict)
    wall_s: float = 0.0

    def progress_line(self) -> str:
        """Where a run stands: jobs submitted and ended, faults injected so far."""
        ended = list(self.finals.values())
        counts = ", ".join(f"{s} {ended.count(s)}" for s in TERMINAL if s in ended)
        return (
            f"[{self.wall_s:7.1f} s] submitted {len(self.ids)}, ended {len(ended)} ({counts}), "
            f"status polls {len(self.status_s)}, faults {len(self.faults)}"
        )

    def lines(self) -> list[str]:
        """The figures, one per line."""
        p50, p95, p99, top = percentiles(self.status_s)
        rate = len(self.finals) / max(self.wall_s, 1e-9)
        out = [
            (
                f"jobs {len(self.ids)}, ended {len(self.finals)} "
                f"({', '.join(f'{s} {list(self.finals.values()).count(s)}' for s in TERMINAL)}), "
                f"wall {self.wall_s:.1f} s, throughput {rate:.2f} jobs/s"
            ),
            (
                f"requests refused (503) {self.refused}, retried after a connection error "
                f"{self.retried}"
            ),
            (
                f"status polls {len(self.status_s)}: p50 {1e3 * p50:.1f} ms, p95 {1e3 * p95:.1f} "
                f"ms, p99 {1e3 * p99:.1f} ms, max {1e3 * top:.1f} ms"
            ),
            f"faults injected: {len(self.faults)} ({', '.join(sorted(set(self.faults)))})",
        ]
        for name, times in sorted(self.recoveries.items()):
            listed = ", ".join(f"{t:.1f}" for t in times)
            out.append(f"recovery after {name}: {listed} s")
        return out


class Client:
    """One client thread: submits its specs, cancels the marked ones, follows all to the end."""

    def __init__(
        self,
        url: str,
        specs: list[tuple[int, dict[str, Any]]],
        report: ChaosReport,
        lock: threading.Lock,
        deadline: float,
        submit_every_s: float = 0.0,
    ) -> None:
        self.http = httpx.Client(base_url=url, timeout=30)
        self.specs, self.report, self.lock, self.deadline = specs, report, lock, deadline
        self.submit_every_s = submit_every_s

    def request(self, method: str, path: str, **kwargs: Any) -> httpx.Response:
        """Send until answered (the API may be restarting), waiting out 503s."""
        while True:
            try:
                response = self.http.request(method, path, **kwargs)
            except httpx.HTTPError:
                with self.lock:
                    self.report.retried += 1
                if time.monotonic() > self.deadline:
                    raise
                time.sleep(0.5)
                continue
            if response.status_code == 503 and time.monotonic() < self.deadline:
                with self.lock:
                    self.report.refused += 1
                time.sleep(1.0)
                continue
            return response

    def submit(self, number: int, spec: dict[str, Any]) -> str:
        body = {key: value for key, value in spec.items() if key != "_cancel"}
        response = self.request("POST", JOBS, json=body)
        assert response.status_code in (200, 202), response.text
        job_id = str(response.json()["id"])
        if spec["_cancel"]:
            self.request("POST", f"{JOBS}/{job_id}/cancel")
            with self.lock:
                self.report.cancelled.add(job_id)
        with self.lock:
            self.report.ids[number] = job_id
        return job_id

    def run(self) -> None:
        pending = []
        for number, spec in self.specs:
            pending.append(self.submit(number, spec))
            time.sleep(self.submit_every_s)
        while pending and time.monotonic() < self.deadline:
            still = []
            for job_id in pending:
                start = time.perf_counter()
                response = self.request("GET", f"{JOBS}/{job_id}")
                elapsed = time.perf_counter() - start
                status = response.json()["status"]
                with self.lock:
                    self.report.status_s.append(elapsed)
                if status not in TERMINAL:
                    still.append(job_id)
                    continue
                result = None
                if status == "succeeded":
                    result = self.request("GET", f"{JOBS}/{job_id}/result").json()
                with self.lock:
                    self.report.finals[job_id] = status
                    if result is not None:
                        self.report.results[job_id] = result
            pending = still
            time.sleep(0.2)
        self.http.close()


class ChaosDriver:
    """Injects the faults into a running cluster until told to stop."""

    def __init__(
        self,
        cluster: Cluster,
        report: ChaosReport,
        lock: threading.Lock,
        pool_kill_every_s: float,
        seed: int = 19,
    ) -> None:
        self.cluster, self.report, self.lock = cluster, report, lock
        self.every_s, self.random = pool_kill_every_s, random.Random(seed)
        self.stopping = threading.Event()
        self.names = iter(f"node{i}" for i in range(3, 100))

    def live_nodes(self) -> list[Worker]:
        return [node for node in self.cluster.workers if node.process.poll() is None]

    def note(self, fault: str, started: float) -> None:
        with self.lock:
            self.report.faults.append(fault)
            self.report.recoveries.setdefault(fault, []).append(time.monotonic() - started)

    def healthy(self) -> bool:
        """The API answers /health with 200 (store and broker reachable)."""
        return httpx.get(f"{self.cluster.service.url}/health", timeout=5).status_code == 200

    def kill_pool_process(self) -> None:
        nodes = [node for node in self.live_nodes() if node.pool()]
        if nodes:
            node = self.random.choice(nodes)
            before = set(node.pool())
            kill(self.random.choice(sorted(before)))
            start = time.monotonic()
            wait_for(lambda: len(set(node.pool()) - before) >= 1, 60, self.cluster.log)
            self.note("pool process killed (replaced)", start)

    def replace_node(self) -> None:
        doomed = self.random.choice(self.live_nodes())
        doomed.kill_node()
        start = time.monotonic()
        self.cluster.worker(next(self.names), concurrency=2)
        self.note("node killed (new node serving)", start)

    def restart_redis(self) -> None:
        self.cluster.redis.stop()
        start = time.monotonic()
        time.sleep(2)
        self.cluster.redis.start()
        wait_for(self.healthy, 120, self.cluster.log)
        self.note("Redis restarted (health ok)", start)

    def restart_api(self) -> None:
        self.cluster.service.stop()
        start = time.monotonic()
        self.cluster.service.start()
        wait_for(self.healthy, 120, self.cluster.service.log)
        self.note("API restarted (health ok)", start)

    def run(self, schedule: list[str]) -> None:
        """Kill a pool process every ``pool_kill_every_s``; between kills, the next big fault
        of ``schedule`` (``node``, ``redis``, ``api``) in turn."""
        big = {"node": self.replace_node, "redis": self.restart_redis, "api": self.restart_api}
        steps = iter(schedule)
        while not self.stopping.wait(self.every_s):
            self.kill_pool_process()
            step = next(steps, None)
            if step is not None and not self.stopping.is_set():
                big[step]()


def run_chaos(
    data: Path,
    database_url: str,
    specs: list[dict[str, Any]],
    clients: int,
    schedule: list[str],
    pool_kill_every_s: float = 5.0,
    timeout_s: float = 600,
    submit_every_s: float = 0.0,
    report: ChaosReport | None = None,
    progress_every_s: float | None = None,
) -> ChaosReport:
    """Run the clients against a fresh cluster while the driver injects faults; each client
    waits ``submit_every_s`` between its submissions (so that a small run outlasts the
    schedule of faults). Fills ``report`` (a new one by default), and prints its progress line
    every ``progress_every_s``. Client threads are daemons: a run stopped by a signal (the
    cluster stopped on the way out) does not wait for them."""
    report, lock = report or ChaosReport(), threading.Lock()
    with Cluster(data, database_url, CHAOS_SETTINGS) as cluster:
        cluster.worker("node1", concurrency=2)
        cluster.worker("node2", concurrency=2)
        deadline = time.monotonic() + timeout_s
        numbered = list(enumerate(specs))
        threads = [
            threading.Thread(
                target=Client(
                    cluster.service.url,
                    numbered[i::clients],
                    report,
                    lock,
                    deadline,
                    submit_every_s,
                ).run,
                daemon=True,
            )
            for i in range(clients)
        ]
        driver = ChaosDriver(cluster, report, lock, pool_kill_every_s)
        chaos = threading.Thread(target=driver.run, args=(schedule,), daemon=True)
        start = time.perf_counter()
        for thread in threads:
            thread.start()
        chaos.start()
        for thread in threads:
            while thread.is_alive():
                thread.join(progress_every_s)
                report.wall_s = time.perf_counter() - start
                if progress_every_s is not None and thread.is_alive():
                    with lock:
                        print(report.progress_line(), flush=True)
        driver.stopping.set()
        chaos.join()
        report.wall_s = time.perf_counter() - start
    return report
