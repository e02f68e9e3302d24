"""The review analysis: each check passes on one design and fails on another for the right reason;
bad options are rejected naming the field; stored results are reused; compare flags regressions."""

import copy
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from pydantic import ValidationError
from review_oracle import expected_measure, ste_figures
from support import load_example

from gearvib.analyses.result_source import use_result_source
from gearvib.jobs.inline import run_job_inline
from gearvib.jobs.input_errors import validation_errors
from gearvib.jobs.result_reuse import StoreResultSource
from gearvib.jobs.spec import parse_spec
from gearvib.jobs.store import JobStore
from gearvib.jobs.submission import InputErrors, check_rules
from gearvib.review.mesh_checks import ste_harmonics_um

MODIFIED = load_example("pair-modes--table2.1-modified-helical")["design"]
UNMODIFIED = load_example("mesh--table2.1-unmodified-helical")["design"]
P4 = load_example("planetary-modes--table5.1-p4")["design"]
P5 = load_example("planetary-modes--table5.1-p5")["design"]
CAMPBELL_ABS = 0.001
"""Percentage points between the review's Campbell margin and the brute-force one (the grid's
resolution, far below it)."""


def changed(design: dict[str, Any], **changes: Any) -> dict[str, Any]:
    """A copy of ``design`` with dotted-path values replaced (``pinion__mass_kg`` style keys)."""
    copied = copy.deepcopy(design)
    for path, value in changes.items():
        *parents, leaf = path.split("__")
        target = copied
        for part in parents:
            target = target[part]
        target[leaf] = value
    return copied


def review(design: dict[str, Any], *checks: dict[str, Any], **options: Any) -> dict[str, Any]:
    return run_job_inline(
        {"analysis": "review", "design": design, "options": {"checks": list(checks), **options}}
    )


def entry(design: dict[str, Any], check: dict[str, Any]) -> dict[str, Any]:
    result = review(design, check)
    assert result["verdict"] == ("pass" if result["checks"][0]["passed"] else "fail")
    return result["checks"][0]  # type: ignore[no-any-return]


def test_resonance_margin_of_the_pair_modes() -> None:
    check = {
        "check": "resonance",
        "speed_range_rpm": [3400, 12000],
        "harmonics": 1,
        "margin_percent": 10,
    }
    good = entry(MODIFIED, check)
    # expected: the Campbell margin of pair-modes' frequencies, brute force (review_oracle);
    # measured 15.07 %: mode 10 (1299.5 Hz) against 27·3400/60 = 1530 Hz at 3400 rpm
    assert good["passed"] and good["measured"] == pytest.approx(
        expected_measure(MODIFIED, check), abs=CAMPBELL_ABS
    )
    assert good["details"]["speed_rpm"] == 3400 and good["details"]["harmonic"] == 1
    assert good["details"]["excitation_Hz"] == pytest.approx(27 * 3400 / 60)
    assert good["analysis"] == "pair-modes" and good["unit"] == "%"
    softer = changed(MODIFIED, mesh_stiffness__k_c_N_per_mm_per_um=100.0)
    soft = entry(softer, check)
    # a softer mesh pulls the mesh-deflection mode down (5804 Hz), 7.5 % from 1·f_mesh at 12000 rpm
    assert not soft["passed"] and soft["measured"] == pytest.approx(
        expected_measure(softer, check), abs=CAMPBELL_ABS
    )
    assert "mesh-deflection" in soft["explanation"] and "12000 rpm" in soft["explanation"]


def test_resonance_margin_of_the_planetary_modes() -> None:
    check = {
        "check": "resonance",
        "speed_range_rpm": [3300, 8000],
        "harmonics": 1,
        "margin_percent": 10,
    }
    good, bad = entry(P4, check), entry(P5, check)
    # f_mesh = Z_s Z_r n / (60 (Z_s + Z_r)) = 2800 Hz at 8000 rpm; first translational-tilting
    # mode 3121.9 Hz (Table 5.2: 3120 Hz) is 11.5 % above it; five planets: 3068 Hz, 9.6 %
    assert good["passed"] and good["measured"] == pytest.approx(
        expected_measure(P4, check), abs=CAMPBELL_ABS
    )
    assert good["measured"] == pytest.approx(100 * (3120 - 2800) / 2800, abs=0.1), "Table 5.2"
    assert good["analysis"] == "planetary-modes"
    assert not bad["passed"] and bad["measured"] == pytest.approx(
        expected_measure(P5, check), abs=CAMPBELL_ABS
    )
    assert bad["measured"] == pytest.approx(100 * (3068 - 2800) / 2800, abs=0.1), "Table 5.2"
    assert "translational-tilting" in bad["explanation"]


