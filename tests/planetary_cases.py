"""Planetary designs shared by the planetary tests: the Table 5.1 example and variants of it."""

import json
from pathlib import Path
from typing import Any

from gearvib.schemas.planetary import PlanetaryDesign

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "planetary-modes--table5.1-p4.json"


def table51_document(planet_count: int = 4) -> dict[str, Any]:
    """Table 5.1 (docs/readings.md#r5-1 to r5-3: ring mass 2.51 kg, bearings at ±20 mm, same-sign
    helix)."""
    document = json.loads(EXAMPLE.read_text())["design"]
    document["planet_count"] = planet_count
    return document


def table51(planet_count: int = 4) -> PlanetaryDesign:
    return PlanetaryDesign.model_validate(table51_document(planet_count))


def asymmetric(planet_count: int = 4, **extra: Any) -> PlanetaryDesign:
    """Section 5.3.4 items 1-4: different bearings at each end, an overhung carrier on one bearing,
    off-centre mass centres, off-centre contact."""
    d = table51_document(planet_count)
    d["sun"]["bearings"][1].update(
        position_mm=55.0, k_radial_N_per_m=0.2e9, kappa_tilt_Nm_per_rad=8e6
    )
    d["ring"]["bearings"][0].update(position_mm=-5.0, k_axial_N_per_m=1.3e9)
    d["carrier"]["bearings"] = [dict(d["carrier"]["bearings"][0], position_mm=30.0)]
    d["planet"]["bearings"][0].update(position_mm=-12.0, k_radial_N_per_m=0.8e9)
    d["sun"]["center_of_mass_mm"] = 7.0
    d["carrier"]["center_of_mass_mm"] = -9.0
    d["planet"]["center_of_mass_mm"] = 3.0
    d["ring"]["center_of_mass_mm"] = -2.0
    d["sun_planet_mesh"]["center_of_stiffness_mm"] = 2.5
    d["ring_planet_mesh"]["center_of_stiffness_mm"] = -1.5
    d.update(extra)
    return PlanetaryDesign.model_validate(d)
