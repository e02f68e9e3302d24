"""A hand-written REXS cylindrical stage as a gear-pair design: geometry from ISO 21771 (d_a =
m (z + 2), d_f = m (z − 2.5) for x = 0 and the ISO 53 rack), torque from the load on the pinion
shaft, and what the file lacks estimated and reported."""

from math import cos, pi, radians

import pytest
from rexs.rexs_files import pair_xml

from gearvib.rexs.designs_from_rexs import import_designs
from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.involute import pair_geometry


def test_stage_imports_as_a_gear_pair() -> None:
    imported = import_designs(pair_xml())
    (document,) = imported.designs
    design = GearPairDesign.model_validate(document)
    assert "Stage [1]" in design.name and "cylindrical_stage 1" in design.name
    assert (design.pinion.teeth, design.gear.teeth) == (20, 40)
    assert design.torque_Nm == 150.0
    assert design.pinion.tip_diameter_mm == pytest.approx(3.0 * 22, rel=1e-12)
    assert design.gear.root_diameter_mm == pytest.approx(3.0 * 37.5, rel=1e-12)
    geometry = pair_geometry(design)
    assert geometry.base_radius_pinion_m == pytest.approx(0.03 * cos(radians(20)), rel=1e-12)
    assert geometry.operating_pressure_angle_rad == pytest.approx(radians(20), rel=1e-12)
    steel_disc = 7850 * pi * 0.03**2 * 0.03  # d = 60 mm, b = 30 mm, no material in the file
    assert design.pinion.mass_kg == pytest.approx(steel_disc, rel=1e-12)
    text = "\n".join(imported.warnings)
    assert "no material density; 7850 kg/m³ assumed" in text
    assert "no positioned bearing in the file" in text
    assert "mesh stiffness estimated by ISO 6336-1" in text
    assert "profile shift x = 0 assumed" in text


def test_without_a_load_the_stated_default_torque_is_reported() -> None:
    document = pair_xml().replace(
        b'<attribute id="torque_around_u_axis" unit="N m">150.0</attribute>', b""
    )
    imported = import_designs(document)
    assert imported.designs[0]["torque_Nm"] == 100.0
    assert any("100 N·m assumed on the pinion" in warning for warning in imported.warnings)
