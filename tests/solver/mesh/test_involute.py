"""Involute pair geometry against the reading of Table 2.1 in docs/readings.md#r2-10."""

import pytest
from support import load_example

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.involute import meshing_violations, pair_geometry


def table21() -> GearPairDesign:
    return GearPairDesign.model_validate(
        load_example("geometry--table2.1-modified-helical")["design"]
    )


def test_table21_geometry() -> None:
    """Base radii 35.20 / 45.63 mm, 29.6° reference pressure angle, ε_α 1.424, ε_β 1.303."""
    g = pair_geometry(table21())
    assert g.base_radius_pinion_m * 1e3 == pytest.approx(35.20, abs=0.005)
    assert g.base_radius_gear_m * 1e3 == pytest.approx(45.63, abs=0.005)
    assert g.reference_pressure_angle_rad * 180 / 3.141592653589793 == pytest.approx(29.6, abs=0.05)
    assert g.contact_ratio_transverse == pytest.approx(1.424, abs=5e-4)
    assert g.contact_ratio_overlap == pytest.approx(1.303, abs=5e-4)
    assert meshing_violations(g) == []


def test_reference_pressure_angle_input_is_equivalent() -> None:
    design = table21()
    g = pair_geometry(design)
    alt = design.model_copy(
        update={
            "transverse_operating_pressure_angle_deg": None,
            "transverse_pressure_angle_deg": g.reference_pressure_angle_rad
            * 180
            / 3.141592653589793,
        }
    )
    assert pair_geometry(alt).operating_pressure_angle_rad == pytest.approx(
        g.operating_pressure_angle_rad, rel=1e-12
    )


def test_interference_and_low_contact_ratio_are_reported() -> None:
    design = table21()
    big_tip = design.model_copy(
        update={"gear": design.gear.model_copy(update={"tip_diameter_mm": 130.0})}
    )
    assert meshing_violations(pair_geometry(big_tip))[0][0] == ("gear", "tip_diameter_mm")
    stubby = design.model_copy(
        update={
            "base_helix_angle_deg": 0.0,
            "pinion": design.pinion.model_copy(update={"tip_diameter_mm": 76.0}),
            "gear": design.gear.model_copy(update={"tip_diameter_mm": 97.0}),
        }
    )
    location, message = meshing_violations(pair_geometry(stubby))[0]
    assert location == ("pinion", "tip_diameter_mm")
    assert "contact ratio" in message


def test_operating_helix_and_normal_pressure_angles() -> None:
    """sin ψ_b = sin β_w cos α_wn holds for any involute helicoid (independent identity)."""
    from math import cos, sin

    g = pair_geometry(table21())
    assert sin(g.base_helix_angle_rad) == pytest.approx(
        sin(g.operating_helix_angle_rad) * cos(g.normal_operating_pressure_angle_rad), rel=1e-12
    )
    assert g.normal_operating_pressure_angle_rad < g.operating_pressure_angle_rad
