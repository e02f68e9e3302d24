"""Split-step monodromy against dense matrix exponentials (scipy.linalg.expm) and against the
closed-form multipliers of a constant-coefficient oscillator."""

import math

import numpy as np
import pytest
from scipy.linalg import expm

from gearvib.solver.periodic.split_monodromy import modal_drift, split_monodromy


def _state_matrix(stiffness: np.ndarray, damping: np.ndarray) -> np.ndarray:
    n = stiffness.size
    a = np.zeros((2 * n, 2 * n))
    a[:n, n:] = np.eye(n)
    a[n:, :n] = -np.diag(stiffness)
    a[n:, n:] = -np.diag(damping)
    return a


@pytest.mark.parametrize("damping", [0.04, 2.0, 5.0])
def test_modal_drift_is_the_exponential_of_each_mode(damping: float) -> None:
    # under-, critically (k = 1, b = 2) and over-damped
    stiffness = np.array([1.0])
    drift = modal_drift(stiffness, np.array([damping]), 0.7)
    assert np.allclose(drift[0], expm(_state_matrix(stiffness, np.array([damping])) * 0.7))


def test_product_equals_the_dense_split_product() -> None:
    # the kernel against the same Strang product formed from dense 2n × 2n matrices
    rng = np.random.default_rng(1)
    n, samples = 11, 256
    stiffness = rng.uniform(1.0, 50.0, n)
    damping = 0.04 * np.sqrt(stiffness)
    rows = rng.normal(size=(3, n))
    forcing = 0.1 * rng.normal(size=(samples, 3, 3))
    h = 2 * math.pi / samples
    half = expm(_state_matrix(stiffness, damping) * h / 2)
    product = np.eye(2 * n)
    for d in forcing:
        kick = np.eye(2 * n)
        kick[n:, :n] = -h * rows.T @ d @ rows
        product = half @ kick @ half @ product
    split = split_monodromy(stiffness, damping, rows, forcing, 2 * math.pi)
    assert np.abs(split - product).max() < 1e-12 * np.abs(product).max()


def test_constant_forcing_gives_the_shifted_oscillator_multipliers() -> None:
    # η'' + 0.1 η' + (1 + a²d) η = 0: multipliers exp(s T) with s the roots of the shifted
    # oscillator; the splitting error is second order: 4.2e-6 at 256 samples, 1.1e-6 at 512
    stiffness, damping = np.array([1.0]), np.array([0.1])
    rows, d = np.array([[0.5]]), 0.8
    forcing = np.full((256, 1, 1), d)
    monodromy = split_monodromy(stiffness, damping, rows, forcing, 2 * math.pi)
    shifted = _state_matrix(stiffness + rows[0] ** 2 * d, damping)
    exact = np.linalg.eigvals(expm(shifted * 2 * math.pi))
    values = np.linalg.eigvals(monodromy)
    assert np.sort_complex(values) == pytest.approx(np.sort_complex(exact), abs=1e-5)
