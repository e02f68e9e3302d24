"""Spring network, Eqs. (2.27)–(2.30): the exact numba contact solve against the numpy oracle."""

import numpy as np
import pytest

from gearvib.solver.mesh.spring_network import (
    EQ_2_30,
    SERIES,
    bulk_deflection,
    bulk_deflection_reference,
    segment_forces,
    segment_forces_reference,
    series_matrix,
)

K_C, K_B = 256e9, 4494e6  # docs/readings.md#r2-11, SI


def _random_case(rng: np.random.Generator, n: int = 120) -> tuple[np.ndarray, np.ndarray]:
    delta = rng.normal(2e-6, 4e-6, n)
    length = rng.uniform(0.1e-3, 0.6e-3, n) * (rng.random(n) > 0.1)
    return delta, length


def test_bulk_deflection_matches_bisection_oracle() -> None:
    rng = np.random.default_rng(1)
    for _ in range(200):
        delta, length = _random_case(rng)
        exact = bulk_deflection(delta, length, K_C, K_B)
        assert exact == pytest.approx(
            bulk_deflection_reference(delta, length, K_C, K_B), rel=1e-12, abs=1e-20
        )
        # Eq. (2.28) holds exactly for the sorted solution.
        carried = K_C * np.sum(length * np.maximum(delta - exact, 0.0))
        assert K_B * exact == pytest.approx(carried, rel=1e-12)


@pytest.mark.parametrize("law", [EQ_2_30, SERIES])
def test_segment_forces_match_oracle(law: int) -> None:
    rng = np.random.default_rng(2)
    for _ in range(50):
        delta, length = _random_case(rng)
        force, stiffness = np.zeros_like(delta), np.zeros_like(delta)
        d_b = segment_forces(delta, length, K_C, K_B, law, force, stiffness)
        ref_force, ref_stiffness, ref_db = segment_forces_reference(delta, length, K_C, K_B, law)
        assert d_b == pytest.approx(ref_db, rel=1e-12)
        np.testing.assert_allclose(force, ref_force, rtol=1e-9, atol=1e-9 * np.abs(ref_force).max())
        np.testing.assert_allclose(stiffness, ref_stiffness, rtol=1e-9)
        # Both laws carry the bulk force F = k_b δ_b (docs/readings.md#r2-9: same total force).
        assert force.sum() == pytest.approx(K_B * d_b, rel=1e-10)


def test_partial_contact_loss_and_total_loss() -> None:
    delta = np.array([5e-6, 4e-6, 1e-6, -1e-6])
    length = np.full(4, 0.5e-3)
    force, stiffness = np.zeros(4), np.zeros(4)
    soft_bulk = 1e8  # comparable to k_c l, so δ_b lies between the segment deflections
    d_b = segment_forces(delta, length, K_C, soft_bulk, EQ_2_30, force, stiffness)
    assert 1e-6 < d_b < 4e-6
    assert list(stiffness > 0) == [True, True, False, False]
    assert segment_forces(-np.abs(delta), length, K_C, K_B, EQ_2_30, force, stiffness) == 0.0
    assert not force.any()


def test_uniform_deflection_gives_eq_2_31() -> None:
    """All segments equally deflected: STE = F (1/k_b + 1/(k_c L)), Eq. (2.31)."""
    length = np.full(60, 0.4e-3)
    ste = 3e-6
    force, stiffness = np.zeros(60), np.zeros(60)
    segment_forces(np.full(60, ste), length, K_C, K_B, EQ_2_30, force, stiffness)
    total = force.sum()
    assert ste == pytest.approx(total * (1 / K_B + 1 / (K_C * length.sum())), rel=1e-12)


def test_series_matrix_row_sums_are_eq_2_30_stiffnesses() -> None:
    rng = np.random.default_rng(3)
    length = rng.uniform(0.1e-3, 0.5e-3, 30)
    weights = (rng.random(30) > 0.3).astype(float)
    s = series_matrix(length, weights, K_C, K_B)
    eq_2_30 = K_B * K_C * length * weights / (K_B + K_C * np.sum(length * weights))
    np.testing.assert_allclose(s.sum(axis=1), eq_2_30, rtol=1e-10, atol=1e-6)
