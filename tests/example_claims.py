"""What each example's name claims, checked on its result against an independent source.

``CLAIMS`` maps every example name (file stem of ``examples/<name>.json``) to a function that
takes the example's spec and result and asserts its claim: a dissertation table or figure, a
closed form computed here from the design, a second method (another analysis, a brute-force
oracle, a numerical summation) or a Chapter 6 rule written out here. Tolerances and sources are
stated in each function.
"""

import math
from collections.abc import Callable
from itertools import pairwise
from typing import Any

import numpy as np
import pytest
from review_oracle import expected_measure

from gearvib.analyses.iso_conversion import convert_design
from gearvib.jobs.inline import run_job_inline
from gearvib.schemas.iso21771 import IsoGearPairDesign

Spec = dict[str, Any]
Result = dict[str, Any]
Claim = Callable[[Spec, Result], None]

RA, TT, P = "rotational-axial", "translational-tilting", "planet"
TABLE_5_2 = {
    4: [953, 3120, 3120, 3251, 3743, 5426, 5426, 8177, 8537, 8537],
    5: [1011, 3068, 3068, 3114, 3670, 5184, 5184, 8177, 8177, 8506],
}
"""Table 5.2: the lowest ten natural frequencies (Hz, printed to 1 Hz) of the Table 5.1 set."""
TABLE_5_2_TYPES = {
    4: [RA, TT, TT, RA, RA, TT, TT, P, TT, TT],
    5: [RA, TT, TT, RA, RA, TT, TT, P, P, RA],
}
TABLE_5_2_REL = 1e-3
"""Table 5.2 is printed to 1 Hz and the ring mass is the best fit of docs/readings.md#r5-1 (2.51 kg,
all 20 frequencies within 0.06 %): the largest gap is five planets' 3112.56 Hz against 3114
(0.05 %)."""
TABLE_4_2 = {
    "fig4.7": (0.727, 0.069, 0.209, 0.313, -0.037, -2.891, 0.167, -3.293, 0.030, 4.350),
    "fig4.10": (0.727, 0.181, 0.213, 0.212, -0.034, -3.203, 0.302, -3.124, 0.050, 5.516),
    "fig4.11": (0.716, 0.061, 0.197, 0.118, -0.074, -3.228, 0.185, -3.124, 0.016, 9.005),
    "fig4.12": (0.714, 0.058, 0.202, 0.069, -0.074, -0.230, 0.038, 0.037, 0.028, 9.201),
}
"""Table 4.2 columns: α₀,₀, α₀,₁, α₂,₀, α₂,₁, α₃,₀, φ₂,₁, e₁, ψ₁, μ, d [µm]."""
TABLE_4_2_KEYS = (
    "alpha_0_0",
    "alpha_0_1",
    "alpha_2_0",
    "alpha_2_1",
    "alpha_3_0",
    "phi_2_1",
    "e_1",
    "psi_1",
    "mu",
)


# geometry (Table 2.1, Table 5.1) -----------------------------------------------------------
def involute_contact_ratios(design: dict[str, Any]) -> tuple[float, float]:
    """(ε_α, ε_β) of a pair from its tip diameters, centre distance, operating pressure angle,
    base helix angle and face width: ε_α = (√(r_a1² − r_b1²) + √(r_a2² − r_b2²) − a sin φ) / p_bt
    with r_b = a z/(z₁ + z₂) cos φ and p_bt = 2π r_b1 / z₁; ε_β = b tan ψ_b / p_bt."""
    z1, z2 = design["pinion"]["teeth"], design["gear"]["teeth"]
    a = design["center_distance_mm"]
    phi = math.radians(design["transverse_operating_pressure_angle_deg"])
    rb1, rb2 = (a * z / (z1 + z2) * math.cos(phi) for z in (z1, z2))
    ra1, ra2 = design["pinion"]["tip_diameter_mm"] / 2, design["gear"]["tip_diameter_mm"] / 2
    pitch = 2 * math.pi * rb1 / z1
    path = math.sqrt(ra1**2 - rb1**2) + math.sqrt(ra2**2 - rb2**2) - a * math.sin(phi)
    width = min(design["pinion"]["face_width_mm"], design["gear"]["face_width_mm"])
    overlap = width * math.tan(math.radians(design.get("base_helix_angle_deg", 0.0))) / pitch
    return path / pitch, overlap


def pair_geometry(spec: Spec, result: Result) -> None:
    """Table 2.1 pair: contact ratios by the closed-form involute relations (1e-9 relative);
    Table 2.1's unmodified helical pair has ε_α = 1.424 and ε_β = 1.303 (spur: 0)."""
    profile, overlap = involute_contact_ratios(spec["design"])
    assert result["contact_ratio_transverse"] == _close(profile, 1e-9)
    assert result["contact_ratio_overlap"] == _close(overlap, 1e-9, 1e-12)
    assert result["gear_ratio"] == _close(35 / 27, 1e-12)


def iso_pair_geometry(spec: Spec, result: Result) -> None:
    """Table 2.1 pair entered in ISO 21771 terms (converted by `gearvib iso convert`, which
    gives the reference pressure angle, not the operating one): α_wt from the shifts equals
    Table 2.1's 24.6° (to 1e-4°), the closed-form contact ratios at that angle hold (1e-9),
    and Table 2.1's printed base radii 35.20 / 45.63 mm (to their 0.005 mm rounding) and
    contact ratios 1.424 / 1.303 (to 5e-4) are met."""
    assert result["operating_pressure_angle_deg"] == _close(24.6, 0.0, 1e-4)
    design = {**spec["design"], "transverse_operating_pressure_angle_deg": 24.6}
    profile, overlap = involute_contact_ratios(design)
    assert result["contact_ratio_transverse"] == _close(profile, 1e-6)
    assert result["contact_ratio_overlap"] == _close(overlap, 1e-6)
    assert result["base_radius_pinion_mm"] == _close(35.20, 0.0, 0.005)
    assert result["base_radius_gear_mm"] == _close(45.63, 0.0, 0.005)
    assert result["contact_ratio_transverse"] == _close(1.424, 0.0, 5e-4)
    assert result["contact_ratio_overlap"] == _close(1.303, 0.0, 5e-4)


