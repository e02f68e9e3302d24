"""REXS gear data in ISO 21771 terms: one mesh as an :class:`IsoPairGeometry`.

Read per gear: ``number_of_teeth``, ``normal_module``, ``helix_angle_reference_diameter``
(signed: positive for a right hand), ``face_width``, ``tip_diameter``, ``root_diameter``, and
from its flanks (``flank`` relation) ``normal_pressure_angle`` and
``addendum_modification_coefficient`` (x = 0, with a warning, when absent). The basic rack comes
from the gear's tool (``ordered_reference``): h_fP* = the tool's addendum coefficient, ρ_fP* =
its tip radius factor (ISO 53 defaults without a tool). Per stage: ``center_distance`` and its
allowance (``upper_center_distance_allowance``, or the DIN 3964 ``center_distance_tolerance_
field``). Face offsets are the gears' axial positions from the mesh plane: gearvib's own
``mesh_plane_mm`` on the stage, else the midpoint between the gears' mid faces.
"""

from typing import Any, Literal

from gearvib.rexs.custom_data import custom_data
from gearvib.rexs.errors import RexsError
from gearvib.rexs.model import Component, RexsModel
from gearvib.rexs.supports import axial_coordinate, gear_axis
from gearvib.rexs.tolerances import din3964_allowance_mm
from gearvib.schemas.iso21771 import BasicRack, IsoGear, IsoPairGeometry

TOOL_TYPES = ("rack_shaped_tool", "cutter_wheel_tool")


def required(component: Component, attribute: str) -> Any:
    """The attribute's value; RexsError naming the component when it is missing."""
    value = component.value(attribute)
    if value is None:
        raise RexsError(component.label, f"required attribute {attribute} is missing")
    return value


def _flank_value(model: RexsModel, gear: Component, attribute: str) -> float | None:
    values = []
    for relation in model.relations_of("flank", gear.id, "gear"):
        for ref in relation.refs:
            if ref.role in ("left", "right"):
                value = model.components[ref.id].value(attribute)
                if value is not None:
                    values.append(float(value))
    if not values:
        value = gear.value(attribute)
        return None if value is None else float(value)
    if max(values) - min(values) > 1e-12 * max(1.0, abs(max(values))):
        raise RexsError(
            gear.label,
            f"its left and right flanks differ in {attribute} ({values}): "
            "asymmetric flanks are not supported",
        )
    return values[0]


def basic_rack(model: RexsModel, gear: Component) -> BasicRack:
    """The basic rack the gear's tool generates (ISO 53 defaults without a tool)."""
    for tool_id in model.partners("ordered_reference", gear.id, "origin", "referenced"):
        tool = model.components[tool_id]
        if tool.type in TOOL_TYPES:
            dedendum = tool.value("addendum_coefficient_reference_profile")
            fillet = tool.value("tip_radius_factor")
            defaults = BasicRack()
            return BasicRack(
                dedendum_coefficient=defaults.dedendum_coefficient
                if dedendum is None
                else dedendum,
                root_fillet_radius_coefficient=(
                    defaults.root_fillet_radius_coefficient if fillet is None else fillet
                ),
            )
    return BasicRack()


def iso_gear(model: RexsModel, gear: Component, offset_mm: float, warnings: list[str]) -> IsoGear:
    """One gear in ISO 21771 terms."""
    shift = _flank_value(model, gear, "addendum_modification_coefficient")
    if shift is None:
        warnings.append(
            f"{gear.label}: no addendum_modification_coefficient; profile shift x = 0 assumed"
        )
    return IsoGear(
        teeth=int(required(gear, "number_of_teeth")),
        internal=gear.type == "ring_gear",
        profile_shift=0.0 if shift is None else shift,
        face_width_mm=float(required(gear, "face_width")),
        face_offset_mm=offset_mm,
        tip_diameter_mm=gear.value("tip_diameter"),
        root_diameter_mm=gear.value("root_diameter"),
        basic_rack=basic_rack(model, gear),
    )


def _same(stage: Component, pinion: Component, gear: Component, name: str, value: Any) -> Any:
    mate = value(gear)
    own = value(pinion)
    if abs(own - mate) > 1e-9 * max(1.0, abs(own)):
        raise RexsError(
            stage.label, f"its gears {pinion.id} and {gear.id} differ in {name} ({own} ≠ {mate})"
        )
    return own


def _offsets(stage: Component, pinion: Component, gear: Component) -> tuple[float, float]:
    axis = gear_axis(pinion)
    here, there = axial_coordinate(pinion, axis), axial_coordinate(gear, axis)
    if here is None or there is None:
        return 0.0, 0.0
    plane = custom_data(stage).get("mesh_plane_mm")
    middle = (here + there) / 2 if plane is None else float(plane)
    return here - middle, there - middle


def _hand(
    stage: Component, pinion: Component, gear: Component, internal: bool
) -> Literal["left", "right"]:
    beta_p = float(pinion.value("helix_angle_reference_diameter") or 0.0)
    beta_g = float(gear.value("helix_angle_reference_diameter") or 0.0)
    if beta_p != 0 and beta_g != 0 and (beta_p * beta_g > 0) != internal:
        raise RexsError(
            stage.label,
            f"helix hands of gears {pinion.id} and {gear.id} do not mesh "
            f"(an {'internal pair needs the same' if internal else 'external pair needs opposite'}"
            " hands)",
        )
    return "left" if beta_p < 0 else "right"


def allowance_mm(stage: Component, center_distance_mm: float | None) -> float | None:
    """How far the centre distance may exceed the backlash-free one, mm, or None."""
    upper = stage.value("upper_center_distance_allowance")
    if upper is not None:
        return abs(float(upper)) * 1e-3  # µm in REXS
    field = stage.value("center_distance_tolerance_field_din_3964_1980")
    if field is None or center_distance_mm is None:
        return None
    return din3964_allowance_mm(int(field), center_distance_mm, f"{stage.label}")


def iso_pair(
    model: RexsModel, stage: Component, pinion: Component, gear: Component, warnings: list[str]
) -> IsoPairGeometry:
    """The mesh of ``stage`` between ``pinion`` (external) and ``gear`` in ISO 21771 terms."""
    internal = gear.type == "ring_gear"
    module = _same(
        stage, pinion, gear, "normal_module", lambda g: float(required(g, "normal_module"))
    )
    beta = _same(
        stage,
        pinion,
        gear,
        "helix angle",
        lambda g: abs(float(g.value("helix_angle_reference_diameter") or 0.0)),
    )

    def pressure_angle(g: Component) -> float:
        value = _flank_value(model, g, "normal_pressure_angle")
        if value is None:
            raise RexsError(g.label, "required attribute normal_pressure_angle is missing")
        return value

    alpha = _same(stage, pinion, gear, "normal_pressure_angle", pressure_angle)
    offset_pinion, offset_gear = _offsets(stage, pinion, gear)
    center = stage.value("center_distance")
    return IsoPairGeometry(
        normal_module_mm=module,
        normal_pressure_angle_deg=alpha,
        helix_angle_deg=beta,
        hand=_hand(stage, pinion, gear, internal),
        pinion=iso_gear(model, pinion, offset_pinion, warnings),
        gear=iso_gear(model, gear, offset_gear, warnings),
        center_distance_mm=None if center is None else abs(float(center)),
        center_distance_allowance_mm=allowance_mm(stage, center),
    )