def test_transmission_error_peak_to_peak_and_harmonics() -> None:
    check = {
        "check": "transmission-error",
        "peak_to_peak_limit_um": 1.5,
        "harmonic_limits_um": [0.3],
    }
    # expected: peak to peak and a direct Fourier sum of the mesh analysis' STE (review_oracle)
    good = entry(UNMODIFIED, check)
    assert good["passed"] and good["measured"] == pytest.approx(
        ste_figures(UNMODIFIED, check)[0], rel=1e-9
    )
    harmonic = entry(MODIFIED, check)
    # the modifications raise the first STE harmonic (0.52 µm) while peak to peak stays 0.96 µm
    ptp, (first,) = ste_figures(MODIFIED, check)
    assert first > 0.3 and ptp <= 1.5, "the first harmonic alone fails the check"
    assert not harmonic["passed"] and harmonic["measured"] == pytest.approx(ptp, rel=1e-9)
    assert harmonic["details"]["harmonic_1_um"] == pytest.approx(first, rel=1e-9)
    assert "harmonic 1" in harmonic["explanation"] and "within" in harmonic["explanation"]
    twisted = changed(MODIFIED, relative_twist_deg=0.05)
    misaligned = entry(twisted, {**check, "harmonic_limits_um": []})
    assert not misaligned["passed"] and misaligned["measured"] == pytest.approx(
        ste_figures(twisted, check)[0], rel=1e-9
    )
    assert misaligned["measured"] > 1.5, "0.05° of twist: 1.92 µm peak to peak"
    assert "exceeds" in misaligned["explanation"]


def test_ste_harmonics_of_a_sampled_cosine() -> None:
    phase = np.arange(32) / 32
    assert ste_harmonics_um(
        list(0.4 * np.cos(2 * np.pi * phase) + 0.1 * np.sin(6 * np.pi * phase)), 3
    ) == pytest.approx([0.4, 0.0, 0.1], abs=1e-12)


def test_contact_pattern_centre_and_edge_loading() -> None:
    check = {
        "check": "contact-pattern",
        "centre_tolerance_mm": 2.0,
        "misalignments_deg": [0.0, 0.02],
    }
    good = entry(MODIFIED, check)
    # the lead crown keeps the edges unloaded; 0.02° twist moves the load 1.74 mm off mid face
    # (expected: the centroid of the mesh analysis' mean line load, review_oracle)
    assert good["passed"] and good["measured"] == pytest.approx(
        expected_measure(MODIFIED, check), rel=1e-9
    )
    assert good["details"]["edge_load_percent"] == 0.0
    bad = entry(UNMODIFIED, check)
    assert not bad["passed"] and bad["measured"] == pytest.approx(
        expected_measure(UNMODIFIED, check), rel=1e-9
    )
    assert bad["measured"] > check["centre_tolerance_mm"], "5.61 mm off mid face"
    assert "edge loading 100 %" in bad["explanation"] and "γ = 0.02°" in bad["explanation"]
    assert len(bad["sources"]) == 2 and {s["analysis"] for s in bad["sources"]} == {"mesh"}
    partial = entry(MODIFIED, {**check, "min_contact_percent": 40.0})
    assert not partial["passed"] and "contact down to 30 %" in partial["explanation"]


def test_twist_moment_fluctuation() -> None:
    check = {"check": "twist-moment", "limit_percent_of_torque": 5.0}
    good, bad = entry(UNMODIFIED, check), entry(MODIFIED, check)
    # expected: peak to peak of the mesh analysis' twist moments (review_oracle)
    assert good["passed"] and good["measured"] == pytest.approx(
        expected_measure(UNMODIFIED, check), rel=1e-9
    )
    # the lead crown and relief make the twist moments fluctuate by 13.7 N·m at 200 N·m
    assert not bad["passed"] and bad["measured"] == pytest.approx(
        expected_measure(MODIFIED, check), rel=1e-9
    )
    assert "% of the torque" in bad["explanation"]


