"""Monodromy of a periodic orbit from the stiffness sampled along it (no integration of the
orbit itself).

The variational equations of M q'' + C q' + K q + Wᵀ f(θ, W q) = F about an orbit, written in
the mass-normalised modes η of the classically damped reference M, C, K + Wᵀ K_z W, are

    η_j'' + b_j η_j' + k_j η_j = −Aᵀ D(θ) A η,   D(θ) = ∂f/∂z(θ) − K_z,   A = W Φ (m × n),

a time-invariant, decoupled drift plus a periodic force of rank m ≤ 3 on the velocities. Over
N equal intervals of the period with D held at the sample in each interval's middle (the
harmonic-balance AFT samples, where D is known anyway), Strang splitting gives each interval's
transition matrix as e^{A₀h/2} (I − h B D_j A) e^{A₀h/2}: the drift e^{A₀h/2} is exact per mode
(2 × 2), and the kick is exact because it changes velocities by an amount depending on
positions only ((B D A)² = 0). The product is second order in h, the drift stiff-stable (modes
far above the forcing cost nothing), and each interval costs O(m n²) instead of an RK4 step of
the full 2n × 2n variational system: this is how the continuation judges the stability of every
harmonic-balance point. The eigenvalues are those of the monodromy at θ = 0 (the product
starts half an interval earlier: a similar matrix).
"""

import numpy as np
from numba import njit


def modal_drift(stiffness: np.ndarray, damping: np.ndarray, time: float) -> np.ndarray:
    """e^{A₀ t} of η'' + b η' + k η = 0 per mode: (n, 2, 2), rows (η, η'); under-, critically
    and over-damped alike (through the complex damped frequency)."""
    a = 0.5 * damping
    wd = np.sqrt((stiffness - a * a).astype(complex))
    small = np.abs(wd * time) < 1e-8
    safe = np.where(small, 1.0, wd)
    sinc = np.where(small, time, np.sin(safe * time) / safe)
    cos = np.where(small, 1.0, np.cos(safe * time))
    decay = np.exp(-a * time)
    out = np.empty((stiffness.size, 2, 2))
    out[:, 0, 0] = (decay * (cos + a * sinc)).real
    out[:, 0, 1] = (decay * sinc).real
    out[:, 1, 0] = (-decay * stiffness * sinc).real
    out[:, 1, 1] = (decay * (cos - a * sinc)).real
    return out


@njit(cache=True)
def _drift(x: np.ndarray, e: np.ndarray) -> None:
    """x ← blockdiag(e_j) x for the modal state rows (η_j, η_j')."""
    n = e.shape[0]
    for j in range(n):
        e00, e01, e10, e11 = e[j, 0, 0], e[j, 0, 1], e[j, 1, 0], e[j, 1, 1]
        for c in range(x.shape[1]):
            p, v = x[j, c], x[n + j, c]
            x[j, c] = e00 * p + e01 * v
            x[n + j, c] = e10 * p + e11 * v


@njit(cache=True)
def _kick(x: np.ndarray, rows: np.ndarray, kick: np.ndarray, u: np.ndarray) -> None:
    """η' ← η' − Aᵀ D A η (D including the step); ``u`` is m × 2n scratch."""
    m, n = rows.shape
    width = x.shape[1]
    u[:] = 0.0
    for a in range(m):
        for j in range(n):
            w = rows[a, j]
            for c in range(width):
                u[a, c] += w * x[j, c]
    for j in range(n):
        for a in range(m):
            w = 0.0
            for b in range(m):
                w += rows[b, j] * kick[b, a]
            for c in range(width):
                x[n + j, c] -= w * u[a, c]


@njit(cache=True)
def _split_product(  # type: ignore[no-untyped-def]
    half: np.ndarray, full: np.ndarray, rows: np.ndarray, kicks: np.ndarray
):
    n = rows.shape[1]
    x = np.eye(2 * n)
    u = np.empty((rows.shape[0], 2 * n))
    _drift(x, half)
    for k in range(kicks.shape[0]):
        if k:
            _drift(x, full)
        _kick(x, rows, kicks[k], u)
    _drift(x, half)
    return x


def split_monodromy(
    stiffness: np.ndarray,
    damping: np.ndarray,
    rows: np.ndarray,
    forcing: np.ndarray,
    period: float,
) -> np.ndarray:
    """Monodromy (2n × 2n, modal state (η, η')) over ``period`` from k_j, b_j (n), A (m × n) and
    D at the middles of N equal intervals (N × m × m, the first interval centred on θ = 0)."""
    h = period / forcing.shape[0]
    half = modal_drift(stiffness, damping, 0.5 * h)
    full = modal_drift(stiffness, damping, h)
    return _split_product(half, full, np.ascontiguousarray(rows), np.ascontiguousarray(forcing * h))
