"""Separation function: closed form (4.38)–(4.39) against the numerical Eqs. (4.34)–(4.37)."""

import math

import numpy as np

from gearvib.solver.oscillator.separation_function import (
    separation_closed_form,
    separation_numerical,
)


def test_no_contact_loss_below_threshold() -> None:
    d0, d1, d2, *_ = separation_closed_form(0.8, -2.0, 0.0, 0.0, 0.0, False)
    assert max(abs(d0), abs(d1), abs(d2)) < 1e-12


def test_closed_form_matches_numerical_for_pure_harmonic_motion() -> None:
    # With α₂,₀ = α₃,₀ = α₀,₀ = 0, u of Eq. (4.30) is a cos(θ − γ), for which (4.38)–(4.39)
    # are exact; the numerical route must agree to the sampling error (1e-3).
    a, gamma, e1, psi1 = 1.3, -2.1, 0.1, 0.4
    d0, d1, d2, nu1, nu2, _ = separation_closed_form(a, gamma, e1, psi1, 0.0, False)
    s = separation_numerical(
        a, gamma, alpha_0_0=0.0, alpha_2_0=0.0, alpha_3_0=0.0, e_1=e1, psi_1=psi1
    )
    assert s.losses_per_period == 1 and s.converged
    assert abs(d0 - s.delta_0) < 1e-3
    assert abs(d1 * np.exp(1j * nu1) - s.delta_1 * np.exp(1j * s.nu_1)) < 1e-3
    assert abs(d2 * np.exp(1j * nu2) - s.delta_2 * np.exp(1j * s.nu_2)) < 1e-3


def test_errata_sign_of_nu() -> None:
    # Eq. (4.38) as in docs/readings.md#r4-2: ν₁ = atan2(a sin γ − e₁ sin ψ₁, a cos γ − e₁ cos ψ₁).
    nu1 = separation_closed_form(1.2, 0.5, 0.1, 0.2, 0.0, False)[3]
    assert math.isclose(
        nu1,
        math.atan2(
            1.2 * math.sin(0.5) - 0.1 * math.sin(0.2), 1.2 * math.cos(0.5) - 0.1 * math.cos(0.2)
        ),
    )


def test_mean_shift_and_printed_thresholds_differ_as_documented() -> None:
    # Onset (τ = π) with e₁ = 0: printed a = 1/(1 + α₂,₀/2); mean shift α₂,₀a²/2 + a = 1.
    a20 = 0.25
    printed = 1 / (1 + a20 / 2)
    shifted = (-1 + math.sqrt(1 + 2 * a20)) / a20
    for a, flag in ((printed, True), (shifted, False)):
        assert abs(separation_closed_form(a, 0.0, 0.0, 0.0, a20, flag)[5] + 1) < 1e-12


def test_two_losses_per_period_are_counted() -> None:
    # a = 0.3, α₂,₀ = 20: u = 0.3 cos θ + 0.3 cos 2θ − 0.9 dips below −1 near θ = ±π/2 only.
    s = separation_numerical(
        0.3, 0.0, alpha_0_0=0.0, alpha_2_0=20.0, alpha_3_0=0.0, e_1=0.0, psi_1=0.0
    )
    assert s.losses_per_period == 2
