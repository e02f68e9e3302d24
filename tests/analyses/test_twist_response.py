"""`twist-response` end to end on the Table 2.1/2.2 pair (Sections 3.3.4 and 7.2.2)."""

import pytest
from pydantic import ValidationError
from support import load_example

from gearvib.jobs.inline import run_job_inline
from gearvib.schemas.twist_response_analysis import TwistResponseOptions


@pytest.fixture(scope="module")
def result() -> dict:  # type: ignore[type-arg]
    return run_job_inline(load_example("twist-response--table2.1-modified-helical"))


def test_linear_twist_frequency_is_eq_3_20_and_the_dissertations_425_Hz(result: dict) -> None:  # type: ignore[type-arg]
    """Fitted 2-DOF model at γ_s vs Eq. (3.20) with the 12-DOF mean secant matrix (1 %), and the
    dissertation's twist mode, 425 Hz (Section 3.3.4, stiffness of docs/readings.md#r2-11), within
    1.5 %."""
    assert result["linear_twist_frequency_Hz"] == pytest.approx(
        result["eq_3_20_twist_frequency_Hz"], rel=0.01
    )
    assert result["linear_twist_frequency_Hz"] == pytest.approx(425.0, rel=0.015)


def test_fits_samples_and_curve_are_consistent(result: dict) -> None:  # type: ignore[type-arg]
    samples = result["samples"]
    assert len(samples) == 11 and all(s["converged"] for s in samples)
    zero = next(s for s in samples if s["twist_deg"] == 0.0)
    k_ct = next(f for f in result["fits"] if f["name"] == "k_ct")
    assert k_ct["coefficients_Nm_per_rad"][0] == pytest.approx(zero["k_ct_Nm_per_rad"], rel=1e-12)
    # Section 3.3.4: the mean coupling twist stiffness drops away from γ = 0 (quadratic term < 0).
    assert k_ct["coefficients_Nm_per_rad"][2] < 0
    assert all(0 <= f["rms_relative_error"] < 0.2 for f in result["fits"])
    first = result["excitation_harmonics"][0]
    assert first["modal_force_Nm"] > result["excitation_harmonics"][1]["modal_force_Nm"] > 0
    far = [p for p in result["curve"] if p["mesh_frequency_Hz"] >= 750.0]
    for point in far:
        assert point["twist_amplitude_deg"] == pytest.approx(
            point["linear_twist_amplitude_deg"], rel=0.1
        )
    assert result["peak_twist_amplitude_deg"] == max(
        p["twist_amplitude_deg"] for p in result["curve"]
    )


def test_bad_options_are_rejected() -> None:
    with pytest.raises(ValidationError, match="twist_points must be odd"):
        TwistResponseOptions(twist_points=10)
    with pytest.raises(ValidationError, match="mesh_frequency_stop_Hz"):
        TwistResponseOptions(mesh_frequency_start_Hz=500.0, mesh_frequency_stop_Hz=400.0)
