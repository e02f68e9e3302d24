"""Natural modes of a gear pair and their modal strain energy (Section 3.3.4, Fig. 3.5).

The eigenproblem is (K_m + B) φ = ω² M φ with K_m the mesh-cycle mean of the mesh stiffness at
the operating torque: the secant matrix of Eq. (2.9) (the dissertation's choice) or the tangent
∂g/∂q of the Eq. (2.30) mesh force, which is what small vibrations about the static solution
see (docs/readings.md#r3-2: the secant matrix underestimates the twist stiffness).

Strain energy of a mass-normalised mode (total ½ω²) is split into every bearing component
(signed by the direction of the bearing deflection, so that translation and twisting of a
body are told apart) and into the equivalent springs k_m and k_t of Eq. (2.18). From
K_mesh = k_m w wᵀ + k_t g gᵀ (w the deflection row at the centre of stiffness, g = e_θp − e_θg)
the k_t part is ½ k_t γ² with k_t = K₂₂ − K₂₃²/K₃₃ (Eqs. 2.22, 2.24), and the k_m part is the rest
of ½ φᵀ K_mesh φ. The mesh-deflection mode is the one with the largest k_m share, the
mesh-twist mode the other one with the largest k_t share.
"""

from dataclasses import dataclass

import numpy as np
from scipy.linalg import eigh

from gearvib.solver.pair.system import PairSystem, Stiffness

RIGID_FREQUENCY_HZ = 1.0
"""Modes below this frequency are rigid-body modes (the stiffness scale of a gear pair puts
every constrained mode far above it)."""


@dataclass(frozen=True)
class BearingEnergy:
    """Signed strain-energy shares of one bearing: x, y, z translation and φ, θ, β rotation."""

    body: str
    index: int
    position_mm: float
    shares: np.ndarray


@dataclass(frozen=True)
class PairMode:
    """One natural mode: frequency, mass-normalised shape and its strain-energy distribution."""

    frequency_Hz: float
    shape: np.ndarray
    bearing_energy: tuple[BearingEnergy, ...]
    k_m_share: float
    k_t_share: float
    role: str | None


def driveline_rotation(system: PairSystem) -> np.ndarray:
    """Unit rigid rotation of both gears that leaves the mesh undeflected: r_p βp = −r_g βg."""
    row = system.dte_row
    mode = np.zeros(12)
    mode[2], mode[8] = row[8], -row[2]
    return mode / np.linalg.norm(mode)


def _rotation_is_free(system: PairSystem) -> bool:
    rotation = driveline_rotation(system)
    return bool(rotation @ system.bearings @ rotation <= 1e-9 * np.trace(system.bearings))


def free_motion_projector(system: PairSystem) -> np.ndarray:
    """P = I − u uᵀM / (uᵀMu) removing the driveline rotation u when the bearings leave it free."""
    if not _rotation_is_free(system):
        return np.eye(12)
    rotation = driveline_rotation(system)
    weights = system.mass @ rotation
    return np.eye(12) - np.outer(rotation, weights) / (weights @ rotation)


