"""``gearvib review SPEC.json``: a design review, locally on the job store or through a service.

Prints the report JSON, writes JUnit XML with ``--junit``; exit 0 when every check passes and
nothing regressed against a baseline, 1 otherwise (or when the review could not run), 2 for
invalid input.
"""

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from gearvib.cli.console import (
    EXIT_FAILED,
    EXIT_INVALID,
    fail,
    read_spec,
    silent,
    stderr_progress,
    validated_spec,
)


def _review_document(path: str) -> dict[str, Any]:
    document = read_spec(path)
    if not isinstance(document, dict):
        fail(EXIT_INVALID, f"{path}: a review job spec is a JSON object")
    document.setdefault("analysis", "review")
    if document["analysis"] != "review":
        fail(
            EXIT_INVALID,
            f"analysis: gearvib review runs review job specs, not {document['analysis']!r}",
        )
    return document


def review_locally(document: dict[str, Any], progress: Any) -> dict[str, Any]:
    """Run the review in this process on the local job store: sub-analysis results stored before
    under the same idempotency hash are reused, new ones are stored; the review is stored too."""
    from gearvib.analyses.result_source import use_result_source
    from gearvib.config import get_settings
    from gearvib.jobs.result_reuse import StoreResultSource
    from gearvib.jobs.store import JobStore

    store = JobStore(get_settings().job_store_url)
    spec = validated_spec(document, store)
    source = StoreResultSource(store)
    try:
        with use_result_source(source):
            sourced = source.result(
                {**spec.model_dump(mode="json", exclude={"design_id"}), "force": True}, progress
            )
    except Exception as error:  # noqa: BLE001 - a failed review is exit 1 with its message
        fail(EXIT_FAILED, f"review failed: {type(error).__name__}: {error}")
    print(f"review stored as job {sourced.job_id}", file=sys.stderr)
    return sourced.result


def review_remotely(document: dict[str, Any], url: str, timeout_s: float) -> dict[str, Any]:
    """Post the review to the service at ``url``, follow it, return its result."""
    from gearvib.cli.remote import run_remotely

    job_id, result = run_remotely(url, document, timeout_s)
    print(f"review job {job_id}", file=sys.stderr)
    return result


def cmd_review(args: argparse.Namespace) -> None:
    """Review a design: report on stdout, JUnit to a
    file, exit 1 on a failed check or regression."""
    from gearvib.review.junit import render_junit

    document = _review_document(args.spec)
    if args.url:
        result = review_remotely(document, args.url, args.timeout)
    else:
        result = review_locally(document, stderr_progress if args.progress else silent)
    json.dump(result, sys.stdout, indent=2)
    sys.stdout.write("\n")
    if args.junit:
        Path(args.junit).write_text(render_junit(result))
    regressions = (result.get("comparison") or {}).get("regressions") or []
    for regression in regressions:
        print(f"regression: {regression['message']}", file=sys.stderr)
    if result["verdict"] != "pass" or regressions:
        failed = [entry["name"] for entry in result["checks"] if not entry["passed"]]
        fail(
            EXIT_FAILED,
            f"review {'failed: ' + ', '.join(failed) if failed else 'passed'}"
            f"{f'; {len(regressions)} regressions' if regressions else ''}",
        )


def register(commands: Any) -> None:
    """Add ``review`` to the subcommands."""
    review = commands.add_parser(
        "review",
        help="review a design: checks with a pass/fail verdict (exit 1 on a failure or regression)",
    )
    review.add_argument(
        "spec", help="review job spec JSON file ('-' for stdin); 'analysis' may be left out"
    )
    review.add_argument("--junit", metavar="FILE", help="write the report as JUnit XML")
    review.add_argument(
        "--url",
        help="run through the service at this base URL instead of locally "
        "(API key: $GEARVIB_API_KEY)",
    )
    review.add_argument(
        "--progress", action="store_true", help="show a progress bar on stderr (local runs)"
    )
    review.add_argument(
        "--timeout", type=float, default=3600, help="seconds to wait for a service job"
    )
    review.set_defaults(handler=cmd_review)
