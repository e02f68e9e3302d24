"""A REXS cylindrical stage as a gear-pair design.

The stage's gears (``gear_1`` the pinion, ``gear_2`` the gear) are read in ISO 21771 terms
(:mod:`gearvib.rexs.gear_data`) and converted by :mod:`gearvib.solver.mesh.iso_design`; bodies and
supports are gearvib's own data where the file holds it, estimates otherwise; the torque is that
of an external load on the pinion's (or, through the ratio, the gear's) shaft. gearvib's own data
on the stage (``mesh_stiffness``, ``relative_twist_deg``, and
``transverse_operating_pressure_angle_deg`` for a design given in that form) and gears
(``modifications``, ``form_diameter_mm``, ``transverse_tooth_thickness_mm``) override what the
conversion derives.
"""

from typing import Any

from gearvib.rexs.bodies import gear_inertia
from gearvib.rexs.custom_data import custom_data
from gearvib.rexs.gear_data import iso_pair
from gearvib.rexs.model import Component, RexsModel
from gearvib.rexs.planetary_import import checked_table, stage_name, youngs_modulus_GPa
from gearvib.rexs.stages import Mesh, shaft_of
from gearvib.rexs.supports import body_bearings
from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.schemas.iso21771 import IsoGearPairDesign
from gearvib.solver.mesh.iso_design import unmodified_gear_pair

DEFAULT_TORQUE_NM = 100.0
"""Pinion torque when no external load on the stage's shafts gives one, N·m."""
_GEAR_OVERRIDES = ("modifications", "form_diameter_mm", "transverse_tooth_thickness_mm")


def _shaft_torque(model: RexsModel, gear: Component) -> float | None:
    shaft = shaft_of(model, gear.id)
    if shaft is None:
        return None
    for part in model.partners("assembly", shaft.id, "assembly", "part"):
        load = model.components[part]
        torque = load.value("torque_around_u_axis")
        if load.type == "external_load" and torque:
            return abs(float(torque))
    return None


def pinion_torque(model: RexsModel, mesh: Mesh, warnings: list[str]) -> float:
    """The torque on the pinion, N·m."""
    torque = _shaft_torque(model, mesh.gear_1)
    if torque is not None:
        return torque
    gear_torque = _shaft_torque(model, mesh.gear_2)
    if gear_torque is not None:
        ratio = float(mesh.gear_2.value("number_of_teeth")) / float(
            mesh.gear_1.value("number_of_teeth")
        )
        return gear_torque / ratio
    warnings.append(
        f"{mesh.stage.label}: no external load torque on its shafts; {DEFAULT_TORQUE_NM:g} N·m "
        "assumed on the pinion"
    )
    return DEFAULT_TORQUE_NM


def pair_design(model: RexsModel, mesh: Mesh, warnings: list[str]) -> dict[str, Any]:
    """The gear-pair design document of ``mesh``."""
    pair = iso_pair(model, mesh.stage, mesh.gear_1, mesh.gear_2, warnings)
    table = checked_table(mesh, pair, warnings)
    width = min(pair.pinion.face_width_mm, pair.gear.face_width_mm)
    bodies = {}
    for name, component, iso, row in (
        ("pinion", mesh.gear_1, pair.pinion, table.pinion),
        ("gear", mesh.gear_2, pair.gear, table.gear),
    ):
        body = gear_inertia(model, component, iso, row, pair.normal_module_mm, warnings)
        body["bearings"] = body_bearings(model, component, [], width, 0.0, warnings)
        bodies[name] = {**iso.model_dump(), **body}
    data = custom_data(mesh.stage)
    stiffness = data.get("mesh_stiffness")
    if stiffness is None:
        modulus = youngs_modulus_GPa(model, [mesh.gear_1, mesh.gear_2])
        stiffness = {"method": "iso6336", "youngs_modulus_GPa": modulus}
        warnings.append(
            f"{mesh.stage.label}: mesh stiffness estimated by ISO 6336-1 (E = {modulus:g} GPa)"
        )
    iso_design = IsoGearPairDesign.model_validate(
        {
            **pair.model_dump(exclude={"pinion", "gear"}),
            "name": stage_name(mesh.stage),
            **bodies,
            "torque_Nm": pinion_torque(model, mesh, warnings),
            "relative_twist_deg": data.get("relative_twist_deg", 0.0),
            "mesh_stiffness": stiffness,
        }
    )
    document = unmodified_gear_pair(iso_design, table).model_dump(mode="json")
    operating = data.get("transverse_operating_pressure_angle_deg")
    if operating is not None:
        document["transverse_pressure_angle_deg"] = None
        document["transverse_operating_pressure_angle_deg"] = operating
    for name, component in (("pinion", mesh.gear_1), ("gear", mesh.gear_2)):
        own = custom_data(component)
        document[name].update({key: own[key] for key in _GEAR_OVERRIDES if key in own})
    return GearPairDesign.model_validate(document).model_dump(mode="json")
