"""Frequency response of a gear pair: linear (Eq. 3.19) and nonlinear sweeps (Section 3.3).

For each mesh frequency: RMS (mean removed) of the dynamic transmission error (mesh deflection
at the pitch point, mid face), of the relative twist γ = θp − θg, of every bearing displacement
and of the mesh force; total contact loss (flag and fraction of time); the spectrum at orders
n/2 of the mesh frequency (Fig. 3.11). Nonlinear sweeps carry the state from one frequency to
the next (speed-up ascending, speed-down descending). At selected frequencies the static and
dynamic k_m, k_t, c̄, F, k_pt, k_gt, k_ct over the last cycles (Figs. 3.6, 3.8, 3.13), the dynamic
contact pattern (Fig. 3.4) and the natural frequencies of the cycle-averaged dynamic stiffness
(Fig. 3.7) are recorded.
"""

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from gearvib.solver.mesh.force import generalized_force_kernel
from gearvib.solver.mesh.grid_force import grid_force_kernel, grid_kernel_args
from gearvib.solver.pair.integration import (
    IntegrationSettings,
    LoadedSystem,
    SteadyState,
    run_to_steady_state,
)
from gearvib.solver.pair.modes import (
    PairMode,
    free_motion_projector,
    modes_of_matrix,
    role_frequency,
)
from gearvib.solver.pair.system import PairSystem, Stiffness
from gearvib.solver.pair.twist_model import twist_model_of
from gearvib.solver.vibration.linear_response import (
    harmonic_response,
    harmonic_time_history,
    static_harmonics,
)
from gearvib.solver.vibration.modal_damping import modal_damping_matrix

HALF_ORDERS = np.arange(1, 11) / 2
PATTERN_GRID = (24, 16)
MAX_DETAIL_SAMPLES = 128
HIGHEST_MODE_MARGIN = 1.1


@dataclass(frozen=True)
class ResponseSetup:
    """A system prepared for sweeps: K_m + B, modal damping, excitation harmonics, integrator."""

    system: PairSystem
    stiffness: np.ndarray
    damping: np.ndarray
    harmonics: np.ndarray
    settings: IntegrationSettings
    include_speed_terms: bool
    lengths: np.ndarray
    modes: list[PairMode]
    free_projector: np.ndarray
    kernel: Any
    kernel_args: tuple[Any, ...]
    """Mesh force of the nonlinear integration: ``kernel(*kernel_args, q, position)``."""
    grids: dict[int, tuple[Any, ...]] = field(default_factory=dict)
    """The contact mesh tabulated per step grid (steps per cycle → grid kernel arguments)."""


def prepare_response(
    system: PairSystem,
    stiffness: Stiffness = "secant",
    damping_ratio: float = 0.02,
    include_speed_terms: bool = False,
    force_kernel: tuple[Any, tuple[Any, ...]] | None = None,
    **integration: Any,
) -> ResponseSetup:
    """Damping from (K_m + B, M); the integrator step from the highest natural frequency.

    ``force_kernel`` (kernel, kernel_args) replaces the contact model in the nonlinear
    integration only (e.g. the fitted surrogate of :mod:`surrogate_force`); the static cycle,
    K_m, the linear solution and the detail histories stay on the contact model.
    ``integration`` are :class:`IntegrationSettings` fields (steps_per_period, tolerance, ...).
    """
    kernel, kernel_args = force_kernel or (system.kernel, system.mesh.kernel_args)
    mesh_matrix = system.cycle.mean_stiffness(stiffness)
    total = mesh_matrix + system.bearings
    highest = max(
        modes_of_matrix(system, system.cycle.mean_stiffness(kind))[-1].frequency_Hz
        for kind in ("secant", "tangent")
    )
    lengths = np.where(np.isin(np.arange(12), [0, 1, 2, 6, 7, 8]), system.base_radius_pinion_m, 1.0)
    return ResponseSetup(
        system=system,
        stiffness=total,
        damping=modal_damping_matrix(system.mass, total, damping_ratio),
        harmonics=static_harmonics(system.cycle.q_static),
        settings=IntegrationSettings(
            highest_frequency_Hz=HIGHEST_MODE_MARGIN * highest, **integration
        ),
        include_speed_terms=include_speed_terms,
        lengths=lengths,
        modes=modes_of_matrix(system, mesh_matrix),
        free_projector=free_motion_projector(system),
        kernel=kernel,
        kernel_args=kernel_args,
    )