def planetary_geometry(spec: Spec, result: Result) -> None:
    """Table 5.1 set: ratio 1 + Z_r/Z_s (ring fixed), equal spacing assemblable because
    (Z_s + Z_r)/N is an integer, carrier radius r_s + r_p, tip clearance of neighbours
    2 r_c sin(π/N) − d_a,planet; sun-planet mesh phases frac(i Z_s / N) (Eq. 6.10)."""
    design = spec["design"]
    zs, zr, count = design["sun_teeth"], design["ring_teeth"], design["planet_count"]
    assert result["ratio_ring_fixed"] == _close(1 + zr / zs, 1e-12)
    assert result["assembly"]["assemblable"] == ((zs + zr) % count == 0)
    radius = result["sun_pitch_radius_mm"] + result["planet_pitch_radius_mm"]
    assert result["carrier_radius_mm"] == _close(radius, 1e-9)
    clearance = 2 * radius * math.sin(math.pi / count) - result["planet_tip_diameter_mm"]
    assert result["min_planet_tip_clearance_mm"] == _close(clearance, 1e-9)
    phases = [p["sun_planet_phase_cycles"] for p in result["planets"]]
    expected = [(i * zs / count) % 1.0 for i in range(count)]
    assert np.allclose(phases, expected, atol=1e-12) or np.allclose(
        np.mod(-np.asarray(phases), 1.0), expected, atol=1e-12
    ), phases


# mesh (Chapter 2) --------------------------------------------------------------------------
def normal_force_N(design: dict[str, Any]) -> float:
    """Static equilibrium of the pinion: F_N = T / (r_b1 cos ψ_b), with the base radius and base
    helix angle of the geometry analysis (checked against the closed forms above)."""
    geometry = run_job_inline({"analysis": "geometry", "design": design})
    psi = math.radians(geometry["base_helix_angle_deg"])
    return float(design["torque_Nm"] / (geometry["base_radius_pinion_mm"] * 1e-3 * math.cos(psi)))


def mesh_unmodified(spec: Spec, result: Result) -> None:
    """Table 2.1 pair, unmodified, at its torque: the normal mesh force balances the torque at
    every position (:func:`normal_force_N`, 1e-9 relative); the STE is the mesh deflection;
    every nominal contact line carries load, so the cycle-mean contact line length is the
    closed form ε_α b / cos ψ_b (2 %: 64 positions sample a piecewise-constant length)."""
    design, cycle = spec["design"], result["mesh_cycle"]
    assert np.allclose(cycle["F_N"], normal_force_N(design), rtol=1e-9)
    assert np.allclose(cycle["ste_um"], cycle["mesh_deflection_um"], rtol=1e-12)
    assert min(cycle["contact_fraction"]) == 1.0
    profile, _ = involute_contact_ratios(design)
    psi = math.radians(design.get("base_helix_angle_deg", 0.0))
    width = design["pinion"]["face_width_mm"]
    assert np.mean(cycle["contact_length_mm"]) == _close(profile * width / math.cos(psi), 0.02)


def mesh_modified(spec: Spec, result: Result) -> None:
    """Table 2.1 pair with the Table 2.2 crowns at its torque: force balance as unmodified
    (1e-9); the crowns leave part of the nominal contact lines unloaded at every position and
    the STE exceeds the mesh deflection by the separation they add."""
    design, cycle = spec["design"], result["mesh_cycle"]
    assert np.allclose(cycle["F_N"], normal_force_N(design), rtol=1e-9)
    assert max(cycle["contact_fraction"]) < 1.0, "Table 2.2's crowns: partial contact"
    assert all(s > d for s, d in zip(cycle["ste_um"], cycle["mesh_deflection_um"], strict=True))


def mesh_sweep_deflection(spec: Spec, result: Result) -> None:
    """Imposed mean mesh deflections are met within 0.1 % (measured 0.09 % at 14 µm); torque
    rises with deflection; at 200 N·m the deflection interpolated from the sweep is the mesh
    analysis' at that torque (second method; 2 %: linear interpolation between 2 and 4 µm of a
    stiffening contact and 16 against 64 positions; measured 0.7 %)."""
    points = result["points"]
    values = [p["value"] for p in points]
    assert [p["mean_mesh_deflection_um"] for p in points] == _close(values, 1e-3)
    torques = [p["torque_Nm"] for p in points]
    assert torques == sorted(torques)
    at_200 = float(np.interp(200.0, torques, values))
    mesh = run_job_inline({"analysis": "mesh", "design": spec["design"] | {"torque_Nm": 200.0}})
    assert at_200 == _close(mesh["summary"]["mean_mesh_deflection_um"], 0.02)


def mesh_sweep_twist(spec: Spec, result: Result) -> None:
    """Imposed twists are met; at zero twist the sweep is the mesh analysis of the unmodified
    helical pair (second run; 1e-3: 16 against 64 positions, measured 3e-5); the STE is least at
    zero twist (no crowning: any misalignment unloads part of the lines) and rises both ways."""
    points = result["points"]
    twists = [p["mean_twist_deg"] for p in points]
    assert twists == _close([p["value"] for p in points], 1e-9, 1e-12)
    zero = next(p for p in points if p["value"] == 0.0)
    mesh = run_job_inline({"analysis": "mesh", "design": spec["design"]})
    assert zero["mean_ste_um"] == _close(mesh["summary"]["mean_ste_um"], 1e-3)
    assert zero["mean_ste_um"] <= min(p["mean_ste_um"] for p in points) + 1e-9
    assert points[0]["mean_ste_um"] > 1.5 * zero["mean_ste_um"] < points[-1]["mean_ste_um"]


def mesh_surrogate(spec: Spec, result: Result) -> None:
    """The surrogate reproduces the contact model (second method) on 200 held-out states: mesh
    force within 3 % RMS (measured 1.7 %), twist moments within 4 % (2.5 %), k_m within 5 %
    (3.8 %) and b̄ within 2 % (1.3 %). The other fitted quantities are coarser (k_t 8.2 %, c̄
    7.6 %, modification moment 11 %): they vary sharply where contact lines enter and leave."""
    validation = result["validation"]
    assert validation["states"] == spec["options"]["validation_states"]
    assert validation["force_rms_relative_error"] < 0.03
    assert validation["twist_moment_rms_relative_error"] < 0.04
    errors = {q["name"]: q["validation_rms_relative_error"] for q in result["quantities"]}
    assert errors["k_m_N_per_m"] < 0.05 and errors["b_bar_m"] < 0.02, errors


