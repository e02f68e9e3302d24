"""Force–deflection table for the multiple-scales analysis (Chapter 4 input)."""

from math import cos

import numpy as np
import pytest
from support import load_example

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.force import PairMesh
from gearvib.solver.mesh.spring_network import weighted_stiffness
from gearvib.solver.oscillator.force_deflection import force_deflection_table


def test_unmodified_pair_is_linear_in_transmission_error() -> None:
    design = GearPairDesign.model_validate(
        load_example("mesh--table2.1-unmodified-helical")["design"]
    )
    x = np.array([-1e-6, 1e-6, 2e-6, 5e-6])
    table = force_deflection_table(design, x, np.array([0.0, 0.4]))
    np.testing.assert_allclose(table.unloaded_deflection_m, 0.0, atol=1e-15)
    assert np.all(table.force_N[0] == 0)
    mesh = PairMesh.from_design(design)
    for j, phase in enumerate((0.0, 0.4)):
        system = mesh.position_system(phase)
        k_m = weighted_stiffness(
            system.length_m, (system.length_m > 0).astype(float), mesh.k_c, mesh.k_b
        ).sum()
        psi = mesh.frame.base_helix_angle_rad
        np.testing.assert_allclose(table.force_N[1:, j], k_m * cos(psi) ** 2 * x[1:], rtol=1e-12)
    assert table.equivalent_mass_kg == pytest.approx(
        0.016**2 / (0.016 * 0.04563**2 + 0.016 * 0.03520**2), rel=1e-3
    )


def test_modified_pair_touches_first_at_the_smallest_separation() -> None:
    design = GearPairDesign.model_validate(
        load_example("mesh--table2.1-modified-helical")["design"]
    )
    phases = np.array([0.1, 0.6])
    table = force_deflection_table(design, np.array([0.0]), phases)
    assert np.all(table.unloaded_deflection_m >= 0)
    just_below = force_deflection_table(design, table.unloaded_deflection_m - 1e-9, phases).force_N
    assert np.all(np.diag(just_below) == 0)
    above = force_deflection_table(design, table.unloaded_deflection_m + 1e-7, phases).force_N
    assert np.all(np.diag(above) > 0)