@dataclass(frozen=True)
class PointData:
    """One response point, field names as the pair-response result's ``ResponsePoint``."""

    mesh_frequency_Hz: float
    pinion_speed_rpm: float
    sweep: str
    rms_dte_um: float
    rms_twist_deg: float
    rms_mesh_force_N: float
    mean_mesh_force_N: float
    min_mesh_force_N: float
    total_contact_loss: bool
    contact_loss_fraction: float
    bearings: list[dict[str, Any]]
    spectrum: dict[str, list[float]]
    subharmonic_twist_deg: float
    steady_state: bool
    periodicity_residual: float
    period_cycles: int | None
    cycles: int


def _speed_matrices(
    setup: ResponseSetup, mesh_frequency_Hz: float
) -> tuple[np.ndarray, np.ndarray]:
    if not setup.include_speed_terms:
        return np.zeros((12, 12)), np.zeros((12, 12))
    omega = setup.system.pinion_speed_rad_s(mesh_frequency_Hz)
    return omega * setup.system.gyroscopic, -(omega**2) * setup.system.centripetal


def _spectrum(signal: np.ndarray, cycles: int) -> np.ndarray:
    """Amplitudes at the half orders of a signal sampled over ``cycles`` (even) mesh cycles."""
    amplitudes = 2 * np.abs(np.fft.rfft(signal - signal.mean())) / signal.size
    return amplitudes[(HALF_ORDERS * cycles).astype(int)]


def point_metrics(
    setup: ResponseSetup, f: float, sweep: str, q: np.ndarray, force: np.ndarray, cycles: int
) -> dict[str, Any]:
    system = setup.system
    dte = q @ system.dte_row
    twist = np.degrees(q[:, 1] - q[:, 7])
    bearings = []
    for rows in system.bearing_rows:
        rms = np.std(q @ rows.rows[:3].T, axis=0) * 1e6
        bearings.append(
            {
                "body": rows.body,
                "index": rows.index,
                "position_mm": rows.position_mm,
                "rms_x_um": float(rms[0]),
                "rms_y_um": float(rms[1]),
                "rms_z_um": float(rms[2]),
            }
        )
    twist_spectrum = _spectrum(twist, cycles)
    return {
        "mesh_frequency_Hz": f,
        "pinion_speed_rpm": 60 * f / system.teeth_pinion,
        "sweep": sweep,
        "rms_dte_um": float(np.std(dte) * 1e6),
        "rms_twist_deg": float(np.std(twist)),
        "rms_mesh_force_N": float(np.std(force)),
        "mean_mesh_force_N": float(np.mean(force)),
        "min_mesh_force_N": float(np.min(force)),
        "bearings": bearings,
        "spectrum": {
            "orders": HALF_ORDERS.tolist(),
            "twist_deg": twist_spectrum.tolist(),
            "dte_um": (_spectrum(dte, cycles) * 1e6).tolist(),
        },
        "subharmonic_twist_deg": float(twist_spectrum[0::2].max()),
    }


def linear_point(setup: ResponseSetup, mesh_frequency_Hz: float) -> PointData:
    """Eq. (3.19) at one mesh frequency; the mesh force is linearised about q_s(t)."""
    system = setup.system
    speed_damping, speed_stiffness = _speed_matrices(setup, mesh_frequency_Hz)
    response = harmonic_response(
        system.mass,
        setup.damping,
        setup.stiffness,
        setup.harmonics,
        mesh_frequency_Hz,
        speed_damping,
        speed_stiffness,
    )
    cycles = 2
    phases = np.arange(cycles * setup.settings.samples_per_cycle) / setup.settings.samples_per_cycle
    q = harmonic_time_history(response, phases)
    q_static = harmonic_time_history(setup.harmonics, phases)
    mesh_matrix = setup.stiffness - system.bearings
    generalized = (
        system.torque_vector - q_static @ system.bearings.T + (q - q_static) @ mesh_matrix.T
    )
    force = generalized @ system.force_row
    lost = force <= 0
    return PointData(
        **point_metrics(setup, mesh_frequency_Hz, "linear", q, force, cycles),
        total_contact_loss=bool(lost.any()),
        contact_loss_fraction=float(lost.mean()),
        steady_state=True,
        periodicity_residual=0.0,
        period_cycles=1,
        cycles=0,
    )


