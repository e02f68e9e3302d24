"""The contact-line mesh force g(q, position) tabulated on a fixed grid of mesh positions.

A fixed-step integration of Eq. (3.6) evaluates the mesh only at the positions k / P of its step
grid (P = 2 × steps per mesh cycle: step starts and midpoints). Everything of Eq. (2.1) that
does not depend on q — the segment layout (Eq. 2.3), the lengths, the modification term −h cos ψ
(Eq. 2.2) and the twist arms A_p, A_g of Eq. (2.6) — is tabulated once per grid, with the empty
slots left out. An evaluation then forms δ_i (Eq. 2.1), solves the bulk deflection of Eq. (2.28)
by Newton's method warm-started at the previous δ_b (exact: it stops on the linear piece of the
root, so the start changes nothing but the work) and sums the Eq. (2.30) or series forces into
g = Σ f_i w_i (Eqs. 2.5–2.6) without segment arrays.

``grid_force_kernel(*grid_kernel_args(mesh.kernel_args, P), q, position)`` has the calling
convention of :func:`~gearvib.solver.mesh.force.generalized_force_kernel` and equals it at grid
positions (tests compare both with the plain-numpy
:func:`~gearvib.solver.mesh.force.reference_generalized_force`). Units SI.
"""

from math import cos, sin

import numpy as np
from numba import njit

from gearvib.solver.mesh.contact_lines import layout_segments
from gearvib.solver.mesh.force import (
    PARAM_FRAME,
    PARAM_KB,
    PARAM_KC,
    PARAM_LAW,
    PARAM_TABLES,
    generalized_from_resultants,
)
from gearvib.solver.mesh.spring_network import SERIES
from gearvib.solver.mesh.surface_modifications import table_separation

_NEWTON_PASSES = 64
_SCRATCH = 7
# Grid constants vector: r_p, r_g, ψ, k_c, k_b, law, P.
_R_P, _R_G, _PSI, _K_C, _K_B, _LAW, _P = range(7)
# Rows of a position's segment table.
LENGTH, OFFSET, ARM_P, ARM_G = range(4)


# Not disk-cached: it calls jitted functions of other modules, whose changes the cache misses.
@njit
def _tabulate(
    params: np.ndarray, profile: np.ndarray, lead: np.ndarray, positions: int
) -> tuple[np.ndarray, np.ndarray]:
    """Per grid position the segment count and a (4, slots) table: lengths (m), −h cos ψ (m),
    arms A_p, A_g (m), empty slots left out."""
    size = int(params[7]) * int(params[8])
    b, c, length = np.empty(size), np.empty(size), np.empty(size)
    big_b, e_p, e_g = params[PARAM_FRAME + 2], params[PARAM_FRAME + 3], params[PARAM_FRAME + 4]
    s, co = sin(params[PARAM_FRAME + 5]), cos(params[PARAM_FRAME + 5])
    tables = params[PARAM_TABLES:]
    count = np.zeros(positions, dtype=np.int64)
    table = np.zeros((positions, 4, size))
    for k in range(positions):
        layout_segments(params, k / positions, b, c, length)
        for i in range(size):
            if length[i] > 0.0:
                row = table[k, :, count[k]]
                row[LENGTH] = length[i]
                row[OFFSET] = -table_separation(tables, profile, lead, b[i], c[i]) * co
                row[ARM_P] = (c[i] - e_p) * co + b[i] * s
                row[ARM_G] = -(c[i] - e_g) * co + (big_b - b[i]) * s
                count[k] += 1
    return count, table


def grid_kernel_args(kernel_args: tuple[np.ndarray, ...], positions: int) -> tuple[np.ndarray, ...]:
    """Arguments of :func:`grid_force_kernel` for ``positions`` grid points per mesh cycle.

    ``kernel_args`` are :attr:`PairMesh.kernel_args`. The last entry is the kernel's scratch:
    the warm start of δ_b (m) at index 0, which each call updates, then room for the contact
    sums and the segment deflections (no allocation per call), so one tuple serves one thread.
    """
    params, profile, lead = kernel_args
    frame = params[PARAM_FRAME : PARAM_FRAME + 6]
    constants = np.array(
        [frame[0], frame[1], frame[5], params[PARAM_KC], params[PARAM_KB], params[PARAM_LAW]]
        + [float(positions)]
    )
    count, table = _tabulate(params, profile, lead, positions)
    return constants, count, table, np.zeros(_SCRATCH + table.shape[2])


