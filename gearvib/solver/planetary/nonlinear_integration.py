"""RK4 time integration of the Chapter 5 planetary model with 2p contact-line mesh forces.

    M q̈ + C q̇ + K_b q + Σ_j (F_j δ_jᵀ + M_j s_j γ_jᵀ) = f,

M of Eq. (5.17), K_b the bearing springs of Eqs. (5.5)–(5.10), C modal damping, f the input
torque, and each mesh's F_j, M_j from its gear-pair kernel at mesh position τ + φ_j
(:mod:`gearvib.solver.planetary.nonlinear_meshes`). The step, the recorded quantities and the
per-cycle blocks follow :mod:`gearvib.solver.pair.integration`: classical RK4 at a fixed step on the
mesh-position grid (step starts and midpoints), so each mesh's grid-tabulated kernel
(:mod:`gearvib.solver.mesh.grid_force`) is evaluated at its own tabulated positions when
φ_j · 2 steps is an integer (equally spaced sets with steps a multiple of p; otherwise φ_j is
taken at the nearest half step). Every kernel shares one calling convention,
``kernel(*mesh_args[j], q̂, position)``, so the frozen linear kernel of the tests uses the same
integrator. Units SI.
"""

from dataclasses import dataclass
from math import ceil, floor, gcd

import numpy as np
from numba import njit

from gearvib.solver.vibration.second_order_kernels import newton_second_law, stage

MIN_STEPS_PER_MESH_CYCLE = 64
BLOCK_CYCLES = 2


@dataclass(frozen=True)
class NonlinearSettings:
    """Step, sampling and steady-state knobs (those of the gear-pair integrator).

    At least ``steps_per_period`` steps in the period of ``highest_frequency_Hz`` (20: relative
    frequency error per period (ωh)⁴/120 ≈ 8·10⁻⁵) and ``MIN_STEPS_PER_MESH_CYCLE`` per mesh
    cycle; a steady state repeats over two cycles within ``tolerance``.
    """

    highest_frequency_Hz: float
    steps_per_period: int = 20
    samples_per_cycle: int = 64
    tolerance: float = 1e-2
    min_cycles: int = 6
    max_cycles: int = 200
    record_cycles: int = 4

    def steps_per_cycle(self, mesh_frequency_Hz: float, multiple_of: int = 1) -> int:
        """Steps per mesh cycle: a multiple of the sampling and of ``multiple_of``."""
        needed = max(
            MIN_STEPS_PER_MESH_CYCLE,
            ceil(self.steps_per_period * self.highest_frequency_Hz / mesh_frequency_Hz),
        )
        unit = self.samples_per_cycle * multiple_of // gcd(self.samples_per_cycle, multiple_of)
        return unit * ceil(needed / unit)


# Not cached on disk: the signature holds a dispatcher (the mesh kernel), as in pair.integration.
@njit
def mesh_forces(kernel, mesh_args, couplings, q, position, out, loads, pair_q):  # type: ignore[no-untyped-def]
    """out = Σ_j (F_j δ_j + M_j s_j γ_j) over the meshes; loads[:, j] = F_j (N), M_j (N·m).

    ``couplings`` = (dofs (2p, 12), δ entries, s γ entries, Ā_p, cos ψ, φ_j, Δκ_j); ``pair_q`` a
    (12,) buffer for the pair coordinates. Δκ_j t is added to M_j (a planet override's κ,
    :mod:`gearvib.solver.planetary.nonlinear_meshes`).
    """
    dofs, delta, tilt, arms, cos_psi, phases, extra_kappa = couplings
    out[:] = 0.0
    for j in range(len(mesh_args)):
        d = 0.0
        t = 0.0
        for k in range(dofs.shape[1]):
            d += delta[j, k] * q[dofs[j, k]]
            t += tilt[j, k] * q[dofs[j, k]]
        pair_q[1] = t
        pair_q[9] = (d + arms[j] * t) / cos_psi[j]
        at = position + phases[j]
        g = kernel(*mesh_args[j], pair_q, at - floor(at))
        force = g[9] / cos_psi[j]
        moment = g[1] + arms[j] * force + extra_kappa[j] * t
        loads[0, j] = force
        loads[1, j] = moment
        for k in range(dofs.shape[1]):
            out[dofs[j, k]] += force * delta[j, k] + moment * tilt[j, k]


@njit
def _acceleration(kernel, mesh_args, couplings, matrices, q, v, position, a, g, loads, pair_q):  # type: ignore[no-untyped-def]
    mesh_forces(kernel, mesh_args, couplings, q, position, g, loads, pair_q)
    newton_second_law(matrices[0], matrices[1], matrices[2], matrices[3], g, q, v, a)


