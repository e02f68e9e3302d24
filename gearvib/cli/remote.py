"""``gearvib submit``: a job through a running service, followed to its result."""

import argparse
import json
import sys
from typing import Any

from gearvib.cli.console import EXIT_FAILED, EXIT_INVALID, fail, read_spec, stderr_progress

REQUEST_TIMEOUT_S = 300
"""Per request: submitting a review applies the input rules of every sub-analysis, which takes a
while on a busy service."""


def run_remotely(
    url: str, document: dict[str, Any], timeout_s: float
) -> tuple[str, dict[str, Any]]:
    """Post ``document`` to the service at ``url`` (API key: ``$GEARVIB_API_KEY``), follow the
    job with a progress bar on stderr, return its id and result.

    Exit 2 with the service's one-line error for refused input, 1 when the service cannot be
    reached or answers with an error, or the job does not succeed within ``timeout_s``.
    """
    from gearvib.client import Client, GearvibError, InvalidInput, JobStatus, PayloadTooLarge
    from gearvib.client.errors import describe

    def progress(job: JobStatus) -> None:
        stderr_progress(job.progress, f"{job.status} {job.message}")

    try:
        with Client(url, timeout_s=REQUEST_TIMEOUT_S) as client:
            job = client.submit(document)
            try:
                client.wait(job.id, timeout_s, callback=progress)
            finally:
                sys.stderr.write("\n")
            return job.id, client.result_json(job.id)
    except (InvalidInput, PayloadTooLarge) as refused:
        fail(EXIT_INVALID, describe(refused.detail))
    except GearvibError as error:
        fail(EXIT_FAILED, str(error))


def cmd_submit(args: argparse.Namespace) -> None:
    """Post a job spec to a running service, follow its progress, print the result."""
    document = read_spec(args.spec)
    if args.force:
        document["force"] = True
    _, result = run_remotely(args.url, document, args.timeout)
    json.dump(result, sys.stdout, indent=2)
    sys.stdout.write("\n")


def register(commands: Any) -> None:
    """Add ``submit`` to the subcommands."""
    submit = commands.add_parser(
        "submit", help="post a job spec to a service and wait for the result"
    )
    submit.add_argument("spec", help="job spec JSON file ('-' for stdin)")
    submit.add_argument(
        "--url",
        default="http://127.0.0.1:8000",
        help="service base URL (API key: $GEARVIB_API_KEY)",
    )
    submit.add_argument(
        "--force", action="store_true", help="run again even if an identical job exists"
    )
    submit.add_argument("--timeout", type=float, default=3600, help="seconds to wait for the job")
    submit.set_defaults(handler=cmd_submit)
