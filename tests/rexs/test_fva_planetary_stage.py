"""The FVA planetary stage (sun 17, planets 22 ×3, ring 61, m_n 4 mm, a = 78 mm; REXS 1.1 from
FVA Workbench 5.5) imports as a planetary design on which geometry, modes and phasing run.

Independent sources: the ISO 21771 closed forms written out here (standard gears, x = 0,
h_aP* = 1: d_a = m (z ± 2), ε_α = (√(r_a1² − r_b1²) ± √(r_a2² − r_b2²) ∓ a sin α) / (π m cos α)),
the assembly condition (Z_s + Z_r)/N ∈ ℤ, and the DIN 3964 / ISO 286 js7 allowance for
50 < a ≤ 80 mm (IT7 = 30 µm, ±15 µm).
"""

import json
from math import cos, pi, radians, sin, sqrt
from typing import Any

import pytest
from rexs.rexs_files import fva_file, zipped
from support import load_example

from gearvib.jobs.inline import run_job_inline
from gearvib.rexs.designs_from_rexs import import_designs
from gearvib.rexs.gear_data import iso_pair
from gearvib.rexs.reader import read_rexs
from gearvib.rexs.stages import meshes, planetary_stages
from gearvib.solver.mesh.iso21771 import backlash_free_center_distance_mm, derive_geometry

MODULE, ALPHA, A = 4.0, radians(20.0), 78.0


@pytest.fixture(scope="module")
def imported() -> dict[str, Any]:
    return import_designs(fva_file(".rexs").read_bytes()).as_json()


@pytest.fixture(scope="module")
def design(imported: dict[str, Any]) -> dict[str, Any]:
    (only,) = imported["designs"]
    return only


def _pairs() -> tuple[Any, Any]:
    model, _ = read_rexs(fva_file(".rexs").read_bytes())
    stage = planetary_stages(model, meshes(model))[0]
    sun_mesh, ring_mesh = stage.sun_meshes[0], stage.ring_meshes[0]
    planet = stage.planets[0]
    return (
        iso_pair(model, sun_mesh.stage, stage.sun, planet, []),
        iso_pair(model, ring_mesh.stage, planet, stage.ring, []),
    )


def test_one_planetary_design_named_after_the_stage(design: dict[str, Any]) -> None:
    assert design["kind"] == "planetary"
    assert "Planetenstufe [9]" in design["name"] and "9" in design["name"]
    assert (design["sun_teeth"], design["planet_teeth"], design["ring_teeth"]) == (17, 22, 61)
    assert design["planet_count"] == 3 and design["planet_spacing"] == "equal"
    assert design["sun"]["base_radius_mm"] == pytest.approx(17 * MODULE * cos(ALPHA) / 2, 1e-12)
    assert design["ring"]["base_radius_mm"] == pytest.approx(61 * MODULE * cos(ALPHA) / 2, 1e-12)


def test_what_rexs_lacks_is_reported_as_estimated(imported: dict[str, Any]) -> None:
    text = "\n".join(imported["warnings"])
    assert "mass 1.425 kg and inertias estimated" in text  # sun: 7.85 kg/dm³, d 68 mm, b 50 mm
    assert "mesh stiffness estimated by ISO 6336-1" in text
    assert "radial_stiffness 1e+20 N/m is absent or beyond gearvib's limit" in text
    sun = imported["designs"][0]["sun"]
    solid_disc = 7850 * pi * 0.034**2 * 0.05
    assert sun["mass_kg"] == pytest.approx(solid_disc, rel=1e-12)


@pytest.mark.parametrize("suffix", [".rexsj", ".rexsz"])
def test_json_and_zipped_files_give_the_same_gears(suffix: str, design: dict[str, Any]) -> None:
    if suffix == ".rexsz":
        data = zipped({"model.rexs": fva_file(".rexs").read_bytes()})
    else:
        data = fva_file(suffix).read_bytes()
    other = import_designs(data).designs[0]
    for key in ("sun_teeth", "planet_teeth", "ring_teeth", "planet_count", "face_width_mm"):
        assert other[key] == design[key]
    for body in ("sun", "planet", "ring"):
        assert other[body]["base_radius_mm"] == pytest.approx(design[body]["base_radius_mm"])
        assert other[body]["mass_kg"] == pytest.approx(design[body]["mass_kg"])
    for mesh in ("sun_planet_mesh", "ring_planet_mesh"):
        assert other[mesh] == pytest.approx(design[mesh])


def test_centre_distance_follows_from_the_shifts_within_the_tolerance() -> None:
    for pair in _pairs():
        a_w = backlash_free_center_distance_mm(pair, generating=False)
        assert pair.center_distance_mm == A
        assert abs(a_w - A) <= 0.015  # DIN 3964 field 7 = ISO 286 js7: ±IT7/2 = ±15 µm
        assert pair.center_distance_allowance_mm == pytest.approx(0.015, abs=2e-4)


def _contact_ratio(z1: int, z2: int, internal: bool) -> float:
    r_b1, r_b2 = MODULE * z1 * cos(ALPHA) / 2, MODULE * z2 * cos(ALPHA) / 2
    r_a1 = MODULE * (z1 + 2) / 2
    r_a2 = MODULE * (z2 - 2) / 2 if internal else MODULE * (z2 + 2) / 2
    root_1, root_2 = sqrt(r_a1**2 - r_b1**2), sqrt(r_a2**2 - r_b2**2)
    path = root_1 - root_2 + A * sin(ALPHA) if internal else root_1 + root_2 - A * sin(ALPHA)
    return path / (pi * MODULE * cos(ALPHA))


def test_contact_ratios_of_both_meshes_from_iso21771() -> None:
    sun_pair, ring_pair = _pairs()
    sun = derive_geometry(sun_pair).contact_ratio_transverse
    ring = derive_geometry(ring_pair).contact_ratio_transverse
    assert sun == pytest.approx(_contact_ratio(17, 22, internal=False), rel=1e-12)
    assert ring == pytest.approx(_contact_ratio(22, 61, internal=True), rel=1e-12)
    assert (round(sun, 3), round(ring, 3)) == (1.548, 1.957)


def test_assembly_condition_holds(design: dict[str, Any]) -> None:
    assert (17 + 61) % 3 == 0
    result = run_job_inline({"analysis": "geometry", "design": design, "options": {}})
    assert result["assembly"]["assemblable"] is True
    assert result["carrier_radius_mm"] == pytest.approx(A, rel=1e-12)


def test_modes_and_phasing_run(design: dict[str, Any]) -> None:
    modes = run_job_inline(
        {"analysis": "planetary-modes", "design": design, "options": {"method": "full"}}
    )
    assert modes["stable"] and len(modes["modes"]) > 10
    assert all(mode["frequency_Hz"] >= 0 for mode in modes["modes"])
    phasing = run_job_inline({"analysis": "phasing", "design": design, "options": {}})
    phases = [planet["sun_planet_phase_cycles"] for planet in phasing["planets"]]
    assert phases == pytest.approx([0.0, 2 / 3, 1 / 3])  # Z_s ψ_i / 2π mod 1, Z_s = 17


def test_the_shipped_example_is_built_from_the_file(design: dict[str, Any]) -> None:
    example = load_example("planetary-modes--fva-planetary-stage")
    assert example["analysis"] == "planetary-modes"
    assert json.dumps(example["design"], sort_keys=True) == json.dumps(design, sort_keys=True)