# multiple scales (Chapter 4) ---------------------------------------------------------------
def fig_4_4(spec: Spec, result: Result) -> None:
    """Fig. 4.4 and Section 4.4: all four regions appear; total contact loss starts near
    Ω ≈ 0.97 (0.01); the second-order solution follows the numerical integration within 3.5 % in
    regions 1 and 2 and 5 % in region 4; up and down sweeps jump; at most one contact loss per
    period (region 3's single impact)."""
    assert {r["region"] for r in result["regions"]} == {1, 2, 3, 4}
    assert any(abs(p["Omega"] - 0.97) < 0.01 for p in result["onset_total_contact_loss"])
    deviations = {d["region"]: d["max_relative_deviation"] for d in result["deviation_by_region"]}
    assert deviations[1] < 0.035 and deviations[2] < 0.035 and deviations[4] < 0.05, deviations
    assert {("up", "numerical"), ("down", "numerical")} <= {
        (j["sweep"], j["source"]) for j in result["jumps"]
    }
    assert result["separation_check"]["max_losses_per_period"] == 1


def fig_4_4_continuation(spec: Spec, result: Result) -> None:
    """Fig. 4.4 set traced by continuation: the two folds bound the hysteresis where the
    numerical sweeps jump (docs/validation.md#fig-4-4: up at Ω = 0.965, down at 0.830, within one
    sweep step of 0.01), the orbits between them are unstable (a Floquet multiplier above 1) and
    the branch reaches both ends of the range."""
    branch = result["numerical_branches"][0]
    assert branch["converged"] and result["numerical_converged"]
    folds = sorted(b["Omega"] for b in result["numerical_bifurcations"] if b["type"] == "fold")
    assert len(folds) == 2 and abs(folds[0] - 0.830) < 0.01 and abs(folds[1] - 0.965) < 0.01
    points = branch["points"]
    assert points[0]["Omega"] == spec["options"]["Omega_min"] and points[-1]["Omega"] > 1.1
    unstable = [p for p in points if not p["stable"]]
    assert unstable and all(folds[0] <= p["Omega"] <= folds[1] for p in unstable)
    assert all(p["max_multiplier_abs"] > 1 for p in unstable)


def sphere(spec: Spec, result: Result) -> None:
    """Fig. 4.5 sphere/half-space (ref. [69]): Hertzian α₂,₀ = 2/7 and α₃,₀ = −1/21 from the 3/2
    power law (closed form); the response softens into total contact loss (region 4, 0.73 < Ω <
    0.95 in the text) and the second-order solution tracks the integration within 8 % in every
    region (measured 2.4 %, 3.2 %, 2.1 % and 6.8 % in region 4, where the text notes the
    nonlinearity getting stronger towards the peak)."""
    parameters = result["parameters"]
    assert parameters["alpha_2_0"] == _close(2 / 7, 1e-9)
    assert parameters["alpha_3_0"] == _close(-1 / 21, 1e-9)
    assert result["onset_total_contact_loss"] and 4 in {r["region"] for r in result["regions"]}
    deviations = [d["max_relative_deviation"] for d in result["deviation_by_region"]]
    assert max(deviations) < 0.08, f"{deviations} (measured at most 6.8 %, region 4)"


def table_4_2(column: str, total_loss: bool) -> Claim:
    """Table 4.2 ``column``: the design's parameters are that column; Section 4.4: Fig. 4.7 has
    partial contact loss only (region 2), Figs. 4.10–4.12 reach total contact loss (an unstable
    branch, a jump); amplitude a·d in µm with d of the table (1e-12)."""

    def claim(spec: Spec, result: Result) -> None:
        parameters, reference = result["parameters"], TABLE_4_2[column]
        for key, value in zip(TABLE_4_2_KEYS, reference, strict=False):
            assert parameters[key] == _close(value, 1e-12), key
        assert result["d_um"] == _close(reference[-1], 1e-12)
        assert bool(result["onset_total_contact_loss"]) == total_loss
        assert bool(result["jumps"])
        if not total_loss:
            assert {r["region"] for r in result["regions"]} == {2}
        point = result["curve"][0]
        assert point["amplitude_um"] == _close(point["amplitude"] * reference[-1], 1e-12)

    return claim


def gear_pair_table_4_2(spec: Spec, result: Result) -> None:
    """Table 2.1/2.2 pair through the Chapter 2 mesh, the Table 4.2 Fig. 4.7 case: α₀,₀ within
    1 % of 0.727, ψ₁ within 0.05 rad of −3.293, φ₂,₁ within 0.1 rad of −2.891, α₂,₀ within 15 %
    of 0.209, e₁ within 20 % of 0.167 (measured 0.729, −3.306, −2.933, 0.184, 0.190). d is
    5.39 µm, 24 % above 4.35 µm: the code's β₁,₀ is the transverse stiffness k_m cos²ψ_b, the
    dissertation's the normal one (tests/solver/oscillator/test_gear_force_table.py). The mesh
    mode ω_n = √(k/m) with m = I_p I_g / (I_p r_g² + I_g r_p²) (Section 4.2.1)."""
    parameters = result["parameters"]
    ref = dict(zip(TABLE_4_2_KEYS, TABLE_4_2["fig4.7"], strict=False))
    assert parameters["alpha_0_0"] == _close(ref["alpha_0_0"], 0.01)
    assert abs(math.remainder(parameters["psi_1"] - ref["psi_1"], 2 * math.pi)) < 0.05
    assert abs(math.remainder(parameters["phi_2_1"] - ref["phi_2_1"], 2 * math.pi)) < 0.1
    assert parameters["alpha_2_0"] == _close(ref["alpha_2_0"], 0.15)
    assert parameters["e_1"] == _close(ref["e_1"], 0.2)
    assert 1.15 < result["d_um"] / TABLE_4_2["fig4.7"][-1] < 1.30
    first = result["curve"][0]
    assert first["frequency_Hz"] == _close(first["Omega"] * result["natural_frequency_Hz"], 1e-9)


