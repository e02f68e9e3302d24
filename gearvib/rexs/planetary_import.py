"""A REXS planetary stage as a planetary design (the parameter form of Table 5.1).

Gear geometry is read in ISO 21771 terms (:mod:`gearvib.rexs.gear_data`) and derived by
:mod:`gearvib.solver.mesh.iso21771`: base radii r_b = d_b / 2, operating pressure angles α_wt of
both meshes at their centre distances, base helix angle β_b (signed: positive for a right-hand
planet, the same sign on both meshes). The mesh springs are the ISO 6336 estimate
(:mod:`gearvib.rexs.mesh_estimate`), bodies and supports gearvib's own data where the file holds
it and estimates otherwise (:mod:`gearvib.rexs.bodies`, :mod:`gearvib.rexs.supports`); every
estimate is reported in the warnings.
"""

from math import atan2, degrees, isclose
from typing import Any

import numpy as np

from gearvib.rexs.bodies import carrier_inertia, gear_inertia
from gearvib.rexs.custom_data import custom_data
from gearvib.rexs.errors import RexsError
from gearvib.rexs.estimates import HELD_ROTATION_STIFFNESS_NM_PER_RAD
from gearvib.rexs.gear_data import iso_pair
from gearvib.rexs.mesh_estimate import planetary_mesh_estimates, sun_planet_pair
from gearvib.rexs.model import Component, RexsModel
from gearvib.rexs.stages import Mesh, PlanetaryStage
from gearvib.rexs.supports import body_bearings, gear_axis
from gearvib.schemas.iso21771 import IsoDerivedGeometry, IsoPairGeometry
from gearvib.solver.mesh.iso21771 import derive_geometry, geometry_violations


def stage_name(stage: Component) -> str:
    """A design name holding the REXS stage's name and id."""
    return f"{stage.name or stage.type} (REXS {stage.type} {stage.id})"


def _assumed(pair: IsoPairGeometry, field: tuple[str, ...]) -> bool:
    """Whether a rule broke on what the file does not say: undercut (the file describes gears
    as made; the table's root form diameter accounts for it), or a tip circle the file does not
    give (taken from the basic rack)."""
    if field[-1:] == ("profile_shift",):
        return True
    gear = getattr(pair, field[0], None) if field else None
    return field[-1:] == ("tip_diameter_mm",) and gear is not None and gear.tip_diameter_mm is None


def checked_table(mesh: Mesh, pair: IsoPairGeometry, warnings: list[str]) -> IsoDerivedGeometry:
    """The ISO 21771 table of a mesh; RexsError naming the stage when a geometry rule fails on
    the file's data, a warning when it fails on an assumption (:func:`_assumed`)."""
    table = derive_geometry(pair)
    for field, message in geometry_violations(pair, table):
        if not _assumed(pair, field):
            raise RexsError(mesh.stage.label, f"geometry: {'.'.join(field)}: {message}")
        warnings.append(f"{mesh.stage.label}: {'.'.join(field)} (not in the file): {message}")
    return table


def _same_planets(stage: PlanetaryStage, pairs: list[IsoPairGeometry], role: str) -> None:
    ignore = {"pinion": {"face_offset_mm"}, "gear": {"face_offset_mm"}}
    first = pairs[0].model_dump(exclude=ignore)
    for planet, pair in zip(stage.planets[1:], pairs[1:], strict=True):
        if pair.model_dump(exclude=ignore) != first:
            raise RexsError(
                stage.stage.label,
                f"the {role} mesh of planet {planet.id} differs from that of planet "
                f"{stage.planets[0].id}: the planetary design needs identical planets",
            )


