"""The contact-line mesh force on the three coordinates it depends on (Eqs. 2.1, 2.5–2.6).

Every segment deflection δ_i = ρ + h_i − A_p,i θp − A_g,i θg (Eq. 2.1) depends on q only through
z = W q = (ρ, θp, θg): the common approach ρ = w_ρ·q (the rigid part of Eq. 2.1, m) and the two
twists (rad). The generalized force is then g(q, t) = Wᵀ f(z, t) with f = (F, −Σ f_i A_p,i,
−Σ f_i A_g,i) (N, N·m), which is what periodic-orbit solvers need: the force and its 3 × 3 tangent
∂f/∂z per sample instead of 12 × 12.

The tangent is taken by central differences in z, by default with the steps of
:meth:`~gearvib.solver.mesh.force.PairMesh.tangent_stiffness` (1 µm of approach, 1 µm over the
face half-width for the twists): the Eq. (2.30) force jumps by a segment's share when the segment
enters or leaves contact, so the derivative of the sampled contact set (Eq. 2.9) misses the
moving contact boundary, which the step spans (the orbit solvers use 0.1 µm, see
:data:`.orbit_system.TANGENT_STEP_M`).
The force is the grid-tabulated kernel of :mod:`~gearvib.solver.mesh.grid_force`. SI units.
"""

from math import cos, sin

import numpy as np
from numba import njit

from gearvib.solver.mesh.force import PairMesh
from gearvib.solver.mesh.grid_force import grid_resultants, held_set_tangent

APPROACH_STEP_M = 1e-6
"""Central-difference step of the approach ρ (and, over the face half-width, of the twists)."""


def coordinate_rows(mesh: PairMesh) -> np.ndarray:
    """W (3 × 12): z = W q = (ρ, θp, θg), ρ the approach common to all segments (Eq. 2.1)."""
    frame = mesh.frame
    r_p, r_g = frame.base_radius_pinion_m, frame.base_radius_gear_m
    co, s = cos(frame.base_helix_angle_rad), sin(frame.base_helix_angle_rad)
    rows = np.zeros((3, 12))
    rows[0, [9, 3, 2, 8]] = co, -co, co * r_p, co * r_g
    rows[0, [11, 5, 0, 6]] = s, -s, -s * r_p, -s * r_g
    rows[1, 1] = rows[2, 7] = 1.0
    return rows


def difference_steps(mesh: PairMesh, approach_m: float = APPROACH_STEP_M) -> np.ndarray:
    """Central-difference steps of (ρ, θp, θg): m, rad, rad (the twists by ``approach_m``
    over the face half-width)."""
    half_face = 0.5 * (mesh.field.c_hi_m - mesh.field.c_lo_m)
    twist = approach_m / half_face
    return np.array([approach_m, twist, twist])


@njit(cache=True)
def coordinate_force(  # type: ignore[no-untyped-def]
    grid, z0: float, z1: float, z2: float, position: float, out: np.ndarray
) -> None:
    """f(z, position) (3,) into ``out``; ``grid`` the :func:`grid_kernel_args` tuple."""
    total, moment_p, moment_g = grid_resultants(
        grid[0], grid[1], grid[2], grid[3], z0, z1, z2, position
    )
    out[0], out[1], out[2] = total, -moment_p, -moment_g


@njit(cache=True)
def force_and_tangent(  # type: ignore[no-untyped-def]
    grid,
    z: np.ndarray,
    position: float,
    steps: np.ndarray,
    force: np.ndarray,
    tangent: np.ndarray,
    work: np.ndarray,
) -> None:
    """f(z) (3,) into ``force`` and ∂f/∂z (3 × 3, central differences over ``steps``) into
    ``tangent``; ``work`` is 2 × 3 scratch. Where the contact set is held over the steps the
    differences are those of a linear function, and the held-set tangent
    (:func:`~gearvib.solver.mesh.grid_force.held_set_tangent`) is taken instead."""
    coordinate_force(grid, z[0], z[1], z[2], position, force)
    if held_set_tangent(grid[0], grid[1], grid[2], grid[3], position, steps, tangent):
        for j in range(3):
            tangent[1, j] = -tangent[1, j]
            tangent[2, j] = -tangent[2, j]
        return
    difference_tangent(grid, z, position, steps, tangent, work)


@njit(cache=True)
def difference_tangent(  # type: ignore[no-untyped-def]
    grid,
    z: np.ndarray,
    position: float,
    steps: np.ndarray,
    tangent: np.ndarray,
    work: np.ndarray,
) -> None:
    """∂f/∂z (3 × 3) by central differences over ``steps`` into ``tangent``; ``work`` is
    2 × 3 scratch."""
    shifted = np.empty(3)
    for j in range(3):
        for side in range(2):
            shifted[:] = z
            shifted[j] += steps[j] if side == 0 else -steps[j]
            coordinate_force(grid, shifted[0], shifted[1], shifted[2], position, work[side])
        for i in range(3):
            tangent[i, j] = (work[0, i] - work[1, i]) / (2.0 * steps[j])


@njit(cache=True)
def sampled_force_and_tangent(  # type: ignore[no-untyped-def]
    grid, z: np.ndarray, positions: np.ndarray, steps: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """f (N × 3) and ∂f/∂z (N × 3 × 3) at N samples (z (N × 3), mesh positions (N))."""
    n = positions.size
    force = np.empty((n, 3))
    tangent = np.empty((n, 3, 3))
    work = np.empty((2, 3))
    for k in range(n):
        force_and_tangent(grid, z[k], positions[k], steps, force[k], tangent[k], work)
    return force, tangent


@njit(cache=True)
def sampled_force(  # type: ignore[no-untyped-def]
    grid, z: np.ndarray, positions: np.ndarray
) -> np.ndarray:
    """f (N × 3) at N samples (z (N × 3), mesh positions (N)), without the tangent."""
    n = positions.size
    force = np.empty((n, 3))
    for k in range(n):
        coordinate_force(grid, z[k, 0], z[k, 1], z[k, 2], positions[k], force[k])
    return force