# pair dynamics (Chapter 3) -----------------------------------------------------------------
def pair_modes(spec: Spec, result: Result) -> None:
    """Chapter 3 modes of the Table 2.1/2.2 pair (docs/readings.md#r2-11): twist mode 425 Hz
    and mesh-deflection mode 6750 Hz (2 %); the 2-DOF twist model (Eq. 3.20) within 5 % of the
    full model's twist mode; one rigid-body mode (free rotation) removed from 12 DOF."""
    roles = {m["role"]: m["frequency_Hz"] for m in result["modes"] if m["role"]}
    assert roles["mesh-twist"] == _close(425.0, 0.02)
    assert roles["mesh-deflection"] == _close(6750.0, 0.02)
    twist = result["twist_model"]
    assert twist["twist_frequency_Hz"] == _close(twist["full_model_twist_frequency_Hz"], 0.05)
    assert result["removed_rigid_body_modes"] == 1 and len(result["dof_names"]) == 12


def linear_peak_at_mode(spec: Spec, result: Result, role: str, quantity: str) -> float:
    """The frequency of the linear sweep's peak of ``quantity``, checked to lie within one grid
    step of pair-modes' mode of ``role`` (second analysis; the damped peak of a 2 % mode is
    0.04 % below it). Returns the mode's frequency."""
    modes = run_job_inline({"analysis": "pair-modes", "design": spec["design"]})["modes"]
    frequency = next(m["frequency_Hz"] for m in modes if m["role"] == role)
    linear = [p for p in result["points"] if p["sweep"] == "linear"]
    grid = [p["mesh_frequency_Hz"] for p in linear]
    inside = [p for p in linear if abs(p["mesh_frequency_Hz"] - frequency) < 0.1 * frequency]
    peak = max(inside, key=lambda p: p[quantity])["mesh_frequency_Hz"]
    step = max(b - a for a, b in pairwise(grid))
    assert abs(peak - frequency) <= step, (peak, frequency, step)
    return float(frequency)


def pair_response_modified(spec: Spec, result: Result) -> None:
    """Table 3.1 / Section 3.3.4: the twist mode resonates without total contact loss; the
    nonlinear peak (490 Hz in the text) lies 470–530 Hz, above the linear peak by ≥ 5 %; the mean
    mesh force is T / (r_b1 cos ψ_b) (1e-6)."""
    points = result["points"]
    linear = [p for p in points if p["sweep"] == "linear"]
    linear_peak = max(linear, key=lambda p: p["rms_twist_deg"])["mesh_frequency_Hz"]
    for sweep in ("up", "down"):
        peak = max((p for p in points if p["sweep"] == sweep), key=lambda p: p["rms_twist_deg"])
        assert not peak["total_contact_loss"] and 470 < peak["mesh_frequency_Hz"] < 530
        assert peak["mesh_frequency_Hz"] > 1.05 * linear_peak
    _mean_force(spec, points)


def pair_response_continuation(spec: Spec, result: Result) -> None:
    """Table 2.1/2.2 pair, 200 N·m, ζ = 0.02, periodic orbits continued over 5600–6800 Hz: the
    two folds bound the mesh-resonance hysteresis where the time sweeps jump
    (docs/validation.md: the speed-up sweep leaves the lower branch between 6300 and 6350 Hz,
    the 50 Hz speed-down sweep stays on the resonant branch down to 5800 Hz and then drops);
    the orbits between the folds are unstable (a multiplier above 1), those before the first
    fold stable; the resonant branch at 5800 Hz has the speed-down sweep's 5.02 µm within 2 %.
    At 6600 Hz the resonant branch's orbit is unstable through a complex pair (Neimark–Sacker)
    and the motion surveyed from it is a torus: quasi-periodic, largest Lyapunov exponent zero
    within 0.01 per cycle, DTE sidebands at orders 1 ± δ (combination tones of the mesh
    frequency and the torus frequency: their orders sum to 2 within 1e-3)."""
    assert result["points"] == [] and result["branches"][0]["period_cycles"] == 1
    folds = [b for b in result["bifurcations"] if b["type"] == "fold" and b["branch"] == 0]
    assert 6300 < folds[0]["mesh_frequency_Hz"] < 6350
    assert 5750 < folds[1]["mesh_frequency_Hz"] < 5800
    points = result["branches"][0]["points"]
    f = np.array([p["mesh_frequency_Hz"] for p in points])
    stable = np.array([p["stable"] for p in points])
    turns = np.flatnonzero(np.diff(np.sign(np.diff(f))) != 0) + 1
    first, second = int(turns[0]), int(turns[1])
    assert stable[:first].all() and not stable[first + 1 : second].any()
    upper = slice(second + 1, None)
    dte = np.interp(5800.0, f[upper], [p["rms_dte_um"] for p in points][upper])
    assert dte == pytest.approx(5.02, rel=0.02)
    (motion,) = result["motions"]
    assert motion["mesh_frequency_Hz"] == 6600.0 and not motion["orbit_stable"]
    assert motion["label"] == "quasi-periodic"
    assert abs(motion["lyapunov_exponents_per_cycle"][0]) <= 0.01
    sidebands = [
        line["order"]
        for line in motion["lines"]
        if abs(line["order"] - round(line["order"])) > 1e-2 and 0.5 < line["order"] < 1.5
    ]
    below = max((order for order in sidebands if order < 1.0), default=0.0)
    above = min((order for order in sidebands if order > 1.0), default=0.0)
    assert below + above == pytest.approx(2.0, abs=1e-3)


def pair_response_unmodified_helical(spec: Spec, result: Result) -> None:
    """Section 3.3.5, unmodified helical pair: the linear DTE peaks at pair-modes'
    mesh-deflection mode (one log-grid step); the mean mesh force is T / (r_b1 cos ψ_b)."""
    linear_peak_at_mode(spec, result, "mesh-deflection", "rms_dte_um")
    _mean_force(spec, result["points"])


def pair_response_spur(spec: Spec, result: Result) -> None:
    """Section 3.3.5, unmodified spur pair: no twist excitation (rms twist < 1e-6°); the linear
    DTE peaks at pair-modes' mesh-deflection mode; the speed-up sweep reaches total contact loss
    and then exceeds the linear response by 30 %."""
    points = result["points"]
    assert all(p["rms_twist_deg"] < 1e-6 for p in points)
    linear_peak_at_mode(spec, result, "mesh-deflection", "rms_dte_um")
    linear = {round(p["mesh_frequency_Hz"]): p for p in points if p["sweep"] == "linear"}
    up = [p for p in points if p["sweep"] == "up"]
    jump = next(p for p in up if p["total_contact_loss"])
    assert jump["rms_dte_um"] > 1.3 * linear[round(jump["mesh_frequency_Hz"])]["rms_dte_um"]
    _mean_force(spec, points)


