"""The 2-DOF twist model of Eq. (3.20) against the full model."""

import numpy as np
from pair_standin import standin_system, table_2_1_design

from gearvib.solver.pair.modes import pair_modes, role_frequency
from gearvib.solver.pair.twist_model import twist_model, twist_model_of


def test_twist_model_tracks_the_full_twist_mode() -> None:
    system = standin_system(table_2_1_design())
    full = role_frequency(pair_modes(system), "mesh-twist")
    reduced = twist_model_of(system.mass, system.cycle.secant, system.bearings).twist_frequency_Hz
    assert full is not None
    assert abs(reduced - full) / full < 0.1


def test_lower_coupling_twist_stiffness_raises_the_twist_mode() -> None:
    base = twist_model(0.008, 0.008, 6e4, 6e4, -3e4, 2e4, 2e4)
    lower = twist_model(0.008, 0.008, 6e4, 6e4, -4e4, 2e4, 2e4)
    assert lower.twist_frequency_Hz > base.twist_frequency_Hz
    omega = 2 * np.pi * base.twist_frequency_Hz
    assert np.isclose(omega**2 * 0.008, 6e4 + 2e4 + 3e4, rtol=1e-12)
