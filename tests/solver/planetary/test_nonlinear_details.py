"""Detail-frequency histories and contact-line states of a nonlinear planetary steady window.

Independent reference: each mesh's Chapter 2 contact-line model evaluated directly
(``PairMesh.state``: exact separations and contact solve) at the pair coordinates the planetary
coordinates map to, against the grid-tabulated kernel the integrator used.
"""

import numpy as np
import pytest
from planetary_nonlinear_cases import nonlinear_design, steady_from_linear

from gearvib.schemas.planetary_gears import PlanetaryGearsDesign
from gearvib.solver.phasing.nonlinear_rules import set_mesh_phases
from gearvib.solver.planetary.gear_design import gear_set
from gearvib.solver.planetary.nonlinear import prepare_nonlinear, rms_dte_m
from gearvib.solver.planetary.nonlinear_details import (
    MAX_PATTERN_SAMPLES,
    detail_histories,
    mesh_segment_states,
)

MESH_FREQUENCY_HZ = 1000.0


def test_histories_and_segment_states_of_the_window() -> None:
    """The helical set at 1000 Hz: 8 meshes × 256 samples (4 recorded cycles); the DTE history
    about its mean has the point's RMS DTE (1e-12); the segment forces of the directly evaluated
    contact-line model sum to the kernel's mesh force within 1e-9 of the mean force at every
    pattern sample (at most 128; measured 2.7e-15), and the sun's β history moves by its RMS
    rotation."""
    gears = gear_set(PlanetaryGearsDesign.model_validate(nonlinear_design(False)))
    setup = prepare_nonlinear(gears, set_mesh_phases(gears), 0.05)
    steady, _, steps = steady_from_linear(setup, MESH_FREQUENCY_HZ)
    histories = detail_histories(setup, steady.q, steps)
    dte = np.array(histories["dte_um"])
    force = np.array(histories["mesh_force_N"])
    assert dte.shape == force.shape == (8, 256)
    assert np.std(dte, axis=1) == pytest.approx(rms_dte_m(setup, steady.q) * 1e6, rel=1e-12)
    assert histories["phase_cycles"][:2] == [0.0, 1 / 64]
    beta = np.array(histories["members"]["sun"]["beta_urad"])
    assert np.std(beta) == pytest.approx(np.std(steady.q[:, 2]) * 1e6, rel=1e-12)
    states = mesh_segment_states(setup, steady.q)
    assert len(states) == 8 and all(len(s) == MAX_PATTERN_SAMPLES for s in states)
    stride = 256 // MAX_PATTERN_SAMPLES
    for j, mesh in enumerate(states):
        kernel = force[j, ::stride]
        direct = np.array([s.F_N for s in mesh])
        assert np.abs(direct - kernel).max() <= 1e-9 * kernel.mean()
        assert all(float(s.force_N.sum()) == pytest.approx(s.F_N) for s in mesh)
