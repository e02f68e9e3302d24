"""The harmonic balance condensed onto the mesh coordinates against the full one on all 11
reduced coordinates (HarmonicBalance, the same equations without the receptance): the same
orbit, and ∂R/∂λ against central differences."""

import numpy as np
from pair_orbit_cases import table_2_1_orbits

from gearvib.solver.pair.mesh_balance import MeshBalance
from gearvib.solver.pair.orbits import balance, balanced_samples, balanced_state
from gearvib.solver.periodic.newton import solve_fixed

HARMONICS = 16


def test_condensed_orbit_equals_the_full_harmonic_balance() -> None:
    # 3000 Hz, from the static solution: r at the time sweeps' phases within 1e-8 of its range
    # (measured 5e-7 µm of 380 µm) and the shooting state at θ = 0 alike
    orbit = table_2_1_orbits()
    full = balance(orbit, 3000.0, harmonics=HARMONICS)
    condensed = MeshBalance(orbit, HARMONICS)
    lam = 300.0
    x, _, converged = solve_fixed(condensed, condensed.static, lam, 1e-9, 40, 1e-6)
    assert converged
    r_full, _ = balanced_samples(orbit, full)
    theta = 2 * np.pi * np.arange(r_full.shape[0]) / r_full.shape[0]
    r = condensed.coordinates(x, lam, theta)
    assert np.abs(r - r_full).max() < 1e-8 * np.abs(r_full).max()
    state = balanced_state(orbit, full)
    assert np.abs(condensed.state(x, lam) - state).max() < 1e-8 * np.abs(state).max()


def test_parameter_derivative_equals_central_differences() -> None:
    # the receptance is smooth in λ (the force does not depend on it): within 1e-6 relative
    orbit = table_2_1_orbits()
    condensed = MeshBalance(orbit, HARMONICS)
    lam = 300.0
    x, evaluation, _ = solve_fixed(condensed, condensed.static, lam, 1e-9, 40, 1e-6)
    step = 1e-3
    difference = (condensed.residual(x, lam + step) - condensed.residual(x, lam - step)) / (
        2 * step
    )
    error = np.linalg.norm(difference - evaluation.jacobian_parameter)
    assert error < 1e-6 * np.linalg.norm(evaluation.jacobian_parameter)
