"""A planetary set given by its gears as the parameter-level design of Section 5.2.

From the ISO 21771 tables of the sun-planet and ring-planet pairs at the carrier radius a
(:mod:`gearvib.solver.planetary.gear_meshes`): base radii r_b = d_b / 2, operating pressure angles
Φ_sp, Φ_rp (α_wt of each pair, so that (r_s + r_p)/cos Φ_sp = (r_r − r_p)/cos Φ_rp = a), the
signed base helix angle ±β_b on both meshes (docs/readings.md#r5-3) and the planet tip
diameter. Each planet's meshes get the mesh-cycle mean spring (k, κ, c) of the Chapter 2 model at
the torque that planet carries (:mod:`gearvib.solver.planetary.mesh_stiffness`); planets whose
share differs from planet 1's get them as overrides, and a mesh the user overrides is kept.
"""

from dataclasses import dataclass
from typing import Any

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.schemas.iso21771 import IsoDerivedGeometry
from gearvib.schemas.planetary import PlanetaryDesign
from gearvib.schemas.planetary_gears import PlanetaryGear, PlanetaryGearsDesign
from gearvib.solver.mesh.iso21771 import derive_geometry
from gearvib.solver.mesh.iso_design import unmodified_gear_pair, with_micro_geometry
from gearvib.solver.planetary.gear_meshes import (
    MESH_NAMES,
    MeshName,
    axial_sign,
    carrier_radius_mm,
    iso_pair,
    iso_pair_design,
    planet_shares,
)
from gearvib.solver.planetary.mesh_stiffness import MeshCycleSprings, MeshSpring, mesh_cycle_springs

MM = 1e3
_INERTIA = ("mass_kg", "tilting_inertia_kg_m2", "rotational_inertia_kg_m2", "center_of_mass_mm")


@dataclass(frozen=True)
class SetMesh:
    """One mesh of one planet: its gear-pair design (pinion torque included) and mean springs."""

    mesh: MeshName
    planet: int
    pair: GearPairDesign
    springs: MeshCycleSprings


@dataclass(frozen=True)
class GearSet:
    """The derived set: carrier radius (mm), the two ISO tables, every mesh and the design."""

    carrier_radius_mm: float
    tables: dict[MeshName, IsoDerivedGeometry]
    meshes: tuple[SetMesh, ...]
    design: PlanetaryDesign

    def mesh(self, name: MeshName, planet: int) -> SetMesh:
        """The ``name`` mesh of planet ``planet`` (1-based)."""
        return next(m for m in self.meshes if m.mesh == name and m.planet == planet)


def set_tables(design: PlanetaryGearsDesign) -> dict[MeshName, IsoDerivedGeometry]:
    """ISO 21771 tables of both meshes at the carrier radius."""
    a = carrier_radius_mm(design)
    return {name: derive_geometry(iso_pair(design, name, a)) for name in MESH_NAMES}


def pinion_torque_Nm(
    design: PlanetaryGearsDesign,
    tables: dict[MeshName, IsoDerivedGeometry],
    mesh: MeshName,
    share: float,
) -> float:
    """Pinion torque of ``mesh`` for a planet carrying ``share`` of the sun torque, N·m.

    Sun-planet: w T_s on the sun. Ring-planet: the same normal force on the planet,
    w T_s r_bp / r_bs.
    """
    torque = share * design.sun_torque_Nm
    if mesh == "sun-planet":
        return torque
    sun = tables["sun-planet"]
    return torque * sun.gear.base_diameter_mm / sun.pinion.base_diameter_mm


def mesh_pair(
    design: PlanetaryGearsDesign,
    tables: dict[MeshName, IsoDerivedGeometry],
    mesh: MeshName,
    torque_Nm: float,
) -> GearPairDesign:
    """The Chapter 2 gear-pair design of ``mesh`` at ``torque_Nm`` on its pinion."""
    iso = iso_pair_design(design, mesh, tables[mesh].center_distance_mm, torque_Nm)
    pair = unmodified_gear_pair(iso, tables[mesh])
    return with_micro_geometry(pair, iso.pinion.micro_geometry, iso.gear.micro_geometry)


def set_meshes(
    design: PlanetaryGearsDesign, tables: dict[MeshName, IsoDerivedGeometry]
) -> tuple[SetMesh, ...]:
    """Every planet's two meshes; planets with the same share reuse one mesh cycle."""
    model = design.mesh_model
    solved: dict[tuple[MeshName, float], tuple[GearPairDesign, MeshCycleSprings]] = {}
    out = []
    for planet, share in enumerate(planet_shares(design), start=1):
        for name in MESH_NAMES:
            key = (name, share)
            if key not in solved:
                pair = mesh_pair(
                    design, tables, name, pinion_torque_Nm(design, tables, name, share)
                )
                springs = mesh_cycle_springs(pair, model.positions, model.segments_per_line)
                solved[key] = (pair, springs)
            out.append(SetMesh(name, planet, *solved[key]))
    return tuple(out)


