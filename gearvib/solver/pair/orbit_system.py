"""Eq. (3.6) of a gear pair as a scaled periodic-orbit problem in the mesh phase θ.

With θ = 2π f_mesh t the mesh phase (one mesh period per 2π) and
λ = f_mesh / ``FREQUENCY_SCALE_HZ`` (10 Hz),

    λ² M̃ r'' + λ C̃ r' + K̃ r + W̃ᵀ f̃(θ, W̃ r) = F̃,   ' = d/dθ,

the form of :class:`~gearvib.solver.periodic.harmonic_balance.SecondOrderSystem` (forcing phase =
mesh phase, the mesh force parametric in θ). Coordinates are scaled to micrometres of base-circle
arc (translations in µm, rotations in µm / r_p) and reduced by the driveline rotation
r_p βp = −r_g βg when the bearings leave it free (it decouples: neither the mesh, the bearings,
the modal damping nor the torques act on it), so that q = S V r with V an orthonormal basis of
the M-orthogonal complement. Stiffnesses are divided by the largest diagonal entry of
S (K_m + B) S, so every matrix is of order one. The mesh force f̃ acts on z = (ρ, θp, θg) in SI
(:mod:`.mesh_coordinates`), divided by the same energy scale. No speed terms (Eqs. 3.9–3.10).
"""

from dataclasses import dataclass
from typing import Any

import numpy as np

from gearvib.solver.mesh.grid_force import grid_kernel_args
from gearvib.solver.pair.mesh_coordinates import (
    coordinate_rows,
    difference_steps,
    sampled_force_and_tangent,
)
from gearvib.solver.pair.modes import driveline_rotation
from gearvib.solver.pair.response import ResponseSetup
from gearvib.solver.periodic.harmonic_balance import SecondOrderSystem

FREQUENCY_SCALE_HZ = 10.0
"""λ = f_mesh / this: steps of the arc length weigh 10 Hz like 1 µm of state."""
LENGTH_SCALE_M = 1e-6
TANGENT_STEP_M = 1e-7
"""Approach step of the mesh tangent the orbit solvers use (0.1 µm, about one segment event).
On orbits with total contact loss the multipliers depend on it: at 6600 Hz the largest |μ| is
0.9966 with 1 µm (which smooths over the grazing of the last contact) and 1.009 with 0.1 µm,
as central differences of the period map itself give (1.015 with 0.1 µm perturbations, 1.006
with 0.3 µm), and a time integration started on that orbit leaves it."""
HB_POSITIONS = 256
"""Mesh positions per mesh cycle of the harmonic-balance samples."""


@dataclass(frozen=True)
class OrbitSystem:
    """The scaled, reduced equations of one prepared pair (see the module docstring)."""

    setup: ResponseSetup
    mass: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    projection: np.ndarray
    excitation: np.ndarray
    basis: np.ndarray
    """q (SI) = basis @ r."""
    energy_scale: float
    steps: np.ndarray
    grids: dict[int, tuple[Any, ...]]

    @property
    def size(self) -> int:
        """Number of reduced coordinates n."""
        return int(self.mass.shape[0])

    def grid(self, positions: int) -> tuple[Any, ...]:
        """The contact mesh tabulated at ``positions`` per mesh cycle (cached)."""
        if positions not in self.grids:
            self.grids[positions] = grid_kernel_args(self.setup.system.mesh.kernel_args, positions)
        return self.grids[positions]

    def physical(self, r: np.ndarray) -> np.ndarray:
        """q (…, 12) in SI from reduced scaled coordinates r (…, n)."""
        return r @ self.basis.T

    def reduced(self, q: np.ndarray) -> np.ndarray:
        """r (…, n) from q (…, 12) in SI (the driveline rotation dropped)."""
        return np.linalg.lstsq(self.basis, np.atleast_2d(q).T, rcond=None)[0].T.reshape(
            *np.shape(q)[:-1], self.size
        )

    def second_order_system(self) -> SecondOrderSystem:
        """The harmonic-balance form: mesh force and tangent sampled on the HB grid."""
        grid = self.grid(HB_POSITIONS)
        cache: dict[str, np.ndarray] = {}

        def evaluate(theta: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            if "z" not in cache or cache["z"].shape != z.shape or not np.array_equal(cache["z"], z):
                positions = np.mod(theta / (2 * np.pi), 1.0)
                f, t = sampled_force_and_tangent(
                    grid, np.ascontiguousarray(z), positions, self.steps
                )
                cache.update(z=z.copy(), f=f / self.energy_scale, t=t / self.energy_scale)
            return cache["f"], cache["t"]

        return SecondOrderSystem(
            mass=self.mass,
            damping=self.damping,
            stiffness=self.stiffness,
            projection=self.projection,
            force=lambda theta, z: evaluate(theta, z)[0],
            tangent=lambda theta, z: evaluate(theta, z)[1],
            excitation=lambda theta: np.tile(self.excitation, (theta.size, 1)),
        )


def _reduction(setup: ResponseSetup, scale: np.ndarray) -> np.ndarray:
    """V (12 × n) in scaled coordinates: orthonormal, M-orthogonal to the free rotation."""
    if np.allclose(setup.free_projector, np.eye(12)):
        return np.eye(12)
    system = setup.system
    rotation = driveline_rotation(system) / scale
    weights = scale * (system.mass @ (scale * rotation))
    _, _, vt = np.linalg.svd(weights[None, :])
    return vt[1:].T


def orbit_system(setup: ResponseSetup) -> OrbitSystem:
    """The scaled, reduced Eq. (3.6) of ``setup`` (its modal damping and K_m + B; the mesh
    force is the contact model, whatever force kernel the time sweeps use)."""
    system = setup.system
    scale = np.where(setup.lengths == 1.0, LENGTH_SCALE_M, LENGTH_SCALE_M / setup.lengths)
    v = _reduction(setup, scale)
    basis = scale[:, None] * v
    total = basis.T @ setup.stiffness @ basis
    energy = float(np.max(np.abs(np.diag(total))))
    omega = 2 * np.pi * FREQUENCY_SCALE_HZ
    return OrbitSystem(
        setup=setup,
        mass=omega**2 * (basis.T @ system.mass @ basis) / energy,
        damping=omega * (basis.T @ setup.damping @ basis) / energy,
        stiffness=basis.T @ system.bearings @ basis / energy,
        projection=coordinate_rows(system.mesh) @ basis,
        excitation=basis.T @ system.torque_vector / energy,
        basis=basis,
        energy_scale=energy,
        steps=difference_steps(system.mesh, TANGENT_STEP_M),
        grids={},
    )
