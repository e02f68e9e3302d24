"""Round trips: design → REXS 1.6 (XML and JSON) → design unchanged to float precision (the name
gains the REXS stage reference once), and REXS → design → REXS keeps what gearvib reads."""

import json
from typing import Any

import pytest
from rexs.rexs_files import fva_file
from support import EXAMPLES

from gearvib.rexs.designs_from_rexs import import_designs
from gearvib.rexs.export import export_design
from gearvib.rexs.model import Component, RexsModel
from gearvib.rexs.reader import read_rexs
from gearvib.rexs.stages import meshes, planetary_stages
from gearvib.rexs.writer import write_rexs
from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.schemas.planetary import PlanetaryDesign

FLOAT_PRECISION = 1e-12


def _examples(kind: str) -> list[str]:
    names = []
    for path in sorted(EXAMPLES.glob("*--*.json")):
        design = json.loads(path.read_text()).get("design")
        if not isinstance(design, dict):
            continue
        planetary = design.get("kind") == kind and "sun_teeth" in design
        if planetary or (kind == "gear-pair" and "pinion" in design):
            names.append(path.stem)
    return names


def _design(name: str) -> GearPairDesign | PlanetaryDesign:
    document = json.loads((EXAMPLES / f"{name}.json").read_text())["design"]
    if "sun_teeth" in document:
        return PlanetaryDesign.model_validate(document)
    return GearPairDesign.model_validate(document)


def assert_same(stored: Any, got: Any, path: str = "$") -> None:
    """Equal leaves; floats to FLOAT_PRECISION relative (absolute below 1)."""
    if isinstance(stored, dict):
        assert isinstance(got, dict) and stored.keys() == got.keys(), path
        for key in stored:
            assert_same(stored[key], got[key], f"{path}.{key}")
    elif isinstance(stored, list):
        assert isinstance(got, list) and len(stored) == len(got), path
        for index, (a, b) in enumerate(zip(stored, got, strict=True)):
            assert_same(a, b, f"{path}[{index}]")
    elif isinstance(stored, float) and not isinstance(got, bool):
        assert got == pytest.approx(stored, rel=FLOAT_PRECISION, abs=FLOAT_PRECISION), path
    else:
        assert stored == got, path


def _round_trip(design: GearPairDesign | PlanetaryDesign, form: str) -> dict[str, Any]:
    imported = import_designs(write_rexs(export_design(design), form))  # type: ignore[arg-type]
    (only,) = imported.designs
    return only


@pytest.mark.parametrize("form", ["xml", "json"])
@pytest.mark.parametrize("name", _examples("gear-pair")[:6] + _examples("planetary"))
def test_design_to_rexs_to_design(name: str, form: str) -> None:
    design = _design(name)
    once = _round_trip(design, form)
    original = design.model_dump(mode="json")
    stage_type = "planetary_stage" if design.kind == "planetary" else "cylindrical_stage"
    reference = f" (REXS {stage_type} "
    if reference in original["name"]:
        assert once["name"] == original["name"]
    else:
        assert once["name"].startswith(original["name"] + reference)
    assert_same({**original, "name": once["name"]}, once)
    twice = _round_trip(type(design).model_validate(once), form)
    assert_same(once, twice)


def _gear_values(model: RexsModel, gear: Component) -> dict[str, Any]:
    flanks = [
        model.components[ref.id]
        for relation in model.relations_of("flank", gear.id, "gear")
        for ref in relation.refs
        if ref.role == "left"
    ]
    values = {key: gear.value(key) for key in ("number_of_teeth", "normal_module", "face_width")}
    values["helix"] = gear.value("helix_angle_reference_diameter") or 0.0
    values["alpha_n"] = flanks[0].value("normal_pressure_angle")
    values["x"] = flanks[0].value("addendum_modification_coefficient") or 0.0
    return values


def _stage_values(model: RexsModel) -> dict[str, Any]:
    stage = planetary_stages(model, meshes(model))[0]
    return {
        "sun": _gear_values(model, stage.sun),
        "ring": _gear_values(model, stage.ring),
        "planets": [_gear_values(model, planet) for planet in stage.planets],
        "center_distances": [
            m.stage.value("center_distance") for m in (*stage.sun_meshes, *stage.ring_meshes)
        ],
    }


def test_rexs_to_design_to_rexs_keeps_the_gear_data() -> None:
    data = fva_file(".rexs").read_bytes()
    original, _ = read_rexs(data)
    design = PlanetaryDesign.model_validate(import_designs(data).designs[0])
    written, _ = read_rexs(write_rexs(export_design(design)))
    assert written.version == "1.6"
    assert_same(_stage_values(original), _stage_values(written))
    again = import_designs(write_rexs(export_design(design), "json")).designs[0]
    assert_same(design.model_dump(mode="json"), again)


def test_face_offsets_round_trip() -> None:
    document = json.loads((EXAMPLES / "geometry--table2.1-unmodified-spur.json").read_text())
    document = document["design"]
    document["pinion"]["face_offset_mm"] = 1.5
    design = GearPairDesign.model_validate(document)
    again = _round_trip(design, "xml")
    assert (again["pinion"]["face_offset_mm"], again["gear"]["face_offset_mm"]) == (1.5, 0.0)
