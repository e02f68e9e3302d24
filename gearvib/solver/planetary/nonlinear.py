"""Nonlinear 3-D dynamics of a planetary set given by its gears (Section 7.2.3).

The Chapter 5 model M q̈ + C q̇ + K_b q + Σ_j g_j(q, τ + φ_j) = f with each of the 2p meshes
evaluated by its Chapter 2 contact-line model at its own Chapter 6 phase (coupling and phases in
:mod:`gearvib.solver.planetary.nonlinear_meshes`, time integration in
:mod:`gearvib.solver.planetary.nonlinear_integration`). f is the constant torque of the input
member (:mod:`gearvib.solver.planetary.drive`: on the sun, ring and carrier held by their
bearings' rotation springs; or on the carrier with the output's load torque on the sun, the ring
held). C is the modal damping
of the linear model (``response_system``), whose K = K_b + Σ_j (k_j δ_jᵀ δ_j + κ_j γ_jᵀ γ_j).

Static state. q̄ solves K_b q̄ + ⟨Σ_j g_j(q̄, τ)⟩_τ = f (cycle mean) by Newton iterations with the
linear K as Jacobian.

Linear solution for the same excitation. Linearising every mesh about q̄,
g_j(q, τ) ≈ g_j(q̄, τ) + K_j (q − q̄), leaves the blocked mesh forces g_j(q̄, τ) − ⟨g_j⟩ (the
transmission-error excitation k_m (ē − e) of Section 7.2.3) as the force on the linear model:
F_p of ``response.harmonic_response`` are their harmonics. When each mesh keeps a constant contact
set and contact length, g_j is affine in q at every τ and only the fluctuation of the tilting
stiffness over the cycle separates the two solutions.

Steady state: blocks of two mesh cycles until the state repeats over two cycles within the
tolerance (relative to the response's peak-to-peak, rotations times the carrier radius,
velocities over ω), as in the gear-pair integrator; a point that does not is
flagged with its residual.
"""

from collections.abc import Mapping
from dataclasses import dataclass, field
from math import ceil
from typing import Any

import numpy as np

from gearvib.solver.mesh.grid_force import grid_force_kernel, grid_kernel_args
from gearvib.solver.planetary.drive import InputMember, applied_torque
from gearvib.solver.planetary.gear_design import GearSet
from gearvib.solver.planetary.mesh_stiffness import MeshSpring
from gearvib.solver.planetary.model import PlanetaryModel, planetary_model
from gearvib.solver.planetary.nonlinear_integration import (
    BLOCK_CYCLES,
    NonlinearSettings,
    integrate_cycles,
    mesh_forces,
    work_buffers,
)
from gearvib.solver.planetary.nonlinear_meshes import MeshCouplings, mesh_couplings
from gearvib.solver.planetary.response import ResponseSystem, harmonic_response, response_system

STATIC_TOLERANCE = 1e-12
STATIC_ITERATIONS = 50
STATIC_POSITIONS = 64
HIGHEST_MODE_MARGIN = 1.1


@dataclass(frozen=True)
class NonlinearSetup:
    """The set prepared for time integration (see the module docstring); SI units."""

    model: PlanetaryModel
    system: ResponseSystem
    couplings: MeshCouplings
    bearings: np.ndarray
    torque: np.ndarray
    settings: NonlinearSettings
    length_scale: np.ndarray
    delta_rows: np.ndarray
    sun_teeth: int
    ring_teeth: int
    input_member: InputMember = "sun"
    grids: dict[int, tuple[Any, ...]] = field(default_factory=dict)

    @property
    def dof_count(self) -> int:
        return self.model.dof_count

    def steps_per_cycle(self, mesh_frequency_Hz: float) -> int:
        """The integrator's steps, a multiple of the sampling and of p (phases on the grid)."""
        return self.settings.steps_per_cycle(mesh_frequency_Hz, self.model.planet_count)

    def couplings_tuple(self) -> tuple[np.ndarray, ...]:
        c = self.couplings
        return (c.dofs, c.delta, c.tilt, c.arm_m, c.cos_psi, c.phases_cycles, c.tilt_correction)

    def grid_args(self, steps: int) -> tuple[Any, ...]:
        """Each mesh's grid-tabulated kernel arguments on the 2·steps grid, own warm start."""
        if steps not in self.grids:
            tables: dict[int, tuple[Any, ...]] = {}
            args = []
            for pair in self.couplings.pairs:
                key = id(pair)
                if key not in tables:
                    tables[key] = grid_kernel_args(pair.kernel_args, 2 * steps)
                constants, count, table, scratch = tables[key]
                args.append((constants, count, table, np.zeros_like(scratch)))
            self.grids[steps] = tuple(args)
        return self.grids[steps]

    def matrices(self) -> tuple[np.ndarray, ...]:
        return (1 / self.system.mass_diagonal, self.system.damping, self.bearings, self.torque)