@njit
def rk4_step(kernel, mesh_args, couplings, matrices, q, v, position, dpos, dt, work, loads):  # type: ignore[no-untyped-def]
    """One RK4 step in place on (q, v); ``loads`` gets the mesh forces at the step start.

    ``work`` = (stage q (3, n), stage v (3, n), accelerations (4, n), g (n,), loads (2, 2p),
    pair q (12,)).
    """
    qs, vs, a, g, spare, pair_q = work
    _acceleration(kernel, mesh_args, couplings, matrices, q, v, position, a[0], g, loads, pair_q)
    half = position + 0.5 * dpos
    stage(q, v, v, a[0], 0.5 * dt, qs[0], vs[0])
    _acceleration(
        kernel, mesh_args, couplings, matrices, qs[0], vs[0], half, a[1], g, spare, pair_q
    )
    stage(q, v, vs[0], a[1], 0.5 * dt, qs[1], vs[1])
    _acceleration(
        kernel, mesh_args, couplings, matrices, qs[1], vs[1], half, a[2], g, spare, pair_q
    )
    stage(q, v, vs[1], a[2], dt, qs[2], vs[2])
    end = position + dpos
    _acceleration(kernel, mesh_args, couplings, matrices, qs[2], vs[2], end, a[3], g, spare, pair_q)
    for i in range(q.size):
        q[i] += dt / 6.0 * (v[i] + 2.0 * vs[0, i] + 2.0 * vs[1, i] + vs[2, i])
        v[i] += dt / 6.0 * (a[0, i] + 2.0 * a[1, i] + 2.0 * a[2, i] + a[3, i])


def work_buffers(dof_count: int, mesh_count: int) -> tuple[np.ndarray, ...]:
    """The scratch arrays of :func:`rk4_step`."""
    n = dof_count
    return (
        np.empty((3, n)),
        np.empty((3, n)),
        np.empty((4, n)),
        np.empty(n),
        np.empty((2, mesh_count)),
        np.zeros(12),
    )


@njit
def integrate_cycles(  # type: ignore[no-untyped-def]
    kernel,
    mesh_args,
    couplings,
    matrices,
    q0,
    v0,
    mesh_frequency_Hz,
    steps_per_cycle,
    cycles,
    samples_per_cycle,
    work,
):
    """RK4 over ``cycles`` mesh cycles from mesh position 0.

    ``matrices`` = (M⁻¹ diagonal, C, K_b, f). Returns q samples (cycles·samples, n) at positions
    k/samples, mesh-force samples (cycles·samples, 2p), the state (q, v) at each cycle end
    (cycles, 2n), the steps per cycle and mesh with zero mesh force (total contact loss), and
    the final q, v.
    """
    n = q0.size
    m = len(mesh_args)
    dt = 1.0 / (mesh_frequency_Hz * steps_per_cycle)
    dpos = 1.0 / steps_per_cycle
    stride = steps_per_cycle // samples_per_cycle
    q_samples = np.empty((cycles * samples_per_cycle, n))
    forces = np.empty((cycles * samples_per_cycle, m))
    ends = np.empty((cycles, 2 * n))
    lost = np.zeros((cycles, m), dtype=np.int64)
    loads = np.empty((2, m))
    q, v = q0.copy(), v0.copy()
    for cycle in range(cycles):
        for step in range(steps_per_cycle):
            row = cycle * samples_per_cycle + step // stride
            if step % stride == 0:
                q_samples[row] = q
            rk4_step(
                kernel, mesh_args, couplings, matrices, q, v, step * dpos, dpos, dt, work, loads
            )
            for j in range(m):
                if loads[0, j] <= 0.0:
                    lost[cycle, j] += 1
            if step % stride == 0:
                forces[row] = loads[0]
        ends[cycle, :n] = q
        ends[cycle, n:] = v
    return q_samples, forces, ends, lost, q, v


@njit
def linear_kernel(coefficients, pair_q, position):  # type: ignore[no-untyped-def]
    """Frozen mesh: F = k d, M = κ t, as the pair generalized force ĝ (12,).

    ``coefficients`` = (k, κ, Ā_p, cos ψ); d and t are recovered from q̂ as in
    :func:`mesh_forces` (t = q̂_θp, d = q̂_xg cos ψ − Ā_p t).
    """
    k, kappa, arm, co = coefficients[0], coefficients[1], coefficients[2], coefficients[3]
    t = pair_q[1]
    d = pair_q[9] * co - arm * t
    g = np.zeros(12)
    g[9] = k * d * co
    g[1] = kappa * t - arm * k * d
    return g
