"""The 2p contact-line meshes of a planetary set given by its gears, coupled to its coordinates.

Mesh j (sun-planet or ring-planet of planet i) is the Chapter 2 gear pair of
:mod:`gearvib.solver.planetary.gear_design`. Its segment deflections (Eq. 2.1) depend on the pair's
12 coordinates only through two combinations, because A_p,i + A_g,i = (e_g − e_p) cos ψ + B sin ψ
is the same for every segment (Eq. 2.2):

    δ_i = d − (A_p,i − Ā_p) t + h_i,

with d the approach at the centre of stiffness (the pitch-line point of arm Ā_p, where the mean
mesh matrix has no d–t coupling, :mod:`gearvib.solver.planetary.mesh_stiffness`) and t the relative
tilt θ_p − θ_g. The planetary model measures the same two quantities with the rows it builds its
k and κ springs from: d = δ_j q (Eqs. 5.11, 5.12 as read in docs/readings.md#r5-5) and
t = s_j γ_j q (Eqs. 5.13, 5.14). The sign s_j matches the face direction: the planet frame's axial
coordinate is z = −σ c̄ of the pair's face coordinate (σ = +1 for a right-hand sun,
:mod:`gearvib.solver.planetary.pair_waveform`), and a relative tilt γ moves the deflection at z by
−(z − c) cos ψ γ on the sun-planet mesh and +(z − c) cos ψ γ on the ring-planet mesh, so
s_j = −σ (sun-planet) and +σ (ring-planet).

The pair kernel is evaluated at the pair coordinates q̂ with q̂_θp = t and q̂_xg = (d + Ā_p t)/cos ψ
(all others 0), which give exactly that rigid approach and tilt. Its generalized force ĝ returns
F = ĝ_xg / cos ψ = ∂V/∂d and M = ĝ_θp + Ā_p F = ∂V/∂t, and the mesh acts on the planetary
coordinates with F δ_jᵀ + M s_j γ_jᵀ (the transpose of the same map, so the mesh energy is kept).
Linearised with the mesh-cycle mean tangent matrix this is k δ_jᵀ δ_j + κ γ_jᵀ γ_j: the linear
model's mesh springs of Eq. (5.1) when it is built from the tangent means.

A mesh whose planetary spring κ_m and centre c_m were given apart from its contact-line model (a
planet override; the model's own mean springs κ_o, c_o in ``pattern_springs``): the rows measure
d at c_m while the pair is evaluated with the arm Ā_p of its own centre c_o, which moves the
contact pattern so that its centre of stiffness sits at c_m, and Δκ = κ_m − κ_o adds Δκ t to M
(a linear tilting spring in parallel, kept through contact loss). The mean tangent matrix of
the mesh is then k δ_jᵀ δ_j + κ_m γ_jᵀ γ_j about c_m, the model's spring.

Phases (Chapter 6): mesh j runs at mesh position τ + φ_j, φ_j given by the caller
(:func:`gearvib.solver.phasing.nonlinear_rules.set_mesh_phases`: sun-planet Z_s(α_i − α_1)/2π,
ring-planet −Z_r(α_i − α_1)/2π cycles). Units SI.
"""

from collections.abc import Mapping
from dataclasses import dataclass
from math import cos, sin, tan

import numpy as np

from gearvib.solver.mesh.force import PairMesh
from gearvib.solver.planetary.gear_design import GearSet, SetMesh
from gearvib.solver.planetary.gear_meshes import MESH_NAMES
from gearvib.solver.planetary.mesh_stiffness import MeshSpring
from gearvib.solver.planetary.model import PlanetaryModel
from gearvib.solver.planetary.stiffness import planetary_springs

COUPLED_DOFS = 12
"""Non-zero entries of a mesh row: the six coordinates of the central member and of the planet."""