def natural_modes(
    stiffness: np.ndarray, mass: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Frequencies (Hz), mass-normalised shapes (columns) and the rigid-body mask of (K, M)."""
    eigenvalues, shapes = eigh(stiffness, mass)
    frequencies = np.sqrt(np.clip(eigenvalues, 0.0, None)) / (2 * np.pi)
    return frequencies, shapes, frequencies < RIGID_FREQUENCY_HZ


def unconstrained_modes(system: PairSystem, remove_driveline_rotation: bool) -> np.ndarray:
    """Rigid-body shapes (columns) of K_m + B left after removing the driveline rotation."""
    stiffness = system.cycle.secant + system.bearings
    _, shapes, rigid = natural_modes(stiffness, system.mass)
    free = shapes[:, rigid]
    if remove_driveline_rotation and _rotation_is_free(system) and free.shape[1]:
        rotation = driveline_rotation(system)
        weights = system.mass @ rotation
        free = free - np.outer(rotation, weights @ free) / (weights @ rotation)
        scale = np.linalg.norm(shapes[:, rigid], axis=0).max()
        basis, singular, _ = np.linalg.svd(free, full_matrices=False)
        free = basis[:, singular > 1e-6 * scale]
    return free


def twist_spring(mesh_matrix: np.ndarray) -> float:
    """Spread-twist stiffness k_t = K₂₂ − K₂₃²/K₃₃ of a mesh matrix (Eqs. 2.22, 2.24), N·m/rad."""
    if mesh_matrix[2, 2] <= 0:
        return 0.0
    return float(mesh_matrix[1, 1] - mesh_matrix[1, 2] ** 2 / mesh_matrix[2, 2])


def mesh_stiffness_of(mesh_matrix: np.ndarray, system: PairSystem) -> float:
    """Mesh stiffness k_m = K₃₃ / (DTE row)₃² of a mesh matrix in the pair's DOFs, N/m."""
    return float(mesh_matrix[2, 2] / system.dte_row[2] ** 2)


def display_scale(shape: np.ndarray, system: PairSystem) -> float:
    """Factor that makes the largest mesh (DTE) or bearing displacement of ``shape`` 1 mm."""
    rows = np.vstack([system.dte_row] + [b.rows[:3] for b in system.bearing_rows])
    return float(1e-3 / np.abs(rows @ shape).max())


def _oriented(shape: np.ndarray, system: PairSystem) -> np.ndarray:
    """Sign convention: the largest bearing-deflection or DTE component is positive."""
    rows = np.vstack([system.dte_row] + [b.rows[:3] for b in system.bearing_rows])
    deflections = rows @ shape
    return shape if deflections[np.argmax(np.abs(deflections))] >= 0 else -shape


def _energies(
    system: PairSystem, mesh_matrix: np.ndarray, shape: np.ndarray
) -> tuple[tuple[BearingEnergy, ...], float, float]:
    total = 0.5 * shape @ (mesh_matrix + system.bearings) @ shape
    bearing = []
    for rows in system.bearing_rows:
        deflection = rows.rows @ shape
        signed = 0.5 * rows.stiffness * deflection * np.abs(deflection)
        bearing.append(BearingEnergy(rows.body, rows.index, rows.position_mm, signed / total))
    twist = shape[1] - shape[7]
    k_t_energy = 0.5 * twist_spring(mesh_matrix) * twist**2
    k_m_energy = 0.5 * shape @ mesh_matrix @ shape - k_t_energy
    return tuple(bearing), float(k_m_energy / total), float(k_t_energy / total)


def modes_of_matrix(
    system: PairSystem, mesh_matrix: np.ndarray, remove_driveline_rotation: bool = True
) -> list[PairMode]:
    """Natural modes of (mesh_matrix + B, M), ascending, with energies and roles.

    Rigid-body modes are dropped when ``remove_driveline_rotation`` (the only rigid-body mode a
    valid design may have is the driveline rotation; see :func:`unconstrained_modes`).
    """
    frequencies, shapes, rigid = natural_modes(mesh_matrix + system.bearings, system.mass)
    keep = ~rigid if remove_driveline_rotation else np.ones_like(rigid)
    found = []
    for frequency, shape in zip(frequencies[keep], shapes[:, keep].T):
        shape = _oriented(shape, system)
        bearing, k_m_share, k_t_share = (
            _energies(system, mesh_matrix, shape)
            if frequency >= RIGID_FREQUENCY_HZ
            else ((), 0.0, 0.0)
        )
        found.append(PairMode(float(frequency), shape, bearing, k_m_share, k_t_share, None))
    return _with_roles(found)


def pair_modes(
    system: PairSystem, stiffness: Stiffness = "secant", remove_driveline_rotation: bool = True
) -> list[PairMode]:
    """Modes of (K_m + B, M) with K_m the cycle-mean secant or tangent mesh matrix."""
    return modes_of_matrix(
        system, system.cycle.mean_stiffness(stiffness), remove_driveline_rotation
    )


def _with_roles(modes: list[PairMode]) -> list[PairMode]:
    if not modes:
        return modes
    deflection = int(np.argmax([m.k_m_share for m in modes]))
    twist_shares = [-1.0 if i == deflection else m.k_t_share for i, m in enumerate(modes)]
    twist = int(np.argmax(twist_shares))
    roles = {deflection: "mesh-deflection"}
    if twist_shares[twist] > 0:
        roles[twist] = "mesh-twist"
    return [
        PairMode(m.frequency_Hz, m.shape, m.bearing_energy, m.k_m_share, m.k_t_share, roles.get(i))
        for i, m in enumerate(modes)
    ]


def role_frequency(modes: list[PairMode], role: str) -> float | None:
    """Frequency of the mode with ``role``, Hz, or None."""
    return next((m.frequency_Hz for m in modes if m.role == role), None)
