"""Load on ``gearvib serve`` (loopback): distinct geometry jobs submitted and followed to success
by client threads; prints requests, errors, latency p50/p95/p99/max of submission, status and
result reads, and throughput. The same driver as tests/app/test_load.py (tests/load_driver.py).

With ``--celery-nodes N`` the jobs run on N Celery nodes of ``--concurrency`` processes each, on a
private redis-server and a fresh PostgreSQL database (created and dropped here), computing on
the same machine as the API; ``--busy-periods`` first occupies every pool process with a long
numerical sweep band, so that the load's jobs queue behind them while the status polls go on.

    .venv/bin/python bench/bench_load.py [--jobs 500] [--clients 8] [--workers 2]
                                         [--database-url postgresql+psycopg://.../empty_db]
                                         [--celery-nodes 2 --concurrency 2]
                                         [--busy-periods 4000 --busy-points 10]
                                         [--set NAME=VALUE]
"""

import argparse
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

import httpx
from fault_injection import Cluster, running_sweep_chunks, slow_sweep
from load_driver import LoadReport, distinct_specs, run_load
from sqlalchemy import create_engine, text
from support import POSTGRES_ADMIN_URL, Service, fresh_database, service_env, wait_for


def sessions_opened(url: str) -> int:
    """PostgreSQL sessions opened on the database of ``url`` so far (each a server process)."""
    admin = create_engine(POSTGRES_ADMIN_URL)
    with admin.connect() as connection:
        count = connection.execute(
            text("SELECT sessions FROM pg_stat_database WHERE datname = :name"),
            {"name": url.rsplit("/", 1)[1]},
        ).scalar_one()
    admin.dispose()
    return int(count)


def embedded_load(args: argparse.Namespace, settings: dict[str, str]) -> LoadReport:
    """The load on the embedded pool (SQLite, or ``--database-url``)."""
    with tempfile.TemporaryDirectory(prefix="gearvib-load-") as data:
        extra = {"GEARVIB_LOCAL_WORKERS": str(args.workers), **settings}
        if args.database_url:
            extra["GEARVIB_DATABASE_URL"] = args.database_url
        service = Service(service_env(Path(data), **extra), Path(data) / "serve.log").start()
        try:
            return run_load(service.url, distinct_specs(args.jobs), clients=args.clients)
        finally:
            service.stop()


def occupy_every_process(cluster: Cluster, processes: int, args: argparse.Namespace) -> None:
    """Submit a numerical sweep with one band per pool process (each of ``--busy-points``
    frequencies x ``--busy-periods`` periods, one compiled call per frequency) and wait until
    every process computes one: the load's jobs then queue behind the bands, and its first
    status polls are answered while every pool process computes."""
    spec = slow_sweep(args.busy_points, chunks_per_sweep=processes // 2, periods=args.busy_periods)
    job = httpx.post(f"{cluster.service.url}/api/v1/jobs", json=spec, timeout=30).json()
    wait_for(
        lambda: len(running_sweep_chunks(cluster.store, job["id"])) == processes, 300, cluster.log
    )
    print(
        f"busy: {processes} sweep bands of {args.busy_points} frequencies x "
        f"{args.busy_periods} periods computing when the load started"
    )


def celery_load(args: argparse.Namespace, settings: dict[str, str]) -> LoadReport:
    """The load on Celery nodes beside the API, on a fresh PostgreSQL database."""
    with (
        fresh_database("gearvib_load") as url,
        tempfile.TemporaryDirectory(prefix="gearvib-load-") as data,
    ):
        with Cluster(Path(data), url, settings) as cluster:
            for number in range(args.celery_nodes):
                cluster.worker(f"node{number}", concurrency=args.concurrency)
            if args.busy_periods:
                occupy_every_process(cluster, args.celery_nodes * args.concurrency, args)
            report = run_load(cluster.service.url, distinct_specs(args.jobs), clients=args.clients)
        print(f"PostgreSQL sessions opened: {sessions_opened(url)}")
        return report


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=500)
    parser.add_argument("--clients", type=int, default=8)
    parser.add_argument("--workers", type=int, default=2, help="GEARVIB_LOCAL_WORKERS")
    parser.add_argument(
        "--database-url", default=None, help="an empty job store (default: a fresh SQLite)"
    )
    parser.add_argument("--celery-nodes", type=int, default=0, help="Celery nodes (0: embedded)")
    parser.add_argument("--concurrency", type=int, default=2, help="processes per Celery node")
    parser.add_argument(
        "--busy-periods", type=int, default=0, help="Celery: occupy every process first (0: no)"
    )
    parser.add_argument("--busy-points", type=int, default=10, help="frequencies per busy band")
    parser.add_argument(
        "--set", action="append", default=[], metavar="NAME=VALUE", help="a GEARVIB_ setting"
    )
    args = parser.parse_args()
    settings = dict(item.split("=", 1) for item in args.set)
    if args.celery_nodes:
        report = celery_load(args, settings)
        where = f"{args.celery_nodes} Celery nodes x {args.concurrency} processes, PostgreSQL"
    else:
        report = embedded_load(args, settings)
        store = "PostgreSQL" if args.database_url else "SQLite"
        where = f"{args.workers} local workers, {store} store"
    extra = f", {', '.join(args.set)}" if args.set else ""
    print(f"{args.jobs} jobs, {args.clients} clients, {where}{extra}")
    print("\n".join(report.lines()))
    for error in report.errors[:10]:
        print("error:", error)


if __name__ == "__main__":
    main()
