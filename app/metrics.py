"""``/metrics`` in the Prometheus text format, and the queue figures ``/health`` reports.

Job, chunk and worker figures are computed from the job store at scrape time, so that what the
Celery workers (any number of processes on any machine) did reaches the API without a metrics
endpoint of their own: every chunk's attempts, lost leases, queue time and run time are columns
of the store, and live workers are the nodes whose heartbeat is younger than one lease. Counters
(retries, lost chunks) and the chunk-duration histogram are sums over the stored chunks; they
only grow while jobs are kept. HTTP latency is measured in the API process itself.

Access: with ``GEARVIB_API_KEYS`` set a scrape needs a key, like a job's status; without keys the
service only serves on the loopback interface, and the scrape needs none.
"""

import time
from collections import Counter
from collections.abc import Callable, Iterator
from datetime import UTC, datetime
from typing import Any

from fastapi import APIRouter, FastAPI, Response, params
from prometheus_client import CONTENT_TYPE_LATEST, CollectorRegistry, Histogram, generate_latest
from prometheus_client.core import (
    CounterMetricFamily,
    GaugeMetricFamily,
    HistogramMetricFamily,
    Metric,
)
from prometheus_client.registry import Collector
from sqlalchemy import case, func, select
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from gearvib.config import get_settings
from gearvib.jobs.store import JobStore, chunks, jobs

CHUNK_BUCKETS_S = (0.05, 0.25, 1.0, 5.0, 15.0, 60.0, 300.0, 900.0, 3600.0)
"""Upper bounds of the chunk-duration histogram, seconds."""
HTTP_BUCKETS_S = (0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5)
"""Upper bounds of the HTTP latency histogram, seconds."""


def queue_figures(store: JobStore) -> dict[str, Any]:
    """Chunks queued and running, and the age of the oldest queued chunk (s, 0 when none)."""
    with store.engine.connect() as connection:
        rows = connection.execute(
            select(chunks.c.status, func.count(), func.min(chunks.c.queued_at))
            .where(chunks.c.status.in_(["queued", "running"]))
            .group_by(chunks.c.status)
        ).all()
    counts = {row[0]: int(row[1]) for row in rows}
    oldest = next((row[2] for row in rows if row[0] == "queued" and row[2] is not None), None)
    if oldest is not None and oldest.tzinfo is None:
        oldest = oldest.replace(tzinfo=UTC)
    age = (datetime.now(UTC) - oldest).total_seconds() if oldest is not None else 0.0
    return {
        "chunks_queued": counts.get("queued", 0),
        "chunks_running": counts.get("running", 0),
        "oldest_queued_s": max(age, 0.0),
    }


def live_worker_count(store: JobStore) -> int:
    """Worker nodes (Celery nodes, or the embedded pool) heard from within one lease."""
    return len(store.live_workers(get_settings().chunk_lease_s))


