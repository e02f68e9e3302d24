"""``gearvib run`` and ``gearvib analyses``: analyses in this process, no service needed."""

import argparse
import json
import sys
from typing import Any

from gearvib.analysis_catalogue import SUMMARIES
from gearvib.cli.console import (
    EXIT_FAILED,
    fail,
    read_spec,
    silent,
    stderr_progress,
    validated_spec,
)


def cmd_run(args: argparse.Namespace) -> None:
    """Run a job spec in this process and print its result."""
    from gearvib.config import get_settings
    from gearvib.jobs.inline import run_spec_inline
    from gearvib.jobs.store import JobStore

    document = read_spec(args.spec)
    uses_store = isinstance(document, dict) and document.get("design_id") is not None
    spec = validated_spec(document, JobStore(get_settings().job_store_url) if uses_store else None)
    progress = stderr_progress if args.progress else silent
    try:
        result = run_spec_inline(spec, progress)
    except Exception as error:  # noqa: BLE001 - a solver failure is exit 1 with its message
        fail(EXIT_FAILED, f"{spec.analysis} failed: {type(error).__name__}: {error}")
    json.dump(result, sys.stdout, indent=None if args.compact else 2)
    sys.stdout.write("\n")


def cmd_analyses(args: argparse.Namespace) -> None:
    """List the registered analyses (from the catalogue: no solver import)."""
    width = max(len(name) for name in SUMMARIES)
    for name, summary in SUMMARIES.items():
        print(f"{name:<{width}}  {summary}")


def register(commands: Any) -> None:
    """Add ``run`` and ``analyses`` to the subcommands."""
    run = commands.add_parser("run", help="run a job spec in-process; result JSON on stdout")
    run.add_argument("spec", help="job spec JSON file ('-' for stdin)")
    run.add_argument("--progress", action="store_true", help="show a progress bar on stderr")
    run.add_argument("--compact", action="store_true", help="print the result on one line")
    run.set_defaults(handler=cmd_run)

    listing = commands.add_parser("analyses", help="list the registered analyses")
    listing.set_defaults(handler=cmd_analyses)
