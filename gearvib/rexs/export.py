"""A gearvib design as a REXS 1.6 model that imports back to the same design.

Gear geometry is written in REXS's own ISO 21771 terms, so that other tools read it:
- gear pair: the reference transverse pressure angle α_t and base helix angle β_b of the design
  give tan β = tan β_b / cos α_t, m_n = m_t cos β, tan α_n = tan α_t cos β; the profile shift
  follows from the transverse tooth thickness, x = (s_t cos β / m_n − π/2) / (2 tan α_n) (0 when
  none is given), lowered on both gears alike where the pair would jam at its centre distance
  (inv α_wt = inv α_t + 2 tan α_n Σx / Σz); tip and root diameters and the centre distance are
  written as given, with the centre-distance allowance the shifts' backlash-free distance implies,
  and a rack-shaped tool of sharp tip (ρ_fP* = 0) whose addendum h_fP* = (d − d_f) / (2 m_n) + x
  cuts the given root circle.
- planetary set: α_t is the sun mesh's operating pressure angle (so standard gears keep x = 0),
  β and α_n as above, each gear's module from its base radius, m_t = 2 r_b / (z cos α_t); the
  shifts reproduce both operating pressure angles,
  x_s + x_p = (inv α_w,sp − inv α_t)(z_s + z_p) / (2 tan α_n) and
  x_p − x_r = (inv α_w,rp − inv α_t)(z_p − z_r) / (2 tan α_n), with x_p = 0, at the centre
  distances a = (r_s + r_p) / cos α_w,sp and (r_r − r_p) / cos α_w,rp.
What REXS lacks (mass properties, bearing rotation stiffness, mesh springs, modifications, planet
spacing and overrides) goes into ``custom_gearvib_*`` attributes.
"""

from math import atan, cos, degrees, pi, radians, sin, tan
from typing import Any

from gearvib.rexs.errors import RexsError
from gearvib.rexs.export_parts import add_bearings, add_gear, inertia_data, stage_identity
from gearvib.rexs.gear_data import iso_pair
from gearvib.rexs.model import Component, RexsModel
from gearvib.rexs.model_builder import ModelBuilder, positioned, typed_attribute
from gearvib.rexs.stages import meshes
from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.schemas.planetary import PlanetaryDesign
from gearvib.solver.mesh.involute import pair_geometry
from gearvib.solver.mesh.iso21771 import backlash_free_center_distance_mm, involute
from gearvib.solver.planetary.assembly import design_planet_angles


def _helix(alpha_t: float, base_helix: float) -> tuple[float, float]:
    """(β, α_n) from α_t and β_b, rad."""
    beta = atan(tan(base_helix) / cos(alpha_t))
    return beta, atan(tan(alpha_t) * cos(beta))


def _pair_shifts(
    design: GearPairDesign, alpha_w: float, beta: float, alpha_n: float
) -> tuple[float, float]:
    """Profile shifts of a pair: from the tooth thicknesses, moved down together by the same
    amount where their sum exceeds the backlash-free sum at the centre distance (the teeth would
    jam in ISO 21771 terms)."""
    m_n = design.transverse_module_mm * cos(beta)
    alpha_t = atan(tan(alpha_n) / cos(beta))
    shifts = [
        0.0
        if body.transverse_tooth_thickness_mm is None
        else (body.transverse_tooth_thickness_mm * cos(beta) / m_n - pi / 2) / (2 * tan(alpha_n))
        for body in (design.pinion, design.gear)
    ]
    teeth = design.pinion.teeth + design.gear.teeth
    free_sum = (involute(alpha_w) - involute(alpha_t)) * teeth / (2 * tan(alpha_n))
    excess = max(sum(shifts) - free_sum, 0.0) / 2
    return shifts[0] - excess, shifts[1] - excess


