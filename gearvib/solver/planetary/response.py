"""Steady-state response of the Chapter 5 planetary model to phased periodic mesh excitation.

The first, linear step of Section 7.2.3, and the dynamic verification of the Chapter 6 rules that
Section 7.2.4 (item 2) asks for. The equations of motion are those of Eq. (5.15) at Ω_c = 0 with
viscous damping and a transmission-error excitation:

    M q̈ + C q̇ + K q = f(t),    f(t) = Σ_j k_j e_j(t) w_jᵀ,

with K from the energy of Eq. (5.1) (``planetary_stiffness``), M of Eq. (5.17), and
C = M Φ diag(2ζω_r) Φᵀ M modal damping (``modal_damping``). Mesh j (the sun-planet or
ring-planet mesh of planet i) has the deflection row w_j of Eqs. (5.11)–(5.12) and the spring
energy ½ k_j (w_j q − e_j(t))², so its displacement excitation e_j (a static transmission error
along the line of action) enters as the force k_j e_j w_jᵀ. Tilting springs γ_j are not excited.

Excitation. One waveform e(τ) per mesh type over a mesh cycle τ ∈ [0, 1): by default the
fixed-load static transmission error of the contact-line model of ``planetary_mesh_waveform``,

    e(τ) = (F̄ / k) · (L̄ / L(τ) − ⟨L̄ / L⟩),

the mean normal load F̄ over a mesh stiffness k L(τ)/L̄ that follows the total contact length
L(τ); or a user waveform. Planet i's meshes run at τ + φ_i, with the Chapter 6 mesh phases
φ_i = Z_s(α_i − α_1)/2π (sun-planet) and −Z_r(α_i − α_1)/2π (ring-planet) cycles
(``phasing_rules``). With e(τ) = Re Σ_p E_p e^{j2πpτ}, the p-th harmonic is

    F_p = Σ_j k_j E_p^{(j)} e^{j2πpφ_j} w_jᵀ,
    (K − (pω)² M + j pω C) Q_p = F_p,    q(t) = Re Σ_p Q_p e^{jpωt},

ω = 2π f_mesh, solved directly for every mesh frequency and harmonic p = 1 … P.

Outputs. Central-member motion amplitudes (tilt √(|φ|²+|θ|²), rotation |β|, translation
√(|x|²+|y|²), axial |z|); the dynamic net loads on sun, ring and carrier as the generalized force
−Σ_s k_s (r_s Q − e_s) r_s on the member's six coordinates (moments about its mass centre, in
{E}), summed over its ground bearings ("bearing" loads) or over the springs that join it to the
planets — meshes for sun and ring, planet bearings for the carrier ("planet" loads); grouped as
radial force √(|F_x|²+|F_y|²), tilting moment √(|M_φ|²+|M_θ|²), axial thrust |F_z|, torque |M_β|;
and modal participation η_p = Φᵀ M Q_p over the classified modes (``mode_classification``), as
√(Σ|η_r|²) per mode type (kg^½·m).

A load's relative level is its amplitude over the sum, over planets, of each planet's own
planet-load vector amplitude on that member (force or moment): 1 when all planets add up, 0 when
they cancel — the dynamic counterpart of ``phasing_verification``.
"""

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from gearvib.solver.planetary.mass import body_mass_diagonal
from gearvib.solver.planetary.mesh_waveform import MeshGeometry, contact_lines, waveform_harmonics
from gearvib.solver.planetary.mode_classification import ClassifiedModes, classify_modes
from gearvib.solver.planetary.model import BODY_NAMES_CENTRAL, PlanetaryModel
from gearvib.solver.planetary.modes import ModalSolution, planetary_modes
from gearvib.solver.planetary.stiffness import Springs, planetary_springs
from gearvib.solver.vibration.modal_damping import modal_damping_matrix

LOAD_GROUPS = ("radial_force", "tilting_moment", "axial_thrust", "torque")
MOTION_GROUPS = ("tilt", "rotation", "translation", "axial")
LOAD_SOURCES = ("bearing", "planet")
Array = NDArray[np.float64]
CArray = NDArray[np.complex128]


