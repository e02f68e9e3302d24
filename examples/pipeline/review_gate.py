"""Design-review gate for a CI pipeline: review a design against a baseline through a gearvib
service, write the JUnit report, exit non-zero when a check fails or something regressed.

    python review_gate.py DESIGN.json --checks CHECKS.json --baseline BASELINE.json \
        --url http://gearvib:8000 --junit review.xml

DESIGN.json and BASELINE.json are design documents (gear pair or planetary set; the baseline may
also be an earlier review job, --baseline-job ID); CHECKS.json is the list of review checks (or a
whole review job spec, whose options are used). Exit codes: 0 pass, 1 failed check or regression,
2 invalid input (the service's 422 is printed), 3 service or job failure. A service with API
keys takes the key from $GEARVIB_API_KEY.
"""

import argparse
import json
import os
import sys
import time
from pathlib import Path
from typing import Any

import httpx

PASS, FAILED, INVALID, BROKEN = 0, 1, 2, 3


def load(path: str) -> Any:
    return json.loads(Path(path).read_text())


def review_spec(args: argparse.Namespace) -> dict[str, Any]:
    """The review job spec: the design, the checks, the baseline."""
    checks = load(args.checks)
    options: dict[str, Any] = dict(checks["options"]) if isinstance(checks, dict) else {"checks": checks}
    options.pop("baseline_design", None)
    options.pop("baseline_job_id", None)
    if args.baseline:
        options["baseline_design"] = load(args.baseline)
    elif args.baseline_job:
        options["baseline_job_id"] = args.baseline_job
    return {"analysis": "review", "design": load(args.design), "options": options}


def wait(client: httpx.Client, job_id: str, timeout_s: float) -> dict[str, Any]:
    """Poll the job until it ends."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        job: dict[str, Any] = client.get(f"/api/v1/jobs/{job_id}").raise_for_status().json()
        if job["status"] in ("succeeded", "failed", "cancelled"):
            return job
        time.sleep(1.0)
    raise TimeoutError(f"review job {job_id} did not finish within {timeout_s:.0f} s")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("design", help="design JSON to review")
    parser.add_argument("--checks", required=True, help="JSON list of checks, or a review job spec")
    baseline = parser.add_mutually_exclusive_group()
    baseline.add_argument("--baseline", help="baseline design JSON (e.g. the design on the main branch)")
    baseline.add_argument("--baseline-job", help="id of an earlier review job to compare with")
    parser.add_argument("--url", default="http://127.0.0.1:8000", help="gearvib service base URL")
    parser.add_argument("--junit", default="gearvib-review.xml", help="where to write the JUnit XML")
    parser.add_argument("--timeout", type=float, default=1800, help="seconds to wait for the review")
    args = parser.parse_args(argv)
    key = os.environ.get("GEARVIB_API_KEY")
    headers = {"X-API-Key": key} if key else {}
    with httpx.Client(base_url=args.url.rstrip("/"), timeout=30, headers=headers) as client:
        try:
            posted = client.post("/api/v1/jobs", json=review_spec(args))
            if posted.status_code == 422:
                for error in posted.json()["detail"]:
                    print(f"invalid: {'.'.join(map(str, error['loc']))}: {error['msg']}", file=sys.stderr)
                return INVALID
            job = wait(client, posted.raise_for_status().json()["id"], args.timeout)
            if job["status"] != "succeeded":
                print(f"review job {job['id']} {job['status']}: {job.get('error') or job['message']}", file=sys.stderr)
                return BROKEN
            report = client.get(f"/api/v1/jobs/{job['id']}/result").raise_for_status().json()
            Path(args.junit).write_text(client.get(f"/api/v1/jobs/{job['id']}/junit").raise_for_status().text)
        except (httpx.HTTPError, TimeoutError) as error:
            print(f"gearvib service: {error}", file=sys.stderr)
            return BROKEN
    for entry in report["checks"]:
        print(f"{'PASS' if entry['passed'] else 'FAIL'}  {entry['name']}: {entry['explanation']}")
    regressions = (report.get("comparison") or {}).get("regressions", [])
    for regression in regressions:
        print(f"REGRESSION  {regression['message']}")
    print(f"review job {job['id']}: {report['verdict']}, {len(regressions)} regressions; JUnit in {args.junit}")
    return FAILED if report["verdict"] != "pass" or regressions else PASS


if __name__ == "__main__":
    sys.exit(main())
