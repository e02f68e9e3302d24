"""``gearvib serve`` and ``gearvib worker``: the long-running processes."""

import argparse
import sys
from typing import Any

from gearvib.cli.console import EXIT_INVALID, fail


def cmd_serve(args: argparse.Namespace) -> None:
    """Serve the API and the dashboard; off the loopback interface only with API keys."""
    import uvicorn

    from app.auth import is_loopback, key_digests
    from app.main import create_app
    from gearvib.config import check_settings, get_settings

    try:
        check_settings(get_settings())
        keyed = bool(key_digests(get_settings().api_keys))
    except ValueError as error:
        fail(EXIT_INVALID, str(error))
    if not keyed and not is_loopback(args.host):
        fail(
            EXIT_INVALID,
            f"--host {args.host} is not a loopback address: set GEARVIB_API_KEYS "
            "(make a key with `gearvib keys new`) or serve on 127.0.0.1",
        )
    uvicorn.run(create_app(), host=args.host, port=args.port, log_level=args.log_level)


def cmd_worker(args: argparse.Namespace) -> None:
    """Run a Celery worker for the configured broker, started again whenever it exits on its own
    (:mod:`gearvib.cli.supervisor`) unless ``--no-restart``."""
    from gearvib.config import check_settings, get_settings

    try:
        check_settings(get_settings())
    except ValueError as error:
        fail(EXIT_INVALID, str(error))

    if not get_settings().broker_url:
        fail(
            EXIT_INVALID,
            "GEARVIB_BROKER_URL is not set: a worker needs a broker (e.g. redis://127.0.0.1:6379/0)",
        )
    if not args.no_restart:
        from gearvib.cli.supervisor import Supervisor
        from gearvib.logs import configure_logging

        configure_logging()
        sys.exit(Supervisor(node_command(args)).run())
    from worker.celery_app import celery_app

    argv = [
        "worker",
        f"--loglevel={args.log_level}",
        f"--concurrency={args.concurrency}",
        "--pool=prefork",
    ]
    if args.hostname:
        argv.append(f"--hostname={args.hostname}")
    celery_app.worker_main(argv)


def node_command(args: argparse.Namespace) -> list[str]:
    """The command running this worker's Celery node in a process of its own."""
    command = [sys.executable, "-m", "gearvib", "worker", "--no-restart"]
    command += ["--concurrency", str(args.concurrency), "--log-level", args.log_level]
    return command + (["--hostname", args.hostname] if args.hostname else [])


def register(commands: Any) -> None:
    """Add ``serve`` and ``worker`` to the subcommands."""
    serve = commands.add_parser("serve", help="serve the API and dashboard")
    serve.add_argument(
        "--host",
        default="127.0.0.1",
        help="bind address; any non-loopback address needs GEARVIB_API_KEYS",
    )
    serve.add_argument("--port", type=int, default=8000)
    serve.add_argument("--log-level", default="info")
    serve.set_defaults(handler=cmd_serve)

    worker = commands.add_parser("worker", help="run a Celery worker (needs GEARVIB_BROKER_URL)")
    worker.add_argument("--concurrency", type=int, default=1, help="processes in this worker")
    worker.add_argument("--hostname", default=None, help="Celery node name")
    worker.add_argument("--log-level", default="INFO")
    worker.add_argument(
        "--no-restart",
        action="store_true",
        help="run the node in this process, not started again when it exits on its own "
        "(for a supervisor of your own)",
    )
    worker.set_defaults(handler=cmd_worker)