@njit(cache=True)
def _add_segment(sums: np.ndarray, rows: np.ndarray, i: int, d: float) -> None:
    """Add segment i at deflection d to Σ l, Σ l δ, Σ l δ A_p, Σ l δ A_g, Σ l A_p, Σ l A_g."""
    length, ld = rows[LENGTH, i], rows[LENGTH, i] * d
    sums[0] += length
    sums[1] += ld
    sums[2] += ld * rows[ARM_P, i]
    sums[3] += ld * rows[ARM_G, i]
    sums[4] += length * rows[ARM_P, i]
    sums[5] += length * rows[ARM_G, i]


@njit(cache=True)
def _contact_sums(delta: np.ndarray, rows: np.ndarray, n: int, x: float, sums: np.ndarray) -> None:
    """The sums of :func:`_add_segment` over segments with δ > x ≥ 0."""
    sums[:] = 0.0
    for i in range(n):
        if delta[i] > x:
            _add_segment(sums, rows, i, delta[i])


@njit(cache=True)
def _set_changes(delta: np.ndarray, n: int, old: float, x: float) -> bool:
    """Whether the contact set {δ > x} differs from {δ > old}."""
    lo, hi = min(old, x), max(old, x)
    for i in range(n):
        if lo < delta[i] <= hi:
            return True
    return False


@njit(cache=True)
def _newton_from(
    delta: np.ndarray, rows: np.ndarray, n: int, k_c: float, k_b: float, x: float, sums: np.ndarray
) -> float:
    """Newton passes on Eq. (2.28) from x ≥ 0, ``sums`` holding the contact set of x."""
    for _ in range(_NEWTON_PASSES):
        new = k_c * sums[1] / (k_b + k_c * sums[0])
        if not _set_changes(delta, n, x, new):
            return new
        x = new
        _contact_sums(delta, rows, n, x, sums)
    return x


@njit(cache=True)
def bulk_newton(
    delta: np.ndarray,
    rows: np.ndarray,
    n: int,
    k_c: float,
    k_b: float,
    guess: float,
    sums: np.ndarray,
) -> float:
    """δ_b (m) of Eq. (2.28) by Newton's method from ``guess``; ``sums`` hold its contact set.

    k_b x − k_c Σ l_i ⟨δ_i − x⟩₊ is convex and increasing, so Newton's iterates reach the linear
    piece of the root after finitely many passes; the result does not depend on ``guess``.
    ``rows`` is a (4, n) segment table (lengths in row LENGTH).
    """
    x = max(guess, 0.0)
    _contact_sums(delta, rows, n, x, sums)
    return _newton_from(delta, rows, n, k_c, k_b, x, sums)


@njit(cache=True)
def _rigid_approach(constants: np.ndarray, q: np.ndarray) -> float:
    """The part of δ (Eq. 2.1) common to all segments: rotations β, φ and translations, m."""
    r_p, r_g, psi = constants[_R_P], constants[_R_G], constants[_PSI]
    return cos(psi) * (q[9] - q[3] + q[2] * r_p + q[8] * r_g) + sin(psi) * (
        q[11] - q[5] - q[0] * r_p - q[6] * r_g
    )


@njit(cache=True)
def _deflections(
    rows: np.ndarray,
    n: int,
    rigid: float,
    twist_p: float,
    twist_g: float,
    x: float,
    delta: np.ndarray,
    sums: np.ndarray,
) -> None:
    """Fill δ_i of Eq. (2.1) from the common approach and the twists θp, θg and, in the same
    pass, the contact sums at x ≥ 0."""
    sums[:] = 0.0
    for i in range(n):
        d = rigid + rows[OFFSET, i] - rows[ARM_P, i] * twist_p - rows[ARM_G, i] * twist_g
        delta[i] = d
        if d > x:
            _add_segment(sums, rows, i, d)


@njit(cache=True)
def grid_resultants(
    constants: np.ndarray,
    count: np.ndarray,
    table: np.ndarray,
    scratch: np.ndarray,
    rigid: float,
    twist_p: float,
    twist_g: float,
    position: float,
) -> tuple[float, float, float]:
    """F = Σ f_i (N), Σ f_i A_p,i and Σ f_i A_g,i (N·m) at the grid position nearest
    ``position``: the mesh force depends on q only through the common approach ``rigid`` (m)
    and the twists θp, θg (rad), Eq. (2.1)."""
    p = int(constants[_P])
    k = int(np.floor(position * p + 0.5)) % p
    n, rows = count[k], table[k]
    sums, delta = scratch[1:_SCRATCH], scratch[_SCRATCH : _SCRATCH + n]
    x = max(scratch[0], 0.0)
    _deflections(rows, n, rigid, twist_p, twist_g, x, delta, sums)
    k_c, k_b = constants[_K_C], constants[_K_B]
    d_b = _newton_from(delta, rows, n, k_c, k_b, x, sums)
    scratch[0] = d_b
    if int(constants[_LAW]) == SERIES:
        return (
            k_c * (sums[1] - d_b * sums[0]),
            k_c * (sums[2] - d_b * sums[4]),
            k_c * (sums[3] - d_b * sums[5]),
        )
    scale = k_b * k_c / (k_b + k_c * sums[0])
    return scale * sums[1], scale * sums[2], scale * sums[3]


