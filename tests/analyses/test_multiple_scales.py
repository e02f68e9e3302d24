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
    spec["options"].update(Omega_min=0.8, Omega_max=1.0, numerical_Omega_step=0.01,
                           numerical_bands=2, points=600)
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
            result["curve"][0]["amplitude"] * spec["design"]["d_um"])


def test_force_table_design_reports_expansion() -> None:
    x = np.linspace(-0.2, 2.0, 111)
    phase = np.arange(16) / 16
    force = (2 / 3 * np.clip(x * 1e-6 / 1e-6, 0, None) ** 1.5)[:, None] + 0 * phase
    design = {"kind": "force-table", "deflection_um": x.tolist(), "phase": phase.tolist(),
              "force_N": force.tolist(), "applied_force_N": (2 / 3 + 0.08 / 3 * np.cos(2 * np.pi * phase)).tolist(),
              "mass_kg": 1e-12, "damping_N_s_per_m": 0.016e-6}
    result = run_job_inline({"analysis": "multiple-scales", "design": design,
                             "options": {"points": 300, "separation_check_points": 0}})
    assert result["expansion"]["d_um"] == pytest.approx(1.0, rel=0.01)
    assert result["parameters"]["q_1"] == pytest.approx(0.08 / 3, rel=0.01)
    assert result["curve"][0]["amplitude_um"] is not None


def test_bad_input() -> None:
    with pytest.raises(ValidationError, match="mu"):
        run_job_inline({"analysis": "multiple-scales", "design": {"alpha_0_0": 0.6, "mu": 0.0}})
    x = np.linspace(0.0, 1.0, 11)
    table = ForceTableInput(deflection_um=x.tolist(), phase=(np.arange(8) / 8).tolist(),
                            force_N=[[float(v)] * 8 for v in x], applied_force_N=0.9,
                            mass_kg=1.0, damping_N_s_per_m=1.0)
    with pytest.raises(InputRuleError) as info:
        check(table, MultipleScalesOptions())
    assert info.value.loc[0] == "design"
