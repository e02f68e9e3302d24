"""Mesh-period averages versus twist and mesh deflection (Figs. 2.7, 2.9, 2.18)."""

import numpy as np
import pytest
from support import load_example

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.sweep import SweepSettings, sweep_point, varied_design


def _design(name: str) -> GearPairDesign:
    return GearPairDesign.model_validate(load_example(f"mesh--{name}")["design"])


def test_unmodified_helical_flat_then_dropping_with_twist() -> None:
    """Fig. 2.9: k_m, k_t constant until |γ| ≈ 0.005°,
    then a sharp drop; c̄ moves to the loaded side."""
    design = _design("table2.1-unmodified-helical")
    settings = SweepSettings(positions=16)
    points = {
        g: sweep_point(design, "twist", g, settings) for g in (-0.02, -0.003, 0.0, 0.003, 0.02)
    }
    assert all(p["converged"] for p in points.values())
    flat = [points[g]["mean_k_m_N_per_m"] for g in (-0.003, 0.0, 0.003)]
    assert np.ptp(flat) < 1e-9 * flat[1]
    assert points[0.003]["mean_k_t_Nm_per_rad"] == pytest.approx(
        points[0.0]["mean_k_t_Nm_per_rad"], rel=1e-9
    )
    for g in (-0.02, 0.02):
        assert points[g]["mean_k_m_N_per_m"] < 0.85 * flat[1]
        assert points[g]["mean_k_t_Nm_per_rad"] < 0.4 * points[0.0]["mean_k_t_Nm_per_rad"]
        assert points[g]["mean_contact_fraction"] < 0.8
    assert (
        points[0.02]["mean_c_bar_mm"] * points[-0.02]["mean_c_bar_mm"] < 0
    )  # moves to either side
    assert abs(points[0.02]["mean_c_bar_mm"]) > 2.0


def test_modified_helical_stiffness_rises_smoothly_with_mesh_deflection() -> None:
    """Fig. 2.7: k_m and k_t grow smoothly from 1 to
    20 µm; c̄ stays at mid face (symmetric crown)."""
    design = _design("table2.1-modified-helical")
    settings = SweepSettings(positions=16, support="rotation")
    points = [
        sweep_point(design, "mesh-deflection", d, settings) for d in (1.0, 3.0, 6.0, 10.0, 20.0)
    ]
    k_m = np.array([p["mean_k_m_N_per_m"] for p in points])
    k_t = np.array([p["mean_k_t_Nm_per_rad"] for p in points])
    assert all(p["converged"] for p in points)
    np.testing.assert_allclose(
        [p["mean_mesh_deflection_um"] for p in points], [1, 3, 6, 10, 20], rtol=2e-3
    )
    assert np.all(np.diff(k_m) > 0) and np.all(np.diff(k_t) > 0)
    assert k_m[-1] / k_m[0] > 1.8
    assert np.all(np.diff(k_m, 2) < 0)  # concave: approaching the full-contact value
    assert max(abs(p["mean_c_bar_mm"]) for p in points) < 0.15


def test_unmodified_stiffness_independent_of_deflection() -> None:
    """Fig. 2.18(a): without modifications k_m does not depend on the mesh deflection."""
    design = varied_design(_design("table2.1-modified-helical"), "modification-amplitude", 0.0)
    settings = SweepSettings(positions=8, support="rotation")
    low, high = (sweep_point(design, "torque", t, settings) for t in (50.0, 800.0))
    assert low["mean_k_m_N_per_m"] == pytest.approx(high["mean_k_m_N_per_m"], rel=1e-9)


def test_varied_designs() -> None:
    design = _design("table2.1-modified-helical")
    wide = varied_design(design, "face-width", 40.0)
    assert wide.pinion.face_width_mm == 40.0
    crown = next(m for m in wide.gear.modifications if m.type == "lead-crown")
    assert (crown.start_mm, crown.end_mm) == (-20.0, 20.0)
    assert all(
        m.amount_um == 5.0
        for m in varied_design(design, "modification-amplitude", 5.0).gear.modifications
    )
