"""Bearing matrix, Eq. (2.14) with B₆,₆ = B₁₂,₁₂ = k^Az + k^Bz (docs/readings.md#r2-6)."""

import numpy as np
import pytest
from support import load_example

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.bearings import bearing_matrix


def test_eq_2_14_entries_for_table_2_1() -> None:
    document = load_example("mesh--table2.1-modified-helical")["design"]
    document["pinion"]["center_of_mass_mm"] = 3.0
    document["pinion"]["bearings"][0]["kappa_tilt_Nm_per_rad"] = 50.0
    document["gear"]["bearings"][1]["kappa_rotation_Nm_per_rad"] = 7.0
    b = bearing_matrix(GearPairDesign.model_validate(document))
    k, kz, e = 1e8, 1e7, 3e-3
    la, lb = -10e-3, 10e-3
    assert b[0, 0] == pytest.approx(50.0 + k * (la - e) ** 2 + k * (lb - e) ** 2)
    assert b[1, 1] == pytest.approx(b[0, 0])
    assert b[0, 4] == pytest.approx(k * (e - la) + k * (e - lb))
    assert b[1, 3] == pytest.approx(-b[0, 4])
    assert b[3, 3] == b[4, 4] == pytest.approx(2 * k)
    assert b[5, 5] == pytest.approx(2 * kz)  # docs/readings.md#r2-6: axial, not κ
    assert b[8, 8] == pytest.approx(7.0)
    assert b[6, 10] == pytest.approx(0.0, abs=1e-9)  # gear bearings symmetric about its mass centre
    np.testing.assert_allclose(b, b.T)
    assert np.all(np.linalg.eigvalsh(b) >= -1e-6)


def test_single_bearing_body() -> None:
    document = load_example("mesh--table2.1-modified-helical")["design"]
    document["gear"]["bearings"] = [document["gear"]["bearings"][0]]
    b = bearing_matrix(GearPairDesign.model_validate(document))
    assert b[9, 9] == pytest.approx(1e8)
    assert b[7, 7] == pytest.approx(1e8 * 0.01**2)
