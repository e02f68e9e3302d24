"""Planet mesh phasing rules per harmonic, Sections 6.2–6.3 (Tables 6.1 and 6.2).

The p-th harmonic of the mesh loads at planet i equals that of planet 1 advanced by the mesh
phase pφ_i (Eq. 6.13) and turned by the planet position α_i (Eq. 6.5). Summing over planets
(Eq. 6.15), the in-plane components (radial force, tilting moment) of the net load on a central
member scale with Σ e^{j(pφ_i ± α_i)}, the axial ones (thrust, torque) with Σ e^{jpφ_i}.

Mesh phases, in mesh cycles relative to planet 1, are φ_i = Z_s(α_i − α_1)/2π for the
sun-planet meshes and −Z_r(α_i − α_1)/2π for the ring-planet meshes (the ring turns the other
way relative to the carrier); they agree modulo one cycle exactly when the set is assemblable.
The integer k of Eq. (6.10) (equal spacing, k = mod(pZ_s, N)) or Eq. (6.11) (otherwise,
k = pZ_s) names the category. Which loads vanish is decided by the exponential sums, which for
equal spacing reproduce Table 6.1 and for diametrically opposed planets Table 6.2, and which
also cover arbitrary spacing.
"""

from dataclasses import astuple, dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from gearvib.solver.planetary.assembly import SpacingPattern, relative_fractions, spacing_pattern

Category = Literal["in-phase", "sequential-phase", "counter-phase", "out-of-phase"]
PlanetRelation = Literal["identical", "rotated", "multiples"]
ModeType = Literal["rotational-axial", "translational-tilting", "planet"]
Member = Literal["sun", "ring", "carrier"]
MEMBERS: tuple[Member, ...] = ("sun", "ring", "carrier")
SUM_TOLERANCE = 1e-8

_EQUATIONS = {
    ("equal", "in-phase"): "Eqs. (6.18)-(6.19)",
    ("equal", "sequential-phase"): "Eqs. (6.21)-(6.22)",
    ("equal", "counter-phase"): "Eqs. (6.24), (6.26)",
    ("diametrically-opposed", "in-phase"): "Eqs. (6.27)-(6.28)",
    ("diametrically-opposed", "out-of-phase"): "Eqs. (6.29)-(6.30)",
}


@dataclass(frozen=True)
class MemberLoads:
    """Which net load groups on one central member vanish at a harmonic (Eq. 6.15).

    Radial force and tilting moment share one condition, thrust and torque the other.
    """

    radial_force: bool
    tilting_moment: bool
    axial_thrust: bool
    torque: bool


@dataclass(frozen=True)
class HarmonicPhasing:
    """The phasing of harmonic p of the mesh frequency.

    ``planet_multipliers_deg`` are arg w_i of Eq. (6.26), w_i = e^{jpφ_i}: planet i's loads at
    this harmonic are planet 1's advanced by that angle (and turned by α_i into B¹).
    """

    harmonic: int
    k: int
    category: Category
    k_ring: int
    ring_category: Category
    equations: str
    vanishing: dict[Member, MemberLoads]
    planet_relation: PlanetRelation
    planet_multipliers_deg: tuple[float, ...]
    mode_types: tuple[ModeType, ...]


def vanishing_mask(harmonic: HarmonicPhasing) -> NDArray[np.bool_]:
    """(members, load groups) of which net loads cancel at ``harmonic``: members in
    :data:`MEMBERS` order, groups in :class:`MemberLoads` field order (radial force, tilting
    moment, axial thrust, torque)."""
    return np.array([astuple(harmonic.vanishing[h]) for h in MEMBERS])


@dataclass(frozen=True)
class PlanetPhase:
    """Planet position and fundamental mesh phases (cycles in [0, 1)) relative to planet 1."""

    planet: int
    angle_deg: float
    sun_planet_phase_cycles: float
    ring_planet_phase_cycles: float


@dataclass(frozen=True)
class PhasingRules:
    """Mesh phases and per-harmonic rules of one planet arrangement."""

    spacing: SpacingPattern
    planets: tuple[PlanetPhase, ...]
    harmonics: tuple[HarmonicPhasing, ...]


def fundamental_mesh_phases(
    teeth: int, fractions: NDArray[np.float64], pattern: SpacingPattern, sign: int
) -> NDArray[np.float64]:
    """φ_i = sign·Z·(α_i − α_1)/2π modulo 1, exact integer arithmetic for equal spacing."""
    n = len(fractions)
    if pattern == "equal":
        slots = np.rint(fractions * n).astype(np.int64)
        return np.asarray(np.mod(sign * teeth * slots, n) / n)
    return np.asarray(np.mod(sign * teeth * fractions, 1.0))


def category_of(k: int, planet_count: int, pattern: SpacingPattern, phases: NDArray) -> Category:
    """Table 6.1 (equal), Table 6.2 (diametrically opposed), or all-phases-equal (general)."""
    if pattern == "equal":
        if k == 0:
            return "in-phase"
        return "sequential-phase" if k in (1, planet_count - 1) else "counter-phase"
    if pattern == "diametrically-opposed":
        return "in-phase" if k % 2 == 0 else "out-of-phase"
    return "in-phase" if np.all(_cyclic_gap(phases, 0.0) < SUM_TOLERANCE) else "out-of-phase"


