"""``gearvib iso convert FILE``: ISO 21771 input into the solver's gear-pair design.

FILE holds an ISO design (``kind: "gear-pair-iso"``: prints ``{"design", "geometry"}``), the
geometry of a pair alone (prints ``{"geometry"}``), or a job spec whose design is an ISO design
(prints the job spec with the converted design, ready for ``gearvib run``). Exit 2 with one line
naming the field on invalid input or a broken geometry rule.
"""

import argparse
import json
from typing import Any

from gearvib.cli.console import EXIT_INVALID, fail, read_spec


def _converted(document: Any, location: tuple[str, ...]) -> Any:
    from pydantic import TypeAdapter, ValidationError

    from gearvib.analyses.base import InputRuleError
    from gearvib.analyses.iso_conversion import convert
    from gearvib.jobs.input_errors import one_line, rule_errors, validation_errors
    from gearvib.schemas.iso21771 import IsoInput

    try:
        return convert(TypeAdapter(IsoInput).validate_python(document), location)
    except ValidationError as error:
        fail(EXIT_INVALID, one_line(validation_errors(error, location)))
    except InputRuleError as error:
        fail(EXIT_INVALID, one_line(rule_errors(error)))


def _convert(args: argparse.Namespace) -> None:
    document = read_spec(args.file)
    if isinstance(document, dict) and "analysis" in document:
        conversion = _converted(document.get("design"), ("design",))
        if conversion.design is None:
            fail(EXIT_INVALID, "design: a job spec needs an ISO design (kind gear-pair-iso)")
        output = {**document, "design": conversion.design.model_dump(mode="json")}
    else:
        conversion = _converted(document, ())
        output = conversion.model_dump(
            mode="json", exclude={"design"} if conversion.design is None else None
        )
    print(json.dumps(output, indent=2))


def register(commands: Any) -> None:
    """Add ``gearvib iso convert``."""
    parser = commands.add_parser("iso", help="ISO 21771 gear data into gearvib designs.")
    actions = parser.add_subparsers(dest="iso_command", required=True)
    convert = actions.add_parser(
        "convert", help="Convert an ISO 21771 design, pair geometry or job spec (prints JSON)."
    )
    convert.add_argument("file", help="JSON file ('-' for stdin).")
    convert.set_defaults(handler=_convert)
