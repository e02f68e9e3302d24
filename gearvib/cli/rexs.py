"""``gearvib rexs import FILE`` and ``gearvib rexs export DESIGN.json``: REXS files in and out.

``import`` prints ``{"designs": [...], "warnings": [...]}`` (one design per stage); ``export``
writes a gear-pair or planetary design (or the design of a job spec) as REXS 1.6. A malformed
file or design is exit 2 with one line naming the element and the rule.
"""

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from gearvib.cli.console import EXIT_INVALID, fail, read_spec


def _read_bytes(path: str) -> bytes:
    from gearvib.rexs.containers import MAX_MODEL_BYTES

    try:
        if path == "-":
            data = sys.stdin.buffer.read(MAX_MODEL_BYTES + 1)
        else:
            with Path(path).open("rb") as stream:
                data = stream.read(MAX_MODEL_BYTES + 1)
    except OSError as error:
        fail(EXIT_INVALID, f"{path}: cannot read: {error.strerror}")
    if len(data) > MAX_MODEL_BYTES:
        fail(EXIT_INVALID, f"{path}: file: larger than {MAX_MODEL_BYTES} bytes")
    return data


def cmd_import(args: argparse.Namespace) -> None:
    """Print the designs of a REXS file."""
    from gearvib.rexs.designs_from_rexs import import_designs
    from gearvib.rexs.errors import RexsError

    try:
        imported = import_designs(_read_bytes(args.file))
    except RexsError as error:
        fail(EXIT_INVALID, f"{args.file}: {error}")
    json.dump(imported.as_json(), sys.stdout, indent=None if args.compact else 2)
    sys.stdout.write("\n")


def _design(document: Any, path: str) -> Any:
    from pydantic import TypeAdapter, ValidationError

    from gearvib.jobs.input_errors import one_line, validation_errors
    from gearvib.schemas.gear_pair import GearPairDesign
    from gearvib.schemas.planetary import PlanetaryDesign

    if isinstance(document, dict) and isinstance(document.get("design"), dict):
        document = document["design"]
    try:
        return TypeAdapter(GearPairDesign | PlanetaryDesign).validate_python(document)
    except ValidationError as error:
        fail(EXIT_INVALID, f"{path}: {one_line(validation_errors(error))}")


def cmd_export(args: argparse.Namespace) -> None:
    """Write a design as REXS 1.6."""
    from gearvib.rexs.errors import RexsError
    from gearvib.rexs.export import export_design
    from gearvib.rexs.writer import write_rexs

    design = _design(read_spec(args.design), args.design)
    try:
        data = write_rexs(export_design(design), args.format)
    except (RexsError, ValueError) as error:
        fail(EXIT_INVALID, f"{args.design}: {error}")
    if args.output:
        Path(args.output).write_bytes(data)
    else:
        sys.stdout.buffer.write(data)


def register(commands: Any) -> None:
    """Add ``rexs import`` and ``rexs export`` to the subcommands."""
    rexs = commands.add_parser("rexs", help="import and export REXS gearbox files")
    actions = rexs.add_subparsers(dest="rexs_command", required=True)
    reading = actions.add_parser(
        "import", help="print the designs of a .rexs, .rexsj or .rexsz file as JSON"
    )
    reading.add_argument("file", help="REXS file ('-' for stdin)")
    reading.add_argument("--compact", action="store_true", help="print on one line")
    reading.set_defaults(handler=cmd_import)
    writing = actions.add_parser("export", help="write a design (or a job spec's) as REXS 1.6")
    writing.add_argument("design", help="design or job spec JSON file ('-' for stdin)")
    writing.add_argument("--format", choices=("xml", "json"), default="xml")
    writing.add_argument("--output", "-o", help="file to write (default: stdout)")
    writing.set_defaults(handler=cmd_export)
