"""The topography modification: a grid sampled from any other modification reproduces it.

Exactly at the grid nodes (the sampled numbers, to float rounding), exactly everywhere for
modifications bilinear in roll angle × face (slopes, flank twist: a 2 × 2 grid), through the mesh
kernel's union-grid table (both gears, different grids), and in the mesh results to the
interpolation error measured here for Table 2.2's parabolic reliefs and circular crown.
"""

from typing import Any

import numpy as np
import pytest
from support import load_example

from gearvib.jobs.inline import run_job_inline
from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.schemas.modifications import Topography
from gearvib.solver.mesh.contact_lines import active_path_m, contact_field
from gearvib.solver.mesh.force import PairMesh, reference_generalized_force
from gearvib.solver.mesh.involute import DEG, MM, pair_geometry
from gearvib.solver.mesh.surface_modifications import (
    flank_ranges,
    lead_separation_m,
    profile_separation_m,
    separation_m,
    separation_tables,
    surface_separation_m,
)

MODIFIED = "mesh--table2.1-modified-helical"
LINEAR_MODS = [
    {"type": "profile-slope", "amount_um": 6.0},
    {"type": "helix-slope", "amount_um": -4.0},
    {
        "type": "topography",
        "roll_angles_deg": [10.0, 40.0],
        "face_positions_mm": [-10.0, 10.0],
        "amounts_um": [[3.0, -3.0], [-3.0, 3.0]],
    },
]


def _design(example: str = MODIFIED, **mods: list[dict[str, Any]]) -> GearPairDesign:
    document = load_example(example)["design"]
    for name, body_mods in mods.items():
        document[name]["modifications"] = body_mods
    return GearPairDesign.model_validate(document)


def _nodes(design: GearPairDesign, name: str, n_roll: int, n_face: int) -> Any:
    """Roll angles (rad, from deg nodes), mesh c (m) and the gear's flank, base radius."""
    geometry = pair_geometry(design)
    flank = flank_ranges(design, geometry)[0 if name == "pinion" else 1]
    r_b = geometry.base_radius_pinion_m if name == "pinion" else geometry.base_radius_gear_m
    body = getattr(design, name)
    roll_deg = list(np.linspace(flank.sap_roll_rad, flank.tip_roll_rad, n_roll) / DEG)
    face_mm = list(np.linspace(-body.face_width_mm / 2, body.face_width_mm / 2, n_face))
    return roll_deg, face_mm, flank, r_b


def _own_removal(design: GearPairDesign, name: str, roll: Any, c: Any) -> np.ndarray:
    """One gear's own removal (m) at its roll angles and mesh axial positions."""
    geometry = pair_geometry(design)
    flank = flank_ranges(design, geometry)[0 if name == "pinion" else 1]
    r_b = geometry.base_radius_pinion_m if name == "pinion" else geometry.base_radius_gear_m
    mods = getattr(design, name).modifications
    return (
        profile_separation_m(mods, roll, flank, r_b)
        + lead_separation_m(mods, c, flank)
        + surface_separation_m(mods, roll, c, flank, r_b)
    )


def sampled_topography(design: GearPairDesign, name: str, n_roll: int, n_face: int) -> Topography:
    """The topography of ``name``'s modifications sampled on an n_roll × n_face grid."""
    roll_deg, face_mm, flank, _ = _nodes(design, name, n_roll, n_face)
    roll, local = np.meshgrid(np.asarray(roll_deg) * DEG, np.asarray(face_mm) * MM, indexing="ij")
    h = _own_removal(design, name, roll, local + flank.face_offset_m)
    return Topography(
        roll_angles_deg=roll_deg, face_positions_mm=face_mm, amounts_um=(h / 1e-6).tolist()
    )


def _replaced(design: GearPairDesign, name: str, topography: Topography) -> GearPairDesign:
    document = design.model_dump(mode="json")
    document[name]["modifications"] = [topography.model_dump(mode="json")]
    return GearPairDesign.model_validate(document)


def test_topography_equals_the_sampled_modifications_at_the_grid_nodes() -> None:
    """Table 2.2's gear modifications sampled on 13 × 7 nodes: the same numbers at the nodes, to
    the float rounding of storing them in µm (1e-15 relative)."""
    design = _design()
    topography = sampled_topography(design, "gear", 13, 7)
    roll_deg, face_mm, flank, r_b = _nodes(design, "gear", 13, 7)
    roll, local = np.meshgrid(np.asarray(roll_deg) * DEG, np.asarray(face_mm) * MM, indexing="ij")
    c = local + flank.face_offset_m
    at_nodes = surface_separation_m([topography], roll, c, flank, r_b)
    np.testing.assert_allclose(at_nodes, _own_removal(design, "gear", roll, c), rtol=1e-15, atol=0)
    assert np.abs(at_nodes).max() > 5e-6


