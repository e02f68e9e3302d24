"""Chaos run on the distributed path (tests/chaos_driver.py): the API and two Celery nodes on a
private append-only redis-server and a fresh PostgreSQL database (created and dropped here);
client threads submit distinct jobs and follow them while a pool process is killed every few
seconds, a node is killed and replaced, Redis and the API are restarted. Prints a progress line
every minute; at the end (or when stopped by SIGTERM or Ctrl-C, with what it has so far)
throughput, status latency p50/p95/p99, recovery times, and every job that did not end as
expected or whose result differs from an in-process run.

    .venv/bin/python bench/bench_chaos.py [--jobs 2000] [--clients 16] [--check-every 10]
"""

import argparse
import json
import signal
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

from chaos_driver import ChaosReport, chaos_specs, run_chaos
from support import fresh_database

from gearvib.jobs.inline import run_job_inline
from gearvib.jobs.store import finite_json

SCHEDULE = ["node", "redis", "api", "node", "redis", "api"]
PROGRESS_EVERY_S = 60.0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=2000)
    parser.add_argument("--clients", type=int, default=16)
    parser.add_argument("--check-every", type=int, default=10, help="compare every n-th result")
    parser.add_argument("--timeout", type=float, default=3600)
    args = parser.parse_args()
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))  # stop the cluster on the way out
    specs, report = chaos_specs(args.jobs), ChaosReport()
    try:
        with (
            fresh_database("gearvib_chaos") as url,
            tempfile.TemporaryDirectory(prefix="gearvib-chaos-") as data,
        ):
            run_chaos(
                Path(data),
                url,
                specs,
                clients=args.clients,
                schedule=SCHEDULE,
                timeout_s=args.timeout,
                report=report,
                progress_every_s=PROGRESS_EVERY_S,
            )
    finally:
        print(f"{args.jobs} jobs, {args.clients} clients, 2 Celery nodes x 2 processes, PostgreSQL")
        print("\n".join(report.lines()))
    wrong = [
        (number, report.finals.get(job_id))
        for number, job_id in report.ids.items()
        if report.finals.get(job_id)
        not in (("succeeded", "cancelled") if specs[number]["_cancel"] else ("succeeded",))
    ]
    print(f"jobs not ending as expected: {len(wrong)} {wrong[:10]}")
    checked = differing = 0
    for number, job_id in list(report.ids.items())[:: args.check_every]:
        if report.finals.get(job_id) == "succeeded":
            body = {key: value for key, value in specs[number].items() if key != "_cancel"}
            expected = json.loads(json.dumps(finite_json(run_job_inline(body)), allow_nan=False))
            checked += 1
            differing += report.results[job_id] != expected
    print(f"results compared with in-process runs: {checked}, differing: {differing}")


if __name__ == "__main__":
    main()