def _cyclic_gap(a: NDArray[np.float64], b: NDArray[np.float64] | float) -> NDArray[np.float64]:
    d = np.mod(np.asarray(a) - b, 1.0)
    return np.minimum(d, 1.0 - d)


def _member_loads(in_plane: bool | np.bool_, axial: bool | np.bool_) -> MemberLoads:
    return MemberLoads(bool(in_plane), bool(in_plane), bool(axial), bool(axial))


def _vanishing_groups(
    harmonic_phases: NDArray[np.float64], fractions: NDArray[np.float64]
) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
    """(in-plane vanishes, axial vanishes) per harmonic from the sums of Eq. (6.15)."""
    n = len(fractions)
    w = np.exp(2j * np.pi * harmonic_phases)
    turn = np.exp(2j * np.pi * fractions)
    tol = SUM_TOLERANCE * n
    axial = np.abs(w.sum(axis=1)) < tol
    in_plane = (np.abs((w * turn).sum(axis=1)) < tol) & (np.abs((w / turn).sum(axis=1)) < tol)
    return in_plane, axial


def _planet_relation(
    harmonic_phases: NDArray[np.float64], fractions: NDArray[np.float64]
) -> PlanetRelation:
    if np.all(_cyclic_gap(harmonic_phases, 0.0) < SUM_TOLERANCE):
        return "identical"
    if np.all(_cyclic_gap(harmonic_phases, fractions) < SUM_TOLERANCE) or np.all(
        _cyclic_gap(harmonic_phases, -fractions) < SUM_TOLERANCE
    ):
        return "rotated"
    return "multiples"


def excitable_mode_types(loads: list[MemberLoads]) -> tuple[ModeType, ...]:
    """Mode types (Chapter 5) a harmonic can excite, from the net loads it leaves.

    Surviving thrust or torque drives rotational-axial modes, surviving radial force or tilting
    moment translational-tilting modes; with neither, only planet modes respond. For equal
    spacing this is in-phase → rotational-axial, sequential → translational-tilting,
    counter-phase → planet modes. Other spacings lack the cyclic symmetry behind the Chapter 5
    mode classes, so there the mapping is indicative.
    """
    types: list[ModeType] = []
    if any(not (m.axial_thrust and m.torque) for m in loads):
        types.append("rotational-axial")
    if any(not (m.radial_force and m.tilting_moment) for m in loads):
        types.append("translational-tilting")
    return tuple(types) or ("planet",)


def phasing_rules(
    sun_teeth: int, ring_teeth: int, angles_rad: NDArray[np.float64], harmonic_count: int
) -> PhasingRules:
    """Mesh phases and the rules of Tables 6.1/6.2 for harmonics p = 1 … P.

    Parameters
    ----------
    sun_teeth, ring_teeth
        Z_s and Z_r.
    angles_rad
        Planet positions α_i (rad); planet 1 defines the basis B¹.
    harmonic_count
        P, the number of mesh-frequency harmonics.
    """
    n = len(angles_rad)
    pattern = spacing_pattern(angles_rad)
    fractions = relative_fractions(angles_rad)
    if pattern == "equal":
        fractions = np.rint(fractions * n) / n
    sun_phase = fundamental_mesh_phases(sun_teeth, fractions, pattern, +1)
    ring_phase = fundamental_mesh_phases(ring_teeth, fractions, pattern, -1)
    p = np.arange(1, harmonic_count + 1)
    sun_p = np.mod(p[:, None] * sun_phase[None, :], 1.0)
    ring_p = np.mod(p[:, None] * ring_phase[None, :], 1.0)
    sun_plane, sun_axial = _vanishing_groups(sun_p, fractions)
    ring_plane, ring_axial = _vanishing_groups(ring_p, fractions)
    harmonics = []
    for row, harmonic in enumerate(p.tolist()):
        k = harmonic * sun_teeth % n if pattern == "equal" else harmonic * sun_teeth
        k_ring = -harmonic * ring_teeth % n if pattern == "equal" else -harmonic * ring_teeth
        category = category_of(k, n, pattern, sun_p[row])
        loads: dict[Member, MemberLoads] = {
            "sun": _member_loads(sun_plane[row], sun_axial[row]),
            "ring": _member_loads(ring_plane[row], ring_axial[row]),
            "carrier": _member_loads(
                sun_plane[row] and ring_plane[row], sun_axial[row] and ring_axial[row]
            ),
        }
        harmonics.append(
            HarmonicPhasing(
                harmonic=harmonic,
                k=int(k),
                category=category,
                k_ring=int(k_ring),
                ring_category=category_of(k_ring, n, pattern, ring_p[row]),
                equations=_EQUATIONS.get((pattern, category), "Eqs. (6.14)-(6.16)"),
                vanishing=loads,
                planet_relation=_planet_relation(sun_p[row], fractions),
                planet_multipliers_deg=tuple(float(v) for v in 360.0 * sun_p[row]),
                mode_types=excitable_mode_types(list(loads.values())),
            )
        )
    planets = tuple(
        PlanetPhase(
            planet=i + 1,
            angle_deg=float(np.degrees(angles_rad[i])),
            sun_planet_phase_cycles=float(sun_phase[i]),
            ring_planet_phase_cycles=float(ring_phase[i]),
        )
        for i in range(n)
    )
    return PhasingRules(spacing=pattern, planets=planets, harmonics=tuple(harmonics))
