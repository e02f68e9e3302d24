"""ISO/VDI micro-geometry mapped onto the modification model, against the closed-form removals.

The oracle is written here from the definitions in :mod:`gearvib.schemas.micro_geometry`, in the
pinion's roll length u (= b on the line of action) and its face position z: tip relief C (1 −
(u_a − u)/L)₊ (linear), C ((u − u_C)/(u_a − u_C))² (parabolic), R − √(R² − (u − u_C)²) with R =
(L² + C²)/2C (arc); root relief mirrored from the SAP; crowning C ((u − u_m)/(½ range))²; slope
f (u − u_m)/range; lead crowning C (2z/b)² or R − √(R² − z²); helix slope f z/b; end relief
C ((|z| − b/2 + L)/L)₊; flank twist S (u − u_m)/range · z/b.
"""

from math import sqrt
from typing import Any

import numpy as np
import pytest
from support import load_example

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.schemas.micro_geometry import MicroGeometry
from gearvib.solver.mesh.contact_lines import active_path_m
from gearvib.solver.mesh.involute import pair_geometry
from gearvib.solver.mesh.iso_design import with_micro_geometry
from gearvib.solver.mesh.micro_geometry import MicroGeometryError
from gearvib.solver.mesh.surface_modifications import flank_ranges, separation_m

UM = 1e-6


def _base() -> GearPairDesign:
    return GearPairDesign.model_validate(
        load_example("mesh--table2.1-unmodified-helical")["design"]
    )


def _points(design: GearPairDesign) -> tuple[np.ndarray, np.ndarray, dict[str, float]]:
    """A 60 × 41 grid over the active path and the face, and the pinion's u_SAP, u_a, b."""
    geometry = pair_geometry(design)
    b_start, b_end = active_path_m(geometry)
    width = design.pinion.face_width_mm * 1e-3
    b, c = np.meshgrid(
        np.linspace(b_start, b_end, 60), np.linspace(-width / 2, width / 2, 41), indexing="ij"
    )
    flank = flank_ranges(design, geometry)[0]
    r_b = geometry.base_radius_pinion_m
    return b, c, {"sap": flank.sap_roll_rad * r_b, "tip": flank.tip_roll_rad * r_b, "b": width}


def _removal(micro: dict[str, Any]) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict[str, float]]:
    design = _base()
    modified = with_micro_geometry(design, MicroGeometry.model_validate(micro), MicroGeometry())
    b, c, span = _points(design)
    return separation_m(modified, pair_geometry(modified), b, c), b, c, span


def _arc(x: np.ndarray, length: float, amount: float) -> np.ndarray:
    radius = (length**2 + amount**2) / (2 * amount)
    return radius - np.sqrt(radius**2 - x**2)


def _tip_diameter_at(u: float) -> float:
    r_b = pair_geometry(_base()).base_radius_pinion_m
    return 2e3 * sqrt(r_b**2 + u**2)


def _closed_forms() -> list[tuple[str, dict[str, Any], Any]]:
    """(name, micro-geometry, removal(b, c, span) in m)."""
    c_a, length = 8.0 * UM, 2e-3
    return [
        (
            "linear tip relief by length",
            {"tip_relief": {"amount_um": 8.0, "length_mm": 2.0}},
            lambda u, z, s: c_a * np.clip(1 - (s["tip"] - u) / length, 0, None),
        ),
        (
            "parabolic tip relief by start diameter",
            {
                "tip_relief": {
                    "amount_um": 8.0,
                    "start_diameter_mm": "tip-2mm",
                    "shape": "parabolic",
                }
            },
            lambda u, z, s: c_a * (np.clip(u - (s["tip"] - length), 0, None) / length) ** 2,
        ),
        (
            "arc tip relief",
            {"tip_relief": {"amount_um": 8.0, "length_mm": 2.0, "shape": "arc"}},
            lambda u, z, s: _arc(np.clip(u - (s["tip"] - length), 0, None), length, c_a),
        ),
        (
            "linear root relief by length",
            {"root_relief": {"amount_um": 8.0, "length_mm": 2.0}},
            lambda u, z, s: c_a * np.clip(1 - (u - s["sap"]) / length, 0, None),
        ),
        (
            "profile crowning",
            {"profile_crowning_um": 6.0},
            lambda u, z, s: (
                6 * UM * ((u - (s["sap"] + s["tip"]) / 2) / ((s["tip"] - s["sap"]) / 2)) ** 2
            ),
        ),
        (
            "profile slope",
            {"profile_slope_um": -5.0},
            lambda u, z, s: -5 * UM * (u - (s["sap"] + s["tip"]) / 2) / (s["tip"] - s["sap"]),
        ),
        (
            "parabolic lead crowning",
            {"lead_crowning_um": 7.0, "lead_crowning_shape": "parabolic"},
            lambda u, z, s: 7 * UM * (2 * z / s["b"]) ** 2,
        ),
        (
            "circular lead crowning",
            {"lead_crowning_um": 7.0},
            lambda u, z, s: _arc(np.abs(z), s["b"] / 2, 7 * UM),
        ),
        (
            "helix slope",
            {"helix_slope_um": 4.0},
            lambda u, z, s: 4 * UM * z / s["b"],
        ),
        (
            "end relief at both ends",
            {"end_relief": [{"amount_um": 9.0, "length_mm": 3.0}]},
            lambda u, z, s: 9 * UM * np.clip((np.abs(z) - s["b"] / 2 + 3e-3) / 3e-3, 0, None),
        ),
        (
            "flank twist",
            {"flank_twist_um": 12.0},
            lambda u, z, s: (
                12 * UM * (u - (s["sap"] + s["tip"]) / 2) / (s["tip"] - s["sap"]) * z / s["b"]
            ),
        ),
    ]


@pytest.mark.parametrize(("name", "micro", "oracle"), _closed_forms(), ids=lambda v: str(v)[:40])
def test_each_iso_modification_removes_its_closed_form(name: str, micro: Any, oracle: Any) -> None:
    """Every part of the micro-geometry, mapped, removes what its definition says (1e-15 m)."""
    design = _base()
    _, _, span = _points(design)
    relief = micro.get("tip_relief", {})
    if relief.get("start_diameter_mm") == "tip-2mm":
        relief["start_diameter_mm"] = _tip_diameter_at(span["tip"] - 2e-3)
    h, b, c, span = _removal(micro)
    np.testing.assert_allclose(h, oracle(b, c, span), rtol=0, atol=1e-15)


def test_iso_parts_add_up() -> None:
    """Several parts on one flank remove the sum of their separate removals."""
    chosen = ("linear root", "profile", "circular lead", "helix", "end", "flank")
    parts = [micro for name, micro, _ in _closed_forms() if name.startswith(chosen)]
    assert len(parts) == 7
    merged: dict[str, Any] = {}
    for micro in parts:
        merged.update(micro)
    total = sum(_removal(micro)[0] for micro in parts)
    np.testing.assert_allclose(_removal(merged)[0], total, rtol=0, atol=1e-15)


def test_a_relief_longer_than_the_profile_names_its_field() -> None:
    with pytest.raises(MicroGeometryError) as caught:
        _removal({"root_relief": {"amount_um": 5.0, "length_mm": 40.0}})
    assert caught.value.field == ("pinion", "micro_geometry", "root_relief", "length_mm")
