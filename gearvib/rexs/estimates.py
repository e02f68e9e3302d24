"""What the dynamics needs and REXS does not hold: mass properties and supports, estimated.

Mass properties treat a body as coaxial hollow cylinders of the material's density, each
centred on the gear plane: m = ρ π (r_o² − r_i²) L, J^z = m (r_o² + r_i²)/2,
J^x = m (3 (r_o² + r_i²) + L²)/12. An external gear is a cylinder out to its reference circle
from its bore (``inner_diameter``; solid when absent); a ring gear one from its reference circle
out to a rim of s_R = 1.2 h_t beyond its root circle (the rim thickness from which ISO 6336-3
takes the rim factor Y_B = 1, h_t = (h_aP* + h_fP*) m_n); a carrier the side plates and carrier
shaft sections of its ``planet_carrier`` (planet pins left out).

Bearing stiffness the file does not give, or gives beyond gearvib's limit (a "rigid" stand-in such
as 1e20 N/m), is the stated default below (the supports of the dissertation's Table 5.1).
"""

from dataclasses import dataclass
from math import pi

from gearvib.rexs.model import Component, RexsModel
from gearvib.schemas.common import MAX_STIFFNESS

STEEL_DENSITY_KG_PER_M3 = 7850.0
"""Density used when a gear's material gives none."""
DEFAULT_BEARING_STIFFNESS_N_PER_M = 5e8
"""Radial and axial stiffness of a bearing the file gives no usable stiffness for (Table 5.1)."""
HELD_ROTATION_STIFFNESS_NM_PER_RAD = 9e10
"""Rotational stiffness of the member held against rotation (ring, carrier) (Table 5.1)."""
RIM_THICKNESS_PER_TOOTH_DEPTH = 1.2
"""s_R / h_t of an estimated ring rim (ISO 6336-3: Y_B = 1 from s_R / h_t ≥ 1.2)."""
MM = 1e-3


@dataclass(frozen=True)
class MassProperties:
    """Mass m (kg), tilting inertia J^x = J^y and polar inertia J^z (kg·m²)."""

    mass_kg: float
    tilting_inertia_kg_m2: float
    rotational_inertia_kg_m2: float

    def __add__(self, other: "MassProperties") -> "MassProperties":
        return MassProperties(
            self.mass_kg + other.mass_kg,
            self.tilting_inertia_kg_m2 + other.tilting_inertia_kg_m2,
            self.rotational_inertia_kg_m2 + other.rotational_inertia_kg_m2,
        )


def hollow_cylinder(
    outer_diameter_mm: float, inner_diameter_mm: float, length_mm: float, density_kg_m3: float
) -> MassProperties:
    """Mass properties of a hollow cylinder about its own centre."""
    r_o, r_i, length = outer_diameter_mm * MM / 2, inner_diameter_mm * MM / 2, length_mm * MM
    mass = density_kg_m3 * pi * (r_o**2 - r_i**2) * length
    squares = r_o**2 + r_i**2
    return MassProperties(mass, mass * (3 * squares + length**2) / 12, mass * squares / 2)


def density_of(model: RexsModel, component: Component) -> float | None:
    """Density of the material a component refers to, kg/m³, or None."""
    for material_id in model.partners("reference", component.id, "origin", "referenced"):
        material = model.components[material_id]
        if material.type == "material" and material.value("density"):
            return float(material.value("density")) * 1e3
    return None


def carrier_parts(model: RexsModel, carrier_shafts: list[Component]) -> list[Component]:
    """Side plates and shaft sections of the carrier (planet pins left out)."""
    carriers = {
        owner
        for shaft in carrier_shafts
        for owner in model.partners("assembly", shaft.id, "part", "assembly")
        if model.components[owner].type == "planet_carrier"
    }
    plates = [
        model.components[part]
        for carrier in carriers
        for part in model.partners("assembly", carrier, "assembly", "part")
        if model.components[part].type == "side_plate"
    ]
    sections = [
        model.components[part]
        for shaft in carrier_shafts
        for part in model.partners("assembly", shaft.id, "assembly", "part")
        if model.components[part].type == "shaft_section"
    ]
    return plates + sections


def _mean(part: Component, name: str) -> float | None:
    """Mean of ``<name>_begin`` and ``<name>_end`` (either alone when the other is absent)."""
    values = [v for v in (part.value(f"{name}_begin"), part.value(f"{name}_end")) if v is not None]
    return sum(values) / len(values) if values else None


def part_cylinder(part: Component, density_kg_m3: float) -> MassProperties | None:
    """A side plate or shaft section as a hollow cylinder (mean of begin and end diameters)."""
    outer = part.value("outer_diameter") or _mean(part, "outer_diameter")
    inner = part.value("inner_diameter") or _mean(part, "inner_diameter")
    length = part.value("length")
    if outer is None or length is None:
        return None
    return hollow_cylinder(outer, inner or 0.0, length, density_kg_m3)


def usable_stiffness(value: float | None) -> float | None:
    """A stiffness from the file, N/m or N·m/rad, or None when absent, zero or beyond the limit."""
    if value is None or not 0 < value <= MAX_STIFFNESS:
        return None
    return float(value)
