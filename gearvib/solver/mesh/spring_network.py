"""Local/bulk spring network of the discretized contact, Eqs. (2.27)–(2.30).

Each segment i (length l_i) has a local spring k_c l_i; one bulk spring k_b is in series with all
of them. For given total deflections δ_i the bulk deflection δ_b solves the monotone equation

    k_b δ_b = k_c Σ l_i max(δ_i − δ_b, 0)                                  (2.27)–(2.29)

exactly (sorting: the segments in contact are the ones with the largest δ_i), and the contact
state is H_i = [δ_i > δ_b]. Two force laws share that state and the total force F = k_b δ_b:

- ``EQ_2_30`` (default, the dissertation's): parallel springs
  k_i = k_b k_c l_i H_i / (k_b + k_c Σ l_j H_j) with f_i = k_i δ_i (Eq. 2.30);
- ``SERIES``: the exact network, f_i = k_c l_i (δ_i − δ_b) H_i (docs/readings.md#r2-9: same F,
  different moments; twist stiffness larger by (k_b + k_c L)/k_b).

Units: δ in m, l in m, k_c in N/m², k_b in N/m, forces in N. The numba kernels are checked
against :func:`bulk_deflection_reference` (bisection, plain numpy) in the tests.
"""

import numpy as np
from numba import njit

EQ_2_30 = 0
SERIES = 1


@njit(cache=True)
def bulk_deflection(delta: np.ndarray, length: np.ndarray, k_c: float, k_b: float) -> float:
    """Exact δ_b (m) of Eq. (2.28) for segment deflections ``delta`` (m) and lengths (m)."""
    n = delta.shape[0]
    keyed = np.empty(n)
    for i in range(n):
        keyed[i] = delta[i] if length[i] > 0.0 else -np.inf
    order = np.argsort(-keyed)
    if n == 0 or keyed[order[0]] <= 0.0:
        return 0.0
    sum_l = 0.0
    sum_ld = 0.0
    candidate = 0.0
    for m in range(n):
        i = order[m]
        if keyed[i] == -np.inf:
            break
        sum_l += length[i]
        sum_ld += length[i] * delta[i]
        candidate = k_c * sum_ld / (k_b + k_c * sum_l)
        if m + 1 == n or keyed[order[m + 1]] <= candidate:
            break
    return candidate


@njit(cache=True)
def segment_forces(
    delta: np.ndarray,
    length: np.ndarray,
    k_c: float,
    k_b: float,
    law: int,
    force: np.ndarray,
    stiffness: np.ndarray,
) -> float:
    """Fill segment forces (N) and Eq. (2.30) stiffnesses k_i (N/m); return δ_b (m).

    ``stiffness`` holds k_i for both laws (it is the row sum of the series network's stiffness
    matrix too); a segment is in contact where ``stiffness > 0``.
    """
    d_b = bulk_deflection(delta, length, k_c, k_b)
    n = delta.shape[0]
    in_contact_length = 0.0
    for i in range(n):
        if length[i] > 0.0 and delta[i] > d_b and delta[i] > 0.0:
            in_contact_length += length[i]
    scale = k_b * k_c / (k_b + k_c * in_contact_length)
    for i in range(n):
        if length[i] > 0.0 and delta[i] > d_b and delta[i] > 0.0:
            stiffness[i] = scale * length[i]
            if law == SERIES:
                force[i] = k_c * length[i] * (delta[i] - d_b)
            else:
                force[i] = stiffness[i] * delta[i]
        else:
            stiffness[i] = 0.0
            force[i] = 0.0
    return d_b


def bulk_deflection_reference(
    delta: np.ndarray, length: np.ndarray, k_c: float, k_b: float, tolerance: float = 1e-15
) -> float:
    """δ_b by bisection on the monotone residual of Eq. (2.28): the plain-numpy oracle."""
    if not np.any((length > 0) & (delta > 0)):
        return 0.0
    lo, hi = 0.0, float(delta[length > 0].max())
    while hi - lo > tolerance * max(hi, 1e-300):
        mid = 0.5 * (lo + hi)
        residual = k_b * mid - k_c * np.sum(length * np.maximum(delta - mid, 0.0))
        lo, hi = (mid, hi) if residual < 0 else (lo, mid)
    return 0.5 * (lo + hi)


def segment_forces_reference(
    delta: np.ndarray, length: np.ndarray, k_c: float, k_b: float, law: int = EQ_2_30
) -> tuple[np.ndarray, np.ndarray, float]:
    """(force N, k_i N/m, δ_b m) in plain numpy, for :func:`segment_forces` to be tested against."""
    d_b = bulk_deflection_reference(delta, length, k_c, k_b)
    contact = (length > 0) & (delta > d_b) & (delta > 0)
    stiffness = np.where(contact, k_b * k_c * length / (k_b + k_c * np.sum(length[contact])), 0.0)
    if law == SERIES:
        force = np.where(contact, k_c * length * (delta - d_b), 0.0)
    else:
        force = stiffness * delta
    return force, stiffness, d_b


def weighted_stiffness(
    length: np.ndarray, weights: np.ndarray, k_c: float, k_b: float
) -> np.ndarray:
    """Eq. (2.30) with a contact weight η_i ∈ [0, 1] in place of H_i (N/m).

    η_i strictly between 0 and 1 is the set-valued Heaviside at ε_i = 0, used to resolve contact
    states that the Section 2.3.1 iteration toggles forever (docs/readings.md#r2-8).
    """
    return k_b * k_c * length * weights / (k_b + k_c * np.sum(length * weights))


def series_matrix(length: np.ndarray, weights: np.ndarray, k_c: float, k_b: float) -> np.ndarray:
    """Segment stiffness matrix S (f = S δ for fixed
    contact weights η) of the exact series network."""
    local = k_c * length * weights
    return np.diag(local) - np.outer(local, local) / (k_b + local.sum())