def test_twist_mode_not_excited() -> None:
    check = {
        "check": "twist-mode",
        "speed_range_rpm": [1200, 3000],
        "harmonics": 1,
        "margin_percent": 10,
    }
    good, bad = entry(MODIFIED, check), entry(UNMODIFIED, check)
    # twist mode 426.4 Hz against 27·1200/60 = 540 Hz; the unmodified pair's 763.9 Hz is crossed
    # (expected: Campbell brute force over pair-modes' mesh-twist modes, review_oracle)
    assert good["passed"] and good["measured"] == pytest.approx(
        expected_measure(MODIFIED, check), abs=CAMPBELL_ABS
    )
    assert 425 * 1.02 > 540 * (1 - good["measured"] / 100) > 425 * 0.98, "425 Hz, r2-11"
    assert not bad["passed"] and bad["measured"] == pytest.approx(0.0, abs=1e-9)
    assert "mesh-twist" in bad["explanation"] and bad["details"]["speed_rpm"] == pytest.approx(
        763.9 * 60 / 27, abs=1
    )


def test_dynamic_response_closed_form() -> None:
    check = {"check": "dynamic-response", "speed_range_rpm": [1000, 4000], "limit_um": 2.0}
    good = entry(MODIFIED, check)
    # expected: the largest a·d of the multiple-scales curve over the range (review_oracle)
    assert good["passed"] and good["measured"] == pytest.approx(
        expected_measure(MODIFIED, check), rel=1e-9
    )
    assert good["analysis"] == "multiple-scales" and not good["details"]["total_contact_loss"]
    inert = changed(
        MODIFIED, pinion__rotational_inertia_kg_m2=0.048, gear__rotational_inertia_kg_m2=0.048
    )
    heavy = entry(inert, check)
    # three times the inertia: ω_n 2757 → 1592 Hz, inside the 450–1800 Hz mesh range; contact lost
    assert not heavy["passed"] and heavy["measured"] == pytest.approx(
        expected_measure(inert, check), rel=1e-9
    )
    assert heavy["measured"] > check["limit_um"], "5.89 µm"
    assert heavy["details"]["total_contact_loss"] and "total contact loss" in heavy["explanation"]
    allowed = entry(
        changed(
            MODIFIED, pinion__rotational_inertia_kg_m2=0.048, gear__rotational_inertia_kg_m2=0.048
        ),
        {**check, "limit_um": 10.0, "allow_total_contact_loss": True},
    )
    assert allowed["passed"] and "(allowed)" in allowed["explanation"]


def test_dynamic_response_sweep_reads_the_pair_response_peak(tmp_path: Path) -> None:
    check = {
        "check": "dynamic-response",
        "speed_range_rpm": [4500, 6500],
        "limit_um": 0.4,
        "method": "pair-response",
        "points": 3,
    }
    store = JobStore(f"sqlite:///{tmp_path / 'jobs.sqlite3'}")
    source = StoreResultSource(store)
    with use_result_source(source):
        result = source.result(
            {"analysis": "review", "design": MODIFIED, "options": {"checks": [check]}}
        ).result["checks"][0]
    assert result["analysis"] == "pair-response" and not result["passed"]
    sweep = store.get_job(result["job_id"])
    assert sweep is not None and sweep.spec["options"]["mesh_frequency_start_Hz"] == pytest.approx(
        27 * 4500 / 60
    )
    assert (
        sweep.spec["options"]["sweeps"] == ["up", "down"] and sweep.spec["options"]["points"] == 3
    )
    points = (store.job_result(result["job_id"]) or {})["points"]
    assert result["measured"] == pytest.approx(max(p["rms_dte_um"] for p in points), rel=1e-12)


def test_phasing_cancellation() -> None:
    check = {
        "check": "phasing",
        "harmonics": [1, 3],
        "quantities": [
            {"member": "sun", "quantity": "radial_force"},
            {"member": "sun", "quantity": "torque"},
        ],
    }
    good, bad = entry(P4, check), entry(P5, check)
    assert good["passed"] and good["measured"] < 1e-12
    # five planets, Z_s = 30: p Z_s mod N = 0, the sun-planet meshes are in phase and torques add
    assert not bad["passed"] and bad["measured"] > 0.5
    assert "sun torque at harmonic 1" in bad["explanation"]


def test_assembly() -> None:
    good = entry(P4, {"check": "assembly"})
    assert good["passed"] and good["measured"] == 0.0 and good["analysis"] == "geometry"
    bad = entry(
        changed(P4, planet_spacing="custom", planet_angles_deg=[0, 80, 180, 270]),
        {"check": "assembly"},
    )
    # step 360/(30 + 70) = 3.6°: 80° is 0.8° from 79.2°
    assert not bad["passed"] and bad["measured"] == pytest.approx(0.8, abs=1e-9)
    assert "planet 2" in bad["explanation"]
    crowded = entry(P4, {"check": "assembly", "min_tip_clearance_mm": 30.0})
    assert not crowded["passed"] and "tips are" in crowded["explanation"]