@dataclass(frozen=True)
class ResponseSystem:
    """Matrices of M q̈ + C q̇ + K q = f and the springs, modes and mesh rows they come from.

    ``sun_mesh_rows`` / ``ring_mesh_rows`` index the δ row of each planet's sun-planet /
    ring-planet mesh in ``springs`` (planet order).
    """

    model: PlanetaryModel
    mass_diagonal: Array
    stiffness: Array
    damping: Array
    springs: Springs
    modes: ModalSolution
    classified: ClassifiedModes
    sun_mesh_rows: NDArray[np.int64]
    ring_mesh_rows: NDArray[np.int64]


def _first_rows(springs: Springs, labels: list[str]) -> NDArray[np.int64]:
    """Index of the first row of each element: the δ row of a mesh (``planetary_springs`` order)."""
    return np.array([springs.element.index(label) for label in labels], dtype=np.int64)


def response_system(model: PlanetaryModel, damping_ratio: float) -> ResponseSystem:
    """K, M, modal C (ratio ζ in every mode), and the classified modes of the set."""
    springs = planetary_springs(model)
    stiffness = springs.matrix()
    mass_diagonal = body_mass_diagonal(model)
    modes = planetary_modes(model)
    p = model.planet_count
    return ResponseSystem(
        model=model,
        mass_diagonal=mass_diagonal,
        stiffness=stiffness,
        damping=modal_damping_matrix(np.diag(mass_diagonal), stiffness, damping_ratio),
        springs=springs,
        modes=modes,
        classified=classify_modes(model, modes),
        sun_mesh_rows=_first_rows(springs, [f"sun-planet-{i + 1}" for i in range(p)]),
        ring_mesh_rows=_first_rows(springs, [f"ring-planet-{i + 1}" for i in range(p)]),
    )


def contact_transmission_error(geometry: MeshGeometry, k_N_per_m: float, samples: int) -> Array:
    """Fixed-load static transmission error e(τ) − ⟨e⟩ over one mesh cycle, m.

    e = F̄ / (k L(τ)/L̄): the mean normal load over a stiffness following the contact length.
    Raises ``ValueError`` when the contact length vanishes somewhere in the cycle.
    """
    total = contact_lines(geometry, np.arange(samples) / samples)[0]
    if total.min() <= 0:
        raise ValueError("the contact length vanishes during the mesh cycle (contact ratio < 1)")
    compliance = total.mean() / total
    return np.asarray(geometry.mean_normal_force_N / k_N_per_m * (compliance - compliance.mean()))


def excitation_harmonics(samples_m: Array, harmonic_count: int) -> CArray:
    """E_p, p = 1 … P, of e(τ) sampled at τ = 0, 1/M, …: e = Re Σ E_p e^{j2πpτ}, m."""
    return waveform_harmonics(np.asarray(samples_m, dtype=float)[:, None], harmonic_count)[1:, 0]


def spring_excitation(
    system: ResponseSystem,
    sun_harmonics_m: CArray,
    ring_harmonics_m: CArray,
    sun_phases_cycles: Array,
    ring_phases_cycles: Array,
    sun_scale: Array | None = None,
    ring_scale: Array | None = None,
) -> CArray:
    """e_s per harmonic and spring, (P, springs): phased E_p on the mesh δ rows, 0 elsewhere.

    ``sun_scale`` / ``ring_scale`` (per planet, default 1) multiply each planet's waveform, e.g.
    k̄/k_i for a fixed-load error on mistuned meshes.
    """
    p = np.arange(1, sun_harmonics_m.size + 1)[:, None]
    count = system.model.planet_count
    sun_scale = np.ones(count) if sun_scale is None else sun_scale
    ring_scale = np.ones(count) if ring_scale is None else ring_scale
    out = np.zeros((p.size, system.springs.stiffness.size), dtype=complex)
    out[:, system.sun_mesh_rows] = (
        sun_harmonics_m[:, None] * sun_scale * np.exp(2j * np.pi * p * sun_phases_cycles)
    )
    out[:, system.ring_mesh_rows] = (
        ring_harmonics_m[:, None] * ring_scale * np.exp(2j * np.pi * p * ring_phases_cycles)
    )
    return out