def export_gear_pair(design: GearPairDesign) -> RexsModel:
    """The REXS model of a gear-pair design."""
    geometry = pair_geometry(design)
    beta, alpha_n = _helix(geometry.reference_pressure_angle_rad, geometry.base_helix_angle_rad)
    m_n = design.transverse_module_mm * cos(beta)
    builder = ModelBuilder()
    name, stage_id = stage_identity(design.name, "cylindrical_stage")
    stage = builder.component(
        "cylindrical_stage",
        name,
        {"center_distance": design.center_distance_mm},
        {
            "mesh_stiffness": design.mesh_stiffness.model_dump(mode="json"),
            "relative_twist_deg": design.relative_twist_deg,
            "transverse_operating_pressure_angle_deg": (
                design.transverse_operating_pressure_angle_deg
            ),
            "mesh_plane_mm": 0.0,
        },
        component_id=stage_id,
    )
    casing = builder.component("gear_casing", "casing")
    gears = []
    shifts = _pair_shifts(design, geometry.operating_pressure_angle_rad, beta, alpha_n)
    for role, body, y, hand, shift in (
        ("pinion", design.pinion, 0.0, 1.0, shifts[0]),
        ("gear", design.gear, design.center_distance_mm, -1.0, shifts[1]),
    ):
        thickness = body.transverse_tooth_thickness_mm
        gear, shaft = add_gear(
            builder,
            "cylindrical_gear",
            role,
            {
                "number_of_teeth": body.teeth,
                "normal_module": m_n,
                "helix_angle_reference_diameter": hand * degrees(beta),
                "face_width": body.face_width_mm,
                "tip_diameter": body.tip_diameter_mm,
                "root_diameter": body.root_diameter_mm,
                **positioned([body.face_offset_mm, y, 0.0]),
            },
            {"normal_pressure_angle": degrees(alpha_n), "addendum_modification_coefficient": shift},
            {
                "inertia": inertia_data(body),
                "transverse_tooth_thickness_mm": thickness,
                "form_diameter_mm": body.form_diameter_mm,
                "modifications": [m.model_dump(mode="json") for m in body.modifications],
            },
            [0.0, y, 0.0],
        )
        add_bearings(builder, shaft, casing, body.bearings, [body.face_offset_mm, y, 0.0], role)
        reference_diameter = body.teeth * design.transverse_module_mm
        dedendum = (reference_diameter - body.root_diameter_mm) / (2 * m_n) + shift
        tool = builder.component(
            "rack_shaped_tool",
            f"{role} tool",
            {"addendum_coefficient_reference_profile": dedendum, "tip_radius_factor": 0.0},
        )
        builder.relate("ordered_reference", (gear, "origin"), (tool, "referenced"), order=1)
        gears.append((gear, shaft))
    builder.relate("stage", (gears[0][0], "gear_1"), (stage, "stage"), (gears[1][0], "gear_2"))
    load = builder.component(
        "external_load", "pinion torque", {"torque_around_u_axis": design.torque_Nm}
    )
    builder.relate("assembly", (gears[0][1], "assembly"), (load, "part"))
    _allow_backlash(builder.model, stage)
    return builder.model


def _allow_backlash(model: RexsModel, stage: Component) -> None:
    """Give the stage the allowance over the backlash-free centre distance its shifts imply."""
    mesh = next(m for m in meshes(model) if m.stage.id == stage.id)
    pair = iso_pair(model, stage, mesh.gear_1, mesh.gear_2, [])
    excess = float(stage.value("center_distance")) - backlash_free_center_distance_mm(pair)
    if excess > 0:
        attribute = typed_attribute("upper_center_distance_allowance", excess * 1e3)
        stage.attributes[attribute.id] = attribute


def _planetary_helix(design: PlanetaryDesign) -> tuple[float, float, float, float]:
    """(α_t, β, α_n, hand sign of the planet) of an exported planetary set, rad."""
    alpha_t = radians(design.sun_planet_mesh.operating_pressure_angle_deg)
    psi = radians(design.sun_planet_mesh.base_helix_angle_deg)
    beta, alpha_n = _helix(alpha_t, abs(psi))
    return alpha_t, beta, alpha_n, -1.0 if psi < 0 else 1.0


def _check_base_pitch(design: PlanetaryDesign) -> None:
    pitches = {
        name: getattr(design, name).base_radius_mm / getattr(design, f"{name}_teeth")
        for name in ("sun", "planet", "ring")
    }
    if max(pitches.values()) - min(pitches.values()) > 1e-9 * max(pitches.values()):
        raise RexsError(
            "design base_radius_mm",
            "sun, planet and ring base radii per tooth differ "
            f"({', '.join(f'{k} {v:.6g}' for k, v in pitches.items())} mm): "
            "no involute set has them, so it cannot be written as gear geometry",
        )


def _shifts(design: PlanetaryDesign, alpha_t: float, alpha_n: float) -> dict[str, float]:
    """Profile shifts x of sun, planet (0) and ring for both operating pressure angles."""
    z_s, z_p, z_r = design.sun_teeth, design.planet_teeth, design.ring_teeth
    inv_t = involute(alpha_t)
    inv_s = involute(radians(design.sun_planet_mesh.operating_pressure_angle_deg))
    inv_r = involute(radians(design.ring_planet_mesh.operating_pressure_angle_deg))
    return {
        "sun": (inv_s - inv_t) * (z_s + z_p) / (2 * tan(alpha_n)),
        "planet": 0.0,
        "ring": -(inv_r - inv_t) * (z_p - z_r) / (2 * tan(alpha_n)),
    }


