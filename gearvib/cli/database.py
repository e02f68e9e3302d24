"""``gearvib db upgrade | current | downgrade``: the job store's schema revision.

The service migrates the store itself on start; these commands do it ahead of a deployment or
take it back before installing an older gearvib.
"""

import argparse
from typing import Any


def add_database_url(parser: argparse.ArgumentParser) -> None:
    """The ``--database-url`` option: which store a command works on."""
    parser.add_argument(
        "--database-url",
        default=None,
        help="SQLAlchemy URL of the job store (default: GEARVIB_DATABASE_URL, else the SQLite "
        "store in GEARVIB_DATA_DIR)",
    )


def chosen_store_url(args: argparse.Namespace) -> str:
    """``--database-url`` if given, else the store the settings point at."""
    from gearvib.config import get_settings

    return str(args.database_url or get_settings().job_store_url)


def cmd_upgrade(args: argparse.Namespace) -> None:
    """Migrate the store to ``args.revision``."""
    from gearvib.jobs.migrations import migrate
    from gearvib.jobs.store import make_engine

    engine = make_engine(chosen_store_url(args))
    print(f"store at revision {migrate(engine, args.revision)}")
    engine.dispose()


def cmd_current(args: argparse.Namespace) -> None:
    """Print the store's revision and the head revision."""
    from gearvib.jobs.migrations import current_revision, head_revision
    from gearvib.jobs.store import make_engine

    engine = make_engine(chosen_store_url(args))
    with engine.connect() as connection:
        revision = current_revision(connection)
    engine.dispose()
    head = head_revision()
    print(f"{revision} (head)" if revision == head else f"{revision or 'none'} (head is {head})")


def cmd_downgrade(args: argparse.Namespace) -> None:
    """Take the store back to ``args.revision``."""
    from gearvib.jobs.migrations import downgrade
    from gearvib.jobs.store import make_engine

    engine = make_engine(chosen_store_url(args))
    downgrade(engine, args.revision)
    engine.dispose()
    print(f"store at revision {args.revision}")


def register(commands: Any) -> None:
    """Add ``db`` with ``upgrade``, ``current`` and ``downgrade``."""
    database = commands.add_parser("db", help="job store schema: upgrade, current, downgrade")
    actions = database.add_subparsers(dest="db_command", required=True)
    upgrade = actions.add_parser("upgrade", help="migrate the job store (default: to head)")
    upgrade.add_argument("revision", nargs="?", default="head")
    current = actions.add_parser("current", help="print the job store's schema revision")
    back = actions.add_parser(
        "downgrade", help="take the job store back to REVISION (0001 = gearvib 0.1.0)"
    )
    back.add_argument("revision")
    for parser, handler in ((upgrade, cmd_upgrade), (current, cmd_current), (back, cmd_downgrade)):
        add_database_url(parser)
        parser.set_defaults(handler=handler)