def _support_angle(model_sun: Component, planet: Component) -> float | None:
    axis = gear_axis(model_sun)
    here, centre = planet.value("support_vector"), model_sun.value("support_vector")
    if axis is None or here is None or centre is None or len(here) != 3 or len(centre) != 3:
        return None
    radial = np.asarray(here, dtype=float) - np.asarray(centre, dtype=float)
    radial -= np.dot(radial, axis) * axis
    reference = np.array([0.0, 0.0, 1.0]) if abs(axis[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    reference -= np.dot(reference, axis) * axis
    second = np.cross(axis, reference)
    return degrees(atan2(float(np.dot(radial, second)), float(np.dot(radial, reference))))


def planet_angles(stage: PlanetaryStage) -> list[float]:
    """Planet positions ψ_i from planet 1 (deg, counter-clockwise about the sun's axis): from the
    gears' support vectors, else from the sun–planet stages' rotation about −u."""
    angles = [_support_angle(stage.sun, planet) for planet in stage.planets]
    if any(angle is None for angle in angles):
        turned = [m.stage.value("rotating_angle_around_neg_u_axis") for m in stage.sun_meshes]
        if any(angle is None for angle in turned):
            raise RexsError(stage.stage.label, "planet positions: no support vectors or angles")
        angles = [-float(angle) for angle in turned]
    first = float(angles[0] or 0.0)
    return [round((float(angle or 0.0) - first) % 360.0, 9) % 360.0 for angle in angles]


def _spacing(angles: list[float], data: dict[str, Any]) -> dict[str, Any]:
    if "planet_spacing" in data:
        return {key: data[key] for key in ("planet_spacing", "planet_angles_deg") if key in data}
    step = 360.0 / len(angles)
    if all(isclose(a, i * step, abs_tol=1e-6) for i, a in enumerate(sorted(angles))):
        return {"planet_spacing": "equal"}
    return {"planet_spacing": "custom", "planet_angles_deg": angles}


def youngs_modulus_GPa(model: RexsModel, gears: list[Component]) -> float:
    """2 E1 E2 / (E1 + E2) of the sun and planet materials (206 GPa without one)."""
    moduli = []
    for gear in gears:
        found = [
            model.components[i].value("elastic_modulus")
            for i in model.partners("reference", gear.id, "origin", "referenced")
        ]
        moduli.append(next((e / 1e3 for e in found if e), 206.0))
    return 2 * moduli[0] * moduli[1] / (moduli[0] + moduli[1])


def _mesh(
    data: dict[str, Any], alpha: float, psi: float, estimate: Any, label: str, warnings: list[str]
) -> dict[str, Any]:
    mesh = {"operating_pressure_angle_deg": alpha, "base_helix_angle_deg": psi}
    if isinstance(data.get("mesh"), dict):
        return {**mesh, **data["mesh"]}
    warnings.append(
        f"{label}: mesh stiffness estimated by ISO 6336-1 (c′ = "
        f"{estimate.single_tooth_N_per_mm_um:.3g}, c_γα = {estimate.mesh_N_per_mm_um:.3g} "
        f"N/(mm·µm)): k = {estimate.k_N_per_m:.4g} N/m, κ = k b²/12"
    )
    return {
        **mesh,
        "k_N_per_m": estimate.k_N_per_m,
        "kappa_Nm_per_rad": estimate.kappa_Nm_per_rad,
        "center_of_stiffness_mm": 0.0,
    }


def planetary_design(
    model: RexsModel, stage: PlanetaryStage, warnings: list[str]
) -> dict[str, Any]:
    """The planetary design document of ``stage``."""
    sun_pairs = [
        iso_pair(model, m.stage, stage.sun, p, warnings)
        for m, p in zip(stage.sun_meshes, stage.planets, strict=True)
    ]
    ring_pairs = [
        iso_pair(model, m.stage, p, stage.ring, warnings)
        for m, p in zip(stage.ring_meshes, stage.planets, strict=True)
    ]
    _same_planets(stage, sun_pairs, "sun")
    _same_planets(stage, ring_pairs, "ring")
    sun_table = checked_table(stage.sun_meshes[0], sun_pairs[0], warnings)
    ring_table = checked_table(stage.ring_meshes[0], ring_pairs[0], warnings)
    sun_iso, planet_iso, ring_iso = sun_pairs[0].pinion, sun_pairs[0].gear, ring_pairs[0].gear
    module = sun_pairs[0].normal_module_mm
    width = min(sun_iso.face_width_mm, planet_iso.face_width_mm, ring_iso.face_width_mm)
    planet = stage.planets[0]
    bodies = {
        "sun": gear_inertia(model, stage.sun, sun_iso, sun_table.pinion, module, warnings),
        "planet": gear_inertia(model, planet, planet_iso, sun_table.gear, module, warnings),
        "ring": gear_inertia(model, stage.ring, ring_iso, ring_table.gear, module, warnings),
    }
    held = {"sun": 0.0, "planet": 0.0, "ring": HELD_ROTATION_STIFFNESS_NM_PER_RAD}
    components = {"sun": stage.sun, "planet": planet, "ring": stage.ring}
    for name, component in components.items():
        bodies[name]["bearings"] = body_bearings(model, component, [], width, held[name], warnings)
    carrier = carrier_inertia(
        model,
        stage.stage,
        stage.carrier_shafts,
        sun_table.center_distance_mm * 2 + planet_iso.face_width_mm,
        width,
        warnings,
    )
    carrier["bearings"] = body_bearings(
        model, planet, stage.carrier_shafts, width, HELD_ROTATION_STIFFNESS_NM_PER_RAD, warnings
    )
    sign = -1.0 if sun_table.gear.hand == "left" else 1.0
    psi = sign * sun_table.base_helix_angle_deg
    estimates = planetary_mesh_estimates(
        sun_planet_pair(sun_table, bodies["sun"], bodies["planet"], width),
        sun_table.contact_ratio_transverse,
        ring_table.gear,
        ring_table.contact_ratio_transverse,
        youngs_modulus_GPa(model, [stage.sun, planet]),
    )
    data = custom_data(stage.stage)
    shifted = any(abs(g.profile_shift) > 0 for g in (sun_iso, planet_iso, ring_iso))
    document: dict[str, Any] = {
        "kind": "planetary",
        "name": stage_name(stage.stage),
        "sun_teeth": sun_iso.teeth,
        "ring_teeth": ring_iso.teeth,
        "planet_teeth": planet_iso.teeth,
        "planet_count": len(stage.planets),
        **_spacing(planet_angles(stage), data),
        "profile_shifted": data.get(
            "profile_shifted",
            shifted or ring_iso.teeth != sun_iso.teeth + 2 * planet_iso.teeth,
        ),
        "face_width_mm": width,
        "sun_planet_mesh": _mesh(
            custom_data(stage.sun_meshes[0].stage),
            sun_table.operating_pressure_angle_deg,
            psi,
            estimates[0],
            f"{stage.sun_meshes[0].stage.label} (sun–planet)",
            warnings,
        ),
        "ring_planet_mesh": _mesh(
            custom_data(stage.ring_meshes[0].stage),
            ring_table.operating_pressure_angle_deg,
            psi,
            estimates[1],
            f"{stage.ring_meshes[0].stage.label} (ring–planet)",
            warnings,
        ),
        "sun": {**bodies["sun"], "base_radius_mm": sun_table.pinion.base_diameter_mm / 2},
        "ring": {**bodies["ring"], "base_radius_mm": ring_table.gear.base_diameter_mm / 2},
        "planet": {**bodies["planet"], "base_radius_mm": sun_table.gear.base_diameter_mm / 2},
        "carrier": carrier,
        "planet_overrides": data.get("planet_overrides", []),
    }
    if planet_iso.tip_diameter_mm is not None:
        document["planet_tip_diameter_mm"] = planet_iso.tip_diameter_mm
    return document