def _errors(document: dict[str, Any]) -> list[dict[str, Any]]:
    """The 422 entries the API would answer with (validation, then input rules)."""
    try:
        spec = parse_spec(document)
    except ValidationError as error:
        return validation_errors(error)
    try:
        check_rules(spec)
    except InputErrors as error:
        return error.errors
    return []


def _locations(document: dict[str, Any]) -> list[tuple[Any, ...]]:
    return [tuple(e["loc"]) for e in _errors(document)]


@pytest.mark.parametrize(
    ("check", "design", "field"),
    [
        ({"check": "no-such-check"}, MODIFIED, "check"),
        ({"check": "resonance", "speed_range_rpm": [3000, 1000]}, MODIFIED, "speed_range_rpm"),
        ({"check": "resonance", "speed_range_rpm": [1000, 1000]}, MODIFIED, "speed_range_rpm"),
        (
            {"check": "resonance", "speed_range_rpm": [1000, 3000], "margin_percent": -5},
            MODIFIED,
            "margin_percent",
        ),
        (
            {"check": "resonance", "speed_range_rpm": [1000, 3000], "harmonics": 0},
            MODIFIED,
            "harmonics",
        ),
        (
            {"check": "transmission-error", "peak_to_peak_limit_um": -1},
            MODIFIED,
            "peak_to_peak_limit_um",
        ),
        (
            {"check": "transmission-error", "peak_to_peak_limit_um": 1, "torques_Nm": [-3]},
            MODIFIED,
            "torques_Nm",
        ),
        (
            {"check": "dynamic-response", "speed_range_rpm": [1, 2], "limit_mm": 1},
            MODIFIED,
            "limit_mm",
        ),
        (
            {
                "check": "phasing",
                "harmonics": [0],
                "quantities": [{"member": "sun", "quantity": "torque"}],
            },
            P4,
            "harmonics",
        ),
        (
            {
                "check": "phasing",
                "harmonics": [1],
                "quantities": [{"member": "sun", "quantity": "torque"}],
            },
            MODIFIED,
            "check",
        ),
        ({"check": "twist-moment", "limit_percent_of_torque": 5}, P4, "check"),
    ],
)
def test_bad_options_name_the_field(
    check: dict[str, Any], design: dict[str, Any], field: str
) -> None:
    errors = _errors({"analysis": "review", "design": design, "options": {"checks": [check]}})
    assert errors and all(tuple(e["loc"][:3]) == ("options", "checks", 0) for e in errors), errors
    assert any(field in e["loc"] or f"'{field}'" in e["msg"] for e in errors), errors


def test_options_a_check_derives_for_its_analysis_are_checked_up_front() -> None:
    # 200 000 rpm × 27 teeth / 60 = 90 kHz … 450 kHz mesh frequency: beyond pair-response's cap
    check = {
        "check": "dynamic-response",
        "speed_range_rpm": [200_000, 1_000_000],
        "limit_um": 1,
        "method": "pair-response",
    }
    errors = _errors({"analysis": "review", "design": MODIFIED, "options": {"checks": [check]}})
    assert [e["loc"] for e in errors] == [["options", "checks", 0]]
    assert errors[0]["msg"].startswith(
        "pair-response cannot run with the options this check derives"
    )


def test_bad_baselines() -> None:
    checks = [{"check": "resonance", "speed_range_rpm": [1000, 3000]}]
    other_kind = _locations(
        {
            "analysis": "review",
            "design": MODIFIED,
            "options": {"checks": checks, "baseline_design": P4},
        }
    )
    assert other_kind == [("options", "baseline_design", "kind")]
    both = _locations(
        {
            "analysis": "review",
            "design": MODIFIED,
            "options": {"checks": checks, "baseline_design": MODIFIED, "baseline_job_id": "x"},
        }
    )
    assert both and both[0][0] == "options"
    with pytest.raises(ValueError, match="baseline_job_id: job 'x'"):
        run_job_inline(
            {
                "analysis": "review",
                "design": MODIFIED,
                "options": {"checks": checks, "baseline_job_id": "x"},
            }
        )
    no_overlap = changed(MODIFIED, gear__face_offset_mm=30.0)
    # the sub-analysis rule's design location moves into the baseline design
    located = _locations(
        {
            "analysis": "review",
            "design": MODIFIED,
            "options": {"checks": checks, "baseline_design": no_overlap},
        }
    )
    assert len(located) == 1 and located[0][:3] == ("options", "baseline_design", "gear"), located


