"""The ``gearvib`` command: run, serve, worker, submit, analyses.

Exit codes: 0 success; 1 solver or job failure; 2 invalid input (one line on stderr).
"""

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any, NoReturn

from pydantic import ValidationError

EXIT_FAILED = 1
EXIT_INVALID = 2


def _fail(code: int, message: str) -> NoReturn:
    print(f"gearvib: {message}", file=sys.stderr)
    raise SystemExit(code)


def _read_spec(path: str) -> Any:
    try:
        text = sys.stdin.read() if path == "-" else Path(path).read_text()
    except OSError as error:
        _fail(EXIT_INVALID, f"{path}: cannot read: {error.strerror}")
    try:
        return json.loads(text, parse_constant=lambda name: _fail(EXIT_INVALID, f"{path}: {name} is not allowed"))
    except json.JSONDecodeError as error:
        _fail(EXIT_INVALID, f"{path}: malformed JSON: {error.msg} at line {error.lineno} column {error.colno}")


def cmd_run(args: argparse.Namespace) -> None:
    """Run a job spec in this process and print its result."""
    from gearvib.config import get_settings
    from gearvib.jobs.inline import run_spec_inline
    from gearvib.jobs.input_errors import one_line, validation_errors
    from gearvib.jobs.spec import parse_spec
    from gearvib.jobs.store import JobStore
    from gearvib.jobs.submission import InputErrors, UnknownDesign, check_rules, resolve_design

    document = _read_spec(args.spec)
    try:
        spec = parse_spec(document)
        store = JobStore(get_settings().job_store_url) if spec.design_id else None
        spec = resolve_design(spec, store)
        check_rules(spec)
    except ValidationError as error:
        _fail(EXIT_INVALID, one_line(validation_errors(error)))
    except InputErrors as error:
        _fail(EXIT_INVALID, one_line(error.errors))
    except UnknownDesign as error:
        _fail(EXIT_INVALID, f"design_id: design {error} not found in the local store")
    progress = _stderr_progress if args.progress else _silent
    try:
        result = run_spec_inline(spec, progress)
    except Exception as error:  # noqa: BLE001 - a solver failure is exit 1 with its message
        _fail(EXIT_FAILED, f"{spec.analysis} failed: {type(error).__name__}: {error}")
    json.dump(result, sys.stdout, indent=None if args.compact else 2)
    sys.stdout.write("\n")


def _silent(fraction: float, message: str = "") -> None:
    """Ignore progress."""


def _stderr_progress(fraction: float, message: str = "") -> None:
    filled = int(30 * min(max(fraction, 0.0), 1.0))
    sys.stderr.write(f"\r[{'#' * filled}{'.' * (30 - filled)}] {100 * fraction:5.1f}% {message[:40]:<40}")
    sys.stderr.flush()


def cmd_serve(args: argparse.Namespace) -> None:
    """Serve the API and the dashboard."""
    import uvicorn

    from app.main import create_app

    uvicorn.run(create_app(), host=args.host, port=args.port, log_level=args.log_level)


def cmd_worker(args: argparse.Namespace) -> None:
    """Run a Celery worker for the configured broker."""
    from gearvib.config import get_settings

    if not get_settings().broker_url:
        _fail(EXIT_INVALID, "GEARVIB_BROKER_URL is not set: a worker needs a broker (e.g. redis://127.0.0.1:6379/0)")
    from worker.celery_app import celery_app

    argv = ["worker", f"--loglevel={args.log_level}", f"--concurrency={args.concurrency}", "--pool=prefork"]
    if args.hostname:
        argv.append(f"--hostname={args.hostname}")
    celery_app.worker_main(argv)


def cmd_submit(args: argparse.Namespace) -> None:
    """Post a job spec to a running service, follow its progress, print the result."""
    import httpx

    from gearvib.jobs.input_errors import one_line

    document = _read_spec(args.spec)
    if args.force:
        document["force"] = True
    base = args.url.rstrip("/")
    with httpx.Client(base_url=base, timeout=30) as client:
        try:
            response = client.post("/api/v1/jobs", json=document)
        except httpx.HTTPError as error:
            _fail(EXIT_FAILED, f"cannot reach {base}: {error}")
        if response.status_code in (413, 422):
            _fail(EXIT_INVALID, one_line(response.json()["detail"]))
        if response.status_code not in (200, 202):
            _fail(EXIT_FAILED, f"service answered {response.status_code}: {response.text[:200]}")
        job = _follow(client, response.json()["id"], args.timeout)
        if job["status"] != "succeeded":
            _fail(EXIT_FAILED, f"job {job['id']} {job['status']}: {job.get('error') or job['message']}")
        result = client.get(f"/api/v1/jobs/{job['id']}/result").json()
    json.dump(result, sys.stdout, indent=2)
    sys.stdout.write("\n")


def _follow(client: Any, job_id: str, timeout_s: float) -> dict[str, Any]:
    deadline = time.monotonic() + timeout_s
    while True:
        job: dict[str, Any] = client.get(f"/api/v1/jobs/{job_id}").json()
        _stderr_progress(job["progress"], f"{job['status']} {job['message']}")
        if job["status"] in ("succeeded", "failed", "cancelled"):
            sys.stderr.write("\n")
            return job
        if time.monotonic() > deadline:
            _fail(EXIT_FAILED, f"job {job_id} still {job['status']} after {timeout_s:.0f} s")
        time.sleep(0.5)


def cmd_analyses(args: argparse.Namespace) -> None:
    """List the registered analyses."""
    from gearvib.analyses import REGISTRY

    width = max(len(name) for name in REGISTRY)
    for name, analysis in REGISTRY.items():
        print(f"{name:<{width}}  {analysis.summary}")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``gearvib``."""
    parser = argparse.ArgumentParser(prog="gearvib", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)

    run = commands.add_parser("run", help="run a job spec in-process; result JSON on stdout")
    run.add_argument("spec", help="job spec JSON file ('-' for stdin)")
    run.add_argument("--progress", action="store_true", help="show a progress bar on stderr")
    run.add_argument("--compact", action="store_true", help="print the result on one line")
    run.set_defaults(handler=cmd_run)

    serve = commands.add_parser("serve", help="serve the API and dashboard")
    serve.add_argument("--host", default="127.0.0.1")
    serve.add_argument("--port", type=int, default=8000)
    serve.add_argument("--log-level", default="info")
    serve.set_defaults(handler=cmd_serve)

    worker = commands.add_parser("worker", help="run a Celery worker (needs GEARVIB_BROKER_URL)")
    worker.add_argument("--concurrency", type=int, default=1, help="processes in this worker")
    worker.add_argument("--hostname", default=None, help="Celery node name")
    worker.add_argument("--log-level", default="INFO")
    worker.set_defaults(handler=cmd_worker)

    submit = commands.add_parser("submit", help="post a job spec to a service and wait for the result")
    submit.add_argument("spec", help="job spec JSON file ('-' for stdin)")
    submit.add_argument("--url", default="http://127.0.0.1:8000", help="service base URL")
    submit.add_argument("--force", action="store_true", help="run again even if an identical job exists")
    submit.add_argument("--timeout", type=float, default=3600, help="seconds to wait for the job")
    submit.set_defaults(handler=cmd_submit)

    listing = commands.add_parser("analyses", help="list the registered analyses")
    listing.set_defaults(handler=cmd_analyses)
    return parser


def main(argv: list[str] | None = None) -> None:
    """Entry point of the ``gearvib`` console script."""
    args = build_parser().parse_args(argv)
    args.handler(args)
