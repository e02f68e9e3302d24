"""A planet override's mesh in the nonlinear planetary model (Sections 7.2.3–7.2.4).

k: the overridden mesh's contact-line model gets k_c and k_b scaled by the override's k over the
derived k (:func:`gearvib.solver.planetary.mistuning.mistuned_set`), and the linear model's k of
that mesh is the scaled model's mesh-cycle mean, so the two agree on k. κ and c: the override's,
apart from the scaling. The planetary model's spring of the mesh uses them, and its contact-line
mesh is centred at the given c and stiffened in tilt by the given κ minus its own
(:mod:`gearvib.solver.planetary.nonlinear_meshes`), so that its mean tangent matrix is the
model's spring.
"""

from dataclasses import replace

from gearvib.analyses.planetary_gears import derived_set
from gearvib.schemas.planetary import PlanetaryDesign, PlanetaryMesh
from gearvib.schemas.planetary_gears import PlanetaryGearsDesign
from gearvib.solver.planetary.gear_design import GearSet
from gearvib.solver.planetary.gear_meshes import MESH_NAMES, MeshName
from gearvib.solver.planetary.mesh_stiffness import MeshSpring
from gearvib.solver.planetary.mistuning import mistuned_set


def _override_field(name: str) -> str:
    return f"{name.replace('-', '_')}_mesh"


def overridden_meshes(given: PlanetaryGearsDesign) -> list[tuple[MeshName, int, PlanetaryMesh]]:
    """(mesh name, planet, the override's mesh) of every planet override that gives a mesh."""
    return [
        (name, o.planet, mesh)
        for o in given.planet_overrides
        for name in MESH_NAMES
        if (mesh := getattr(o, _override_field(name))) is not None
    ]


def nonlinear_set(given: PlanetaryGearsDesign) -> GearSet:
    """The derived set with the overridden meshes scaled, their κ and c the override's."""
    overridden = overridden_meshes(given)
    if not overridden:
        return derived_set(given)
    cleared = {_override_field(name): None for name in MESH_NAMES}
    plain = given.model_copy(
        update={"planet_overrides": [o.model_copy(update=cleared) for o in given.planet_overrides]}
    )
    derived = derived_set(plain)
    stiffness = given.mesh_model.stiffness
    factors = {
        (name, planet): mesh.k_N_per_m
        / getattr(derived.mesh(name, planet).springs, stiffness).k_N_per_m
        for name, planet, mesh in overridden
    }
    return _given_tilting(mistuned_set(plain, factors), overridden)


def _given_tilting(
    gears: GearSet, overridden: list[tuple[MeshName, int, PlanetaryMesh]]
) -> GearSet:
    """``gears`` with the parameter-level κ and c of the overridden meshes set as given."""
    document = gears.design.model_dump(mode="json")
    entries = {o["planet"]: o for o in document["planet_overrides"]}
    for name, planet, mesh in overridden:
        field = _override_field(name)
        entry = entries.setdefault(planet, {"planet": planet})
        entry[field] = {
            **(entry.get(field) or document[field]),
            "kappa_Nm_per_rad": mesh.kappa_Nm_per_rad,
            "center_of_stiffness_mm": mesh.center_of_stiffness_mm,
        }
    document["planet_overrides"] = [entries[p] for p in sorted(entries)]
    return replace(gears, design=PlanetaryDesign.model_validate(document))


def pattern_springs(given: PlanetaryGearsDesign, gears: GearSet) -> dict[str, MeshSpring]:
    """The overridden meshes' own mean springs (``sun-planet-2`` …) in ``gears``."""
    stiffness = given.mesh_model.stiffness
    return {
        f"{name}-{planet}": getattr(gears.mesh(name, planet).springs, stiffness)
        for name, planet, _ in overridden_meshes(given)
    }
