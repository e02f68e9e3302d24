"""Surrogate of the equivalent stiffness model (Section
7.2.1): sampling, fit error, fast mesh force."""

import numpy as np
import pytest
from support import load_example

from gearvib.analyses.mesh_surrogate import surrogate_ranges
from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.schemas.mesh_surrogate_analysis import SurrogateSettings
from gearvib.solver.mesh.bearings import bearing_matrix
from gearvib.solver.mesh.cycle import solve_position
from gearvib.solver.mesh.force import PairMesh
from gearvib.solver.mesh.surrogate import approach_for_deflection, fit_surrogate, state_at
from gearvib.solver.mesh.surrogate_force import (
    SurrogateMesh,
    surrogate_force_kernel,
    validate_surrogate,
)


@pytest.fixture(scope="module")
def mesh() -> PairMesh:
    return PairMesh.from_design(
        GearPairDesign.model_validate(load_example("mesh--table2.1-modified-helical")["design"])
    )


@pytest.fixture(scope="module")
def fast(mesh: PairMesh) -> SurrogateMesh:
    ranges = surrogate_ranges(SurrogateSettings())
    return SurrogateMesh.from_mesh(fit_surrogate(mesh, ranges), mesh)


def test_sampled_state_is_the_rotation_only_static_solution(mesh: PairMesh) -> None:
    """The (δ̄, γ) state equals the Section 2.3.3 static solution (pinion rotation free, θp = γ)."""
    design = mesh.design
    twist = np.radians(0.03)
    static = solve_position(
        mesh, bearing_matrix(design), 300.0, 0.37, "rotation", "specified", twist
    )
    s = approach_for_deflection(mesh, 0.37, twist, np.array([static.state.mesh_deflection_m]))[0]
    state = mesh.state(state_at(mesh, s, twist), 0.37)
    assert state.F_N == pytest.approx(static.state.F_N, rel=1e-9)
    assert state.k_t_Nm_per_rad == pytest.approx(static.state.k_t_Nm_per_rad, rel=1e-9)


def test_fit_and_off_grid_errors(mesh: PairMesh, fast: SurrogateMesh) -> None:
    """Default settings on the Table 2.1/2.2 pair: measured k_m 3.0 %, b̄ 1.0 % RMS fit error;
    off-grid force 1.7 % RMS (bounds leave about 50 % margin)."""
    fit = fast.fit
    assert fit.samples == 6 * 11 * 32
    assert fit.rms_error["k_m_N_per_m"] < 0.045 and fit.rms_error["b_bar_m"] < 0.015
    assert fit.rms_error["k_t_Nm_per_rad"] < 0.09 and fit.rms_error["c_bar_m"] < 0.07
    check = validate_surrogate(mesh, fast, 60, seed=3)
    assert check.force_rms_error < 0.03 and check.twist_moment_rms_error < 0.04


def test_kernel_equals_the_numpy_oracle(fast: SurrogateMesh) -> None:
    """Random general q (in range, beyond the ranges, separated): kernel = oracle to round-off."""
    rng = np.random.default_rng(7)
    r_p = fast.frame.base_radius_pinion_m
    loaded = 0
    for _ in range(40):
        q = rng.normal(scale=2e-6, size=12)
        q[[0, 1, 2, 6, 7, 8]] /= r_p
        q[1] = q[7] + np.radians(rng.uniform(-0.15, 0.15))
        q[2] += rng.uniform(-2e-6, 9e-6) / (r_p * np.cos(fast.frame.base_helix_angle_rad))
        position = float(rng.uniform())
        exact = fast.generalized_force(q, position)
        kernel = surrogate_force_kernel(*fast.kernel_args, q, position)
        scale = max(np.abs(exact).max(), 1e-300)
        assert np.abs(kernel - exact).max() <= 1e-10 * scale
        loaded += bool(exact.any())
    assert 10 < loaded < 40
    assert not fast.generalized_force(np.zeros(12), 0.3).any()
