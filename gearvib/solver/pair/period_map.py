"""Period map of the gear pair, Eq. (3.6) in the scaled form of :mod:`.orbit_system`, with its
variational equations.

The state y = (r, r') at mesh phase θ = 0 is carried one (or ``periods``) mesh periods on by
classical RK4 at the fixed step of the time sweeps (:class:`.integration.IntegrationSettings`:
≥ 20 steps per period of the highest mode and ≥ 64 per mesh cycle), on the same tabulated contact
mesh (step starts and midpoints). Alongside the state the variational equations

    Φ' = [[0, I], [−(K̃ + W̃ᵀ ∂f̃/∂z W̃)/λ², −C̃/λ]] Φ  (with M̃⁻¹),   Φ(0) = I,

and the λ-derivative s' = A s + ∂y'/∂λ are integrated by the same RK4 stages, so Φ(2π) is the
monodromy of the discrete map and its eigenvalues the Floquet multipliers. ∂f̃/∂z is the
central-difference tangent of :mod:`.mesh_coordinates` (the continuous contact model). The map
also records r and the mesh force F at ``samples_per_cycle`` phases per cycle and counts the
steps begun in total contact loss (F ≤ 0), as the time sweeps do.
"""

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from gearvib.solver.pair.mesh_coordinates import force_and_tangent
from gearvib.solver.pair.orbit_system import FREQUENCY_SCALE_HZ, OrbitSystem


@njit(cache=True)
def _derivative(  # type: ignore[no-untyped-def]
    grid, steps, matrices, lam, position, y, out, force, tangent, work
):
    """out = dY/dθ for Y (2n × 2n+2): state, monodromy columns, λ-derivative; returns F (N)."""
    minv_k, minv_c, minv_wt, w, minv_f, energy = matrices
    n = minv_k.shape[0]
    cols = y.shape[1]
    z = w @ y[:n, 0]
    force_and_tangent(grid, z, position, steps, force, tangent, work)
    inv2 = 1.0 / (lam * lam)
    stiffness = (minv_k + minv_wt @ (tangent / energy) @ w) * inv2
    damping = minv_c / lam
    acceleration = (minv_f - minv_k @ y[:n, 0] - lam * (minv_c @ y[n:, 0])) * inv2
    acceleration -= (minv_wt @ (force / energy)) * inv2
    out[:n, :] = y[n:, :]
    out[n:, 0] = acceleration
    out[n:, 1:] = -(stiffness @ y[:n, 1:]) - damping @ y[n:, 1:]
    out[n:, cols - 1] += -(minv_c @ y[n:, 0]) * inv2 - 2.0 * acceleration / lam
    return force[0]


@njit(cache=True)
def period_kernel(  # type: ignore[no-untyped-def]
    grid, steps, matrices, lam, y0, steps_per_cycle, periods, samples_per_cycle
):
    """RK4 over ``periods`` mesh cycles from y0 at θ = 0.

    Returns Y (2n × 2n+2) at the end, r samples (periods·samples, n), F samples and the number
    of steps begun with F ≤ 0.
    """
    m = y0.size
    n = m // 2
    y = np.zeros((m, m + 2))
    y[:, 0] = y0
    for i in range(m):
        y[i, i + 1] = 1.0
    k = np.empty((4, m, m + 2))
    stage = np.empty((m, m + 2))
    force, tangent, work = np.empty(3), np.empty((3, 3)), np.empty((2, 3))
    h = 2.0 * math.pi / steps_per_cycle
    stride = steps_per_cycle // samples_per_cycle
    samples = np.empty((periods * samples_per_cycle, n))
    forces = np.empty(periods * samples_per_cycle)
    lost = 0
    for step in range(periods * steps_per_cycle):
        position = step / steps_per_cycle
        half = position + 0.5 / steps_per_cycle
        f0 = _derivative(grid, steps, matrices, lam, position, y, k[0], force, tangent, work)
        if step % stride == 0:
            samples[step // stride] = y[:n, 0]
            forces[step // stride] = f0
        if f0 <= 0.0:
            lost += 1
        stage[:] = y + 0.5 * h * k[0]
        _derivative(grid, steps, matrices, lam, half, stage, k[1], force, tangent, work)
        stage[:] = y + 0.5 * h * k[1]
        _derivative(grid, steps, matrices, lam, half, stage, k[2], force, tangent, work)
        stage[:] = y + h * k[2]
        _derivative(
            grid,
            steps,
            matrices,
            lam,
            position + 1.0 / steps_per_cycle,
            stage,
            k[3],
            force,
            tangent,
            work,
        )
        y += h / 6.0 * (k[0] + 2.0 * k[1] + 2.0 * k[2] + k[3])
    return y, samples, forces, lost


@dataclass
class OrbitRecord:
    """r and F at the sample phases of the last map evaluation, and its contact loss."""

    r: np.ndarray
    force_N: np.ndarray
    contact_loss_fraction: float


class PairPeriodMap:
    """y = (r, r') at θ = 0 → one (or ``periods``) mesh periods later, with monodromy and ∂/∂λ
    (λ = f_mesh / FREQUENCY_SCALE_HZ); the orbit of the last call is kept in :attr:`record`."""

    def __init__(self, orbit: OrbitSystem) -> None:
        self.orbit = orbit
        self.settings = orbit.setup.settings
        inv_mass = np.linalg.inv(orbit.mass)
        self.matrices = (
            inv_mass @ orbit.stiffness,
            inv_mass @ orbit.damping,
            np.ascontiguousarray(inv_mass @ orbit.projection.T),
            np.ascontiguousarray(orbit.projection),
            inv_mass @ orbit.excitation,
            orbit.energy_scale,
        )
        self.record = OrbitRecord(np.zeros((0, orbit.size)), np.zeros(0), 0.0)
        self.last_parameter = 0.0

    def steps_per_cycle(self, lam: float) -> int:
        """RK4 steps per mesh cycle at λ (as the time sweeps)."""
        return self.settings.steps_per_cycle(lam * FREQUENCY_SCALE_HZ)

    def __call__(
        self, y: np.ndarray, lam: float, periods: int = 1
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """End state, monodromy ∂y_T/∂y₀ and ∂y_T/∂λ."""
        steps = self.steps_per_cycle(lam)
        grid = self.orbit.grid(2 * steps)
        end, r, force, lost = period_kernel(
            grid,
            self.orbit.steps,
            self.matrices,
            float(lam),
            np.ascontiguousarray(y, dtype=float),
            steps,
            periods,
            self.settings.samples_per_cycle,
        )
        self.record = OrbitRecord(r, force, lost / (steps * periods))
        self.last_parameter = float(lam)
        return end[:, 0].copy(), end[:, 1:-1].copy(), end[:, -1].copy()