def pair_response_unity_ratio(spec: Spec, result: Result) -> None:
    """Section 3.3.3 unity-ratio spur pair: the linear DTE peaks at pair-modes' mesh-deflection
    mode (the result's own modes summary agrees, 1e-9); no twist (spur)."""
    frequency = linear_peak_at_mode(spec, result, "mesh-deflection", "rms_dte_um")
    assert result["modes"]["mesh_deflection_Hz"] == _close(frequency, 1e-9)
    assert all(p["rms_twist_deg"] < 1e-6 for p in result["points"])
    _mean_force(spec, result["points"])


def _mean_force(spec: Spec, points: list[dict[str, Any]]) -> None:
    """The mean mesh force of the linear sweep balances the torque (:func:`normal_force_N`,
    1e-6). The nonlinear sweeps' period means shift by up to 0.4 % (a nonlinear mean shift, not
    checked here)."""
    force = normal_force_N(spec["design"])
    linear = [p["mean_mesh_force_N"] for p in points if p["sweep"] == "linear"]
    assert linear == _close([force] * len(linear), 1e-6)


def twist_response(spec: Spec, result: Result) -> None:
    """Section 3.3.4: the fitted 2-DOF model's linear twist frequency within 1 % of Eq. (3.20)
    and 1.5 % of the dissertation's 425 Hz; the backbone starts at the linear frequency."""
    linear = result["linear_twist_frequency_Hz"]
    assert linear == _close(result["eq_3_20_twist_frequency_Hz"], 0.01)
    assert linear == _close(425.0, 0.015)
    assert result["backbone"][0]["frequency_Hz"] == _close(linear, 1e-9)


# planetary sets (Chapters 5 and 6) ---------------------------------------------------------
def table_5_2(planets: int) -> Claim:
    """Table 5.2: the lowest ten frequencies within ``TABLE_5_2_REL`` and their mode types."""

    def claim(spec: Spec, result: Result) -> None:
        modes = result["modes"][:10]
        for mode, frequency, kind in zip(
            modes, TABLE_5_2[planets], TABLE_5_2_TYPES[planets], strict=True
        ):
            assert mode["frequency_Hz"] == _close(frequency, TABLE_5_2_REL), (
                f"mode {mode['index']}: {mode['frequency_Hz']:.2f} Hz, Table 5.2 {frequency} Hz"
            )
            assert mode["type"] == kind

    return claim


def planetary_mode_structure(spec: Spec, result: Result) -> None:
    """Section 5.4's mode structure of an equally spaced set with N > 2 planets (no table for an
    imported stage): 6(N + 3) modes, 12 rotational-axial of multiplicity one, 24
    translational-tilting in 12 degenerate pairs (equal frequencies within 1e-6), 6(N − 3)
    planet modes; mass-normalised energies sum to one."""
    count = spec["design"]["planet_count"]
    modes = result["modes"]
    assert len(modes) == 6 * (count + 3)
    by_type = result["counts_by_type"]
    assert by_type["rotational-axial"] == 12 and by_type["translational-tilting"] == 24
    assert by_type["planet"] == 6 * (count - 3)
    pairs = sorted(m["frequency_Hz"] for m in modes if m["type"] == TT)
    assert pairs[0::2] == _close(pairs[1::2], 1e-6)
    assert all(m["multiplicity"] == 1 for m in modes if m["type"] == RA)
    for mode in modes:
        assert sum(mode["kinetic_energy_fraction"].values()) == _close(1.0, 1e-9)


