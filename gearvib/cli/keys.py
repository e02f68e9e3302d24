"""``gearvib keys``: make API keys and the hashed entries of ``GEARVIB_API_KEYS``."""

import argparse
import sys
from typing import Any

from gearvib.cli.console import EXIT_INVALID, fail


def cmd_keys_new(args: argparse.Namespace) -> None:
    """Print a fresh random key and its ``GEARVIB_API_KEYS`` entry."""
    from app.auth import hash_key, new_key

    key = new_key()
    print(f"key: {key}")
    print(f"GEARVIB_API_KEYS={hash_key(key)}")


def cmd_keys_hash(args: argparse.Namespace) -> None:
    """Print the ``sha256:`` entry of an existing key (from stdin without KEY or with ``-``).

    Standard input keeps the key out of the shell history and the process list, and reads keys
    of any form, those starting with ``-`` included (older ``keys new`` made some).
    """
    from app.auth import hash_key

    from_stdin = args.key in (None, "-")
    key = sys.stdin.readline().strip() if from_stdin else args.key
    if not key:
        fail(EXIT_INVALID, "keys hash: the key is empty")
    print(hash_key(key))


def register(commands: Any) -> None:
    """Add ``keys new`` and ``keys hash`` to the subcommands."""
    keys = commands.add_parser("keys", help="make API keys for GEARVIB_API_KEYS")
    actions = keys.add_subparsers(dest="keys_command", required=True)
    new = actions.add_parser("new", help="print a new random key and its sha256: entry")
    new.set_defaults(handler=cmd_keys_new)
    hashing = actions.add_parser("hash", help="print the sha256: entry of KEY")
    hashing.add_argument(
        "key", metavar="KEY", nargs="?", help="the key (default or '-': one line of stdin)"
    )
    hashing.set_defaults(handler=cmd_keys_hash)
