"""Modes of (K_m + B, M), modal strain energy (Fig. 3.5) and the roles of Section 3.3.4."""

import numpy as np
from pair_standin import bearing_matrix_from_rows, standin_system, table_2_1_design

from gearvib.solver.mesh.bearings import bearing_matrix
from gearvib.solver.pair.modes import (
    driveline_rotation,
    pair_modes,
    twist_spring,
    unconstrained_modes,
)


def test_bearing_rows_reproduce_eq_2_14() -> None:
    design = table_2_1_design()
    assert np.allclose(bearing_matrix_from_rows(design), bearing_matrix(design))


def test_energy_shares_add_up_and_roles_follow_the_largest_mesh_energy() -> None:
    system = standin_system(table_2_1_design())
    modes = pair_modes(system)
    assert len(modes) == 11
    for mode in modes:
        bearing = sum(np.abs(b.shares).sum() for b in mode.bearing_energy)
        assert np.isclose(bearing + mode.k_m_share + mode.k_t_share, 1.0, atol=1e-9)
    deflection = max(modes, key=lambda m: m.k_m_share)
    twist = max((m for m in modes if m is not deflection), key=lambda m: m.k_t_share)
    assert deflection.role == "mesh-deflection" and twist.role == "mesh-twist"
    assert [m.role for m in modes].count(None) == 9
    assert deflection.k_m_share > 0.9 and twist.k_t_share > 0.5


def test_twist_spring_recovers_k_t_of_eq_2_18() -> None:
    system = standin_system(
        table_2_1_design(),
        k_t_fluctuation=0.0,
        k_m_fluctuation=0.0,
        c_shuttle_m=0.0,
        b_shuttle_pitches=0.0,
    )
    assert np.isclose(twist_spring(system.cycle.secant), 4.0e4, rtol=1e-9)


def test_bearing_energy_signs_tell_translation_from_twisting() -> None:
    system = standin_system(table_2_1_design())
    for mode in pair_modes(system):
        for bearing in mode.bearing_energy:
            shape_deflection = bearing.shares[:3]
            assert np.all(np.abs(shape_deflection) <= 1.0 + 1e-12)
    shares = np.array([[b.shares[0] for b in m.bearing_energy] for m in pair_modes(system)])
    opposite = np.sign(shares[:, 0]) * np.sign(shares[:, 1]) < 0
    same = np.sign(shares[:, 0]) * np.sign(shares[:, 1]) > 0
    assert opposite.any() and same.any()


def test_driveline_rotation_is_the_only_rigid_mode_of_table_2_1() -> None:
    system = standin_system(table_2_1_design())
    rotation = driveline_rotation(system)
    assert np.allclose((system.cycle.secant + system.bearings) @ rotation, 0.0, atol=1e-3)
    assert unconstrained_modes(system, remove_driveline_rotation=True).shape[1] == 0
    assert unconstrained_modes(system, remove_driveline_rotation=False).shape[1] == 1


def test_spur_pair_without_axial_bearings_has_free_axial_modes() -> None:
    design = table_2_1_design(helix_deg=0.0)
    free_axial = [b.model_copy(update={"k_axial_N_per_m": 0.0}) for b in design.pinion.bearings]
    design = design.model_copy(
        update={"pinion": design.pinion.model_copy(update={"bearings": free_axial})}
    )
    free = unconstrained_modes(standin_system(design), remove_driveline_rotation=True)
    assert free.shape[1] == 1
    assert np.argmax(np.abs(free[:, 0])) == 5
