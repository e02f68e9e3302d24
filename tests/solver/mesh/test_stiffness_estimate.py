"""k_c, k_b: Eq. (2.31) calibration and the ISO 6336-1 estimate."""

from math import cos

import numpy as np
import pytest
from support import load_example

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.involute import pair_geometry
from gearvib.solver.mesh.stiffness_estimate import (
    calibrate,
    iso6336_single_tooth,
    mesh_stiffness_constants,
    split_local_bulk,
)


def test_calibration_recovers_eq_2_31_constants() -> None:
    """Two-level data (spur-like one/two pairs in contact) are fitted exactly by Eq. (2.31);
    smooth helical-like data within the error of averaging 1/L over four points."""
    k_c, k_b, force = 256e9, 4494e6, 6440.0
    length = np.repeat([20e-3, 40e-3], 8)
    ste_um = force * (1 / k_b + 1 / (k_c * length)) * 1e6
    fit_c, fit_b = calibrate(ste_um, length * 1e3, force)
    assert fit_c == pytest.approx(k_c, rel=1e-9) and fit_b == pytest.approx(k_b, rel=1e-9)
    smooth = np.linspace(30e-3, 36e-3, 24)
    fit_c, fit_b = calibrate(force * (1 / k_b + 1 / (k_c * smooth)) * 1e6, smooth * 1e3, force)
    assert fit_c == pytest.approx(k_c, rel=0.01) and fit_b == pytest.approx(k_b, rel=0.01)
    with pytest.raises(ValueError, match="non-positive"):
        calibrate(np.linspace(1, 2, 24), smooth * 1e3, force)


def test_calibrated_design_uses_design_torque() -> None:
    document = load_example("mesh--table2.1-unmodified-helical")["design"]
    design = GearPairDesign.model_validate(document)
    g = pair_geometry(design)
    force = 200.0 / (g.base_radius_pinion_m * cos(g.base_helix_angle_rad))
    length = np.repeat([28.0, 35.0], 5)
    ste = force * (1 / 4494e6 + 1 / (256e9 * length * 1e-3)) * 1e6
    document["mesh_stiffness"] = {
        "method": "calibrated",
        "ste_um": ste.tolist(),
        "contact_length_mm": length.tolist(),
    }
    constants = mesh_stiffness_constants(GearPairDesign.model_validate(document), g)
    assert constants.k_c_N_per_m2 == pytest.approx(256e9, rel=1e-9)
    assert constants.k_b_N_per_m == pytest.approx(4494e6, rel=1e-9)


def test_iso6336_level_and_split() -> None:
    """Standard spur pair z = 20/40, x = 0: q′ = 0.04723 + 0.15551/20 + 0.25791/40 → c′ = 0.8/q′."""
    document = load_example("mesh--table2.1-unmodified-spur")["design"]
    document.update(
        transverse_operating_pressure_angle_deg=None,
        transverse_pressure_angle_deg=20.0,
        center_distance_mm=90.0,
        transverse_module_mm=3.0,
    )
    document["pinion"].update(
        teeth=20, tip_diameter_mm=66.0, root_diameter_mm=52.5, transverse_tooth_thickness_mm=None
    )
    document["gear"].update(
        teeth=40, tip_diameter_mm=126.0, root_diameter_mm=112.5, transverse_tooth_thickness_mm=None
    )
    design = GearPairDesign.model_validate(document)
    g = pair_geometry(design)
    single, mesh = iso6336_single_tooth(design, g, 206.0)
    assert single == pytest.approx(0.8 / (0.04723 + 0.15551 / 20 + 0.25791 / 40), rel=1e-12)
    assert mesh == pytest.approx(single * (0.75 * g.contact_ratio_transverse + 0.25), rel=1e-12)
    k_c, k_b = split_local_bulk(single, mesh, g.contact_ratio_transverse, 0.02, 0.0)
    one_pair = 1 / (1 / k_b + 1 / (k_c * 0.02))
    mean = 1 / (1 / k_b + 1 / (k_c * 0.02 * g.contact_ratio_transverse))
    assert one_pair == pytest.approx(single * 20 * 1e6, rel=1e-10)
    assert mean == pytest.approx(mesh * 20 * 1e6, rel=1e-10)