def force_harmonics(system: ResponseSystem, excitation: CArray) -> CArray:
    """F_p = Σ_s k_s e_s,p r_s, (P, n)."""
    return np.asarray((system.springs.stiffness * excitation) @ system.springs.rows)


def harmonic_response(system: ResponseSystem, forces: CArray, mesh_frequencies_Hz: Array) -> CArray:
    """Q_p for every mesh frequency and harmonic, (frequencies, P, n): one direct solve of
    (K − Ω²M + jΩC) Q = F each, in mass-weighted coordinates M^{1/2} q.

    Round-off: the symmetry-cancelled components come out near 1e-11–1e-9 of the surviving ones
    for Table 5.1-like sets. The floor is set by the round-off asymmetry of the assembled K and F
    (planet angles in floating point) amplified by the set's stiffness spread; equilibrating the
    solve differently or modal superposition does not lower it (modal superposition raises it).
    """
    p = np.arange(1, forces.shape[0] + 1)
    omega = 2 * np.pi * np.asarray(mesh_frequencies_Hz)[:, None] * p[None, :]
    w = 1 / np.sqrt(system.mass_diagonal)
    stiffness = system.stiffness * w[:, None] * w[None, :]
    damping = system.damping * w[:, None] * w[None, :]
    dynamic = (
        stiffness[None, None]
        - (omega**2)[..., None, None] * np.eye(w.size)[None, None]
        + 1j * omega[..., None, None] * damping[None, None]
    )
    rhs = np.broadcast_to(forces * w, omega.shape + forces.shape[1:])[..., None]
    return np.asarray(np.linalg.solve(dynamic, rhs)[..., 0] * w)


def motion_groups(response: CArray, member: int) -> Array:
    """(…, 4) tilt (rad), rotation (rad), translation (m), axial (m) amplitudes of a member."""
    q = np.abs(response[..., 6 * member : 6 * member + 6])
    return np.stack(
        [np.hypot(q[..., 0], q[..., 1]), q[..., 2], np.hypot(q[..., 3], q[..., 4]), q[..., 5]],
        axis=-1,
    )


def load_groups(load: CArray) -> Array:
    """(…, 6) generalized force in (φ, θ, β, x, y, z) order → (…, 4) radial force, tilting moment,
    axial thrust, torque amplitudes (N, N·m)."""
    a = np.abs(load)
    return np.stack(
        [np.hypot(a[..., 3], a[..., 4]), np.hypot(a[..., 0], a[..., 1]), a[..., 5], a[..., 2]],
        axis=-1,
    )


def _element_groups(system: ResponseSystem, member: int) -> tuple[list[int], list[list[int]]]:
    """Spring indices of the member's ground bearings, and of its links to each planet."""
    name = BODY_NAMES_CENTRAL[member]
    element = system.springs.element
    bearing = [s for s, e in enumerate(element) if e.startswith(f"{name}-bearing-")]
    planets = [
        [
            s
            for s, e in enumerate(element)
            if (
                e.startswith(f"planet-{i + 1}-bearing-")
                if name == "carrier"
                else e == f"{name}-planet-{i + 1}"
            )
        ]
        for i in range(system.model.planet_count)
    ]
    return bearing, planets


@dataclass(frozen=True)
class MemberLoads:
    """Dynamic loads on one central member, (frequencies, P, 6) complex generalized forces in
    (φ, θ, β, x, y, z) order, and ``planet_scale`` (frequencies, P, 2): Σ_i of planet i's own
    planet-load force and moment vector amplitudes."""

    bearing: CArray
    planet: CArray
    planet_scale: Array


def member_loads(
    system: ResponseSystem, response: CArray, excitation: CArray, member: int
) -> MemberLoads:
    """Generalized forces −Σ_s k_s (r_s Q − e_s) r_s on ``member`` (see module docstring)."""
    rows = system.springs.rows[:, 6 * member : 6 * member + 6]
    tension = system.springs.stiffness * (response @ system.springs.rows.T - excitation[None])
    bearing, planets = _element_groups(system, member)
    each = np.stack([-(tension[..., s] @ rows[s]) for s in planets], axis=0)
    scale = np.stack(
        [
            np.linalg.norm(each[..., 3:], axis=-1).sum(axis=0),
            np.linalg.norm(each[..., :3], axis=-1).sum(axis=0),
        ],
        axis=-1,
    )
    return MemberLoads(
        bearing=-(tension[..., bearing] @ rows[bearing]),
        planet=each.sum(axis=0),
        planet_scale=scale,
    )


