"""Expansion of force-deflection tables into the parameters of Eq. (4.11), Eqs. (4.3)–(4.14)."""

import numpy as np
import pytest

from gearvib.solver.oscillator.force_expansion import ExpansionError, expand_force_table

PHASE = np.arange(16) / 16


def _hertz_table(k: float = 0.04) -> tuple:
    x = np.linspace(-0.2, 2.0, 221)
    f = (2 / 3 * np.clip(x, 0, None) ** 1.5)[:, None] + 0 * PHASE
    return x, f, 2 / 3 + 2 * k / 3 * np.cos(2 * np.pi * PHASE)


def test_sphere_half_space_parameters() -> None:
    # Section 4.2.1: f = (2/3)x^{3/2}, F = 2/3 + (2k/3)cos ζt, m = 1, c = 2μ gives x_m = 1, d = 1,
    # ω_n = 1, α₀,₀ = 2/3, α₂,₀ = 1/4, α₃,₀ = −1/24, q₁ = 2k/3 (tolerance: 1 % from the secant g₀
    # and 2 % on α₃,₀ from the least-squares window ±0.5d).
    x, f, load = _hertz_table()
    e = expand_force_table(x, PHASE, f, load, 1.0, 0.016)
    p = e.parameters
    assert abs(e.x_m_m - 1) < 1e-9 and abs(e.d_m - 1) < 0.01 and abs(e.omega_n_rad_per_s - 1) < 1e-4
    assert abs(p.alpha_0_0 - 2 / 3) < 0.01 * 2 / 3 and abs(p.alpha_2_0 - 0.25) < 0.01 * 0.25
    assert abs(p.alpha_3_0 + 1 / 24) < 0.02 / 24 * 1.5
    assert abs(p.q_1 - 0.08 / 3) < 0.01 * 0.08 / 3 and abs(p.rho_1) < 1e-9
    assert abs(p.mu - 0.008) < 1e-6 and e.fit_rms_relative < 1e-4


def test_time_varying_linear_contact() -> None:
    # f = k(t)(x − g(t)) for x ≥ g: B₁(t) = k(t), B₀(t) = k(t)(x_m − g(t)); exact for the fit.
    # k = k₀(1 + κcos(2πt − φ_k)), g = g₀ + g₁cos(2πt − ψ): α₁,₁ = κ, e₁ = g₁/d,
    # ψ₁ = ψ − Φ₀,₁ where Φ₀,₁ is the phase of B₀'s first harmonic.
    k0, kappa, phi_k, g0, g1, psi = 1e8, 0.2, 0.3, 1e-6, 2e-7, 0.7
    x = np.linspace(0, 20e-6, 401)
    k = k0 * (1 + kappa * np.cos(2 * np.pi * PHASE - phi_k))
    g = g0 + g1 * np.cos(2 * np.pi * PHASE - psi)
    f = np.clip(k * (x[:, None] - g), 0, None)
    load = 500.0
    e = expand_force_table(x, PHASE, f, load, 0.5, 10.0)
    x_m_expected = load / k0 + np.mean(k * g) / k0  # mean of k(x_m − g) = F
    assert abs(e.x_m_m - x_m_expected) < 1e-12
    assert abs(e.alpha[1, 1] - kappa) < 1e-6
    assert abs(e.parameters.e_1 - g1 / e.d_m) < 1e-3 * g1 / e.d_m
    assert abs(np.angle(np.exp(1j * (e.parameters.psi_1 + e.beta_phase_rad[0, 1] - psi)))) < 1e-6
    assert abs(e.omega_n_rad_per_s - np.sqrt(k0 / 0.5)) < 1e-6 * np.sqrt(k0 / 0.5)


def test_bad_tables_name_the_field() -> None:
    x, f, load = _hertz_table()
    with pytest.raises(ExpansionError) as info:
        expand_force_table(x[x < 1.2], PHASE, f[x < 1.2], load, 1.0, 0.016)
    assert info.value.field == "deflection_um" and "window" in info.value.message
    bumpy = f.copy()
    bumpy[(x > 0.8) & (x < 1.3)] = 2 / 3
    with pytest.raises(ExpansionError) as info:
        expand_force_table(x, PHASE, bumpy, load, 1.0, 0.016)
    assert info.value.field == "force_N" and "monotone" in info.value.message
    ramp = np.linspace(0.5, 0.9, PHASE.size)
    with pytest.raises(ExpansionError) as info:
        expand_force_table(x, PHASE, f, ramp, 1.0, 0.016)
    assert info.value.field == "applied_force_N" and "periodic" in info.value.message
    with pytest.raises(ExpansionError) as info:
        expand_force_table(x, PHASE[:6], f[:, :6], 2 / 3, 1.0, 0.016)
    assert info.value.field == "phase"