def _loaded(setup: ResponseSetup, mesh_frequency_Hz: float) -> LoadedSystem:
    """The matrices of one mesh frequency; the contact model tabulated on its step grid."""
    system = setup.system
    speed_damping, speed_stiffness = _speed_matrices(setup, mesh_frequency_Hz)
    kernel, kernel_args = setup.kernel, setup.kernel_args
    if kernel is generalized_force_kernel:
        steps = setup.settings.steps_per_cycle(mesh_frequency_Hz)
        if steps not in setup.grids:
            setup.grids[steps] = grid_kernel_args(kernel_args, 2 * steps)
        kernel, kernel_args = grid_force_kernel, setup.grids[steps]
    return LoadedSystem(
        kernel=kernel,
        kernel_args=kernel_args,
        inv_mass=1 / np.diag(system.mass),
        damping=setup.damping + speed_damping,
        stiffness=system.bearings + speed_stiffness,
        f_ext=system.torque_vector,
        force_row=system.force_row,
        length_scale=setup.lengths,
        free_projector=setup.free_projector,
    )


def initial_state(
    setup: ResponseSetup, mesh_frequency_Hz: float, start: str
) -> tuple[np.ndarray, np.ndarray]:
    """(q, q̇) at mesh phase 0: on the static solution q_s(t) or the linear steady state."""
    harmonics = setup.harmonics
    if start == "linear":
        speed_damping, speed_stiffness = _speed_matrices(setup, mesh_frequency_Hz)
        harmonics = harmonic_response(
            setup.system.mass,
            setup.damping,
            setup.stiffness,
            harmonics,
            mesh_frequency_Hz,
            speed_damping,
            speed_stiffness,
        )
    rate = 2j * np.pi * mesh_frequency_Hz * np.arange(harmonics.shape[0])
    q = harmonic_time_history(harmonics, np.zeros(1))[0]
    v = harmonic_time_history(harmonics * rate[:, None], np.zeros(1))[0]
    return q, setup.free_projector @ v


def steady_state_from(
    setup: ResponseSetup, mesh_frequency_Hz: float, q: np.ndarray, v: np.ndarray
) -> SteadyState:
    """The nonlinear integration at one mesh frequency from (q, q̇) at mesh phase 0."""
    return run_to_steady_state(
        _loaded(setup, mesh_frequency_Hz), q, v, mesh_frequency_Hz, setup.settings
    )


def nonlinear_point(setup: ResponseSetup, steady: SteadyState, f: float, sweep: str) -> PointData:
    """Metrics of a steady (or flagged) nonlinear response."""
    record = setup.settings.record_cycles
    return PointData(
        **point_metrics(setup, f, sweep, steady.q, steady.force_N, record),
        total_contact_loss=bool(steady.contact_loss_fraction > 0),
        contact_loss_fraction=steady.contact_loss_fraction,
        steady_state=steady.converged,
        periodicity_residual=steady.residual,
        period_cycles=steady.period_cycles,
        cycles=steady.cycles,
    )


def sweep_band(
    setup: ResponseSetup,
    frequencies_Hz: Sequence[float],
    sweep: str,
    detail_indices: set[int],
    start: str = "static",
    progress: Callable[[float, str], None] | None = None,
) -> tuple[list[PointData], list[dict[str, Any]]]:
    """Nonlinear sweep over ``frequencies_Hz`` in the given order, carrying the state.

    Every point starts from the state the previous one ended in, so the sweep stays on its
    branch; ``detail_indices`` (positions in ``frequencies_Hz``) also get
    :func:`response_detail`.
    """
    q, v = initial_state(setup, frequencies_Hz[0], start)
    points, details = [], []
    for index, f in enumerate(frequencies_Hz):
        steady = steady_state_from(setup, f, q, v)
        q, v = steady.q_end, steady.v_end
        points.append(nonlinear_point(setup, steady, f, sweep))
        if index in detail_indices:
            details.append(response_detail(setup, steady, f, sweep))
        if progress is not None:
            progress((index + 1) / len(frequencies_Hz), f"{sweep} {f:.1f} Hz")
    return points, details


