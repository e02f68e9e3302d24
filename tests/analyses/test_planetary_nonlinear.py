"""The nonlinear option of ``planetary-response``: which set it integrates."""

import pytest
from planetary_nonlinear_cases import nonlinear_design

from gearvib.analyses.planetary_nonlinear import nonlinear_set
from gearvib.schemas.gear_pair import GivenStiffness
from gearvib.schemas.planetary_gears import PlanetaryGearsDesign
from gearvib.solver.planetary.gear_design import gear_set

K_C, K_B = 256.0, 4494.0
"""k_c (N/(mm·µm)) and k_b (N/µm) of tests/data/planetary_nonlinear_p4.json, both meshes."""


def test_a_planet_override_mesh_mistunes_its_contact_line_mesh() -> None:
    """Planet 2's sun-planet mesh overridden with k 5 % above the derived one: that planet's
    contact-line mesh gets k_c, k_b 5 % above the design's (256 N/(mm·µm), 4494 N/µm), every
    other mesh keeps them, and the linear model's k of the mesh is the scaled mesh's tangent mean
    (above planet 1's, below 1.05 times it: less deflection at the same load, less contact)."""
    document = nonlinear_design(False)
    tuned = gear_set(PlanetaryGearsDesign.model_validate(document)).design.sun_planet_mesh
    stiffer = tuned.model_dump() | {"k_N_per_m": 1.05 * tuned.k_N_per_m}
    given = PlanetaryGearsDesign.model_validate(
        document | {"planet_overrides": [{"planet": 2, "sun_planet_mesh": stiffer}]}
    )
    gears = nonlinear_set(given)
    for mesh in gears.meshes:
        factor = 1.05 if (mesh.mesh, mesh.planet) == ("sun-planet", 2) else 1.0
        spec = mesh.pair.mesh_stiffness
        assert isinstance(spec, GivenStiffness)
        assert spec.k_c_N_per_mm_per_um == pytest.approx(factor * K_C, rel=1e-12)
        assert spec.k_b_N_per_um == pytest.approx(factor * K_B, rel=1e-12)
    (override,) = gears.design.planet_overrides
    assert override.planet == 2 and override.sun_planet_mesh is not None
    assert tuned.k_N_per_m < override.sun_planet_mesh.k_N_per_m < 1.05 * tuned.k_N_per_m
