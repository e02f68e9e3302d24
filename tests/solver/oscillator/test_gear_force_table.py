"""Gear-pair input (c) of Chapter 4: Chapter 2 force-deflection table → Eq. (4.11) parameters."""

import math

import numpy as np
import pytest
from support import load_example

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.oscillator.force_deflection import ForceDeflectionTable
from gearvib.solver.oscillator.gear_force_table import (
    GearOscillator,
    applied_mesh_force,
    gear_oscillator,
)
from gearvib.solver.oscillator.integration import sweep
from gearvib.solver.oscillator.multiple_scales import (
    frequency_response,
    initial_state,
    interpolate_along,
    predicted_sweep,
)

# Table 4.2, Figure 4.7 column (dissertation): the Table 2.1/2.2 helical pair at 200 N·m.
TABLE_4_2_FIG_4_7 = {
    "alpha_0_0": 0.727,
    "alpha_0_1": 0.069,
    "alpha_2_0": 0.209,
    "alpha_2_1": 0.313,
    "alpha_3_0": -0.037,
    "phi_2_1": -2.891,
    "e_1": 0.167,
    "psi_1": -3.293,
    "d_um": 4.350,
}


@pytest.fixture(scope="module")
def design() -> GearPairDesign:
    return GearPairDesign.model_validate(
        load_example("multiple-scales--table2.1-modified-helical")["design"]
    )


@pytest.fixture(scope="module")
def gear(design: GearPairDesign) -> GearOscillator:
    return gear_oscillator(design, 0.03)


def _angle(a: float, b: float) -> float:
    return abs(math.remainder(a - b, 2 * math.pi))


def test_grid_covers_contact_onset_and_window(design: GearPairDesign, gear: GearOscillator) -> None:
    table, e = gear.table, gear.expansion
    assert table.phases.size == 32 and table.deflection_m.size == 161
    assert (
        np.all(table.force_N[0] == 0.0)
        and table.deflection_m[0] < table.unloaded_deflection_m.min()
    )
    assert table.deflection_m[-1] >= e.x_m_m + 1.2 * e.d_m
    assert gear.applied_force_N == pytest.approx(
        200.0 / 0.035200, rel=1e-4
    )  # T_p / r_p, base radius
    assert applied_mesh_force(design) == gear.applied_force_N
    # c = 2μmω_n with m = I_pI_g/(I_pr_g² + I_gr_p²) (Section 4.2.1).
    assert gear.damping_N_s_per_m == pytest.approx(
        2 * 0.03 * table.equivalent_mass_kg * e.omega_n_rad_per_s
    )
    assert e.parameters.mu == 0.03 and e.parameters.q_1 == pytest.approx(0.0, abs=1e-12)
    assert e.fit_rms_relative < 0.005 and abs(e.mean_load_mismatch) < 0.01


def test_table_4_2_figure_4_7(gear: GearOscillator) -> None:
    # Our Chapter 2 table (k_c = 256 N/(mm·µm), k_b = 4494 N/µm, docs/readings.md#r2-11) vs the
    # dissertation's own contact algorithm. Agreeing: α₀,₀ within 1 %, ψ₁ within 0.05 rad, φ₂,₁
    # within 0.1 rad, α₂,₀ within 15 %, e₁ within 20 %. d is 24 % larger: our β₁,₀ = 1.45×10⁹ N/m is
    # the rotation-only (transverse) stiffness k_m cos²ψ; with the normal mesh stiffness k_m =
    # β₁,₀/cos²ψ (the ≈1.8×10⁹ N/m Table 4.2 implies), F/(α₀,₀ k_m) is within 5 % of 4.35 µm.
    p, e = gear.expansion.parameters, gear.expansion
    ref = TABLE_4_2_FIG_4_7
    assert p.alpha_0_0 == pytest.approx(ref["alpha_0_0"], rel=0.01)
    assert _angle(p.psi_1, ref["psi_1"]) < 0.05 and _angle(p.phi_2_1, ref["phi_2_1"]) < 0.1
    assert p.alpha_2_0 == pytest.approx(ref["alpha_2_0"], rel=0.15)
    assert p.e_1 == pytest.approx(ref["e_1"], rel=0.2)
    assert 1.15 < e.d_m * 1e6 / ref["d_um"] < 1.30
    cos_psi = math.cos(math.radians(28.08))
    d_normal = gear.applied_force_N / (p.alpha_0_0 * e.beta[1, 0] / cos_psi**2) * 1e6
    assert d_normal == pytest.approx(ref["d_um"], rel=0.05)


