"""Surrogate of the equivalent stiffness model (Section 7.2.1): fit error and fast mesh force."""

import numpy as np
from support import load_example

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh_cycle import solve_position
from gearvib.solver.mesh_force import PairMesh
from gearvib.solver.mesh_surrogate import SurrogateMesh, fit_surrogate
from gearvib.solver.pair_bearings import bearing_matrix


def test_surrogate_fits_and_reproduces_the_mesh_force() -> None:
    design = GearPairDesign.model_validate(load_example("mesh--table2.1-modified-helical")["design"])
    fit = fit_surrogate(design, [2.0, 5.0, 9.0, 14.0], [-0.04, 0.0, 0.04], positions=16)
    assert fit.samples == 4 * 3 * 16
    assert fit.rms_error["k_m_N_per_m"] < 0.08 and fit.rms_error["b_bar_m"] < 0.05
    assert fit.rms_error["k_t_Nm_per_rad"] < 0.12
    mesh = PairMesh.from_design(design)
    fast = SurrogateMesh.from_mesh(fit, mesh)
    bearings = bearing_matrix(design)
    errors = []
    for position, torque, twist_deg in ((0.13, 300.0, 0.02), (0.52, 500.0, -0.01), (0.8, 700.0, 0.0)):
        solution = solve_position(mesh, bearings, torque, position, "rotation", "specified", np.radians(twist_deg))
        exact = mesh.generalized_force(solution.q, position)
        approx = fast.generalized_force(solution.q, position)
        errors.append(abs(approx[2] - exact[2]) / abs(exact[2]))
        assert abs(approx[1] - exact[1]) < 0.15 * abs(exact[1])
    assert max(errors) < 0.08
    assert not fast.generalized_force(np.zeros(12), 0.3).any()  # unloaded: crowned teeth do not touch
