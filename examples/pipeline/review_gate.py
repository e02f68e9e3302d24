"""Design-review gate for a CI pipeline: review a design against a baseline through a gearvib
service, write the JUnit report, exit non-zero when a check fails or something regressed.

    python review_gate.py DESIGN.json --checks CHECKS.json --baseline BASELINE.json \
        --url http://gearvib:8000 --junit review.xml

DESIGN.json and BASELINE.json are design documents (gear pair or planetary set; the baseline may
also be an earlier review job, --baseline-job ID); CHECKS.json is the list of review checks (or a
whole review job spec, whose options are used). Exit codes: 0 pass, 1 failed check or regression,
2 invalid input (the service's 422 is printed), 3 service or job failure. A service with API
keys takes the key from $GEARVIB_API_KEY. Needs the gearvib package (its client,
``gearvib.client``).
"""

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from gearvib.client import Client, GearvibError, InvalidInput

PASS, FAILED, INVALID, BROKEN = 0, 1, 2, 3
REQUEST_TIMEOUT_S = 300
"""Per request: submitting a review applies the input rules of every sub-analysis on both
designs, which takes a while on a busy service."""


def load(path: str) -> Any:
    return json.loads(Path(path).read_text())


def review_spec(args: argparse.Namespace) -> dict[str, Any]:
    """The review job spec: the design, the checks, the baseline."""
    checks = load(args.checks)
    options: dict[str, Any] = (
        dict(checks["options"]) if isinstance(checks, dict) else {"checks": checks}
    )
    options.pop("baseline_design", None)
    options.pop("baseline_job_id", None)
    if args.baseline:
        options["baseline_design"] = load(args.baseline)
    elif args.baseline_job:
        options["baseline_job_id"] = args.baseline_job
    return {"analysis": "review", "design": load(args.design), "options": options}


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("design", help="design JSON to review")
    parser.add_argument("--checks", required=True, help="JSON list of checks, or a review job spec")
    baseline = parser.add_mutually_exclusive_group()
    baseline.add_argument(
        "--baseline", help="baseline design JSON (e.g. the design on the main branch)"
    )
    baseline.add_argument("--baseline-job", help="id of an earlier review job to compare with")
    parser.add_argument("--url", default="http://127.0.0.1:8000", help="gearvib service base URL")
    parser.add_argument(
        "--junit", default="gearvib-review.xml", help="where to write the JUnit XML"
    )
    parser.add_argument(
        "--timeout", type=float, default=1800, help="seconds to wait for the review"
    )
    return parser.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    with Client(args.url, timeout_s=REQUEST_TIMEOUT_S) as client:
        try:
            job = client.submit(review_spec(args))
            client.wait(job.id, args.timeout)
            report = client.result_json(job.id)
            Path(args.junit).write_text(client.junit(job.id))
        except InvalidInput as refused:
            for error in refused.detail:
                where = ".".join(map(str, error["loc"]))
                print(f"invalid: {where}: {error['msg']}", file=sys.stderr)
            return INVALID
        except GearvibError as error:
            print(f"gearvib service: {error}", file=sys.stderr)
            return BROKEN
    for entry in report["checks"]:
        print(f"{'PASS' if entry['passed'] else 'FAIL'}  {entry['name']}: {entry['explanation']}")
    regressions = (report.get("comparison") or {}).get("regressions", [])
    for regression in regressions:
        print(f"REGRESSION  {regression['message']}")
    print(
        f"review job {job.id}: {report['verdict']}, {len(regressions)} regressions; "
        f"JUnit in {args.junit}"
    )
    return FAILED if report["verdict"] != "pass" or regressions else PASS


if __name__ == "__main__":
    sys.exit(main())
