"""M, G, C of Eqs. (3.8)–(3.10) with the reading of G₇,₈ in docs/readings.md#r3-1."""

import numpy as np
from pair_standin import table_2_1_design

from gearvib.solver.pair.inertia import (
    centripetal_matrix,
    gyroscopic_matrix,
    mass_matrix,
    speed_ratio,
)


def test_mass_matrix_is_eq_3_8() -> None:
    design = table_2_1_design()
    assert np.allclose(np.diag(mass_matrix(design)), [0.008, 0.008, 0.016, 3, 3, 3] * 2)


def test_gyroscopic_matrix_vanishes_for_table_2_1_and_uses_gear_inertias() -> None:
    design = table_2_1_design()
    assert np.allclose(gyroscopic_matrix(design), 0.0)
    gear = design.gear.model_copy(update={"rotational_inertia_kg_m2": 0.02})
    changed = design.model_copy(update={"gear": gear})
    g = gyroscopic_matrix(changed)
    assert np.allclose(g, -g.T)
    assert g[0, 1] == 0.0
    assert np.isclose(g[6, 7], speed_ratio(changed) * (0.02 - 2 * 0.008))


def test_speed_ratio_and_centripetal_matrix() -> None:
    design = table_2_1_design()
    assert np.isclose(speed_ratio(design), -27 / 35)
    c = centripetal_matrix(design)
    assert np.allclose(
        np.diag(c)[[0, 1, 6, 7]], [0.008, 0.008, 0.008 * (27 / 35) ** 2, 0.008 * (27 / 35) ** 2]
    )
    assert np.count_nonzero(c) == 4
