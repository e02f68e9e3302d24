"""PairMesh: numba kernel = numpy oracle, Eq. (2.10) modification force, potential, invariance."""

from math import cos

import numpy as np
import pytest
from support import load_example

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.force import (
    PairMesh,
    generalized_force_kernel,
    reference_generalized_force,
)


def _mesh(name: str, **kwargs: object) -> PairMesh:
    return PairMesh.from_design(
        GearPairDesign.model_validate(load_example(f"mesh--{name}")["design"]), **kwargs
    )  # type: ignore[arg-type]


def _random_q(rng: np.random.Generator, mesh: PairMesh) -> np.ndarray:
    q = rng.normal(0, 1e-6, 12) * np.array([30, 100, 30, 1, 1, 1, 30, 100, 30, 1, 1, 1])
    q[2] = rng.uniform(2e-6, 9e-6) / mesh.frame.base_radius_pinion_m
    return q


@pytest.mark.parametrize(
    ("name", "network", "tolerance"),
    [
        ("table2.1-unmodified-helical", "eq-2.30", 1e-11),
        ("table2.1-unmodified-spur", "series", 1e-11),
        ("table2.1-modified-helical", "eq-2.30", 2e-4),  # h tabulated vs exact
    ],
)
def test_kernel_matches_numpy_oracle(name: str, network: str, tolerance: float) -> None:
    mesh = _mesh(name, network=network)
    rng = np.random.default_rng(7)
    for _ in range(30):
        q, position = _random_q(rng, mesh), rng.uniform(-2, 2)
        fast = mesh.generalized_force(q, position)
        oracle = reference_generalized_force(mesh, q, position)
        assert np.abs(fast - oracle).max() <= tolerance * np.abs(oracle).max()


def test_kernel_is_callable_from_numba_code() -> None:
    from numba import njit

    @njit
    def total(args: tuple, q: np.ndarray) -> float:
        acc = 0.0
        for k in range(8):
            acc += generalized_force_kernel(*args, q, k / 8.0)[2]
        return acc

    mesh = _mesh("table2.1-modified-helical")
    q = np.zeros(12)
    q[2] = 6e-6 / mesh.frame.base_radius_pinion_m
    expected = sum(mesh.generalized_force(q, k / 8)[2] for k in range(8))
    assert total(mesh.kernel_args, q) == pytest.approx(expected, rel=1e-14)


def test_generalized_force_is_eq_2_9_times_q_minus_eq_2_10_modification_force() -> None:
    """g = K q − c Σ k h w (Eq. 2.10 as in docs/readings.md#r2-4: e.g. entry 3 is + r_p c² Σ kh)."""
    mesh = _mesh("table2.1-modified-helical")
    rng = np.random.default_rng(8)
    c = cos(mesh.frame.base_helix_angle_rad)
    for _ in range(10):
        q, position = _random_q(rng, mesh), rng.random()
        state = mesh.state(q, position)
        k, h = state.stiffness_N_per_m, state.separation_m
        matrix = mesh.secant_stiffness(q, position)
        modification = matrix @ q - mesh.generalized_force(q, position)
        kh = float(k @ h)
        assert modification[2] == pytest.approx(
            mesh.frame.base_radius_pinion_m * c**2 * kh, rel=1e-9
        )
        assert modification[3] == pytest.approx(-(c**2) * kh, rel=1e-9)
        assert modification[9] == pytest.approx(c**2 * kh, rel=1e-9)


def test_series_network_force_is_the_gradient_of_its_energy() -> None:
    """Exact network: U(q) = min over δ_b of ½k_b δ_b² + ½Σ k_c l (δ−δ_b)₊²; g = ∂U/∂q."""
    mesh = _mesh("table2.1-modified-helical", network="series")
    rng = np.random.default_rng(9)

    def energy(q: np.ndarray, position: float) -> float:
        state = mesh.state(q, position)
        d_b = state.bulk_deflection_m
        eps = np.maximum(state.delta_m - d_b, 0.0)
        return 0.5 * mesh.k_b * d_b**2 + 0.5 * mesh.k_c * float(np.sum(state.length_m * eps**2))

    for _ in range(5):
        q, position = _random_q(rng, mesh), rng.random()
        g = mesh.generalized_force(q, position)
        for j in (1, 2, 3, 5, 7, 11):
            step = 1e-10 * (100 if j in (1, 7) else 30 if j == 2 else 1)
            dq = np.zeros(12)
            dq[j] = step
            numeric = (energy(q + dq, position) - energy(q - dq, position)) / (2 * step)
            assert numeric == pytest.approx(g[j], rel=1e-5, abs=1e-6 * np.abs(g).max())


def test_rigid_body_motion_of_the_pair_does_not_load_the_mesh() -> None:
    mesh = _mesh("table2.1-unmodified-helical")
    q = np.zeros(12)
    q[2] = 5e-6 / mesh.frame.base_radius_pinion_m
    base = mesh.generalized_force(q, 0.3)
    moved = q.copy()
    moved[[3, 9]] += 2e-6
    moved[[4, 10]] += -3e-6
    moved[[5, 11]] += 1e-6
    np.testing.assert_allclose(mesh.generalized_force(moved, 0.3), base, rtol=1e-12, atol=1e-9)


def test_torque_vector_and_tangent_inside_a_contact_set() -> None:
    mesh = _mesh("table2.1-unmodified-helical")
    f = mesh.torque_vector(200.0)
    assert f[2] == 200.0 and f[8] == pytest.approx(200.0 * 35 / 27, rel=1e-3)
    driveline = np.zeros(12)
    driveline[2], driveline[8] = (
        1 / mesh.frame.base_radius_pinion_m,
        -1 / mesh.frame.base_radius_gear_m,
    )
    assert f @ driveline == pytest.approx(0, abs=1e-9), "the rigid driveline rotation does no work"
    q = np.zeros(12)
    q[2] = 5e-6 / mesh.frame.base_radius_pinion_m
    np.testing.assert_allclose(
        mesh.tangent_stiffness(q, 0.4, step_m=1e-10),
        mesh.secant_stiffness(q, 0.4),
        rtol=1e-5,
        atol=1e-3,
    )
    assert mesh.mesh_period_rad == pytest.approx(2 * np.pi / 27)