def relative_levels(loads: CArray, planet_scale: Array) -> Array:
    """(…, 4) load groups over the planets' summed force (radial, thrust) or moment scale."""
    groups = load_groups(loads)
    scale = planet_scale[..., [0, 1, 0, 1]]
    return np.divide(groups, scale, out=np.zeros_like(groups), where=scale > 0)


def member_levels(loads: list[MemberLoads], row: int) -> Array:
    """Relative load levels of every member at harmonic
    ``row``: (frequencies, members, sources, 4)."""
    return np.stack(
        [
            np.stack(
                [
                    relative_levels(getattr(m, s)[:, row], m.planet_scale[:, row])
                    for s in LOAD_SOURCES
                ],
                axis=1,
            )
            for m in loads
        ],
        axis=1,
    )


def modal_participation(system: ResponseSystem, response: CArray) -> dict[str, Array]:
    """√(Σ|η_r|²) over the modes of each type present, η = Φᵀ M Q, (frequencies, P) each."""
    eta = response @ (system.classified.shapes * system.mass_diagonal[:, None])
    types = np.array(system.classified.types)
    return {
        t: np.sqrt((np.abs(eta[..., types == t]) ** 2).sum(axis=-1)) for t in dict.fromkeys(types)
    }


@dataclass(frozen=True)
class ResponsePeak:
    """A local maximum of the response at harmonic p and the natural frequency nearest p·f."""

    mesh_frequency_Hz: float
    response_frequency_Hz: float
    mode_index: int | None
    mode_frequency_Hz: float | None
    mode_type: str | None


def response_peaks(
    mesh_frequencies_Hz: Array,
    amplitude: Array,
    harmonic: int,
    mode_frequencies_Hz: Array,
    mode_types: tuple[str, ...],
    excitable: tuple[str, ...],
) -> list[ResponsePeak]:
    """Interior local maxima of ``amplitude`` over the grid, each with the nearest natural
    frequency of an ``excitable`` type (compared at the response frequency p·f)."""
    peaks = []
    candidates = np.array([t in excitable for t in mode_types]) & (mode_frequencies_Hz > 0)
    interior = (
        np.flatnonzero((amplitude[1:-1] > amplitude[:-2]) & (amplitude[1:-1] >= amplitude[2:])) + 1
    )
    for k in interior:
        f = float(mesh_frequencies_Hz[k]) * harmonic
        index = None
        if candidates.any():
            pool = np.flatnonzero(candidates)
            index = int(pool[np.argmin(np.abs(mode_frequencies_Hz[pool] - f))])
        peaks.append(
            ResponsePeak(
                mesh_frequency_Hz=float(mesh_frequencies_Hz[k]),
                response_frequency_Hz=f,
                mode_index=index,
                mode_frequency_Hz=None if index is None else float(mode_frequencies_Hz[index]),
                mode_type=None if index is None else mode_types[index],
            )
        )
    return peaks


CANCELLED_LEVEL = 1e-8
"""Cancelled loads must stay below this fraction of the surviving ones (round-off floor, see
:func:`harmonic_response`)."""
OFFERED_LEVEL = 1e-6


def cancellation_ratio(relative: Array, vanishing: NDArray[np.bool_]) -> Array:
    """Per frequency: the largest cancelled relative level over the largest surviving one.

    ``relative`` (frequencies, members, sources, 4) relative levels; ``vanishing`` (members, 4)
    what the rules cancel. Where nothing survives the reference is 1 (full addition).
    """
    mask = np.broadcast_to(vanishing[:, None, :], relative.shape[1:])
    cancelled = np.where(mask, relative, 0.0).reshape(relative.shape[0], -1).max(axis=1)
    surviving = np.where(mask, 0.0, relative).reshape(relative.shape[0], -1).max(axis=1)
    reference = surviving if (~mask).any() else np.ones_like(surviving)
    return np.divide(cancelled, reference, out=np.full_like(cancelled, np.inf), where=reference > 0)
