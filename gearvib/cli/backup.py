"""``gearvib export`` and ``gearvib import``: designs and finished jobs to and from a JSON file."""

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from gearvib.cli.console import EXIT_FAILED, EXIT_INVALID, fail, read_spec
from gearvib.cli.database import add_database_url, chosen_store_url


def cmd_export(args: argparse.Namespace) -> None:
    """Write the backup document of the store to ``args.file`` ('-' for stdout)."""
    from gearvib.jobs.backup import export_backup
    from gearvib.jobs.store import JobStore

    store = JobStore(chosen_store_url(args))
    document = export_backup(
        store,
        with_designs=args.only != "jobs",
        with_jobs=args.only != "designs",
        analyses=args.analysis,
    )
    store.engine.dispose()
    text = json.dumps(document, allow_nan=False)
    if args.file == "-":
        sys.stdout.write(text + "\n")
    else:
        try:
            Path(args.file).write_text(text + "\n")
        except OSError as error:
            fail(EXIT_FAILED, f"{args.file}: cannot write: {error.strerror}")
    summary = f"exported {len(document['designs'])} designs and {len(document['jobs'])} jobs"
    print(summary, file=sys.stderr if args.file == "-" else sys.stdout)


def cmd_import(args: argparse.Namespace) -> None:
    """Add the designs and jobs of a backup file that the store does not have yet."""
    from sqlalchemy.exc import SQLAlchemyError

    from gearvib.jobs.backup import BackupFormatError, import_backup
    from gearvib.jobs.store import JobStore

    document = read_spec(args.file)
    store = JobStore(chosen_store_url(args))
    try:
        counts = import_backup(store, document)
    except BackupFormatError as error:
        fail(EXIT_INVALID, f"{args.file}: {error}")
    except SQLAlchemyError as error:
        fail(
            EXIT_FAILED,
            f"import rolled back, nothing written: {type(error).__name__}: {error.args[0]}",
        )
    finally:
        store.engine.dispose()
    print(counts.summary())


def register(commands: Any) -> None:
    """Add ``export`` and ``import``."""
    export = commands.add_parser(
        "export", help="write designs and finished jobs with results to a JSON backup"
    )
    export.add_argument("file", help="backup file to write ('-' for stdout)")
    export.add_argument(
        "--only", choices=["designs", "jobs"], default=None, help="export only designs or only jobs"
    )
    export.add_argument(
        "--analysis",
        action="append",
        default=None,
        metavar="NAME",
        help="export only jobs of this analysis (repeatable)",
    )
    add_database_url(export)
    export.set_defaults(handler=cmd_export)

    restore = commands.add_parser(
        "import", help="add the designs and jobs of a backup not yet in the store"
    )
    restore.add_argument("file", help="backup file to read ('-' for stdin)")
    add_database_url(restore)
    restore.set_defaults(handler=cmd_import)
