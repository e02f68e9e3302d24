"""Load on ``gearvib serve`` (loopback): distinct geometry jobs submitted and followed to success
by client threads; prints requests, errors, latency p50/p95/max of submission, status and result
reads, and throughput. The same driver as tests/app/test_load.py (tests/load_driver.py).

    .venv/bin/python bench/bench_load.py [--jobs 500] [--clients 8] [--workers 2]
                                         [--database-url postgresql+psycopg://.../empty_db]
"""

import argparse
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

from load_driver import distinct_specs, run_load
from support import Service, service_env


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=500)
    parser.add_argument("--clients", type=int, default=8)
    parser.add_argument("--workers", type=int, default=2, help="GEARVIB_LOCAL_WORKERS")
    parser.add_argument(
        "--database-url", default=None, help="an empty job store (default: a fresh SQLite)"
    )
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="gearvib-load-") as data:
        extra = {"GEARVIB_LOCAL_WORKERS": str(args.workers)}
        if args.database_url:
            extra["GEARVIB_DATABASE_URL"] = args.database_url
        service = Service(service_env(Path(data), **extra), Path(data) / "serve.log").start()
        try:
            report = run_load(service.url, distinct_specs(args.jobs), clients=args.clients)
        finally:
            service.stop()
    store = "PostgreSQL" if args.database_url else "SQLite"
    print(f"{args.jobs} jobs, {args.clients} clients, {args.workers} local workers, {store} store")
    print("\n".join(report.lines()))
    for error in report.errors[:10]:
        print("error:", error)


if __name__ == "__main__":
    main()
