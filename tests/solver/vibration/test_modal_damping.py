"""Modal damping: Φᵀ D Φ = diag(2 ζ ω) for mass-normalised modes; rigid modes undamped."""

import numpy as np
from pair_standin import standin_system, table_2_1_design
from scipy.linalg import eigh

from gearvib.solver.vibration.modal_damping import modal_damping_matrix


def test_modal_damping_is_diagonal_in_the_modes() -> None:
    system = standin_system(table_2_1_design())
    stiffness = system.cycle.secant + system.bearings
    damping = modal_damping_matrix(system.mass, stiffness, 0.05)
    eigenvalues, shapes = eigh(stiffness, system.mass)
    modal = shapes.T @ damping @ shapes
    omega = np.sqrt(np.clip(eigenvalues, 0, None))
    expected = np.where(omega > 2 * np.pi, 0.1 * omega, 0.0)
    assert np.allclose(modal, np.diag(expected), atol=1e-6 * expected.max())
    assert abs(modal[0, 0]) < 1e-6 * expected.max()


def test_per_mode_ratios() -> None:
    system = standin_system(table_2_1_design())
    stiffness = system.cycle.secant + system.bearings
    ratios = np.linspace(0.01, 0.12, 12)
    damping = modal_damping_matrix(system.mass, stiffness, ratios)
    eigenvalues, shapes = eigh(stiffness, system.mass)
    modal = np.diag(shapes.T @ damping @ shapes)
    assert np.allclose(modal[1:], 2 * ratios[1:] * np.sqrt(eigenvalues[1:]), rtol=1e-6)
