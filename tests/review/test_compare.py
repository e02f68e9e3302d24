"""Comparison rules on hand-made entries, and the Campbell closest approach on hand numbers."""

from typing import Any

import pytest

from gearvib.review.compare import compare, margin
from gearvib.review.modal_checks import closest_approach
from gearvib.schemas.review_analysis import CheckEntry, CompareSettings


def entry(
    name: str,
    measured: float,
    limit: float,
    comparison: str = "<=",
    check: str = "transmission-error",
    **extra: Any,
) -> CheckEntry:
    passed = measured <= limit if comparison == "<=" else measured >= limit
    return CheckEntry.model_validate(
        {
            "name": name,
            "check": check,
            "passed": passed,
            "measured": measured,
            "limit": limit,
            "unit": "µm",
            "comparison": comparison,
            "analysis": "mesh",
            "job_id": None,
            "reused": False,
            "sources": [],
            "explanation": "",
            "details": {},
            **extra,
        }
    )


def test_margins_of_upper_and_lower_limits() -> None:
    assert margin(entry("a", 0.5, 2.0)) == pytest.approx(0.75)
    assert margin(entry("b", 15.0, 10.0, ">=", "resonance")) == pytest.approx(0.5)


def test_changes_that_matter() -> None:
    settings = CompareSettings()
    baseline = [
        entry("ste", 1.0, 2.0),
        entry("margin", 20.0, 10.0, ">=", "resonance", natural_frequencies_Hz=[100.0, 200.0]),
        entry("fixed", 3.0, 2.0),
    ]
    design = [
        entry("ste", 1.5, 2.0),
        entry("margin", 12.0, 10.0, ">=", "resonance", natural_frequencies_Hz=[101.0, 190.0]),
        entry("fixed", 1.0, 2.0),
        entry("new", 1.0, 2.0),
    ]
    result = compare(baseline, design, settings)
    kinds = [(c.check, c.kind, c.regression) for c in result.changes]
    # STE 1.0 → 1.5 µm: +50 % and the margin 50 % → 25 % of the limit
    assert ("ste", "value-up", True) in kinds and ("ste", "margin-lost", True) in kinds
    # resonance margin 100 % → 20 % of the limit; 200 → 190 Hz is a 5 % shift, 100 → 101 Hz is not
    assert ("margin", "margin-lost", True) in kinds
    shift = next(c for c in result.changes if c.kind == "frequency-shift")
    assert (
        not shift.regression
        and shift.change_percent == pytest.approx(-5.0)
        and "1 natural" in shift.message
    )
    assert ("fixed", "newly-passing", False) in kinds and ("new", "missing", False) in kinds
    assert (
        result.regressed
        and all(c.regression for c in result.regressions)
        and len(result.regressions) == 3
    )


def test_closest_approach_clamps_to_the_speed_range() -> None:
    # 27 teeth: 0.45 Hz/rpm; 1000 Hz crosses harmonic 1 at 2222 rpm, outside [3000, 6000]
    approach = closest_approach([("m", 1000.0)], 0.45, [3000.0, 6000.0], 1)
    assert approach is not None and approach.speed_rpm == 3000.0
    assert approach.margin_percent == pytest.approx(100 * (1350 - 1000) / 1350)
    # harmonic 2 (0.9 Hz/rpm) is nearer at 3000 rpm than harmonic 1 only when 2700 Hz is: it is not
    assert closest_approach([("m", 1000.0)], 0.45, [3000.0, 6000.0], 2) == approach
    crossing = closest_approach([("m", 1000.0), ("n", 5000.0)], 0.45, [1500.0, 6000.0], 2)
    assert crossing is not None and crossing.margin_percent == pytest.approx(0.0, abs=1e-12)
    assert (crossing.mode, crossing.harmonic, crossing.speed_rpm) == (
        "m",
        1,
        pytest.approx(1000.0 / 0.45),
    )
