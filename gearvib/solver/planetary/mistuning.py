"""A planetary set by its gears with mistuned meshes: chosen meshes stiffer or softer.

Mesh j of planet i gets its Chapter 2 contact-line model with k_c and k_b (Eqs. 2.27–2.30) both
multiplied by a factor s: every segment's stiffness, and so the mesh force at a given deflection,
scales by s. Its mesh-cycle mean springs (k, κ, c) are derived again from the scaled model, so the
linear model of the set (overrides of the parameter-level design) and its contact-line meshes
(:func:`gearvib.solver.planetary.nonlinear.prepare_nonlinear`) describe the same mistuned set.

The modes of a mistuned or unequally spaced set do not fall into the Chapter 5 types; its
response is then measured on the modes of its tuned, equally spaced counterpart
(:func:`reference_basis`).
"""

from collections.abc import Mapping

from gearvib.schemas.gear_pair import GearPairDesign, GivenStiffness
from gearvib.schemas.planetary_gears import PlanetaryGearsDesign
from gearvib.solver.mesh.involute import pair_geometry
from gearvib.solver.mesh.stiffness_estimate import (
    N_PER_MM_UM,
    N_PER_UM,
    mesh_stiffness_constants,
)
from gearvib.solver.planetary.gear_design import (
    GearSet,
    SetMesh,
    gear_set,
    set_meshes,
    set_of_meshes,
    set_tables,
)
from gearvib.solver.planetary.gear_meshes import MeshName
from gearvib.solver.planetary.mesh_stiffness import mesh_cycle_springs
from gearvib.solver.planetary.model import planetary_model
from gearvib.solver.planetary.nonlinear_loads import ModeBasis, is_classified, mode_basis
from gearvib.solver.planetary.response import ResponseSystem, response_system

MeshKey = tuple[MeshName, int]
"""(mesh name, planet number 1-based)."""


def scaled_stiffness_pair(pair: GearPairDesign, factor: float) -> GearPairDesign:
    """``pair`` with its k_c and k_b (by its own stiffness method) times ``factor``."""
    constants = mesh_stiffness_constants(pair, pair_geometry(pair))
    given = GivenStiffness(
        k_c_N_per_mm_per_um=factor * constants.k_c_N_per_m2 / N_PER_MM_UM,
        k_b_N_per_um=factor * constants.k_b_N_per_m / N_PER_UM,
    )
    return pair.model_copy(update={"mesh_stiffness": given})


def mistuned_set(design: PlanetaryGearsDesign, factors: Mapping[MeshKey, float]) -> GearSet:
    """The set of ``design``, mesh (name, planet) stiffer by ``factors[(name, planet)]``."""
    tables = set_tables(design)
    model = design.mesh_model
    meshes = []
    for mesh in set_meshes(design, tables):
        factor = factors.get((mesh.mesh, mesh.planet), 1.0)
        if factor != 1.0:
            pair = scaled_stiffness_pair(mesh.pair, factor)
            springs = mesh_cycle_springs(pair, model.positions, model.segments_per_line)
            mesh = SetMesh(mesh.mesh, mesh.planet, pair, springs)
        meshes.append(mesh)
    return set_of_meshes(design, tables, tuple(meshes))


def tuned_counterpart(design: PlanetaryGearsDesign) -> PlanetaryGearsDesign:
    """``design`` equally spaced, with equal load shares and no per-planet overrides."""
    return design.model_copy(
        update={
            "planet_spacing": "equal",
            "planet_angles_deg": None,
            "planet_overrides": [],
            "load_share": None,
        }
    )


def reference_basis(design: PlanetaryGearsDesign, system: ResponseSystem) -> ModeBasis:
    """The modes the per-harmonic shares are measured on: those of ``system`` (the linear model
    of ``design``) when all are classified, else those of :func:`tuned_counterpart`."""
    own = mode_basis(system)
    if is_classified(own):
        return own
    counterpart = response_system(planetary_model(gear_set(tuned_counterpart(design)).design), 0.02)
    return mode_basis(counterpart, "tuned equally spaced counterpart")
