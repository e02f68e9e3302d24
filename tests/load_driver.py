"""A bounded load on a running gearvib service (loopback only, fixed job count): submit distinct
cheap jobs from several client threads, poll their status and result until every job has
succeeded, and record every unexpected answer and the latency of every request.

Shared by tests/app/test_load.py (assertions) and bench/bench_load.py (figures).
"""

import json
import statistics
import threading
import time
from dataclasses import dataclass, field
from typing import Any

import httpx
from support import load_example

JOBS = "/api/v1/jobs"


def distinct_specs(count: int) -> list[dict[str, Any]]:
    """``count`` geometry jobs of the Table 2.1 spur
    pair, each with its own torque (own spec hash)."""
    base = load_example("geometry--table2.1-unmodified-spur")
    specs = []
    for i in range(count):
        design = {**base["design"], "torque_Nm": 100.0 + 0.5 * i}
        specs.append({**base, "design": design})
    return specs


def percentiles(values: list[float]) -> tuple[float, float, float, float]:
    """(p50, p95, p99, max) of ``values``."""
    if len(values) < 2:
        return (values[0],) * 4 if values else (0.0, 0.0, 0.0, 0.0)
    cuts = statistics.quantiles(values, n=100, method="inclusive")
    return cuts[49], cuts[94], cuts[98], max(values)


@dataclass
class LoadReport:
    """What a load run saw."""

    job_ids: list[str] = field(default_factory=list)
    results: dict[str, Any] = field(default_factory=dict)
    errors: list[str] = field(default_factory=list)
    submit_s: list[float] = field(default_factory=list)
    status_s: list[float] = field(default_factory=list)
    result_s: list[float] = field(default_factory=list)
    results_refused_early: int = 0
    wall_s: float = 0.0

    @property
    def requests(self) -> int:
        """Every HTTP request made."""
        return len(self.submit_s) + len(self.status_s) + len(self.result_s)

    def merge(self, part: "LoadReport") -> None:
        """Add what one client saw."""
        self.job_ids.extend(part.job_ids)
        self.results.update(part.results)
        self.errors.extend(part.errors)
        self.submit_s.extend(part.submit_s)
        self.status_s.extend(part.status_s)
        self.result_s.extend(part.result_s)
        self.results_refused_early += part.results_refused_early

    def lines(self) -> list[str]:
        """The figures, one per line."""
        out = [
            (
                f"jobs {len(self.job_ids)} ({len(set(self.job_ids))} distinct ids), requests "
                f"{self.requests}, errors {len(self.errors)}, wall {self.wall_s:.1f} s, throughput "
                f"{self.requests / self.wall_s:.0f} requests/s, "
                f"{len(self.results) / self.wall_s:.1f} jobs/s"
            ),
            f"result reads before success answered 409: {self.results_refused_early}",
        ]
        for name, values in (
            ("submit", self.submit_s),
            ("status", self.status_s),
            ("result", self.result_s),
        ):
            p50, p95, p99, top = percentiles(values)
            out.append(
                f"{name:<6} n={len(values):>5}  p50 {1e3 * p50:6.1f} ms  p95 {1e3 * p95:6.1f} "
                f"ms  p99 {1e3 * p99:6.1f} ms  max {1e3 * top:6.1f} ms"
            )
        return out


class _Client:
    """One client thread's share of the load."""

    def __init__(
        self,
        base_url: str,
        specs: list[dict[str, Any]],
        report: LoadReport,
        lock: threading.Lock,
        deadline: float,
    ) -> None:
        self.http = httpx.Client(base_url=base_url, timeout=30)
        self.specs, self.report, self.lock, self.deadline = specs, report, lock, deadline
        self.part = LoadReport()

    def _timed(
        self, into: list[float], method: str, path: str, **kwargs: Any
    ) -> httpx.Response | None:
        start = time.perf_counter()
        try:
            response = self.http.request(method, path, **kwargs)
        except httpx.HTTPError as error:
            self.part.errors.append(f"{method} {path}: {type(error).__name__}: {error}")
            return None
        into.append(time.perf_counter() - start)
        return response

    def _status(self, job_id: str) -> str | None:
        response = self._timed(self.part.status_s, "GET", f"{JOBS}/{job_id}")
        if response is None:
            return None
        if response.status_code != 200:
            self.part.errors.append(
                f"status of {job_id}: HTTP {response.status_code} {response.text[:200]}"
            )
            return None
        return str(response.json()["status"])

    def _result(self, job_id: str, succeeded: bool) -> None:
        """Read the result; before success it must be refused with 409, after it complete JSON."""
        response = self._timed(self.part.result_s, "GET", f"{JOBS}/{job_id}/result")
        if response is None:
            return
        if response.status_code == 409 and not succeeded:
            self.part.results_refused_early += 1
        elif response.status_code == 200:
            if not succeeded:
                self._check_succeeded_since(job_id)
            try:
                self.part.results[job_id] = json.loads(response.content)
            except ValueError as error:
                self.part.errors.append(f"result of {job_id} is not complete JSON: {error}")
        else:
            self.part.errors.append(
                f"result of {job_id}: HTTP {response.status_code} {response.text[:200]}"
            )

    def _check_succeeded_since(self, job_id: str) -> None:
        """A 200 for a job last seen unfinished: an error unless it has succeeded since."""
        status = self._status(job_id)
        if status != "succeeded":
            self.part.errors.append(f"result of {job_id} served while it was {status}")

    def run(self) -> None:
        ids: list[str] = []
        for spec in self.specs:
            response = self._timed(self.part.submit_s, "POST", JOBS, json=spec)
            if response is None:
                continue
            if response.status_code != 202:
                self.part.errors.append(
                    f"submit: HTTP {response.status_code} {response.text[:200]}"
                )
                continue
            job_id = response.json()["id"]
            ids.append(job_id)
            status = self._status(job_id)
            self._result(job_id, status == "succeeded")
        pending = list(ids)
        while pending and time.monotonic() < self.deadline:
            still = []
            for job_id in pending:
                status = self._status(job_id)
                if status in ("failed", "cancelled"):
                    self.part.errors.append(f"job {job_id} ended {status}")
                elif status == "succeeded":
                    self._result(job_id, True)
                else:
                    still.append(job_id)
                    self._result(job_id, False)
            pending = still
            if pending:
                time.sleep(0.05)
        self.part.errors.extend(f"job {job_id} unfinished at the deadline" for job_id in pending)
        self.http.close()
        self.part.job_ids = ids
        with self.lock:
            self.report.merge(self.part)


def run_load(
    base_url: str, specs: list[dict[str, Any]], clients: int = 8, timeout_s: float = 150
) -> LoadReport:
    """Submit ``specs`` from ``clients`` threads (every job must be new: 202) and follow each job
    to success, reading its result along the way."""
    report, lock = LoadReport(), threading.Lock()
    deadline = time.monotonic() + timeout_s
    workers = [_Client(base_url, specs[i::clients], report, lock, deadline) for i in range(clients)]
    threads = [threading.Thread(target=worker.run) for worker in workers]
    start = time.perf_counter()
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    report.wall_s = time.perf_counter() - start
    return report