def planetary_modes_from_gears(spec: Spec, result: Result) -> None:
    """A helical set given by its gears (Section 5.2), checked three ways.

    Assembly: (Z_s + Z_r)/N is an integer (Eq. 6.9). Geometry in closed form for unshifted gears:
    m_t = m_n / cos β, tan α_t = tan α_n / cos β, carrier radius a = m_t (Z_s + Z_p)/2 (1e-9).
    Modes: equal within 2e-3 to those of the parameter-level design written out here with base
    radii Z m_t cos α_t / 2, Φ = α_t, ψ = +β_b (right-hand sun) and, per mesh, k = mean k_m,
    κ = mean k_t and c = c̄ + (b̄ − r_bp tan Φ) tan ψ from the ``mesh`` analysis (rotation
    support) of the pair converted by the ISO 21771 conversion, at the planet's share of the
    sun torque (ring mesh: the same normal force). The mesh-cycle mean of the k_t samples differs
    from the k_t of the mean Eq. (2.9) matrix the conversion uses by a few tenths of a percent.
    Then Section 5.4's mode structure: 12 rotational-axial, 24 translational-tilting modes in
    degenerate pairs, 6(N − 3) planet modes (an RA and a planet mode of this set happen to cross
    near 72.7 kHz, so multiplicities are not checked).
    """
    design = spec["design"]
    sun, planet, ring = design["sun"], design["planet"], design["ring"]
    count = design["planet_count"]
    assert (sun["teeth"] + ring["teeth"]) % count == 0
    beta = math.radians(design["helix_angle_deg"])
    m_t = design["normal_module_mm"] / math.cos(beta)
    alpha_t = math.atan(
        math.tan(math.radians(design["normal_pressure_angle_deg"])) / math.cos(beta)
    )
    carrier = m_t * (sun["teeth"] + planet["teeth"]) / 2
    assert result["geometry"]["carrier_radius_mm"] == _close(carrier, 1e-9)
    psi = math.atan(math.tan(beta) * math.cos(alpha_t))
    radius = {
        name: g["teeth"] * m_t * math.cos(alpha_t) / 2
        for name, g in (("sun", sun), ("planet", planet), ("ring", ring))
    }
    share = design["sun_torque_Nm"] / count
    meshes = {}
    for name, pinion, gear, torque, stiffness in (
        ("sun_planet", sun, planet, share, design["sun_planet_mesh_stiffness"]),
        (
            "ring_planet",
            planet,
            ring,
            share * radius["planet"] / radius["sun"],
            design["ring_planet_mesh_stiffness"],
        ),
    ):
        iso = {
            "kind": "gear-pair-iso",
            "normal_module_mm": design["normal_module_mm"],
            "normal_pressure_angle_deg": design["normal_pressure_angle_deg"],
            "helix_angle_deg": design["helix_angle_deg"],
            "center_distance_mm": carrier,
            "pinion": pinion,
            "gear": gear | {"internal": name == "ring_planet"},
            "torque_Nm": torque,
            "mesh_stiffness": stiffness,
        }
        pair = convert_design(IsoGearPairDesign.model_validate(iso)).design
        summary = run_job_inline(
            {
                "analysis": "mesh",
                "design": pair.model_dump(mode="json"),
                "options": {"positions": 32, "support": "rotation"},
            }
        )["summary"]
        pitch = radius["sun" if name == "sun_planet" else "planet"]
        c = summary["mean_c_bar_mm"] + (
            summary["mean_b_bar_mm"] - pitch * math.tan(alpha_t)
        ) * math.tan(psi)
        meshes[name] = {
            "operating_pressure_angle_deg": math.degrees(alpha_t),
            "base_helix_angle_deg": math.degrees(psi),
            "k_N_per_m": summary["mean_k_m_N_per_m"],
            "kappa_Nm_per_rad": summary["mean_k_t_Nm_per_rad"],
            "center_of_stiffness_mm": c,
        }
    bodies = (
        "mass_kg",
        "tilting_inertia_kg_m2",
        "rotational_inertia_kg_m2",
        "center_of_mass_mm",
        "bearings",
    )
    parameter = {
        "kind": "planetary",
        "sun_teeth": sun["teeth"],
        "planet_teeth": planet["teeth"],
        "ring_teeth": ring["teeth"],
        "planet_count": count,
        "sun_planet_mesh": meshes["sun_planet"],
        "ring_planet_mesh": meshes["ring_planet"],
        "carrier": design["carrier"],
        **{
            name: {k: g[k] for k in bodies} | {"base_radius_mm": radius[name]}
            for name, g in (("sun", sun), ("planet", planet), ("ring", ring))
        },
    }
    expected = run_job_inline({"analysis": "planetary-modes", "design": parameter})
    got = [m["frequency_Hz"] for m in result["modes"]]
    assert got == _close([m["frequency_Hz"] for m in expected["modes"]], 2e-3)
    assert [m["type"] for m in result["modes"]] == [m["type"] for m in expected["modes"]]
    modes = result["modes"]
    assert len(modes) == 6 * (count + 3)
    assert result["counts_by_type"] == {
        RA: 12,
        TT: 24,
        P: 6 * (count - 3),
        "unclassified": 0,
        "rigid-body": 0,
    }
    pairs = sorted(m["frequency_Hz"] for m in modes if m["type"] == TT)
    assert pairs[0::2] == _close(pairs[1::2], 1e-6)


def planetary_meshes(spec: Spec, result: Result) -> None:
    """Every mesh of the set by gears is the ``mesh`` analysis of that mesh (the selector
    ``options.mesh``, rotation support, same positions and pattern cells): STE, k_m and the mean
    contact pattern equal exactly; the secant k the modal model receives is the mean k_m (1e-9);
    both meshes of a planet carry T_s/N on the sun, T_s r_bp/(N r_bs) on the planet (1e-12)."""
    design, options = spec["design"], spec["options"]
    count = design["planet_count"]
    assert len(result["meshes"]) == 2 * count
    ratio = design["planet"]["teeth"] / design["sun"]["teeth"]
    for entry in result["meshes"]:
        share = design["sun_torque_Nm"] / count
        expected = share if entry["mesh"] == "sun-planet" else share * ratio
        assert entry["pinion_torque_Nm"] == _close(expected, 1e-12)
        assert entry["k_N_per_m"] == _close(entry["mean_k_m_N_per_m"], 1e-9)
    for mesh in ("sun-planet", "ring-planet"):
        single = run_job_inline(
            {
                "analysis": "mesh",
                "design": design,
                "options": options
                | {"support": "rotation", "mesh": {"type": mesh, "planet": count}},
            }
        )
        entry = next(m for m in result["meshes"] if (m["mesh"], m["planet"]) == (mesh, count))
        assert entry["ste_um"] == single["mesh_cycle"]["ste_um"]
        assert entry["k_m_N_per_m"] == single["mesh_cycle"]["k_m_N_per_m"]
        assert entry["mean_load_N_per_mm"] == single["contact_pattern"]["mean_load_N_per_mm"]


def equal_spacing_rule(zs: int, count: int, harmonic: int) -> tuple[str, bool, bool]:
    """Table 6.1 (equal spacing), k = mod(p Z_s, N): (category, in-plane loads vanish, axial
    loads vanish). k = 0 in phase (axial add), k = 1 or N − 1 sequential (in-plane add), else
    counter phase (all cancel)."""
    k = harmonic * zs % count
    if k == 0:
        return "in-phase", True, False
    if k in (1, count - 1):
        return "sequential-phase", False, True
    return "counter-phase", True, True


def opposed_spacing_rule(zs: int, harmonic: int) -> tuple[str, bool, bool]:
    """Table 6.2 (diametrically opposed planets), k = p Z_s: even in phase (in-plane loads
    cancel, axial add), odd out of phase (in-plane add, axial cancel)."""
    if harmonic * zs % 2 == 0:
        return "in-phase", True, False
    return "out-of-phase", False, True


def rule_for(design: dict[str, Any], harmonic: int) -> tuple[str, bool, bool]:
    zs, count = design["sun_teeth"], design["planet_count"]
    if design.get("planet_spacing", "equal") == "equal":
        return equal_spacing_rule(zs, count, harmonic)
    return opposed_spacing_rule(zs, harmonic)


RESPONDING = {"in-phase": RA, "sequential-phase": TT, "counter-phase": P}
"""Section 6.4: the mode type a harmonic of each category excites (equal spacing)."""


