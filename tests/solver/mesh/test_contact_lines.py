"""Contact lines on the plane of action: spacing, inclination, clipping, total length."""

from math import cos, tan

import numpy as np
import pytest
from support import load_example

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.contact_lines import contact_field, contact_lines
from gearvib.solver.mesh.involute import pair_geometry


def _design(name: str) -> GearPairDesign:
    return GearPairDesign.model_validate(load_example(f"mesh--{name}")["design"])


def test_helical_lines_are_inclined_spaced_and_clipped() -> None:
    design = _design("table2.1-unmodified-helical")
    geometry = pair_geometry(design)
    field = contact_field(design, geometry, 40)
    lines = contact_lines(field, geometry, 0.37)
    n = field.segments_per_line
    active = [k for k in range(field.n_lines) if lines.length_m[k * n : (k + 1) * n].sum() > 0]
    assert len(active) >= 2
    for k in active:
        seg = slice(k * n, (k + 1) * n)
        slope = np.diff(lines.b_m[seg]) / np.diff(lines.c_m[seg])
        np.testing.assert_allclose(slope, tan(geometry.base_helix_angle_rad), rtol=1e-12)
        assert np.all(
            (lines.b_m[seg] >= field.b_start_m - 1e-12) & (lines.b_m[seg] <= field.b_end_m + 1e-12)
        )
        assert np.all((lines.c_m[seg] >= -0.01) & (lines.c_m[seg] <= 0.01))
    # Neighbouring lines are one transverse base pitch apart at equal c.
    k0, k1 = active[0], active[1]
    b0 = lines.b_m[k0 * n] + (0.0 - lines.c_m[k0 * n]) * tan(geometry.base_helix_angle_rad)
    b1 = lines.b_m[k1 * n] + (0.0 - lines.c_m[k1 * n]) * tan(geometry.base_helix_angle_rad)
    assert b1 - b0 == pytest.approx(geometry.base_pitch_m, rel=1e-12)


def test_mean_contact_length_is_eps_alpha_face_over_cos_psi() -> None:
    """Mean total contact length over a mesh period = ε_α b / cos ψ (ISO 6336-1)."""
    design = _design("table2.1-unmodified-helical")
    geometry = pair_geometry(design)
    field = contact_field(design, geometry, 40)
    total = [contact_lines(field, geometry, p).total_length_m for p in np.arange(400) / 400]
    expected = geometry.contact_ratio_transverse * 0.020 / cos(geometry.base_helix_angle_rad)
    assert np.mean(total) == pytest.approx(expected, rel=2e-3)


def test_spur_contact_alternates_between_one_and_two_pairs() -> None:
    design = _design("table2.1-unmodified-spur")
    geometry = pair_geometry(design)
    field = contact_field(design, geometry, 10)
    totals = np.array(
        [contact_lines(field, geometry, p).total_length_m for p in np.arange(1000) / 1000]
    )
    assert set(np.round(totals * 1e3, 9)) == {20.0, 40.0}
    two_pair_fraction = np.mean(totals > 0.03)
    assert two_pair_fraction == pytest.approx(geometry.contact_ratio_transverse - 1, abs=2e-3)


def test_position_is_periodic_with_one_mesh_period() -> None:
    design = _design("table2.1-unmodified-helical")
    geometry = pair_geometry(design)
    field = contact_field(design, geometry, 20)
    a, b = contact_lines(field, geometry, 0.2), contact_lines(field, geometry, 3.2)
    np.testing.assert_allclose(a.b_m, b.b_m, atol=1e-15)
    np.testing.assert_allclose(a.length_m, b.length_m, atol=1e-15)