def _center_distances(design: PlanetaryDesign) -> tuple[float, float]:
    """(sun–planet, ring–planet) centre distances of the operating pressure angles, mm."""
    r_s, r_p, r_r = (getattr(design, n).base_radius_mm for n in ("sun", "planet", "ring"))
    return (
        (r_s + r_p) / cos(radians(design.sun_planet_mesh.operating_pressure_angle_deg)),
        (r_r - r_p) / cos(radians(design.ring_planet_mesh.operating_pressure_angle_deg)),
    )


def _planet_support(angle_rad: float, radius_mm: float) -> list[float]:
    """Planet centre at ``angle_rad`` about +x, counted from +z towards −y (as the import reads
    it: :func:`gearvib.rexs.planetary_import.planet_angles`)."""
    return [0.0, -radius_mm * sin(angle_rad), radius_mm * cos(angle_rad)]


def _stage_data(design: PlanetaryDesign) -> dict[str, Any]:
    data: dict[str, Any] = {
        "carrier": inertia_data(design.carrier),
        "planet_spacing": design.planet_spacing,
        "profile_shifted": design.profile_shifted,
        "planet_overrides": [o.model_dump(mode="json") for o in design.planet_overrides],
    }
    if design.planet_angles_deg is not None:
        data["planet_angles_deg"] = design.planet_angles_deg
    return data


def export_planetary(design: PlanetaryDesign) -> RexsModel:
    """The REXS model of a planetary design."""
    _check_base_pitch(design)
    alpha_t, beta, alpha_n, hand = _planetary_helix(design)
    shifts = _shifts(design, alpha_t, alpha_n)
    a_sun, a_ring = _center_distances(design)
    builder = ModelBuilder()
    name, stage_id = stage_identity(design.name, "planetary_stage")
    stage = builder.component(
        "planetary_stage", name, custom=_stage_data(design), component_id=stage_id
    )
    casing = builder.component("gear_casing", "casing")

    def gear(role: str, gear_type: str, sign: float, support: list[float]) -> Any:
        body = getattr(design, role)
        teeth = getattr(design, f"{role}_teeth")
        m_t = 2 * body.base_radius_mm / (teeth * cos(alpha_t))
        tip = design.planet_tip_diameter_mm if role == "planet" else None
        component, shaft = add_gear(
            builder,
            gear_type,
            role,
            {
                "number_of_teeth": teeth,
                "normal_module": m_t * cos(beta),
                "helix_angle_reference_diameter": sign * hand * degrees(beta),
                "face_width": design.face_width_mm,
                "tip_diameter": tip,
                **positioned(support),
            },
            {
                "normal_pressure_angle": degrees(alpha_n),
                "addendum_modification_coefficient": shifts[role],
            },
            {"inertia": inertia_data(body)},
            support,
        )
        add_bearings(builder, shaft, casing, body.bearings, support, role)
        return component, shaft

    sun, sun_shaft = gear("sun", "cylindrical_gear", -1.0, [0.0, 0.0, 0.0])
    ring, ring_shaft = gear("ring", "ring_gear", 1.0, [0.0, 0.0, 0.0])
    for shaft in (sun_shaft, ring_shaft):
        builder.relate("central_shaft", (stage, "planetary_stage"), (shaft, "shaft"))
    carrier_shaft = builder.component("shaft", "carrier shaft", positioned([0.0, 0.0, 0.0]))
    builder.relate("planet_carrier_shaft", (stage, "planetary_stage"), (carrier_shaft, "shaft"))
    add_bearings(
        builder, carrier_shaft, casing, design.carrier.bearings, [0.0, 0.0, 0.0], "carrier"
    )
    mesh_data = {
        "sun": {"mesh": design.sun_planet_mesh.model_dump(mode="json")},
        "ring": {"mesh": design.ring_planet_mesh.model_dump(mode="json")},
    }
    for index, angle in enumerate(design_planet_angles(design), start=1):
        planet, planet_shaft = gear(
            "planet", "cylindrical_gear", 1.0, _planet_support(angle, a_sun)
        )
        planet.name = f"planet {index}"
        builder.relate("planet_shaft", (stage, "planetary_stage"), (planet_shaft, "shaft"))
        for role, mate, distance in (("sun", sun, a_sun), ("ring", ring, a_ring)):
            mesh = builder.component(
                "cylindrical_stage",
                f"{role}–planet {index}",
                {"center_distance": distance},
                mesh_data[role],
            )
            first, second = (mate, planet) if role == "sun" else (planet, mate)
            builder.relate("stage", (first, "gear_1"), (mesh, "stage"), (second, "gear_2"))
    return builder.model


def export_design(design: GearPairDesign | PlanetaryDesign) -> RexsModel:
    """The REXS 1.6 model of a gear-pair or planetary design."""
    if isinstance(design, PlanetaryDesign):
        return export_planetary(design)
    return export_gear_pair(design)