@njit(cache=True)
def held_set_tangent(
    constants: np.ndarray,
    count: np.ndarray,
    table: np.ndarray,
    scratch: np.ndarray,
    position: float,
    steps: np.ndarray,
    tangent: np.ndarray,
) -> bool:
    """∂(F, Σ f_i A_p,i, Σ f_i A_g,i)/∂(ρ, θp, θg) (3 × 3) with the contact set held, into
    ``tangent``, from the δ_i and δ_b that :func:`grid_resultants` has just left in ``scratch``
    at ``position``; returns whether that set is held while each coordinate alone moves by up
    to its step in ``steps`` (m, rad, rad).

    With the set held the segment forces are linear in the coordinates (Eq. 2.1:
    ∂δ_i/∂z = a_i = (1, −A_p,i, −A_g,i)), so the tangent is a sum over the loaded segments, and
    where the set is held over the steps it equals central differences over them (up to
    rounding). Eq. (2.30): f_i = s l_i δ_i, s = k_b k_c / (k_b + k_c Σ l); in series,
    f_i = k_c l_i (δ_i − δ_b) with ∂δ_b/∂z = k_c Σ l_i a_i / (k_b + k_c Σ l). The set moves
    by δ_b's change, so it is held when |δ_i − δ_b| exceeds |a_ij − ∂δ_b/∂z_j| h_j.
    """
    p = int(constants[_P])
    k = int(np.floor(position * p + 0.5)) % p
    n, rows = count[k], table[k]
    delta, d_b = scratch[_SCRATCH : _SCRATCH + n], scratch[0]
    k_c, k_b = constants[_K_C], constants[_K_B]
    tangent[:, :] = 0.0
    total = 0.0
    weights, arms, sums = np.empty(3), np.empty(3), np.zeros(3)
    for i in range(n):
        if delta[i] > d_b:
            length = rows[LENGTH, i]
            weights[0], weights[1], weights[2] = 1.0, rows[ARM_P, i], rows[ARM_G, i]
            arms[0], arms[1], arms[2] = 1.0, -rows[ARM_P, i], -rows[ARM_G, i]
            total += length
            for r in range(3):
                sums[r] += length * weights[r]
                for j in range(3):
                    tangent[r, j] += length * weights[r] * arms[j]
    moved = np.empty(3)
    moved[0] = k_c * sums[0] / (k_b + k_c * total)
    moved[1] = -k_c * sums[1] / (k_b + k_c * total)
    moved[2] = -k_c * sums[2] / (k_b + k_c * total)
    if int(constants[_LAW]) == SERIES:
        for r in range(3):
            for j in range(3):
                tangent[r, j] = k_c * (tangent[r, j] - sums[r] * moved[j])
    else:
        tangent[:, :] *= k_b * k_c / (k_b + k_c * total)
    for i in range(n):
        gap = abs(delta[i] - d_b)
        arms[0], arms[1], arms[2] = 1.0, -rows[ARM_P, i], -rows[ARM_G, i]
        for j in range(3):
            if gap <= (abs(arms[j] - moved[j]) * steps[j]) * (1.0 + 1e-9) + 1e-15:
                return False
    return True


# Not disk-cached: it calls generalized_from_resultants of force.py (see _tabulate).
@njit
def grid_force_kernel(
    constants: np.ndarray,
    count: np.ndarray,
    table: np.ndarray,
    scratch: np.ndarray,
    q: np.ndarray,
    position: float,
) -> np.ndarray:
    """g(q, position) (12,) at the grid position nearest ``position`` (N, N·m)."""
    rigid = _rigid_approach(constants, q)
    total, moment_p, moment_g = grid_resultants(
        constants, count, table, scratch, rigid, q[1], q[7], position
    )
    r_p, r_g, psi = constants[_R_P], constants[_R_G], constants[_PSI]
    return generalized_from_resultants(r_p, r_g, psi, total, moment_p, moment_g)
