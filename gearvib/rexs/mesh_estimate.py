"""Planetary mesh stiffness from the ISO 6336-1 estimate of
:mod:`gearvib.solver.mesh.stiffness_estimate` (Method B), for the parameter form of the
planetary design.

c′ of the sun–planet mesh is evaluated on the external pair sun (pinion) – planet as a gear-pair
design; that of the ring–planet mesh on the planet (pinion) with the ring's profile shift and
virtual tooth number taken as infinite (ISO 6336-1: z_n2 = ∞ for internal gears). The mean mesh
stiffness c_γα = c′ (0.75 ε_α + 0.25) uses each mesh's own ISO 21771 contact ratio ε_α, and
the springs of the planetary model are k = c_γα b and, with the stiffness spread evenly over the
face width, the tilting stiffness κ = k b² / 12.
"""

from dataclasses import dataclass, replace
from math import inf
from typing import Any

from gearvib.schemas.gear_pair import GearBody, GearPairDesign, Iso6336Stiffness
from gearvib.schemas.iso21771 import IsoDerivedGeometry, IsoGearGeometry
from gearvib.solver.mesh.involute import pair_geometry
from gearvib.solver.mesh.stiffness_estimate import iso6336_single_tooth

N_PER_M_PER_N_PER_UM = 1e6
"""c_γα [N/(mm·µm)] × b [mm] = N/µm = 1e6 N/m."""


@dataclass(frozen=True)
class MeshEstimate:
    """k (N/m), κ (N·m/rad), and the ISO 6336 c′ and c_γα they come from (N/(mm·µm))."""

    k_N_per_m: float
    kappa_Nm_per_rad: float
    single_tooth_N_per_mm_um: float
    mesh_N_per_mm_um: float


def _gear_body(row: IsoGearGeometry, body: dict[str, Any], width_mm: float) -> GearBody:
    return GearBody.model_validate(
        {
            **body,
            "teeth": row.teeth,
            "face_width_mm": width_mm,
            "tip_diameter_mm": row.tip_diameter_mm,
            "root_diameter_mm": row.root_diameter_mm,
            "transverse_tooth_thickness_mm": row.transverse_tooth_thickness_mm,
        }
    )


def sun_planet_pair(
    table: IsoDerivedGeometry, sun: dict[str, Any], planet: dict[str, Any], width_mm: float
) -> GearPairDesign:
    """The sun (pinion) – planet pair of the ISO table ``table`` as a gear-pair design;
    ``sun`` and ``planet`` are the bodies' mass properties and bearings."""
    return GearPairDesign(
        transverse_module_mm=table.transverse_module_mm,
        center_distance_mm=table.center_distance_mm,
        transverse_pressure_angle_deg=table.transverse_pressure_angle_deg,
        base_helix_angle_deg=abs(table.base_helix_angle_deg),
        pinion=_gear_body(table.pinion, sun, width_mm),
        gear=_gear_body(table.gear, planet, width_mm),
        torque_Nm=1.0,  # c′ and c_γα do not depend on the load
        mesh_stiffness=Iso6336Stiffness(),
    )


def _estimate(single: float, contact_ratio: float, width_mm: float) -> MeshEstimate:
    mesh = single * (0.75 * contact_ratio + 0.25)
    k = mesh * width_mm * N_PER_M_PER_N_PER_UM
    return MeshEstimate(k, k * (width_mm * 1e-3) ** 2 / 12, single, mesh)


def planetary_mesh_estimates(
    design: GearPairDesign,
    sun_contact_ratio: float,
    ring: IsoGearGeometry,
    ring_contact_ratio: float,
    youngs_modulus_GPa: float,
) -> tuple[MeshEstimate, MeshEstimate]:
    """(sun–planet, ring–planet) estimates from the sun–planet ``design`` and the ring row."""
    width_mm = min(design.pinion.face_width_mm, design.gear.face_width_mm)
    geometry = pair_geometry(design)
    single_sun, _ = iso6336_single_tooth(design, geometry, youngs_modulus_GPa)
    ring_thickness = {"transverse_tooth_thickness_mm": ring.transverse_tooth_thickness_mm}
    ring_side = design.model_copy(
        update={"pinion": design.gear, "gear": design.gear.model_copy(update=ring_thickness)}
    )
    # z_n2 = ∞: the ring's terms of q′ vanish (PairGeometry types teeth as int)
    ring_geometry = replace(geometry, teeth_pinion=design.gear.teeth, teeth_gear=inf)  # type: ignore[arg-type]
    single_ring, _ = iso6336_single_tooth(ring_side, ring_geometry, youngs_modulus_GPa)
    return (
        _estimate(single_sun, sun_contact_ratio, width_mm),
        _estimate(single_ring, ring_contact_ratio, width_mm),
    )
