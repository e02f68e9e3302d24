"""Analysis ``mesh-surrogate`` end to end, its input rules, and pair-response with the fast mesh."""

import numpy as np
import pytest
from pydantic import ValidationError
from support import load_example

from gearvib.analyses.base import InputRuleError
from gearvib.analyses.mesh_surrogate import check_surrogate
from gearvib.jobs.inline import run_job_inline
from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.schemas.mesh_surrogate_analysis import MeshSurrogateOptions
from gearvib.solver.mesh.surrogate import FITTED, SurrogateBasis


def test_example_result_evaluates_client_side() -> None:
    """Coefficients + basis from the JSON reproduce the fit; errors reported per quantity."""
    result = run_job_inline(load_example("mesh-surrogate--table2.1-modified-helical"))
    assert [q["name"] for q in result["quantities"]] == list(FITTED)
    basis = result["basis"]
    rebuilt = SurrogateBasis(
        basis["deflection_degree"],
        basis["twist_degree"],
        basis["harmonics"],
        tuple(v * 1e-6 for v in basis["deflection_range_um"]),
        tuple(np.radians(basis["twist_range_deg"])),
    )
    k_m = next(q for q in result["quantities"] if q["name"] == "k_m_N_per_m")
    row = rebuilt.matrix(np.array([3.3e-6]), np.array([0.0]), np.array([0.25]))[0]
    value = row @ np.ravel(k_m["coefficients"])
    assert 0.5 * k_m["rms_value"] < value < 1.5 * k_m["rms_value"]
    assert k_m["fit_rms_relative_error"] < 0.045 and k_m["validation_rms_relative_error"] < 0.06
    assert result["validation"]["force_rms_relative_error"] < 0.03


def test_bad_input() -> None:
    design = GearPairDesign.model_validate(
        load_example("mesh--table2.1-modified-helical")["design"]
    )
    with pytest.raises(InputRuleError) as error:
        check_surrogate(design, MeshSurrogateOptions(twist_min_deg=-0.8, twist_max_deg=0.8))
    assert error.value.loc == ("options", "twist_max_deg")
    with pytest.raises(ValidationError, match="deflection_degree must be smaller"):
        MeshSurrogateOptions(deflection_points=4, deflection_degree=4)
    with pytest.raises(ValidationError, match="deflection_max_um"):
        MeshSurrogateOptions(deflection_min_um=5.0, deflection_max_um=3.0)


def test_pair_response_with_the_surrogate_matches_the_contact_model() -> None:
    """Speed-up sweep 300 Hz (off resonance) → 490 Hz (nonlinear twist resonance, twist RMS ≈ 4×
    linear) of the Table 2.1/2.2 pair. Measured surrogate vs contact: RMS DTE +5.5 % / +2.9 %,
    RMS twist +15.5 % / +0.8 %. Bounds: DTE 10 %, twist 25 % off resonance and 10 % at it."""
    spec = load_example("pair-response--table2.1-modified-helical")
    spec["options"].update(
        mesh_frequency_start_Hz=300.0,
        mesh_frequency_stop_Hz=490.0,
        points=2,
        sweeps=["up"],
        detail_frequencies_Hz=[],
        points_per_band=20,
        overlap_points=0,
    )
    contact = run_job_inline(spec)
    spec["options"]["mesh_model"] = "surrogate"
    fast = run_job_inline(spec)
    assert (
        contact["mesh_model"] == "contact" and contact["surrogate_fit_rms_relative_error"] is None
    )
    assert (
        fast["mesh_model"] == "surrogate"
        and fast["surrogate_fit_rms_relative_error"]["k_m_N_per_m"] < 0.045
    )
    (c_off, c_peak), (f_off, f_peak) = contact["points"], fast["points"]
    assert c_peak["rms_twist_deg"] > 3 * c_off["rms_twist_deg"]
    assert f_off["rms_dte_um"] == pytest.approx(c_off["rms_dte_um"], rel=0.10)
    assert f_off["rms_twist_deg"] == pytest.approx(c_off["rms_twist_deg"], rel=0.25)
    assert f_peak["rms_dte_um"] == pytest.approx(c_peak["rms_dte_um"], rel=0.10)
    assert f_peak["rms_twist_deg"] == pytest.approx(c_peak["rms_twist_deg"], rel=0.10)
    assert all(p["steady_state"] for p in contact["points"] + fast["points"])
