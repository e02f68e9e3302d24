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
from typing import Any, Literal

from pydantic import ValidationError

from gearvib.errors import InputRuleError
from gearvib.progress import JobCancelled
from gearvib.review import mesh_checks, modal_checks, planetary_checks
from gearvib.review.reading import JSON, Reader, ResultSource, Verdict
from gearvib.schemas.review_analysis import CheckEntry


@dataclass(frozen=True)
class CheckKind:
    """One kind of check: the designs it applies to, its limit field (unit, pass rule), its
    evaluation and the specs it needs before its results are known."""

    kinds: tuple[str, ...]
    limit_field: str
    unit: str
    comparison: Literal["<=", ">="]
    evaluate: Callable[[Any, Any, Reader], Verdict]
    specs: Callable[[Any, Any], list[JSON]]


GEAR_PAIR, PLANETARY = ("gear-pair",), ("planetary",)


def _modes(design: Any, check: Any) -> list[JSON]:
    return [modal_checks.modes_spec(design)]


def _dynamic(design: Any, check: Any) -> list[JSON]:
    if check.method == "pair-response":
        return [modal_checks.pair_response_spec(design, check)]
    return [modal_checks.multiple_scales_base_spec(design, check)]


CHECKS: dict[str, CheckKind] = {
    "resonance": CheckKind(
        GEAR_PAIR + PLANETARY, "margin_percent", "%", ">=", modal_checks.resonance, _modes
    ),
    "transmission-error": CheckKind(
        GEAR_PAIR,
        "peak_to_peak_limit_um",
        "µm",
        "<=",
        mesh_checks.transmission_error,
        lambda d, c: mesh_checks.operating_specs(d, c.torques_Nm),
    ),
    "contact-pattern": CheckKind(
        GEAR_PAIR,
        "centre_tolerance_mm",
        "mm",
        "<=",
        mesh_checks.contact_pattern,
        lambda d, c: mesh_checks.operating_specs(d, c.torques_Nm, c.misalignments_deg),
    ),
    "twist-moment": CheckKind(
        GEAR_PAIR,
        "limit_percent_of_torque",
        "% of torque",
        "<=",
        mesh_checks.twist_moment,
        lambda d, c: mesh_checks.operating_specs(d, c.torques_Nm),
    ),
    "twist-mode": CheckKind(
        GEAR_PAIR, "margin_percent", "%", ">=", modal_checks.twist_mode, _modes
    ),
    "dynamic-response": CheckKind(
        GEAR_PAIR, "limit_um", "µm", "<=", modal_checks.dynamic_response, _dynamic
    ),
    "phasing": CheckKind(
        PLANETARY,
        "max_relative_level",
        "relative level",
        "<=",
        planetary_checks.phasing,
        lambda d, c: [planetary_checks.phasing_spec(d, c)],
    ),
    "assembly": CheckKind(
        PLANETARY,
        "max_deviation_deg",
        "deg",
        "<=",
        planetary_checks.assembly,
        lambda d, c: [planetary_checks.assembly_spec(d)],
    ),
}


def check_applies(
    design: Any,
    checks: list[Any],
    design_location: tuple[str | int, ...],
    check_spec: Callable[[JSON], None],
) -> None:
    """InputRuleError naming ``options.checks[i].check`` when a check does not apply to the design
    kind; the sub-analyses' own input rules on the specs each check derives up front (their design
    errors located in the design at ``design_location``, the others at the check).

    ``check_spec(spec)`` validates a derived job spec and applies its analysis's input rules
    (pydantic ValidationError, InputRuleError located in that spec).
    """
    for index, check in enumerate(checks):
        kind = CHECKS[check.check]
        if design.kind not in kind.kinds:
            raise InputRuleError(
                ("options", "checks", index, "check"),
                f"check '{check.check}' applies to {' and '.join(kind.kinds)} "
                f"designs, not {design.kind}",
            )
        for spec in kind.specs(design, check):
            try:
                check_spec(spec)
            except ValidationError as error:
                first = error.errors(include_url=False)[0]
                raise InputRuleError(
                    ("options", "checks", index),
                    f"{spec['analysis']} cannot run with the options this "
                    f"check derives: {first['msg']}",
                ) from error
            except InputRuleError as error:
                if error.loc[:1] == ("design",):
                    raise InputRuleError((*design_location, *error.loc[1:]), error.msg) from error
                raise InputRuleError(
                    ("options", "checks", index), f"{spec['analysis']}: {error}"
                ) from error


def evaluate_check(
    name: str,
    design: Any,
    check: Any,
    source: ResultSource,
    progress: Callable[[float, str], None],
) -> CheckEntry:
    """Run one check on ``design``, reading sub-analyses from ``source``: its verdict with every
    result it read. A sub-analysis that fails makes the check fail with ``details.error``
    (measured null) instead of the review."""
    kind = CHECKS[check.check]
    reader = Reader(source, progress)
    try:
        verdict = kind.evaluate(design, check, reader)
    except JobCancelled:
        raise
    except Exception as error:  # noqa: BLE001 - reported as the check's error
        where = reader.reading or "the check"
        verdict = Verdict(
            False,
            None,
            None,
            f"not evaluated: {where} failed: {type(error).__name__}: {error}",
            {"error": True},
        )
    progress(1.0, f"{name}: {'passed' if verdict.passed else 'failed'}")
    return CheckEntry(
        name=name,
        check=check.check,
        passed=verdict.passed,
        measured=verdict.measured,
        limit=getattr(check, kind.limit_field),
        unit=kind.unit,
        comparison=kind.comparison,
        analysis=verdict.origin.analysis if verdict.origin else (reader.reading or ""),
        job_id=verdict.origin.job_id if verdict.origin else None,
        reused=all(origin.reused for origin in reader.origins),
        sources=reader.origins,
        explanation=verdict.explanation,
        details=verdict.details,
        natural_frequencies_Hz=verdict.natural_frequencies_Hz,
    )
