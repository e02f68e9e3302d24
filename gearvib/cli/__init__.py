"""The ``gearvib`` command. Every module of this package that defines ``register(commands)``
adds its subcommands (run, analyses, serve, worker, submit, ...).

Exit codes: 0 success; 1 solver or job failure; 2 invalid input (one line on stderr).
"""

import argparse
import importlib
import pkgutil


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``gearvib``, with the subcommands of every command module."""
    parser = argparse.ArgumentParser(prog="gearvib", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)
    for module_info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        module = importlib.import_module(f"{__name__}.{module_info.name}")
        register = getattr(module, "register", None)
        if register is not None:
            register(commands)
    return parser


def main(argv: list[str] | None = None) -> None:
    """Entry point of the ``gearvib`` console script."""
    args = build_parser().parse_args(argv)
    args.handler(args)