def _table_amplitudes(
    gear: GearOscillator,
    table: ForceDeflectionTable,
    omegas: np.ndarray,
    states: list,
    periods: int,
) -> np.ndarray:
    """Eq. (4.1) with the tabulated f(x, t) itself, m x'' + c x' + f(x, t) = F, by RK4.

    Non-dimensional with the expansion's x_m, d and ω_n only (u = (x − x_m)/d, T = ω_n t); f is
    bilinear in (x, phase), periodic in phase and zero below the grid (no contact). All
    frequencies at once; first-harmonic amplitude of u over the last 20 periods.
    """
    e = gear.expansion
    x, force = table.deflection_m, np.hstack([table.force_N, table.force_N[:, :1]])
    scale = e.beta[1, 0] * e.d_m
    samples = table.phases.size

    def acceleration(theta: float, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        s = (e.x_m_m + e.d_m * u - x[0]) / (x[1] - x[0])
        i = np.clip(np.floor(s).astype(int), 0, x.size - 2)
        a = np.clip(s - i, 0.0, None)
        q = (theta / (2 * np.pi)) % 1.0 * samples
        j = min(int(q), samples - 1)
        b = q - j
        f = (1 - b) * ((1 - a) * force[i, j] + a * force[i + 1, j]) + b * (
            (1 - a) * force[i, j + 1] + a * force[i + 1, j + 1]
        )
        return -2 * e.parameters.mu * v - (np.where(s < 0, 0.0, f) - gear.applied_force_N) / scale

    n, last = 128, 20
    u, v = np.array([s[0] for s in states]), np.array([s[1] for s in states])
    h, dtheta = 2 * np.pi / (omegas * n), 2 * np.pi / n
    harmonic = np.zeros(omegas.size, complex)
    for k in range(periods * n):
        theta = (k % n) * dtheta
        if k >= (periods - last) * n:
            harmonic += u * np.exp(-1j * theta)
        a1 = acceleration(theta, u, v)
        u2, v2 = u + h / 2 * v, v + h / 2 * a1
        a2 = acceleration(theta + dtheta / 2, u2, v2)
        u3, v3 = u + h / 2 * v2, v + h / 2 * a2
        a3 = acceleration(theta + dtheta / 2, u3, v3)
        u4, v4 = u + h * v3, v + h * a3
        a4 = acceleration(theta + dtheta, u4, v4)
        u = u + h / 6 * (v + 2 * v2 + 2 * v3 + v4)
        v = v + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
    return 2 * np.abs(harmonic) / (last * n)


def _kept_terms_table(gear: GearOscillator) -> ForceDeflectionTable:
    """f rebuilt from the terms the perturbation solution keeps (B₀, B₂ to r = 1; B₁,₀; B₃,₀)."""
    e, table = gear.expansion, gear.table
    theta = 2 * np.pi * table.phases
    dx = table.deflection_m[:, None] - e.x_m_m
    force = np.zeros((table.deflection_m.size, theta.size))
    for i in range(4):
        b = e.beta[i, 0] + (
            e.beta[i, 1] * np.cos(theta - e.beta_phase_rad[i, 1]) if i in (0, 2) else 0.0
        )
        force += b * dx**i
    return ForceDeflectionTable(
        table.deflection_m,
        table.phases,
        force,
        table.unloaded_deflection_m,
        table.equivalent_mass_kg,
    )


def test_closed_form_against_integration_of_the_table(gear: GearOscillator) -> None:
    # Independent check of the gear input at Ω = 0.8 (contact kept), 1.0 (total contact loss) and
    # 1.1 (contact kept, past the peak), all starting from the closed-form state, 150 periods
    # (μ = 0.03: the transient decays by e^-28).
    # (1) the table integrator itself: a table rebuilt from the kept terms reproduces the
    #     polynomial integration of Eqs. (4.11)–(4.12) to 1 % (no contact loss at 0.8 and 1.1);
    # (2) closed form (second order) vs polynomial integration: within 3 %;
    # (3) closed form vs the Chapter 2 table itself: within 15 % (measured 6 %, 1.4 %, 12 %). The
    #     gap is the stiffness fluctuation α₁,r (α₁,₁ = 0.11, α₁,₂ = 0.07, near principal parametric
    #     resonance at Ω ≈ 1) that the perturbation solution neglects (reported as a warning).
    p = gear.expansion.parameters
    curve = frequency_response(p, 0.7, 1.2, points=600)
    omegas = np.array([0.8, 1.0, 1.1])
    amplitudes, positions, _ = predicted_sweep(curve, omegas)
    states = [
        initial_state(
            p, o, a, interpolate_along(curve.gamma, s), interpolate_along(curve.delta[:, 0], s)
        )
        for o, a, s in zip(omegas, amplitudes, positions)
    ]
    polynomial = np.array(
        [
            sweep(p, np.array([o]), s, min_periods=150, max_periods=150).amplitude[0]
            for o, s in zip(omegas, states)
        ]
    )
    kept = _table_amplitudes(
        gear, _kept_terms_table(gear), omegas[[0, 2]], [states[0], states[2]], 150
    )
    np.testing.assert_allclose(kept, polynomial[[0, 2]], rtol=0.01)
    np.testing.assert_allclose(amplitudes, polynomial, rtol=0.03)
    table = _table_amplitudes(gear, gear.table, omegas, states, 150)
    np.testing.assert_allclose(amplitudes, table, rtol=0.15)
    assert np.max(np.abs(amplitudes / table - 1)) > 0.05  # the neglected α₁,r do show