def prepare_nonlinear(
    gears: GearSet,
    phases_cycles: np.ndarray,
    damping_ratio: float = 0.02,
    sun_torque_Nm: float | None = None,
    segments_per_line: int = 40,
    input_member: InputMember = "sun",
    pattern_springs: Mapping[str, MeshSpring] | None = None,
    **integration: Any,
) -> NonlinearSetup:
    """Set up the nonlinear model of ``gears`` with mesh phases ``phases_cycles`` (φ_j, sun-planet
    meshes first; :func:`gearvib.solver.phasing.nonlinear_rules.set_mesh_phases`); the sun torque
    T_s the meshes transmit (default: the sum of its sun-planet pinion torques) applied as
    ``input_member`` drives (:func:`gearvib.solver.planetary.drive.applied_torque`);
    ``pattern_springs`` the contact-line models' own mean springs of meshes whose model κ and c
    were given apart from them (:func:`gearvib.solver.planetary.nonlinear_meshes.mesh_couplings`).
    ``integration`` are :class:`NonlinearSettings` fields."""
    model = planetary_model(gears.design)
    system = response_system(model, damping_ratio)
    couplings = mesh_couplings(gears, model, segments_per_line, phases_cycles, pattern_springs)
    n = model.dof_count
    if sun_torque_Nm is None:
        sun_torque_Nm = sum(
            gears.mesh("sun-planet", i).pair.torque_Nm for i in range(1, model.planet_count + 1)
        )
    lengths = np.where(np.arange(n) % 6 < 3, model.carrier_radius_m, 1.0)
    highest = float(system.modes.frequencies_Hz.max())
    return NonlinearSetup(
        model=model,
        system=system,
        couplings=couplings,
        bearings=system.stiffness - couplings.frozen_matrix(n),
        torque=applied_torque(model, sun_torque_Nm, input_member),
        settings=NonlinearSettings(
            highest_frequency_Hz=HIGHEST_MODE_MARGIN * highest, **integration
        ),
        length_scale=lengths,
        delta_rows=couplings.dense_rows(n)[0],
        sun_teeth=gears.design.sun_teeth,
        ring_teeth=gears.design.ring_teeth,
        input_member=input_member,
    )


def mesh_force_vector(
    setup: NonlinearSetup, q: np.ndarray, position: float, kernel: Any, args: tuple[Any, ...]
) -> tuple[np.ndarray, np.ndarray]:
    """Σ_j g_j on the planetary coordinates at (q, τ) and the (2, 2p) mesh forces F_j, M_j."""
    out = np.zeros(setup.dof_count)
    loads = np.zeros((2, setup.couplings.count))
    mesh_forces(kernel, args, setup.couplings_tuple(), q, position, out, loads, np.zeros(12))
    return out, loads


def static_state(
    setup: NonlinearSetup, steps: int, positions: np.ndarray | None = None
) -> np.ndarray:
    """q̄ with K_b q̄ + mean over ``positions`` of Σ g_j = f (default: the whole cycle)."""
    positions = np.arange(STATIC_POSITIONS) / STATIC_POSITIONS if positions is None else positions
    args = setup.grid_args(steps)
    solve = np.linalg.inv(setup.system.stiffness)
    q = solve @ setup.torque
    for _ in range(STATIC_ITERATIONS):
        mean = np.mean(
            [mesh_force_vector(setup, q, float(t), grid_force_kernel, args)[0] for t in positions],
            axis=0,
        )
        residual = setup.torque - setup.bearings @ q - mean
        step = solve @ residual
        q = q + step
        if np.abs(step * setup.length_scale).max() <= STATIC_TOLERANCE:
            break
    return q


@dataclass(frozen=True)
class LinearSolution:
    """q(τ) = q̄ + Re Σ_p Q_p e^{j2πpτ}: static state, force and response harmonics (P, n)."""

    q_static: np.ndarray
    forces: np.ndarray
    response: np.ndarray

    def history(self, positions: np.ndarray) -> np.ndarray:
        p = np.arange(1, self.response.shape[0] + 1)
        phase = np.exp(2j * np.pi * np.outer(positions, p))
        return self.q_static + np.real(phase @ self.response)

    def velocity(self, positions: np.ndarray, mesh_frequency_Hz: float) -> np.ndarray:
        p = np.arange(1, self.response.shape[0] + 1)
        rate = 2j * np.pi * mesh_frequency_Hz * p
        phase = np.exp(2j * np.pi * np.outer(positions, p))
        return np.real(phase @ (self.response * rate[:, None]))


