"""Analysis `multiple-scales` end to end: contract names, fan-out sweeps, bad input."""

import json
from pathlib import Path

import numpy as np
import pytest
from pydantic import ValidationError

from gearvib.analyses.base import InputRuleError
from gearvib.analyses.multiple_scales import ANALYSES, check
from gearvib.jobs.inline import run_job_inline
from gearvib.schemas.contact_oscillator import ForceTableInput
from gearvib.schemas.multiple_scales_analysis import MultipleScalesOptions

EXAMPLES = Path(__file__).parents[2] / "examples"


def test_fig44_example_with_numerical_bands() -> None:
    # The example, narrowed for test time; bands run as separate chunks with overlap.
    spec = json.loads((EXAMPLES / "multiple-scales--fig4.4.json").read_text())
    spec["options"].update(
        Omega_min=0.8, Omega_max=1.0, numerical_Omega_step=0.01, numerical_bands=2, points=600
    )
    assert len(ANALYSES[0].plan(None, MultipleScalesOptions(**spec["options"]))) == 5
    result = run_job_inline(spec)
    point = result["curve"][0]
    assert {"Omega", "amplitude", "stable"} <= point.keys()
    assert all({"Omega", "amplitude"} <= p.keys() for p in result["onset_total_contact_loss"])
    assert {p["sweep"] for p in result["numerical"]} == {"up", "down"}
    assert len(result["numerical"]) == 2 * 21
    assert {r["region"] for r in result["regions"]} == {1, 2, 3, 4}
    assert any(abs(p["Omega"] - 0.97) < 0.01 for p in result["onset_total_contact_loss"])
    deviations = {d["region"]: d["max_relative_deviation"] for d in result["deviation_by_region"]}
    assert deviations[1] < 0.035 and deviations[2] < 0.035 and deviations[4] < 0.05
    sources = {(j["sweep"], j["source"]) for j in result["jumps"]}
    assert {("up", "numerical"), ("down", "numerical"), ("up", "closed-form")} <= sources
    assert result["first_order_curve"] and result["separation_check"]["max_losses_per_period"] == 1


@pytest.mark.parametrize("name", sorted(p.name for p in EXAMPLES.glob("multiple-scales--*.json")))
def test_examples_closed_form_runs(name: str) -> None:
    spec = json.loads((EXAMPLES / name).read_text())
    spec["options"].update(numerical=False, points=300, separation_check_points=5)
    result = run_job_inline(spec)
    assert result["curve"] and result["continuation_status"][0] == "left the frequency range"
    if spec["design"].get("d_um"):
        assert result["curve"][0]["amplitude_um"] == pytest.approx(
            result["curve"][0]["amplitude"] * spec["design"]["d_um"]
        )


def test_force_table_design_reports_expansion() -> None:
    x = np.linspace(-0.2, 2.0, 111)
    phase = np.arange(16) / 16
    force = (2 / 3 * np.clip(x * 1e-6 / 1e-6, 0, None) ** 1.5)[:, None] + 0 * phase
    design = {
        "kind": "force-table",
        "deflection_um": x.tolist(),
        "phase": phase.tolist(),
        "force_N": force.tolist(),
        "applied_force_N": (2 / 3 + 0.08 / 3 * np.cos(2 * np.pi * phase)).tolist(),
        "mass_kg": 1e-12,
        "damping_N_s_per_m": 0.016e-6,
    }
    result = run_job_inline(
        {
            "analysis": "multiple-scales",
            "design": design,
            "options": {"points": 300, "separation_check_points": 0},
        }
    )
    assert result["expansion"]["d_um"] == pytest.approx(1.0, rel=0.01)
    assert result["parameters"]["q_1"] == pytest.approx(0.08 / 3, rel=0.01)
    assert result["curve"][0]["amplitude_um"] is not None


def test_bad_input() -> None:
    with pytest.raises(ValidationError, match="mu"):
        run_job_inline({"analysis": "multiple-scales", "design": {"alpha_0_0": 0.6, "mu": 0.0}})
    x = np.linspace(0.0, 1.0, 11)
    table = ForceTableInput(
        deflection_um=x.tolist(),
        phase=(np.arange(8) / 8).tolist(),
        force_N=[[float(v)] * 8 for v in x],
        applied_force_N=0.9,
        mass_kg=1.0,
        damping_N_s_per_m=1.0,
    )
    with pytest.raises(InputRuleError) as info:
        check(table, MultipleScalesOptions())
    assert info.value.loc[0] == "design"


def test_gear_pair_design_end_to_end() -> None:
    # Input (c): the Table 2.1/2.2 pair at 200 N·m, f(x, t) from the Chapter 2 mesh. Reports d,
    # ω_n and the expansion; α₁,₁ and the r ≥ 2 harmonics it neglects are flagged.
    spec = json.loads((EXAMPLES / "multiple-scales--table2.1-modified-helical.json").read_text())
    spec["options"].update(points=300, separation_check_points=5)
    result = run_job_inline(spec)
    expansion = result["expansion"]
    assert result["d_um"] == expansion["d_um"] and 4.0 < result["d_um"] < 6.0
    assert result["natural_frequency_Hz"] == pytest.approx(expansion["natural_frequency_Hz"])
    assert expansion["mass_kg"] == pytest.approx(4.82, rel=0.01)
    assert expansion["applied_force_N"] == pytest.approx(200 / 0.0352, rel=1e-3)
    assert result["parameters"]["mu"] == 0.03 and result["parameters"][
        "alpha_0_0"
    ] == pytest.approx(0.727, rel=0.01)
    assert {w["kind"] for w in result["warnings"]} >= {"neglected-terms"}
    assert any(p["region"] == 4 for p in result["curve"]) and result["onset_total_contact_loss"]
    assert result["curve"][0]["frequency_Hz"] == pytest.approx(0.7 * result["natural_frequency_Hz"])


def test_gear_pair_design_bad_input() -> None:
    spec = json.loads((EXAMPLES / "multiple-scales--table2.1-modified-helical.json").read_text())
    spec["design"]["pinion"]["tip_diameter_mm"] = 72.0  # meshing rules of the geometry analysis
    with pytest.raises(InputRuleError) as info:
        run_job_inline(spec)
    assert info.value.loc[:2] == ("design", "pinion")
    spec = json.loads((EXAMPLES / "multiple-scales--table2.1-modified-helical.json").read_text())
    spec["options"]["expansion_window_fraction"] = 1.0  # window reaches below first contact
    with pytest.raises(InputRuleError) as info:
        run_job_inline(spec)
    assert info.value.loc == ("options", "expansion_window_fraction")
    with pytest.raises(ValidationError, match="damping_ratio"):
        run_job_inline({**spec, "options": {"damping_ratio": 0.0}})
