"""``gearvib submit``: a job through a running service, followed to its result."""

import argparse
import json
import sys
import time
from typing import Any

from gearvib.cli.console import EXIT_FAILED, EXIT_INVALID, fail, read_spec, stderr_progress


def service_client(url: str) -> Any:
    """An HTTP client of the service at ``url``, sending ``GEARVIB_API_KEY`` when it is set."""
    import os

    import httpx

    key = os.environ.get("GEARVIB_API_KEY")
    return httpx.Client(
        base_url=url.rstrip("/"), timeout=30, headers={"X-API-Key": key} if key else {}
    )


def run_remotely(
    client: Any, document: dict[str, Any], timeout_s: float
) -> tuple[str, dict[str, Any]]:
    """Post ``document``, follow the job with a progress bar, return its id and result.

    Exit 2 with the service's one-line error for refused input, 1 when the job does not succeed.
    """
    import httpx

    from gearvib.jobs.input_errors import one_line

    try:
        response = client.post("/api/v1/jobs", json=document)
    except httpx.HTTPError as error:
        fail(EXIT_FAILED, f"cannot reach {client.base_url}: {error}")
    if response.status_code in (413, 422):
        fail(EXIT_INVALID, one_line(response.json()["detail"]))
    if response.status_code not in (200, 202):
        fail(EXIT_FAILED, f"service answered {response.status_code}: {response.text[:200]}")
    job = follow_job(client, response.json()["id"], timeout_s)
    if job["status"] != "succeeded":
        fail(EXIT_FAILED, f"job {job['id']} {job['status']}: {job.get('error') or job['message']}")
    return job["id"], client.get(f"/api/v1/jobs/{job['id']}/result").json()


def cmd_submit(args: argparse.Namespace) -> None:
    """Post a job spec to a running service, follow its progress, print the result."""
    document = read_spec(args.spec)
    if args.force:
        document["force"] = True
    with service_client(args.url) as client:
        _, result = run_remotely(client, document, args.timeout)
    json.dump(result, sys.stdout, indent=2)
    sys.stdout.write("\n")


def follow_job(client: Any, job_id: str, timeout_s: float) -> dict[str, Any]:
    """Poll ``job_id`` with a progress bar until it ends; exit 1 past ``timeout_s``."""
    deadline = time.monotonic() + timeout_s
    while True:
        job: dict[str, Any] = client.get(f"/api/v1/jobs/{job_id}").json()
        stderr_progress(job["progress"], f"{job['status']} {job['message']}")
        if job["status"] in ("succeeded", "failed", "cancelled"):
            sys.stderr.write("\n")
            return job
        if time.monotonic() > deadline:
            fail(EXIT_FAILED, f"job {job_id} still {job['status']} after {timeout_s:.0f} s")
        time.sleep(0.5)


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