FAST_CHECKS = [
    {"check": "resonance", "speed_range_rpm": [3400, 12000], "harmonics": 1},
    {"check": "transmission-error", "peak_to_peak_limit_um": 1.5},
    {"check": "contact-pattern", "centre_tolerance_mm": 2.0},
    {"check": "twist-moment", "limit_percent_of_torque": 10.0},
    {"check": "twist-mode", "speed_range_rpm": [1200, 3000], "harmonics": 1},
]


def test_unchanged_design_reuses_the_stored_results(tmp_path: Path) -> None:
    store = JobStore(f"sqlite:///{tmp_path / 'jobs.sqlite3'}")
    source = StoreResultSource(store)
    spec = {"analysis": "review", "design": MODIFIED, "options": {"checks": FAST_CHECKS}}
    with use_result_source(source):
        first = source.result(spec)
        sub_jobs = [job for job in store.list_jobs() if job.analysis != "review"]
        second = source.result({**spec, "force": True})
    # pair-modes once (resonance and twist-mode share it), mesh once (three checks share it)
    assert sorted(job.analysis for job in sub_jobs) == ["mesh", "pair-modes"]
    assert [job.id for job in store.list_jobs() if job.analysis != "review"] == [
        job.id for job in sub_jobs
    ]
    assert not first.reused and not second.reused and first.job_id != second.job_id
    assert all(e["reused"] for e in second.result["checks"])
    assert [e["job_id"] for e in second.result["checks"]] == [
        e["job_id"] for e in first.result["checks"]
    ]
    assert [e["measured"] for e in second.result["checks"]] == [
        e["measured"] for e in first.result["checks"]
    ]


def test_compare_flags_a_worsened_design(tmp_path: Path) -> None:
    worse = changed(MODIFIED, relative_twist_deg=0.05)
    result = review(worse, *FAST_CHECKS, baseline_design=MODIFIED)
    assert result["baseline"]["source"] == "design" and result["baseline"]["verdict"] == "pass"
    kinds = {(c["check"], c["kind"]) for c in result["comparison"]["regressions"]}
    # 0.05° of twist: STE 0.96 → 1.92 µm, the centroid 0 → 4.1 mm off mid face with edge loading
    assert ("transmission-error", "value-up") in kinds and (
        "contact-pattern",
        "newly-failing",
    ) in kinds
    ste = next(c for c in result["comparison"]["changes"] if c["kind"] == "value-up")
    assert ste["baseline"] == pytest.approx(0.96, abs=0.01) and ste["design"] == pytest.approx(
        1.92, abs=0.01
    )
    assert result["comparison"]["regressed"] and result["verdict"] == "fail"
    unchanged = review(MODIFIED, *FAST_CHECKS, baseline_design=MODIFIED)
    assert unchanged["comparison"] == {"changes": [], "regressions": [], "regressed": False}


def test_compare_with_a_baseline_job_and_frequency_shifts(tmp_path: Path) -> None:
    store = JobStore(f"sqlite:///{tmp_path / 'jobs.sqlite3'}")
    source = StoreResultSource(store)
    checks = FAST_CHECKS[:1]
    with use_result_source(source):
        baseline = source.result(
            {"analysis": "review", "design": MODIFIED, "options": {"checks": checks}}
        )
        softer = changed(MODIFIED, mesh_stiffness__k_c_N_per_mm_per_um=100.0)
        result = source.result(
            {
                "analysis": "review",
                "design": softer,
                "options": {"checks": checks, "baseline_job_id": baseline.job_id},
            }
        ).result
    assert result["baseline"] == {
        **result["baseline"],
        "source": "job",
        "job_id": baseline.job_id,
        "verdict": "pass",
    }
    kinds = {c["kind"]: c for c in result["comparison"]["changes"]}
    assert kinds["newly-failing"]["regression"] and not kinds["frequency-shift"]["regression"]
    # the mesh-deflection mode: 6804 → 5804 Hz
    assert kinds["frequency-shift"]["change_percent"] == pytest.approx(
        100 * (5803.9 - 6804.4) / 6804.4, abs=0.1
    )
    with use_result_source(source), pytest.raises(ValueError, match="not a review"):
        source.result(
            {
                "analysis": "review",
                "design": MODIFIED,
                "options": {
                    "checks": checks,
                    "baseline_job_id": baseline.result["checks"][0]["job_id"],
                },
            }
        )
