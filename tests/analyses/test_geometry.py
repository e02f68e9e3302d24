"""The ``geometry`` analysis end to end in-process."""

import pytest
from support import load_example

from gearvib.analyses.base import InputRuleError
from gearvib.jobs.inline import run_job_inline


def test_geometry_contract_names() -> None:
    result = run_job_inline(load_example("geometry--table2.1-modified-helical"))
    assert result["contact_ratio_transverse"] == pytest.approx(1.424, abs=5e-4)
    assert result["contact_ratio_overlap"] == pytest.approx(1.303, abs=5e-4)
    spur = run_job_inline(load_example("geometry--table2.1-unmodified-spur"))
    assert spur["contact_ratio_overlap"] == 0


def test_non_meshing_pair_is_rejected_with_its_field() -> None:
    document = load_example("geometry--table2.1-unmodified-spur")
    document["design"]["gear"]["tip_diameter_mm"] = 130.0
    with pytest.raises(InputRuleError) as raised:
        run_job_inline(document)
    assert raised.value.loc == ("design", "gear", "tip_diameter_mm")


def test_planetary_geometry_assembly_and_phases() -> None:
    """Z_s = 30, Z_r = 70: (Z_s + Z_r)/N integer for N = 4, 5; k = Z_s mod N sets the phases."""
    four = run_job_inline(load_example("geometry--table5.1-p4"))
    assert four["assembly"]["assemblable"] and four["spacing_pattern"] == "equal"
    assert four["assembly"]["tooth_sum"] == 100
    assert [p["sun_planet_phase_cycles"] for p in four["planets"]] == pytest.approx(
        [0, 0.5, 0, 0.5]
    )
    assert four["carrier_radius_mm"] == pytest.approx(
        four["ring_side_center_distance_mm"], rel=1e-9
    )
    assert four["ratio_ring_fixed"] == pytest.approx(1 + 70 / 30)
    five = run_job_inline(load_example("geometry--table5.1-p5"))
    assert all(p["sun_planet_phase_cycles"] == pytest.approx(0) for p in five["planets"])


def test_unassemblable_planet_angles_are_reported_with_nearest() -> None:
    document = load_example("geometry--table5.1-p4")
    document["design"] |= {"planet_spacing": "custom", "planet_angles_deg": [0, 91, 180, 270]}
    result = run_job_inline(document)
    assert not result["assembly"]["assemblable"]
    second = result["assembly"]["planets"][1]
    assert not second["assemblable"] and second["nearest_angle_deg"] == pytest.approx(90.0)