def _histories(
    mesh: Any, q: np.ndarray, phases: np.ndarray
) -> tuple[dict[str, list[Any]], list[Any]]:
    states = [mesh.state(qi, float(p)) for qi, p in zip(q, phases)]
    history = {
        "phase": phases.tolist(),
        "k_m_N_per_m": [s.k_m_N_per_m for s in states],
        "k_t_Nm_per_rad": [s.k_t_Nm_per_rad for s in states],
        "c_bar_mm": [s.c_bar_m * 1e3 if s.k_m_N_per_m > 0 else None for s in states],
        "F_N": [s.F_N for s in states],
        "k_pt_Nm_per_rad": [s.k_pt for s in states],
        "k_gt_Nm_per_rad": [s.k_gt for s in states],
        "k_ct_Nm_per_rad": [s.k_ct for s in states],
    }
    return history, states


def contact_pattern(
    states: Sequence[Any], base_radius_pinion_m: float, face_width_m: float
) -> dict[str, Any]:
    """Largest segment load per length (N/mm) on a pinion roll-angle × face grid."""
    b = np.concatenate([s.b_m for s in states])
    c = np.concatenate([s.c_m for s in states])
    length = np.concatenate([s.length_m for s in states])
    force = np.concatenate([s.force_N for s in states])
    used = length > 0
    roll = np.degrees(b[used] / base_radius_pinion_m)
    load = force[used] / length[used] * 1e-3
    roll_edges = np.linspace(roll.min(), roll.max() + 1e-9, PATTERN_GRID[0] + 1)
    face_edges = np.linspace(
        -face_width_m / 2 * 1e3, face_width_m / 2 * 1e3 + 1e-9, PATTERN_GRID[1] + 1
    )
    i = np.clip(np.searchsorted(roll_edges, roll, side="right") - 1, 0, PATTERN_GRID[0] - 1)
    j = np.clip(
        np.searchsorted(face_edges, c[used] * 1e3, side="right") - 1, 0, PATTERN_GRID[1] - 1
    )
    grid = np.zeros(PATTERN_GRID)
    np.maximum.at(grid, (i, j), load)
    return {
        "roll_angle_pinion_deg": (0.5 * (roll_edges[1:] + roll_edges[:-1])).tolist(),
        "face_mm": (0.5 * (face_edges[1:] + face_edges[:-1])).tolist(),
        "load_N_per_mm": grid.tolist(),
    }


def response_detail(
    setup: ResponseSetup, steady: SteadyState, f: float, sweep: str
) -> dict[str, Any]:
    """Time histories, contact patterns and dynamic natural frequencies at one frequency."""
    system = setup.system
    samples = setup.settings.samples_per_cycle
    stride = max(1, steady.q.shape[0] // MAX_DETAIL_SAMPLES)
    phases = (np.arange(steady.q.shape[0]) / samples)[::stride]
    dynamic, states = _histories(system.mesh, steady.q[::stride], phases)
    static, static_states = _histories(system.mesh, system.cycle.q_static, system.cycle.positions)
    dynamic_matrix = np.mean(
        [system.mesh.secant_stiffness(qi, float(p)) for qi, p in zip(steady.q[::stride], phases)],
        axis=0,
    )
    dynamic_modes = modes_of_matrix(system, dynamic_matrix)
    radius, face = system.base_radius_pinion_m, system.face_width_m
    return {
        "mesh_frequency_Hz": f,
        "sweep": sweep,
        "static": static,
        "dynamic": dynamic,
        "contact_pattern": contact_pattern(states, radius, face),
        "static_contact_pattern": contact_pattern(static_states, radius, face),
        "natural_twist_frequency_Hz": role_frequency(setup.modes, "mesh-twist"),
        "natural_mesh_deflection_frequency_Hz": role_frequency(setup.modes, "mesh-deflection"),
        "dynamic_twist_frequency_Hz": role_frequency(dynamic_modes, "mesh-twist"),
        "dynamic_mesh_deflection_frequency_Hz": role_frequency(dynamic_modes, "mesh-deflection"),
        "dynamic_twist_model_frequency_Hz": twist_model_of(
            system.mass, dynamic_matrix, system.bearings
        ).twist_frequency_Hz,
    }
