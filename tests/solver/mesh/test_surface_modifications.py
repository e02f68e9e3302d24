"""Tooth surface modifications h(b, c): Table 2.2 expressed exactly, tables, misalignment."""

from math import cos, pi

import numpy as np
import pytest
from support import load_example

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.contact_lines import contact_field
from gearvib.solver.mesh.involute import pair_geometry
from gearvib.solver.mesh.surface_modifications import (
    flank_ranges,
    misalignment_separation_m,
    separation_m,
    separation_tables,
)

DEG = pi / 180


def _modified() -> GearPairDesign:
    return GearPairDesign.model_validate(load_example("mesh--table2.1-modified-helical")["design"])


def _b_at_gear_roll(design: GearPairDesign, roll_deg: float) -> float:
    g = pair_geometry(design)
    return g.line_of_action_length_m - roll_deg * DEG * g.base_radius_gear_m


def test_table_2_2_profile_crowns_on_the_gear() -> None:
    """Quadratic tip crown 10 µm from 26° to the gear tip; quadratic root crown 10 µm 26° → 17°."""
    design = _modified()
    g = pair_geometry(design)
    _, gear_flank = flank_ranges(design, g)

    def at(roll_deg: float) -> float:
        b_m = np.array([_b_at_gear_roll(design, roll_deg)])
        return float(separation_m(design, g, b_m, np.array([0.0]))[0])

    assert at(26.0) == pytest.approx(0.0, abs=1e-15)
    assert at(17.0) == pytest.approx(10e-6, rel=1e-12)
    assert at(gear_flank.tip_roll_rad / DEG) == pytest.approx(10e-6, rel=1e-12)
    # Quadratic: half-way from 26° towards 17° the crown is a quarter of its amount.
    assert at(21.5) == pytest.approx(2.5e-6, rel=1e-12)
    assert gear_flank.tip_roll_rad / DEG == pytest.approx(32.35, abs=0.01)


def test_table_2_2_circular_lead_crown() -> None:
    design = _modified()
    g = pair_geometry(design)
    b_mid = _b_at_gear_roll(design, 26.0)
    c = np.array([-0.010, -0.005, 0.0, 0.005, 0.010])
    h = separation_m(design, g, np.full(5, b_mid), c)
    radius = (0.01**2 + 10e-6**2) / (2 * 10e-6)
    expected = radius - np.sqrt(radius**2 - c**2)
    np.testing.assert_allclose(h, expected, rtol=1e-9, atol=1e-15)
    assert h[0] == pytest.approx(10e-6, rel=1e-12) and h[2] == 0.0


def test_tables_reproduce_exact_separation() -> None:
    design = _modified()
    g = pair_geometry(design)
    field = contact_field(design, g, 40)
    tables = separation_tables(design, g, field)
    rng = np.random.default_rng(4)
    b = rng.uniform(field.b_start_m, field.b_end_m, 500)
    c = rng.uniform(field.c_lo_m, field.c_hi_m, 500)
    np.testing.assert_allclose(tables.evaluate(b, c), separation_m(design, g, b, c), atol=2e-10)


def test_misalignment_is_a_rigid_pinion_twist() -> None:
    """−h cos ψ of a pre-twist γ equals the −A_p θ_p term of Eq. (2.1) with θ_p = γ."""
    design = _modified()
    g = pair_geometry(design)
    b, c = np.array([0.012, 0.02]), np.array([-0.008, 0.006])
    gamma = 1e-4
    h = misalignment_separation_m(design, g, b, c, gamma)
    psi = g.base_helix_angle_rad
    a_p = c * cos(psi) + b * np.sin(psi)
    np.testing.assert_allclose(-h * cos(psi), -a_p * gamma, rtol=1e-12)


def test_other_modification_types() -> None:
    document = load_example("mesh--table2.1-unmodified-helical")["design"]
    document["pinion"]["modifications"] = [
        {"type": "tip-relief", "amount_um": 8.0, "start_diameter_mm": 80.0, "shape": "linear"},
        {"type": "lead-end-relief", "amount_um": 4.0, "length_mm": 2.0, "side": "end"},
        {"type": "helix-slope", "amount_um": 6.0},
        {"type": "profile-crown", "amount_um": 3.0},
    ]
    design = GearPairDesign.model_validate(document)
    g = pair_geometry(design)
    pinion_flank, _ = flank_ranges(design, g)
    tip_b = pinion_flank.tip_roll_rad * g.base_radius_pinion_m
    h_tip = separation_m(design, g, np.array([tip_b]), np.array([0.0]))[0]
    assert h_tip == pytest.approx(8e-6 + 3e-6, rel=1e-9)
    mid_b = 0.5 * (pinion_flank.sap_roll_rad + pinion_flank.tip_roll_rad) * g.base_radius_pinion_m
    h_edges = separation_m(design, g, np.full(3, mid_b), np.array([-0.01, 0.009, 0.01]))
    assert h_edges[0] == pytest.approx(-3e-6, abs=1e-12)
    assert h_edges[1] == pytest.approx(2.7e-6 + 2e-6, abs=1e-12)
    assert h_edges[2] == pytest.approx(3e-6 + 4e-6, abs=1e-12)
