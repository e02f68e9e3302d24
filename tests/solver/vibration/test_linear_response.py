"""Eq. (3.19) in the frequency domain."""

import numpy as np
from pair_standin import standin_system, table_2_1_design

from gearvib.solver.vibration.linear_response import (
    harmonic_response,
    harmonic_rms,
    harmonic_time_history,
    static_harmonics,
)
from gearvib.solver.vibration.modal_damping import modal_damping_matrix


def test_harmonics_rebuild_a_band_limited_static_solution() -> None:
    phases = np.arange(24) / 24
    signal = np.outer(
        1.0 + 0.3 * np.cos(2 * np.pi * phases) + 0.1 * np.sin(6 * np.pi * phases), np.ones(12)
    )
    harmonics = static_harmonics(signal)
    assert np.allclose(harmonic_time_history(harmonics, phases), signal)
    assert np.allclose(harmonic_rms(harmonics), np.sqrt(0.3**2 / 2 + 0.1**2 / 2))


def test_quasi_static_limit_is_the_static_solution() -> None:
    system = standin_system(table_2_1_design(), separation_m=1e-6)
    stiffness = system.cycle.secant + system.bearings
    damping = modal_damping_matrix(system.mass, stiffness, 0.02)
    harmonics = static_harmonics(system.cycle.q_static)
    response = harmonic_response(system.mass, damping, stiffness, harmonics, 0.01)
    dte = harmonic_rms(response @ system.dte_row)
    assert np.isclose(dte, harmonic_rms(harmonics @ system.dte_row), rtol=1e-4)


def test_speed_terms_enter_the_dynamic_stiffness() -> None:
    system = standin_system(table_2_1_design(), separation_m=1e-6)
    stiffness = system.cycle.secant + system.bearings
    damping = modal_damping_matrix(system.mass, stiffness, 0.02)
    harmonics = static_harmonics(system.cycle.q_static)
    plain = harmonic_response(system.mass, damping, stiffness, harmonics, 3000.0)
    softened = harmonic_response(
        system.mass,
        damping,
        stiffness,
        harmonics,
        3000.0,
        speed_stiffness=-(2e3**2) * system.centripetal,
    )
    assert not np.allclose(plain, softened)
