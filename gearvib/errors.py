"""The error every layer raises for input that breaks a rule.

It lives below the solver, the review and the analyses so that each can raise it without
importing the layers that catch it (the job submission, the API, the CLI).
"""

from collections.abc import Sequence


class InputRuleError(ValueError):
    """Input that is well-formed but breaks a physical or geometric rule.

    ``loc`` names the offending field relative to the job spec, e.g. ``("design", "pinion",
    "tip_diameter_mm")``; the API turns it into a 422 entry, the CLI into a one-line message.
    """

    def __init__(self, loc: Sequence[str | int], msg: str) -> None:
        super().__init__(f"{'.'.join(str(part) for part in loc)}: {msg}")
        self.loc = tuple(loc)
        self.msg = msg
