"""Static solution, Section 2.3.1: equilibrium residual, Eq. (2.31), specified twist, cycles."""

from math import cos

import numpy as np
import pytest
from support import load_example

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.bearings import bearing_matrix
from gearvib.solver.mesh.force import PairMesh
from gearvib.solver.mesh.static_solution import solve_static


def _setup(name: str) -> tuple[GearPairDesign, PairMesh, np.ndarray]:
    design = GearPairDesign.model_validate(load_example(f"mesh--{name}")["design"])
    return design, PairMesh.from_design(design), bearing_matrix(design)


@pytest.mark.parametrize("name", ["table2.1-modified-helical", "table2.1-unmodified-helical"])
def test_equilibrium_residual_and_transmitted_force(name: str) -> None:
    _, mesh, bearings = _setup(name)
    for position in np.linspace(0, 1, 16, endpoint=False):
        solution = solve_static(mesh, bearings, 200.0, position)
        assert solution.converged, solution.message
        assert solution.residual < 1e-9
        # β_p balance with rotation-free bearings: F r_p cos ψ = T_p.
        r_p, psi = mesh.frame.base_radius_pinion_m, mesh.frame.base_helix_angle_rad
        assert solution.state.F_N * r_p * cos(psi) == pytest.approx(200.0, rel=1e-10)
        if solution.fractional_segments == 0:  # the kernel's hard contact state is the solution's
            g = mesh.generalized_force(solution.q, position)
            free = [j for j in range(12) if j != 8]
            unbalanced = (
                (g + bearings @ solution.q - mesh.torque_vector(200.0))
                / np.where(np.isin(np.arange(12), [0, 1, 2, 6, 7, 8]), r_p, 1.0)
            )[free]
            assert np.abs(unbalanced).max() < 1e-9 * solution.state.F_N


def test_only_pinion_rotation_free_gives_eq_2_31() -> None:
    """Unmodified pair, only β_p free (Section 2.3.2):
    STE = F (1/k_b + 1/(k_c L)) at every position."""
    _, mesh, bearings = _setup("table2.1-unmodified-helical")
    for position in (0.0, 0.31, 0.77):
        solution = solve_static(mesh, bearings, 200.0, position, free_dofs=[2])
        state = solution.state
        expected = state.F_N * (1 / mesh.k_b + 1 / (mesh.k_c * state.contact_length_m))
        assert solution.converged
        assert state.approach_m == pytest.approx(expected, rel=1e-10)
        np.testing.assert_allclose(state.delta_m[state.in_contact], state.approach_m, rtol=1e-10)


def test_specified_twist_is_met() -> None:
    _, mesh, bearings = _setup("table2.1-modified-helical")
    gamma = np.radians(0.05)
    solution = solve_static(mesh, bearings, 200.0, 0.4, twist_rad=gamma)
    assert solution.converged
    assert solution.state.twist_rad == pytest.approx(gamma, rel=1e-12)
    assert solution.applied_twist_moment_Nm != 0.0
    with pytest.raises(ValueError, match="twist"):
        solve_static(mesh, bearings, 200.0, 0.4, free_dofs=[2], twist_rad=gamma)


def test_toggling_contact_sets_are_resolved_as_complementarity() -> None:
    """Eq. (2.30) jumps make the Section 2.3.1 iteration cycle (docs/readings.md#r2-8); the resolved
    state must satisfy equilibrium and ε = 0 on the fractional segments."""
    _, mesh, bearings = _setup("table2.1-modified-helical")
    resolved = 0
    for position in np.linspace(0, 1, 32, endpoint=False):
        solution = solve_static(mesh, bearings, 200.0, position)
        assert solution.converged and solution.residual < 1e-9
        if solution.fractional_segments:
            resolved += 1
            w = solution.weights
            partial = (w > 0) & (w < 1)
            state = solution.state
            eps = state.delta_m - state.bulk_deflection_m
            assert np.abs(eps[partial]).max() < 1e-9 * state.mesh_deflection_m
            hard = (w == 1) | (w == 0)
            exact = mesh.contact_weights(mesh.position_system(position), solution.q)
            np.testing.assert_array_equal(
                exact[hard & (np.abs(eps) > 1e-12)], w[hard & (np.abs(eps) > 1e-12)]
            )
    assert resolved > 0


def test_series_network_converges_without_fractional_contact() -> None:
    design = GearPairDesign.model_validate(
        load_example("mesh--table2.1-modified-helical")["design"]
    )
    mesh = PairMesh.from_design(design, network="series")
    bearings = bearing_matrix(design)
    for position in np.linspace(0, 1, 8, endpoint=False):
        solution = solve_static(mesh, bearings, 200.0, position)
        assert solution.converged and solution.residual < 1e-9