def phasing(spec: Spec, result: Result) -> None:
    """Chapter 6 rule (Tables 6.1 and 6.2, written out here) for every harmonic: its category
    and which central-member loads vanish; the numerical sum of the planets' contact-line
    waveforms (second method) leaves < 1e-9 of full addition where the rule cancels a load and
    > 1 % where it does not."""
    design = spec["design"]
    levels = {h["harmonic"]: h["members"] for h in result["verification"]["harmonics"]}
    for entry in result["harmonics"]:
        category, in_plane, axial = rule_for(design, entry["harmonic"])
        assert entry["category"] == category, entry["harmonic"]
        for member in ("sun", "ring", "carrier"):
            vanishing = entry["vanishing"][member]
            assert vanishing["radial_force"] == vanishing["tilting_moment"] == in_plane
            assert vanishing["axial_thrust"] == vanishing["torque"] == axial
            summed = levels[entry["harmonic"]][member]
            for quantity, cancels in (("radial_force", in_plane), ("torque", axial)):
                level = summed[f"relative_{quantity}"]
                assert (level < 1e-9) if cancels else (level > 0.01), (entry["harmonic"], member)


def planetary_response(spec: Spec, result: Result) -> None:
    """Section 6.4 for the Table 5.1 set: each harmonic's category by Table 6.1 and only its
    mode type responding (in phase: rotational-axial, sequential: translational-tilting, counter
    phase: planet); the response peaks lie within one grid step of f_mode / p."""
    design = spec["design"]
    frequencies = result["mesh_frequencies_Hz"]
    step = frequencies[1] - frequencies[0]
    for entry in result["harmonics"]:
        category, _, _ = rule_for(design, entry["harmonic"])
        assert entry["category"] == category
        assert entry["responding_mode_types"] == [RESPONDING[category]]
        assert entry["peaks"] and all(
            abs(p["mesh_frequency_offset_Hz"]) <= step for p in entry["peaks"]
        )


def planetary_response_nonlinear(spec: Spec, result: Result) -> None:
    """Nonlinear sweep of a p = 4 set by its gears (Section 7.2.3): linear, speed-up and
    speed-down points over the grid in their orders, one RMS DTE and contact-loss fraction per
    mesh (2p); every point steady, no mesh loses contact at this load; the nonlinear RMS DTE
    within 3 % of the linear solution for the blocked mesh forces (what separates them is the
    mesh-stiffness fluctuation of this set, ε_β ≈ 2.1), up and down within 1 % (one branch);
    translational-tilting modes take no share (Z_s = 30, p = 4: no harmonic is sequential,
    Table 6.1). Per harmonic 1 … 4 (odd counter-phase, even in-phase): the linear points leak
    ≤ 1e-8 of their amplitude into the types Table 6.1 excludes and cancel its net loads to
    ≤ 1e-8 of the surviving ones; the nonlinear points, steady to 1 %, keep the in-phase
    harmonics' in-plane cancellation to ≤ 1e-8 (the remaining transient is rotational-axial)
    and leak ≤ 0.1 of the counter-phase harmonics' amplitude into that transient. Each mesh's
    first-harmonic DTE amplitude within 3 % of the linear point's (measured ≤ 1.1 %), its mean
    force within 1e-4 of every other mesh's (equal load sharing); each detail frequency once per
    direction at its nearest sweep point."""
    sweep = spec["options"]["nonlinear"]
    grid = np.linspace(
        sweep["mesh_frequency_start_Hz"],
        sweep["mesh_frequency_stop_Hz"],
        sweep["mesh_frequency_points"],
    )
    points = result["nonlinear_points"]
    meshes = 2 * spec["design"]["planet_count"]
    by_sweep = {s: [p for p in points if p["sweep"] == s] for s in ("linear", "up", "down")}
    for name, order in (("linear", grid), ("up", grid), ("down", grid[::-1])):
        assert [p["mesh_frequency_Hz"] for p in by_sweep[name]] == pytest.approx(order.tolist())
    for p in points:
        assert len(p["rms_dte_um"]) == len(p["contact_loss_fraction"]) == meshes
        assert p["steady_state"] and max(p["contact_loss_fraction"]) == 0.0
        assert p["mode_type_participation"]["translational-tilting"] <= 1e-12
        categories = [h["category"] for h in p["harmonics"]]
        assert categories == ["counter-phase", "in-phase"] * 2
        for h in p["harmonics"]:
            linear_or_in_phase = p["sweep"] == "linear" or h["category"] == "in-phase"
            assert h["cancellation_ratio"] <= (1e-8 if linear_or_in_phase else 1e-1)
            assert h["leak_amplitude_ratio"] <= (1e-8 if p["sweep"] == "linear" else 1e-1)
    linear = {p["mesh_frequency_Hz"]: p["rms_dte_um"] for p in by_sweep["linear"]}
    up = {p["mesh_frequency_Hz"]: p["rms_dte_um"] for p in by_sweep["up"]}
    for p in by_sweep["up"] + by_sweep["down"]:
        f = p["mesh_frequency_Hz"]
        assert p["rms_dte_um"] == pytest.approx(linear[f], rel=3e-2)
        assert p["rms_dte_um"] == pytest.approx(up[f], rel=1e-2)
    first = {p["mesh_frequency_Hz"]: p["spectrum"]["dte_um"] for p in by_sweep["linear"]}
    for p in by_sweep["up"] + by_sweep["down"]:
        mine = [h[0] for h in p["spectrum"]["dte_um"]]
        assert mine == pytest.approx([h[0] for h in first[p["mesh_frequency_Hz"]]], rel=3e-2)
        mean = p["mesh_loads"]["mean_force_N"]
        assert mean == pytest.approx([mean[0]] * meshes, rel=1e-4)
    nearest = [float(grid[np.argmin(np.abs(grid - f))]) for f in sweep["detail_frequencies_Hz"]]
    details = result["nonlinear_details"]
    assert [(d["sweep"], d["mesh_frequency_Hz"]) for d in details] == [
        (s, f) for s in ("up", "down") for f in nearest
    ]