def _mesh_document(
    design: PlanetaryGearsDesign, table: IsoDerivedGeometry, spring: MeshSpring
) -> dict[str, float]:
    sign = axial_sign(design)
    return {
        "operating_pressure_angle_deg": table.operating_pressure_angle_deg,
        "base_helix_angle_deg": sign * table.base_helix_angle_deg,
        "k_N_per_m": spring.k_N_per_m,
        "kappa_Nm_per_rad": spring.kappa_Nm_per_rad,
        "center_of_stiffness_mm": sign * spring.center_m * MM,
    }


def _body(gear: PlanetaryGear, base_diameter_mm: float) -> dict[str, Any]:
    body: dict[str, Any] = {name: getattr(gear, name) for name in _INERTIA}
    body["bearings"] = [bearing.model_dump() for bearing in gear.bearings]
    body["base_radius_mm"] = base_diameter_mm / 2
    return body


def _springs(mesh: SetMesh, design: PlanetaryGearsDesign) -> MeshSpring:
    return getattr(mesh.springs, design.mesh_model.stiffness)


def _overrides(
    design: PlanetaryGearsDesign,
    tables: dict[MeshName, IsoDerivedGeometry],
    meshes: tuple[SetMesh, ...],
) -> list[dict[str, Any]]:
    """Derived meshes of planets that differ from planet 1, under the user's overrides."""
    first = {m.mesh: _springs(m, design) for m in meshes if m.planet == 1}
    derived: dict[int, dict[str, Any]] = {}
    for mesh in meshes:
        spring = _springs(mesh, design)
        if spring != first[mesh.mesh]:
            field = f"{mesh.mesh.replace('-', '_')}_mesh"
            entry = derived.setdefault(mesh.planet, {"planet": mesh.planet})
            entry[field] = _mesh_document(design, tables[mesh.mesh], spring)
    for override in design.planet_overrides:
        given = override.model_dump(exclude_none=True)
        derived[override.planet] = {**derived.get(override.planet, {}), **given}
    return [derived[planet] for planet in sorted(derived)]


def parameter_document(
    design: PlanetaryGearsDesign,
    tables: dict[MeshName, IsoDerivedGeometry],
    meshes: tuple[SetMesh, ...],
) -> dict[str, Any]:
    """The parameter-level design document of ``design`` (see the module docstring)."""
    sun, ring = tables["sun-planet"], tables["ring-planet"]
    first = {m.mesh: _springs(m, design) for m in meshes if m.planet == 1}
    return {
        "kind": "planetary",
        "name": design.name,
        "sun_teeth": design.sun.teeth,
        "planet_teeth": design.planet.teeth,
        "ring_teeth": design.ring.teeth,
        "planet_count": design.planet_count,
        "planet_spacing": design.planet_spacing,
        "planet_angles_deg": design.planet_angles_deg,
        "profile_shifted": design.ring.teeth != design.sun.teeth + 2 * design.planet.teeth,
        "face_width_mm": design.planet.face_width_mm,
        "planet_tip_diameter_mm": sun.gear.tip_diameter_mm,
        "sun_planet_mesh": _mesh_document(design, sun, first["sun-planet"]),
        "ring_planet_mesh": _mesh_document(design, ring, first["ring-planet"]),
        "sun": _body(design.sun, sun.pinion.base_diameter_mm),
        "planet": _body(design.planet, sun.gear.base_diameter_mm),
        "ring": _body(design.ring, ring.gear.base_diameter_mm),
        "carrier": design.carrier.model_dump(),
        "planet_overrides": _overrides(design, tables, meshes),
    }


def gear_set(design: PlanetaryGearsDesign) -> GearSet:
    """The derived set of ``design``: tables, meshes and the parameter-level design."""
    tables = set_tables(design)
    return set_of_meshes(design, tables, set_meshes(design, tables))


def set_of_meshes(
    design: PlanetaryGearsDesign,
    tables: dict[MeshName, IsoDerivedGeometry],
    meshes: tuple[SetMesh, ...],
) -> GearSet:
    """The set of ``design`` with the given meshes (planets whose springs differ from planet 1's
    become overrides of the parameter-level design)."""
    document = parameter_document(design, tables, meshes)
    return GearSet(
        carrier_radius_mm=tables["sun-planet"].center_distance_mm,
        tables=tables,
        meshes=meshes,
        design=PlanetaryDesign.model_validate(document),
    )