def blocked_force_harmonics(
    setup: NonlinearSetup, q_static: np.ndarray, steps: int, harmonics: int
) -> np.ndarray:
    """F_p (P, n) of −(Σ_j g_j(q̄, τ) − mean): f(τ) = Re Σ F_p e^{j2πpτ} over 2·steps samples."""
    positions = np.arange(2 * steps) / (2 * steps)
    args = setup.grid_args(steps)
    forces = np.array(
        [
            mesh_force_vector(setup, q_static, float(t), grid_force_kernel, args)[0]
            for t in positions
        ]
    )
    spectrum = np.fft.fft(-forces, axis=0) / positions.size
    return np.asarray(2 * spectrum[1 : harmonics + 1])


def linear_solution(
    setup: NonlinearSetup,
    q_static: np.ndarray,
    forces: np.ndarray,
    mesh_frequency_Hz: float,
) -> LinearSolution:
    """The linear frequency-domain solution for the blocked mesh forces at one mesh frequency."""
    response = harmonic_response(setup.system, forces, np.array([mesh_frequency_Hz]))[0]
    return LinearSolution(q_static=q_static, forces=forces, response=response)


@dataclass(frozen=True)
class NonlinearSteadyState:
    """The recorded steady (or last) response of one mesh frequency.

    ``q`` (record cycles·samples, n) at positions k/samples; ``force_N`` (…, 2p) F_j;
    ``contact_loss_fraction`` (2p,) fraction of steps with F_j ≤ 0 in the recorded window;
    ``residual`` the last periodicity residual (relative).
    """

    q: np.ndarray
    force_N: np.ndarray
    contact_loss_fraction: np.ndarray
    converged: bool
    residual: float
    period_cycles: int | None
    cycles: int
    q_end: np.ndarray
    v_end: np.ndarray


def _residual(
    ends: list[np.ndarray], lag: int, scale: float, omega: float, lengths: np.ndarray
) -> float:
    if len(ends) <= lag:
        return float("inf")
    n = lengths.size
    change = ends[-1] - ends[-1 - lag]
    q_part = np.abs(change[:n]) * lengths / scale
    v_part = np.abs(change[n:]) * lengths / (scale * omega)
    return float(max(q_part.max(), v_part.max()))


def run_to_steady_state(
    setup: NonlinearSetup,
    q0: np.ndarray,
    v0: np.ndarray,
    mesh_frequency_Hz: float,
    kernel: Any = grid_force_kernel,
    mesh_args: tuple[Any, ...] | None = None,
    floor_m: float = 1e-9,
) -> NonlinearSteadyState:
    """Integrate from (q0, v0) at mesh position 0 until periodic over two cycles, or max_cycles.

    ``kernel``/``mesh_args`` replace the contact meshes (e.g. the frozen :func:`linear_kernel`).
    """
    settings = setup.settings
    steps = setup.steps_per_cycle(mesh_frequency_Hz)
    args = setup.grid_args(steps) if mesh_args is None else mesh_args
    omega = 2 * np.pi * mesh_frequency_Hz
    work = work_buffers(setup.dof_count, setup.couplings.count)
    couplings, matrices = setup.couplings_tuple(), setup.matrices()
    q, v = q0.astype(float), v0.astype(float)
    ends: list[np.ndarray] = []
    blocks: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
    keep = ceil(settings.record_cycles / BLOCK_CYCLES)
    residual, lag_one, cycles = float("inf"), float("inf"), 0
    while cycles < settings.max_cycles:
        q_s, f_s, block_ends, lost, q, v = integrate_cycles(
            kernel,
            args,
            couplings,
            matrices,
            q,
            v,
            mesh_frequency_Hz,
            steps,
            BLOCK_CYCLES,
            settings.samples_per_cycle,
            work,
        )
        cycles += BLOCK_CYCLES
        ends.extend(block_ends)
        blocks = (blocks + [(q_s, f_s, lost)])[-keep:]
        scale = max(float(np.ptp(q_s * setup.length_scale, axis=0).max()), floor_m)
        residual = _residual(ends[-3:], 2, scale, omega, setup.length_scale)
        lag_one = _residual(ends[-3:], 1, scale, omega, setup.length_scale)
        if cycles >= settings.min_cycles and residual < settings.tolerance:
            break
    converged = residual < settings.tolerance
    period = (1 if lag_one < 10 * settings.tolerance else 2) if converged else None
    lost_steps = np.concatenate([b[2] for b in blocks])
    return NonlinearSteadyState(
        q=np.concatenate([b[0] for b in blocks]),
        force_N=np.concatenate([b[1] for b in blocks]),
        contact_loss_fraction=lost_steps.sum(axis=0) / (lost_steps.shape[0] * steps),
        converged=bool(converged),
        residual=float(residual),
        period_cycles=period,
        cycles=cycles,
        q_end=q,
        v_end=v,
    )


def rms_dte_m(setup: NonlinearSetup, q: np.ndarray) -> np.ndarray:
    """RMS (mean removed) of each mesh's approach δ_j q at its centre of stiffness, (2p,) m."""
    return np.asarray(np.std(q @ setup.delta_rows.T, axis=0))
