"""Carrier speed Ω_c ≠ 0: quadratic eigenproblem of Eq. (5.15)."""

import numpy as np
from planetary_cases import table51

from gearvib.solver.planetary.gyroscopic import gyroscopic_matrices, gyroscopic_modes
from gearvib.solver.planetary.model import planetary_model
from gearvib.solver.planetary.modes import planetary_modes

RPM = 2 * np.pi / 60


def test_zero_speed_reproduces_eq_5_26() -> None:
    model = planetary_model(table51(4))
    gyro = gyroscopic_modes(model, 0.0)
    assert np.abs(gyro.frequencies_Hz / planetary_modes(model).frequencies_Hz - 1).max() < 1e-6
    assert gyro.stable


def test_speed_splits_translational_tilting_pairs_only() -> None:
    model = planetary_model(table51(4))
    still = planetary_modes(model).frequencies_Hz
    gyro = gyroscopic_modes(model, 5000 * RPM)
    g, c = gyroscopic_matrices(model, "ring")
    assert np.abs(g + g.T).max() == 0.0 and np.abs(c - c.T).max() == 0.0
    types = np.array(gyro.types)
    assert (types == "rotational-axial").sum() == 12
    assert (types == "translational-tilting").sum() == 24
    # Lowest T-T pair (3121.9 Hz at rest) splits into backward and forward whirl around it.
    tt = gyro.frequencies_Hz[types == "translational-tilting"][:2]
    assert tt[0] < still[1] < tt[1] and tt[1] - tt[0] > 10.0
    assert gyro.stable
