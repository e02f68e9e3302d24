"""What every ``gearvib`` command shares: exit codes, one-line failures, spec reading, progress."""

import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn

if TYPE_CHECKING:
    from gearvib.jobs.spec import JobSpecBase
    from gearvib.jobs.store import JobStore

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
        return json.loads(
            text, parse_constant=lambda name: fail(EXIT_INVALID, f"{path}: {name} is not allowed")
        )
    except json.JSONDecodeError as error:
        fail(
            EXIT_INVALID,
            f"{path}: malformed JSON: {error.msg} at line {error.lineno} column {error.colno}",
        )


def silent(fraction: float, message: str = "") -> None:
    """Ignore progress."""


def stderr_progress(fraction: float, message: str = "") -> None:
    """A 30-character progress bar on stderr."""
    filled = int(30 * min(max(fraction, 0.0), 1.0))
    sys.stderr.write(
        f"\r[{'#' * filled}{'.' * (30 - filled)}] {100 * fraction:5.1f}% {message[:40]:<40}"
    )
    sys.stderr.flush()


def validated_spec(document: Any, store: "JobStore | None") -> "JobSpecBase":
    """``document`` as a job spec with its ``design_id`` resolved in ``store`` and its input rules
    checked; exit 2 with one line naming the field otherwise."""
    from pydantic import ValidationError

    from gearvib.jobs.input_errors import one_line, validation_errors
    from gearvib.jobs.spec import parse_spec
    from gearvib.jobs.submission import InputErrors, UnknownDesign, check_rules, resolve_design

    try:
        spec = resolve_design(parse_spec(document), store)
        check_rules(spec)
    except ValidationError as error:
        fail(EXIT_INVALID, one_line(validation_errors(error)))
    except InputErrors as error:
        fail(EXIT_INVALID, one_line(error.errors))
    except UnknownDesign as error:
        fail(EXIT_INVALID, f"design_id: design {error} not found in the local store")
    return spec