class StoreCollector(Collector):
    """The store's figures, read at every scrape."""

    def __init__(self, store: Callable[[], JobStore]) -> None:
        self.store = store

    def collect(self) -> Iterator[Metric]:
        store = self.store()
        yield self._jobs(store)
        yield from self._chunk_counters(store)
        yield self._durations(store)
        queue = queue_figures(store)
        yield GaugeMetricFamily(
            "gearvib_chunks_queued", "Chunks waiting for a worker.", value=queue["chunks_queued"]
        )
        yield GaugeMetricFamily(
            "gearvib_chunks_running", "Chunks running now.", value=queue["chunks_running"]
        )
        yield GaugeMetricFamily(
            "gearvib_oldest_queued_chunk_age_seconds",
            "Age of the oldest queued chunk (0 when none is queued).",
            value=queue["oldest_queued_s"],
        )
        yield GaugeMetricFamily(
            "gearvib_workers_live",
            "Worker nodes whose heartbeat is younger than one chunk lease.",
            value=live_worker_count(store),
        )

    @staticmethod
    def _jobs(store: JobStore) -> Metric:
        family = GaugeMetricFamily(
            "gearvib_jobs", "Stored jobs by analysis and status.", labels=["analysis", "status"]
        )
        with store.engine.connect() as connection:
            rows = connection.execute(
                select(jobs.c.analysis, jobs.c.status, func.count()).group_by(
                    jobs.c.analysis, jobs.c.status
                )
            )
            counts: Counter[tuple[str, str]] = Counter()
            for analysis, status, count in rows:
                served = "running" if status == "assembling" else status
                counts[(analysis, served)] += int(count)
        for (analysis, served), count in sorted(counts.items()):
            family.add_metric([analysis, served], count)
        return family

    @staticmethod
    def _chunk_counters(store: JobStore) -> Iterator[Metric]:
        retries = func.sum(case((chunks.c.attempts > 1, chunks.c.attempts - 1), else_=0))
        with store.engine.connect() as connection:
            retried, lost = connection.execute(
                select(func.coalesce(retries, 0), func.coalesce(func.sum(chunks.c.lost), 0))
            ).one()
        yield CounterMetricFamily(
            "gearvib_chunk_retries", "Chunk starts after the first, summed.", value=int(retried)
        )
        yield CounterMetricFamily(
            "gearvib_chunks_lost",
            "Chunk leases that expired (the chunk's worker node was lost).",
            value=int(lost),
        )

    @staticmethod
    def _durations(store: JobStore) -> Metric:
        family = HistogramMetricFamily(
            "gearvib_chunk_duration_seconds",
            "Run time of finished chunks by analysis (last attempt).",
            labels=["analysis"],
        )
        duration = chunks.c.duration_s
        columns = [func.sum(case((duration <= bound, 1), else_=0)) for bound in CHUNK_BUCKETS_S]
        with store.engine.connect() as connection:
            rows = connection.execute(
                select(jobs.c.analysis, func.count(), func.sum(duration), *columns)
                .join(jobs, jobs.c.id == chunks.c.job_id)
                .where(duration.is_not(None))
                .group_by(jobs.c.analysis)
            )
            for analysis, count, total, *cumulative in rows:
                buckets = [(f"{b:g}", int(n)) for b, n in zip(CHUNK_BUCKETS_S, cumulative)]
                buckets.append(("+Inf", int(count)))
                family.add_metric([analysis], buckets, float(total or 0.0))
        return family


def route_template(scope: Scope) -> str:
    """The routed path with its parameters as ``{name}`` (``/api/v1/jobs/{job_id}``), so that
    the label set stays bounded; ``unmatched`` for dashboard files and unknown paths."""
    if scope.get("route") is None:
        return "unmatched"
    segments = str(scope["path"]).split("/")
    for name, value in scope.get("path_params", {}).items():
        segments = [f"{{{name}}}" if part == str(value) else part for part in segments]
    return "/".join(segments)


class RequestTimer:
    """ASGI middleware observing every HTTP request's latency by method, route template (as
    routed, e.g. ``/api/v1/jobs/{job_id}``; ``unmatched`` for files and unknown paths) and
    status."""

    def __init__(self, app: ASGIApp, latency: Histogram) -> None:
        self.app, self.latency = app, latency

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        start, status = time.perf_counter(), [500]

        async def send_status(message: Message) -> None:
            if message["type"] == "http.response.start":
                status[0] = int(message["status"])
            await send(message)

        try:
            await self.app(scope, receive, send_status)
        finally:
            route = route_template(scope)
            self.latency.labels(scope["method"], route, str(status[0])).observe(
                time.perf_counter() - start
            )


def install_metrics(app: FastAPI, dependencies: list[params.Depends]) -> None:
    """Serve ``/metrics`` (behind ``dependencies``) and time every request by route."""
    registry = CollectorRegistry(auto_describe=False)
    registry.register(StoreCollector(lambda: app.state.store))
    latency = Histogram(
        "gearvib_http_request_duration_seconds",
        "HTTP request latency by method, route and status.",
        ["method", "route", "status"],
        buckets=HTTP_BUCKETS_S,
        registry=registry,
    )

    app.add_middleware(RequestTimer, latency=latency)

    router = APIRouter(tags=["health"])

    @router.get("/metrics", include_in_schema=False)
    def metrics() -> Response:
        return Response(generate_latest(registry), media_type=CONTENT_TYPE_LATEST)

    app.include_router(router, dependencies=dependencies)
