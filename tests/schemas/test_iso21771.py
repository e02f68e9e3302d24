"""ISO 21771 input, micro-geometry and topography schemas: what they accept and reject."""

from typing import Any

import pytest
from pydantic import TypeAdapter, ValidationError

from gearvib.schemas.iso21771 import IsoGearPairDesign, IsoInput, IsoPairGeometry
from gearvib.schemas.micro_geometry import MicroGeometry
from gearvib.schemas.modifications import Topography

PAIR: dict[str, Any] = {
    "normal_module_mm": 3.0,
    "pinion": {"teeth": 20, "face_width_mm": 20.0},
    "gear": {"teeth": 40, "face_width_mm": 20.0},
}


def _with(part: str, **fields: Any) -> dict[str, Any]:
    return {**PAIR, part: {**PAIR[part], **fields}}


def test_defaults_are_the_iso_53_basic_rack_and_a_right_hand_spur_pair() -> None:
    pair = IsoPairGeometry.model_validate(PAIR)
    rack = pair.pinion.basic_rack
    assert (rack.addendum_coefficient, rack.dedendum_coefficient) == (1.0, 1.25)
    assert rack.root_fillet_radius_coefficient == 0.38
    assert (pair.normal_pressure_angle_deg, pair.helix_angle_deg, pair.hand) == (20.0, 0.0, "right")
    assert pair.center_distance_mm is None and not pair.gear.internal


@pytest.mark.parametrize(
    ("document", "words"),
    [
        (_with("pinion", tip_diameter_mm=66.0, tip_alteration_coefficient=0.0), "at most one"),
        (_with("pinion", internal=True), "pinion must be external"),
        (_with("gear", tooth_thickness_allowance_mm=0.05), "less than or equal to 0"),
        (_with("gear", teeth=2), "greater than or equal to 3"),
        ({**PAIR, "hand": "up"}, "'left' or 'right'"),
        ({**PAIR, "normal_module_mm": 0}, "greater than 0"),
    ],
)
def test_bad_geometry_is_rejected_naming_the_rule(document: dict[str, Any], words: str) -> None:
    with pytest.raises(ValidationError, match=words):
        IsoPairGeometry.model_validate(document)


def test_the_input_union_tells_a_design_from_a_geometry_by_kind() -> None:
    adapter: TypeAdapter[Any] = TypeAdapter(IsoInput)
    assert type(adapter.validate_python(PAIR)) is IsoPairGeometry
    with pytest.raises(ValidationError, match="torque_Nm"):
        adapter.validate_python({**PAIR, "kind": "gear-pair-iso"})
    body = {
        "mass_kg": 1.0,
        "tilting_inertia_kg_m2": 0.01,
        "rotational_inertia_kg_m2": 0.01,
        "bearings": [{"position_mm": 0.0, "k_radial_N_per_m": 1e8, "k_axial_N_per_m": 1e7}],
    }
    design = {
        **PAIR,
        "kind": "gear-pair-iso",
        "pinion": {**PAIR["pinion"], **body},
        "gear": {**PAIR["gear"], **body},
        "torque_Nm": 100.0,
    }
    assert type(adapter.validate_python(design)) is IsoGearPairDesign


@pytest.mark.parametrize(
    ("micro", "words"),
    [
        ({"tip_relief": {"amount_um": 5.0}}, "exactly one of length_mm and start_diameter_mm"),
        (
            {"root_relief": {"amount_um": 5.0, "length_mm": 1.0, "start_diameter_mm": 60.0}},
            "exactly one",
        ),
        ({"tip_relief": {"amount_um": 5.0, "length_mm": 1.0, "shape": "cubic"}}, "'arc'"),
        ({"profile_crowning_um": -1.0}, "greater than or equal to 0"),
        ({"end_relief": [{"amount_um": 1.0, "length_mm": 1.0}] * 3}, "at most 2"),
    ],
)
def test_bad_micro_geometry_is_rejected(micro: dict[str, Any], words: str) -> None:
    with pytest.raises(ValidationError, match=words):
        MicroGeometry.model_validate(micro)


GRID: dict[str, Any] = {
    "roll_angles_deg": [10.0, 20.0, 30.0],
    "face_positions_mm": [-10.0, 10.0],
    "amounts_um": [[1.0, 2.0], [0.0, 0.0], [3.0, -4.0]],
}


@pytest.mark.parametrize(
    ("changes", "words"),
    [
        ({"diameters_mm": [60.0, 62.0, 64.0]}, "exactly one of roll_angles_deg and diameters_mm"),
        ({"roll_angles_deg": [10.0, 30.0, 20.0]}, "profile nodes must increase"),
        ({"face_positions_mm": [10.0, -10.0]}, "face_positions_mm must increase"),
        ({"amounts_um": [[1.0, 2.0], [0.0, 0.0]]}, "one row per profile node"),
        ({"amounts_um": [[1.0], [0.0], [3.0]]}, "one value per face position"),
        ({"amounts_um": [[1.0, 2.0], [0.0, 0.0], [3.0, 600.0]]}, "within ±500"),
    ],
)
def test_bad_topography_grids_are_rejected(changes: dict[str, Any], words: str) -> None:
    with pytest.raises(ValidationError, match=words):
        Topography.model_validate({**GRID, **changes})


def test_a_topography_reports_its_deepest_value_as_its_amount() -> None:
    assert Topography.model_validate(GRID).amount_um == 4.0
