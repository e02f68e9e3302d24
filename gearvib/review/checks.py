"""The check table: which design kinds each check applies to, what it reads, how it is evaluated.

| check              | reads (derived options)                                              |
|--------------------|----------------------------------------------------------------------|
| resonance          | pair-modes / planetary-modes (defaults)                              |
| transmission-error | mesh at each torque (positions 32)                                   |
| contact-pattern    | mesh at each torque × relative twist (positions 32)                  |
| twist-moment       | mesh at each torque (positions 32)                                   |
| twist-mode         | pair-modes (defaults)                                                |
| dynamic-response   | multiple-scales (defaults, then Ω over the speed range) or           |
|                    | pair-response (speed range, `points`, up and down sweeps)            |
| phasing            | phasing (harmonics up to the highest named, verify)                  |
| assembly           | geometry                                                             |
"""

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from gearvib.review import mesh_checks, modal_checks, planetary_checks
from gearvib.review.reading import JSON, Reader
from gearvib.schemas.review_analysis import CheckEntry


@dataclass(frozen=True)
class CheckKind:
    """One kind of check: the designs it applies to, its evaluation and the specs it needs first."""

    kinds: tuple[str, ...]
    evaluate: Callable[[Any, Any, Reader], Any]
    specs: Callable[[Any, Any], list[JSON]]


GEAR_PAIR, PLANETARY = ("gear-pair",), ("planetary",)

CHECKS: dict[str, CheckKind] = {
    "resonance": CheckKind(
        GEAR_PAIR + PLANETARY, modal_checks.resonance,
        lambda d, c: [modal_checks.modes_spec(d)],
    ),
    "transmission-error": CheckKind(
        GEAR_PAIR, mesh_checks.transmission_error,
        lambda d, c: mesh_checks.operating_specs(d, c.torques_Nm),
    ),
    "contact-pattern": CheckKind(
        GEAR_PAIR, mesh_checks.contact_pattern,
        lambda d, c: mesh_checks.operating_specs(d, c.torques_Nm, c.misalignments_deg),
    ),
    "twist-moment": CheckKind(
        GEAR_PAIR, mesh_checks.twist_moment, lambda d, c: mesh_checks.operating_specs(d, c.torques_Nm)
    ),
    "twist-mode": CheckKind(GEAR_PAIR, modal_checks.twist_mode, lambda d, c: [modal_checks.modes_spec(d)]),
    "dynamic-response": CheckKind(
        GEAR_PAIR, modal_checks.dynamic_response,
        lambda d, c: [
            modal_checks.pair_response_spec(d, c) if c.method == "pair-response"
            else modal_checks.multiple_scales_base_spec(d, c)
        ],
    ),
    "phasing": CheckKind(
        PLANETARY, planetary_checks.phasing, lambda d, c: [planetary_checks.phasing_spec(d, c)]
    ),
    "assembly": CheckKind(
        PLANETARY, planetary_checks.assembly, lambda d, c: [planetary_checks.assembly_spec(d)]
    ),
}


def check_applies(design: Any, checks: list[Any], design_location: tuple[str | int, ...]) -> None:
    """InputRuleError naming ``options.checks[i].check`` when a check does not apply to the design
    kind; the sub-analyses' own input rules on the specs each check derives up front (their design
    errors located in the design at ``design_location``, the others at the check)."""
    from gearvib.analyses import REGISTRY
    from gearvib.analyses.base import InputRuleError
    from gearvib.jobs.spec import parse_spec

    for index, check in enumerate(checks):
        kind = CHECKS[check.check]
        if design.kind not in kind.kinds:
            raise InputRuleError(
                ("options", "checks", index, "check"),
                f"check '{check.check}' applies to {' and '.join(kind.kinds)} designs, not {design.kind}",
            )
        for spec in kind.specs(design, check):
            parsed = parse_spec(spec)
            try:
                REGISTRY[parsed.analysis].check(parsed.design, parsed.options)
            except InputRuleError as error:
                if error.loc[:1] == ("design",):
                    raise InputRuleError((*design_location, *error.loc[1:]), error.msg) from error
                raise InputRuleError(("options", "checks", index), f"{parsed.analysis}: {error}") from error


def evaluate_check(name: str, design: Any, check: Any, progress: Callable[[float, str], None]) -> CheckEntry:
    """Run one check on ``design``: its verdict with every result it read."""
    kind = CHECKS[check.check]
    reader = Reader(progress)
    verdict = kind.evaluate(design, check, reader)
    progress(1.0, f"{name}: {'passed' if verdict.passed else 'failed'}")
    return CheckEntry(
        name=name,
        check=check.check,
        passed=verdict.passed,
        measured=verdict.measured,
        limit=verdict.limit,
        unit=verdict.unit,
        comparison=verdict.comparison,
        analysis=verdict.origin.analysis,
        job_id=verdict.origin.job_id,
        reused=all(origin.reused for origin in reader.origins),
        sources=reader.origins,
        explanation=verdict.explanation,
        details=verdict.details,
        natural_frequencies_Hz=verdict.natural_frequencies_Hz,
    )