def test_a_2_by_2_grid_reproduces_slopes_and_twist_everywhere() -> None:
    """Bilinear modifications (profile slope, helix slope, flank twist) are their own 2 × 2
    topography: equal removal over the whole field of action and equal mesh results (1e-9)."""
    spec = load_example("mesh--table2.1-unmodified-helical")
    design = _design("mesh--table2.1-unmodified-helical", pinion=LINEAR_MODS)
    replaced = _replaced(design, "pinion", sampled_topography(design, "pinion", 2, 2))
    geometry = pair_geometry(design)
    b_start, b_end = active_path_m(geometry)
    b, c = np.meshgrid(np.linspace(b_start, b_end, 50), np.linspace(-0.01, 0.01, 30))
    np.testing.assert_allclose(
        separation_m(replaced, geometry, b, c), separation_m(design, geometry, b, c), atol=1e-17
    )
    ours = run_job_inline({**spec, "design": replaced.model_dump(mode="json")})
    theirs = run_job_inline({**spec, "design": design.model_dump(mode="json")})
    for key in ("ste_um", "F_N", "k_m_N_per_m", "c_bar_mm"):
        np.testing.assert_allclose(ours["mesh_cycle"][key], theirs["mesh_cycle"][key], 1e-9, 1e-12)


def test_the_mesh_table_holds_both_gears_topographies_exactly() -> None:
    """Topographies on both gears, on different grids: the kernel's union-grid table equals the
    exact bilinear removal at random points (float rounding), and the numba force equals the
    plain-numpy oracle with the exact h as tightly as for unmodified gears (1e-11)."""
    base = _design()
    design = _replaced(
        _replaced(base, "gear", sampled_topography(base, "gear", 9, 5)),
        "pinion",
        sampled_topography(_design(pinion=LINEAR_MODS), "pinion", 6, 4),
    )
    geometry = pair_geometry(design)
    field = contact_field(design, geometry)
    tables = separation_tables(design, geometry, field)
    rng = np.random.default_rng(3)
    b = rng.uniform(field.b_start_m, field.b_end_m, 2000)
    c = rng.uniform(field.c_lo_m, field.c_hi_m, 2000)
    np.testing.assert_allclose(
        tables.evaluate(b, c), separation_m(design, geometry, b, c), rtol=0, atol=1e-18
    )
    mesh = PairMesh.from_design(design)
    for _ in range(20):
        q = rng.normal(0, 1e-6, 12) * np.array([30, 100, 30, 1, 1, 1, 30, 100, 30, 1, 1, 1])
        q[2] = rng.uniform(2e-6, 9e-6) / mesh.frame.base_radius_pinion_m
        position = rng.uniform(-2, 2)
        oracle = reference_generalized_force(mesh, q, position)
        assert (
            np.abs(mesh.generalized_force(q, position) - oracle).max()
            <= 1e-11 * np.abs(oracle).max()
        )


@pytest.mark.parametrize(("grid", "ste_error_um"), [((81, 41), 0.01), ((161, 81), 0.002)])
def test_sampled_table_2_2_modifications_give_the_same_mesh_results(
    grid: tuple[int, int], ste_error_um: float
) -> None:
    """Table 2.2's parabolic tip and root reliefs and circular lead crown, sampled: the static
    transmission error over the mesh cycle (peak to peak 0.961 µm) differs by at most 0.0064 µm on
    81 × 41 nodes and 0.0014 µm on 161 × 81 (measured; linear interpolation of the curved reliefs,
    error ∝ node spacing²); the mean mesh force is the torque's in both."""
    spec = load_example(MODIFIED)
    design = GearPairDesign.model_validate(spec["design"])
    replaced = _replaced(design, "gear", sampled_topography(design, "gear", *grid))
    ours = run_job_inline({**spec, "design": replaced.model_dump(mode="json")})
    theirs = run_job_inline(spec)
    ste, reference = (
        np.array(ours["mesh_cycle"]["ste_um"]),
        np.array(theirs["mesh_cycle"]["ste_um"]),
    )
    assert np.abs(ste - reference).max() <= ste_error_um
    np.testing.assert_allclose(ours["mesh_cycle"]["F_N"], theirs["mesh_cycle"]["F_N"], rtol=1e-9)


def test_diameter_nodes_are_the_roll_angle_nodes_they_sit_at() -> None:
    """Profile nodes given as diameters d = 2 r_b √(1 + ε²) remove what the same grid given as
    roll angles ε removes."""
    design = _design()
    by_roll = sampled_topography(design, "gear", 7, 3)
    r_b_mm = pair_geometry(design).base_radius_gear_m / MM
    diameters = [2 * r_b_mm * np.sqrt(1 + (e * DEG) ** 2) for e in by_roll.roll_angles_deg or []]
    by_diameter = Topography(
        diameters_mm=diameters,
        face_positions_mm=by_roll.face_positions_mm,
        amounts_um=by_roll.amounts_um,
    )
    geometry = pair_geometry(design)
    field = contact_field(design, geometry)
    rng = np.random.default_rng(4)
    b = rng.uniform(field.b_start_m, field.b_end_m, 500)
    c = rng.uniform(field.c_lo_m, field.c_hi_m, 500)
    np.testing.assert_allclose(
        separation_m(_replaced(design, "gear", by_diameter), geometry, b, c),
        separation_m(_replaced(design, "gear", by_roll), geometry, b, c),
        rtol=1e-12,
        atol=1e-18,
    )