@dataclass(frozen=True)
class MeshCouplings:
    """The 2p meshes, sun-planet meshes first (planet order), then ring-planet.

    ``dofs`` (2p, 12) the planetary coordinates a mesh touches, ``delta`` and ``tilt`` (2p, 12)
    the entries of δ_j and s_j γ_j on them (m, rad per unit coordinate); ``arm_m`` Ā_p of the
    model's centre of stiffness c (in the pair's face coordinate σ c); ``cos_psi`` cos ψ of each
    pair; ``phases_cycles`` φ_j; ``stiffness`` (2p, 2) the model's k (N/m) and κ (N·m/rad), the
    mean tangent ones when the set's ``mesh_model.stiffness`` is ``tangent``;
    ``tilt_correction`` Δκ_j (N·m/rad, 0 unless given apart, module docstring); ``pairs`` the
    gear-pair meshes (kernel arguments).
    """

    labels: tuple[str, ...]
    dofs: np.ndarray
    delta: np.ndarray
    tilt: np.ndarray
    arm_m: np.ndarray
    cos_psi: np.ndarray
    phases_cycles: np.ndarray
    stiffness: np.ndarray
    tilt_correction: np.ndarray
    pairs: tuple[PairMesh, ...]

    @property
    def count(self) -> int:
        return len(self.labels)

    def dense_rows(self, dof_count: int) -> tuple[np.ndarray, np.ndarray]:
        """δ_j and s_j γ_j as dense (2p, n) rows."""
        delta = np.zeros((self.count, dof_count))
        tilt = np.zeros((self.count, dof_count))
        for j in range(self.count):
            delta[j, self.dofs[j]] = self.delta[j]
            tilt[j, self.dofs[j]] = self.tilt[j]
        return delta, tilt

    def frozen_matrix(self, dof_count: int) -> np.ndarray:
        """Σ_j k_j δ_jᵀ δ_j + κ_j γ_jᵀ γ_j: the meshes' springs of the linear model (Eq. 5.1)."""
        delta, tilt = self.dense_rows(dof_count)
        k, kappa = self.stiffness[:, 0], self.stiffness[:, 1]
        return (delta.T * k) @ delta + (tilt.T * kappa) @ tilt


def pitch_arm_m(pair: PairMesh, center_m: float) -> float:
    """Ā_p = (c − e_p) cos ψ + b_w sin ψ, b_w = r_bp tan Φ: the arm of the centre of stiffness."""
    psi = pair.frame.base_helix_angle_rad
    pitch_b = pair.frame.base_radius_pinion_m * tan(pair.geometry.operating_pressure_angle_rad)
    return (center_m - pair.frame.mass_centre_pinion_m) * cos(psi) + pitch_b * sin(psi)


def _coupled(row: np.ndarray) -> np.ndarray:
    dofs = np.flatnonzero(np.any(row != 0.0, axis=0))
    if dofs.size > COUPLED_DOFS:
        raise ValueError("a mesh row couples more than two bodies")
    return np.concatenate([dofs, np.setdiff1d(np.arange(row.shape[1]), dofs)[: 12 - dofs.size]])


def mesh_couplings(
    gears: GearSet,
    model: PlanetaryModel,
    segments_per_line: int,
    phases_cycles: np.ndarray,
    pattern_springs: Mapping[str, MeshSpring] | None = None,
) -> MeshCouplings:
    """Couplings of every mesh of ``gears`` to the coordinates of ``model`` (its SI model), the
    meshes at phases ``phases_cycles`` (φ_j, sun-planet meshes first); ``pattern_springs`` by
    label (``sun-planet-2``): the own mean springs of meshes given apart (module docstring)."""
    springs = planetary_springs(model)
    sigma = _axial_sign(gears)
    own_springs = pattern_springs or {}
    labels, dofs, delta, tilt, arms, cosines, stiffness, pairs = [], [], [], [], [], [], [], []
    corrections = []
    cache: dict[int, PairMesh] = {}
    for name in MESH_NAMES:
        sign = -sigma if name == "sun-planet" else sigma
        for planet in range(1, model.planet_count + 1):
            label = f"{name}-{planet}"
            first = springs.element.index(label)
            rows = springs.rows[first : first + 2]
            chosen = _coupled(rows)
            set_mesh: SetMesh = gears.mesh(name, planet)
            pair = cache.setdefault(
                id(set_mesh.pair), PairMesh.from_design(set_mesh.pair, segments_per_line)
            )
            spring = (model.sun_meshes if name == "sun-planet" else model.ring_meshes)[planet - 1]
            own = own_springs.get(label)
            labels.append(label)
            dofs.append(chosen)
            delta.append(rows[0, chosen])
            tilt.append(sign * rows[1, chosen])
            arms.append(pitch_arm_m(pair, sigma * spring.center_m if own is None else own.center_m))
            corrections.append(0.0 if own is None else spring.kappa - own.kappa_Nm_per_rad)
            cosines.append(cos(pair.frame.base_helix_angle_rad))
            stiffness.append((spring.k, spring.kappa))
            pairs.append(pair)
    return MeshCouplings(
        labels=tuple(labels),
        dofs=np.array(dofs, dtype=np.int64),
        delta=np.array(delta),
        tilt=np.array(tilt),
        arm_m=np.array(arms),
        cos_psi=np.array(cosines),
        phases_cycles=np.asarray(phases_cycles, dtype=float),
        stiffness=np.array(stiffness),
        tilt_correction=np.array(corrections),
        pairs=tuple(pairs),
    )


def _axial_sign(gears: GearSet) -> float:
    """σ: +1 when the pairs are built as given (right-hand sun), −1 when mirrored."""
    helix = gears.design.sun_planet_mesh.base_helix_angle_deg
    return 1.0 if helix >= 0 else -1.0
