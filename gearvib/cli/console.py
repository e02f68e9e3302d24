"""What every ``gearvib`` command shares: exit codes, one-line failures, spec reading, progress."""

import json
import sys
from pathlib import Path
from typing import Any, NoReturn

EXIT_FAILED = 1
EXIT_INVALID = 2


def fail(code: int, message: str) -> NoReturn:
    """Print ``gearvib: message`` on stderr and exit with ``code``."""
    print(f"gearvib: {message}", file=sys.stderr)
    raise SystemExit(code)


def read_spec(path: str) -> Any:
    """The JSON document in ``path`` ('-' for stdin); exit 2 with one line when unreadable."""
    try:
        text = sys.stdin.read() if path == "-" else Path(path).read_text()
    except OSError as error:
        fail(EXIT_INVALID, f"{path}: cannot read: {error.strerror}")
    try:
        return json.loads(text, parse_constant=lambda name: fail(EXIT_INVALID, f"{path}: {name} is not allowed"))
    except json.JSONDecodeError as error:
        fail(EXIT_INVALID, f"{path}: malformed JSON: {error.msg} at line {error.lineno} column {error.colno}")


def silent(fraction: float, message: str = "") -> None:
    """Ignore progress."""


def stderr_progress(fraction: float, message: str = "") -> None:
    """A 30-character progress bar on stderr."""
    filled = int(30 * min(max(fraction, 0.0), 1.0))
    sys.stderr.write(f"\r[{'#' * filled}{'.' * (30 - filled)}] {100 * fraction:5.1f}% {message[:40]:<40}")
    sys.stderr.flush()
