"""The gear stages of a REXS model: cylindrical stages (gear pairs) and planetary stages.

A cylindrical stage is a ``cylindrical_stage`` component with a ``stage`` relation naming its
``gear_1`` and ``gear_2``. A planetary stage is a ``planetary_stage`` component; its planets are
the gears assembled on its ``planet_shaft`` shafts, its meshes the cylindrical stages that hold a
planet, its sun and ring the planets' mates (a ``ring_gear`` is the ring). Cylindrical stages
outside every planetary stage are gear pairs.
"""

from dataclasses import dataclass

from gearvib.rexs.errors import RexsError
from gearvib.rexs.model import Component, RexsModel

GEAR_TYPES = ("cylindrical_gear", "ring_gear")
BEARING_TYPES = (
    "concept_bearing",
    "rolling_bearing_with_catalog_geometry",
    "rolling_bearing_with_detailed_geometry",
    "slide_bearing",
    "hydrodynamic_radial_plain_bearing",
)


@dataclass(frozen=True)
class Mesh:
    """One cylindrical stage: the stage component and its two gears."""

    stage: Component
    gear_1: Component
    gear_2: Component


@dataclass(frozen=True)
class PlanetaryStage:
    """A planetary stage: its component, sun, ring, planets and meshes (planet order)."""

    stage: Component
    sun: Component
    ring: Component
    planets: list[Component]
    sun_meshes: list[Mesh]
    ring_meshes: list[Mesh]
    carrier_shafts: list[Component]


def meshes(model: RexsModel) -> list[Mesh]:
    """Every cylindrical stage with its gears."""
    found = []
    for stage in model.of_type("cylindrical_stage"):
        relations = model.relations_of("stage", stage.id, "stage")
        if len(relations) != 1:
            raise RexsError(stage.label, f"needs one stage relation, found {len(relations)}")
        ids = [relations[0].role("gear_1"), relations[0].role("gear_2")]
        if None in ids:
            raise RexsError(
                f"relation {relations[0].id} (stage)", "needs a gear_1 and a gear_2 reference"
            )
        gears = [model.components[i] for i in ids if i is not None]
        for gear in gears:
            if gear.type not in GEAR_TYPES:
                raise RexsError(gear.label, f"is in {stage.label} but is no cylindrical gear")
        found.append(Mesh(stage, gears[0], gears[1]))
    return found


def shaft_of(model: RexsModel, part_id: int) -> Component | None:
    """The shaft a gear (or other part) is assembled on, or None."""
    owners = model.partners("assembly", part_id, "part", "assembly")
    shafts = [model.components[i] for i in owners if model.components[i].type == "shaft"]
    return shafts[0] if shafts else None


def _planets(model: RexsModel, stage: Component) -> list[Component]:
    planets = []
    for shaft_id in model.partners("planet_shaft", stage.id, "planetary_stage", "shaft"):
        parts = model.partners("assembly", shaft_id, "assembly", "part")
        planets += [model.components[i] for i in parts if model.components[i].type in GEAR_TYPES]
    if not planets:
        raise RexsError(stage.label, "has no planet gears (no gear on its planet_shaft shafts)")
    return sorted(planets, key=lambda planet: planet.id)


def _mates(stage: Component, planet: Component, all_meshes: list[Mesh]) -> tuple[Mesh, Mesh]:
    own = [m for m in all_meshes if planet.id in (m.gear_1.id, m.gear_2.id)]
    ring = [m for m in own if "ring_gear" in (m.gear_1.type, m.gear_2.type)]
    sun = [m for m in own if m not in ring]
    if len(ring) != 1 or len(sun) != 1:
        raise RexsError(
            stage.label,
            f"planet {planet.label} needs one mesh with the sun and one with the ring, "
            f"found {len(sun)} and {len(ring)}",
        )
    return sun[0], ring[0]


def _mate(mesh: Mesh, planet: Component) -> Component:
    return mesh.gear_2 if mesh.gear_1.id == planet.id else mesh.gear_1


def _single(stage: Component, role: str, gears: list[Component]) -> Component:
    if len({gear.id for gear in gears}) != 1:
        raise RexsError(stage.label, f"its planets mesh with more than one {role}")
    return gears[0]


def planetary_stages(model: RexsModel, all_meshes: list[Mesh]) -> list[PlanetaryStage]:
    """Every planetary stage of ``model``."""
    stages = []
    for stage in model.of_type("planetary_stage"):
        planets = _planets(model, stage)
        pairs = [_mates(stage, planet, all_meshes) for planet in planets]
        carriers = model.partners("planet_carrier_shaft", stage.id, "planetary_stage", "shaft")
        stages.append(
            PlanetaryStage(
                stage=stage,
                sun=_single(stage, "sun", [_mate(s, p) for (s, _), p in zip(pairs, planets)]),
                ring=_single(stage, "ring", [_mate(r, p) for (_, r), p in zip(pairs, planets)]),
                planets=planets,
                sun_meshes=[sun for sun, _ in pairs],
                ring_meshes=[ring for _, ring in pairs],
                carrier_shafts=[model.components[i] for i in carriers],
            )
        )
    return stages


def pair_meshes(all_meshes: list[Mesh], planetary: list[PlanetaryStage]) -> list[Mesh]:
    """The cylindrical stages that belong to no planetary stage."""
    taken = {m.stage.id for p in planetary for m in (*p.sun_meshes, *p.ring_meshes)}
    return [mesh for mesh in all_meshes if mesh.stage.id not in taken]