def phasing_search(spec: Spec, result: Result) -> None:
    """Every match meets the search criteria, checked here without the search: ratio
    1 + Z_r/Z_s within the tolerance, Z_r = Z_s + 2 Z_p, every planet at an assemblable angle
    ((Z_s + Z_r)·α/360° an integer), and the targeted loads cancelled at the targeted harmonics
    by Table 6.1/6.2 (:func:`rule_for`)."""
    options = spec["options"]
    assert result["matches"] and len(result["matches"]) <= options["max_results"]
    for match in result["matches"]:
        zs, zr, zp = match["sun_teeth"], match["ring_teeth"], match["planet_teeth"]
        assert zr == zs + 2 * zp
        ratio = 1 + zr / zs
        assert (
            abs(ratio - options["gear_ratio"])
            <= options["ratio_tolerance"] * options["gear_ratio"] + 1e-12
        )
        for angle in match["planet_angles_deg"]:
            turns = (zs + zr) * angle / 360.0
            assert abs(turns - round(turns)) < 1e-9, match
        design = {
            "sun_teeth": zs,
            "planet_count": match["planet_count"],
            "planet_spacing": match["planet_spacing"],
        }
        for target in options["target"]:
            for harmonic in target["harmonics"]:
                _, in_plane, axial = rule_for(design, harmonic)
                for quantity in target["quantities"]:
                    cancels = axial if quantity in ("torque", "axial_thrust") else in_plane
                    assert cancels, (match, harmonic, quantity)


# design review ------------------------------------------------------------------------------
def review(spec: Spec, result: Result) -> None:
    """Each check's measured figure derived from the analysis it reads (review_oracle: Campbell
    brute force, STE peak to peak, twist-moment spread, centroid, multiple-scales peak, assembly
    angles; 0.001 percentage points for Campbell margins, 1e-9 relative otherwise); a figure past
    its limit fails its check; the verdict passes only if every check does. Phasing checks:
    Table 6.1 says whether the named loads cancel at the named harmonics."""
    design, checks = spec["design"], spec["options"]["checks"]
    _review_checks(design, checks, result["checks"])
    assert result["verdict"] == ("pass" if all(e["passed"] for e in result["checks"]) else "fail")
    if spec["options"].get("baseline_design"):
        baseline = result["baseline"]
        _review_checks(spec["options"]["baseline_design"], checks, baseline["checks"])
        regressions = {c["check"] for c in result["comparison"]["regressions"]}
        newly_failing = {
            now["check"]
            for now, before in zip(result["checks"], baseline["checks"], strict=True)
            if before["passed"] and not now["passed"]
        }
        assert newly_failing <= regressions


def _review_checks(
    design: dict[str, Any], checks: list[dict[str, Any]], entries: list[dict[str, Any]]
) -> None:
    for check, entry in zip(checks, entries, strict=True):
        expected = expected_measure(design, check)
        if expected is not None:
            tolerance = 1e-3 if check["check"] in ("resonance", "twist-mode") else 0.0
            assert abs(entry["measured"] - expected) <= tolerance + 1e-9 * abs(expected), (
                check["check"],
                entry["measured"],
                expected,
            )
        if check["check"] == "phasing":
            rules = [rule_for(design, h) for h in check["harmonics"]]
            cancels = all(
                (axial if q["quantity"] in ("torque", "axial_thrust") else in_plane)
                for _, in_plane, axial in rules
                for q in check["quantities"]
            )
            assert entry["passed"] == cancels
        limit, comparison = entry.get("limit"), entry.get("comparison")
        if limit is not None and comparison in ("<=", ">="):
            within = (
                entry["measured"] <= limit if comparison == "<=" else entry["measured"] >= limit
            )
            assert within or not entry["passed"], (check["check"], entry["measured"], limit)


# the table --------------------------------------------------------------------------------
def _close(expected: Any, rel: float, abs_: float = 0.0) -> Any:
    return pytest.approx(expected, rel=rel, abs=abs_)


CLAIMS: dict[str, Claim] = {
    "geometry--table2.1-modified-helical": pair_geometry,
    "geometry--table2.1-unmodified-spur": pair_geometry,
    "geometry--iso21771-table2.1": iso_pair_geometry,
    "geometry--table5.1-p4": planetary_geometry,
    "geometry--table5.1-p5": planetary_geometry,
    "mesh--table2.1-modified-helical": mesh_modified,
    "mesh--table2.1-unmodified-helical": mesh_unmodified,
    "mesh--table2.1-unmodified-spur": mesh_unmodified,
    "mesh-surrogate--table2.1-modified-helical": mesh_surrogate,
    "mesh-sweep--table2.1-modified-helical-deflection": mesh_sweep_deflection,
    "mesh-sweep--table2.1-unmodified-helical-twist": mesh_sweep_twist,
    "multiple-scales--fig4.4": fig_4_4,
    "multiple-scales--fig4.4-continuation": fig_4_4_continuation,
    "multiple-scales--sphere": sphere,
    "multiple-scales--table2.1-modified-helical": gear_pair_table_4_2,
    "multiple-scales--table4.2-fig4.7": table_4_2("fig4.7", total_loss=False),
    "multiple-scales--table4.2-fig4.10": table_4_2("fig4.10", total_loss=True),
    "multiple-scales--table4.2-fig4.11": table_4_2("fig4.11", total_loss=True),
    "multiple-scales--table4.2-fig4.12": table_4_2("fig4.12", total_loss=True),
    "pair-modes--table2.1-modified-helical": pair_modes,
    "pair-response--continuation-table2.1": pair_response_continuation,
    "pair-response--table2.1-modified-helical": pair_response_modified,
    "pair-response--table2.1-unmodified-helical": pair_response_unmodified_helical,
    "pair-response--table2.1-unmodified-spur": pair_response_spur,
    "pair-response--unity-ratio-spur": pair_response_unity_ratio,
    "phasing--diametrically-opposed-p4": phasing,
    "phasing--table5.1-p4": phasing,
    "phasing-search--ratio4.5-no-torque-thrust-h1-3": phasing_search,
    "phasing-search--ratio6-no-radial-h1": phasing_search,
    "planetary-meshes--geometry-p4": planetary_meshes,
    "planetary-modes--table5.1-p4": table_5_2(4),
    "planetary-modes--table5.1-p5": table_5_2(5),
    "planetary-modes--fva-planetary-stage": planetary_mode_structure,
    "planetary-modes--geometry-p4": planetary_modes_from_gears,
    "planetary-response--nonlinear-p4": planetary_response_nonlinear,
    "planetary-response--table5.1-p4": planetary_response,
    "planetary-response--table5.1-p5": planetary_response,
    "review--compare-misaligned-helical": review,
    "review--table2.1-modified-helical": review,
    "review--table5.1-p4": review,
    "twist-response--table2.1-modified-helical": twist_response,
}
