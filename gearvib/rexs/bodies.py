"""Mass properties of the gear bodies of a REXS model: gearvib's own data, else estimated."""

from typing import Any

from gearvib.rexs.custom_data import custom_data
from gearvib.rexs.estimates import (
    RIM_THICKNESS_PER_TOOTH_DEPTH,
    STEEL_DENSITY_KG_PER_M3,
    MassProperties,
    carrier_parts,
    density_of,
    hollow_cylinder,
    part_cylinder,
)
from gearvib.rexs.model import Component, RexsModel
from gearvib.schemas.iso21771 import IsoGear, IsoGearGeometry


def _given(component: Component) -> dict[str, Any] | None:
    inertia = custom_data(component).get("inertia")
    return dict(inertia) if isinstance(inertia, dict) else None


def _as_body(properties: MassProperties) -> dict[str, Any]:
    return {
        "mass_kg": properties.mass_kg,
        "tilting_inertia_kg_m2": properties.tilting_inertia_kg_m2,
        "rotational_inertia_kg_m2": properties.rotational_inertia_kg_m2,
        "center_of_mass_mm": 0.0,
    }


def _density(model: RexsModel, component: Component, warnings: list[str]) -> float:
    density = density_of(model, component)
    if density is None:
        warnings.append(
            f"{component.label}: no material density; {STEEL_DENSITY_KG_PER_M3:g} kg/m³ assumed"
        )
        return STEEL_DENSITY_KG_PER_M3
    return density


def gear_inertia(
    model: RexsModel,
    gear: Component,
    iso: IsoGear,
    row: IsoGearGeometry,
    module_mm: float,
    warnings: list[str],
) -> dict[str, Any]:
    """Mass properties of a gear body (see :mod:`gearvib.rexs.estimates`)."""
    given = _given(gear)
    if given is not None:
        return given
    density = _density(model, gear, warnings)
    if row.internal:
        depth = (
            iso.basic_rack.addendum_coefficient + iso.basic_rack.dedendum_coefficient
        ) * module_mm
        outer = row.root_diameter_mm + 2 * RIM_THICKNESS_PER_TOOTH_DEPTH * depth
        properties = hollow_cylinder(outer, row.reference_diameter_mm, iso.face_width_mm, density)
    else:
        bore = float(gear.value("inner_diameter") or 0.0)
        properties = hollow_cylinder(row.reference_diameter_mm, bore, iso.face_width_mm, density)
    warnings.append(
        f"{gear.label}: mass {properties.mass_kg:.4g} kg and inertias estimated from the gear "
        "body geometry and material density"
    )
    return _as_body(properties)


def carrier_inertia(
    model: RexsModel,
    stage: Component,
    carrier_shafts: list[Component],
    fallback_diameter_mm: float,
    width_mm: float,
    warnings: list[str],
) -> dict[str, Any]:
    """Mass properties of the carrier: gearvib's data on the planetary stage, its side plates and
    carrier shaft sections, or a steel disc of ``fallback_diameter_mm`` and half the face width."""
    given = custom_data(stage).get("carrier")
    if isinstance(given, dict):
        return dict(given)
    parts = carrier_parts(model, carrier_shafts)
    pieces = [part_cylinder(part, _density(model, part, [])) for part in parts]
    found = [piece for piece in pieces if piece is not None]
    if found:
        total = found[0]
        for piece in found[1:]:
            total = total + piece
        warnings.append(
            f"{stage.label}: carrier mass {total.mass_kg:.4g} kg and inertias estimated from "
            f"{len(found)} side plates and shaft sections"
        )
        return _as_body(total)
    disc = hollow_cylinder(fallback_diameter_mm, 0.0, width_mm / 2, STEEL_DENSITY_KG_PER_M3)
    warnings.append(
        f"{stage.label}: no carrier geometry; carrier estimated as a steel disc of "
        f"{fallback_diameter_mm:.1f} mm and {width_mm / 2:.1f} mm"
    )
    return _as_body(disc)
