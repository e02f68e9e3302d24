"""Parts every exported design has: gears with flanks on shafts, bearings, design names."""

import re
from typing import Any

from gearvib.rexs.model import Component
from gearvib.rexs.model_builder import ModelBuilder, positioned
from gearvib.rexs.supports import N_MM_PER_N_M
from gearvib.rexs.vocabulary import CUSTOM_ROTATION
from gearvib.schemas.bearings import Bearing

_IMPORTED_NAME = re.compile(r"^(?P<name>.*) \(REXS (?P<type>[a-z_]+) (?P<id>\d+)\)$")


def stage_identity(name: str, stage_type: str) -> tuple[str, int | None]:
    """(stage name, component id) of a design name an import gave (``… (REXS type id)``)."""
    match = _IMPORTED_NAME.match(name)
    if match and match["type"] == stage_type:
        return match["name"], int(match["id"])
    return name, None


def inertia_data(body: Any) -> dict[str, float]:
    """The mass properties of a design body as gearvib data."""
    return {
        "mass_kg": body.mass_kg,
        "tilting_inertia_kg_m2": body.tilting_inertia_kg_m2,
        "rotational_inertia_kg_m2": body.rotational_inertia_kg_m2,
        "center_of_mass_mm": body.center_of_mass_mm,
    }


def add_bearings(
    builder: ModelBuilder,
    shaft: Component,
    casing: Component,
    bearings: list[Bearing],
    origin_mm: list[float],
    label: str,
) -> None:
    """Concept bearings on ``shaft`` at their positions from ``origin_mm`` along x."""
    for index, bearing in enumerate(bearings, start=1):
        component = builder.component(
            "concept_bearing",
            f"{label} bearing {index}",
            {
                **positioned([origin_mm[0] + bearing.position_mm, *origin_mm[1:]]),
                "radial_force_absorption": bearing.k_radial_N_per_m > 0,
                "radial_stiffness": bearing.k_radial_N_per_m,
                "axial_force_absorption": (
                    "both_directions" if bearing.k_axial_N_per_m > 0 else "no_direction"
                ),
                "axial_stiffness": bearing.k_axial_N_per_m,
                "bending_stiffness": bearing.kappa_tilt_Nm_per_rad * N_MM_PER_N_M,
                CUSTOM_ROTATION: bearing.kappa_rotation_Nm_per_rad * N_MM_PER_N_M,
            },
        )
        builder.relate(
            "side", (shaft, "inner_part"), (casing, "outer_part"), (component, "assembly")
        )


def add_gear(
    builder: ModelBuilder,
    gear_type: str,
    name: str,
    attributes: dict[str, Any],
    flank: dict[str, float],
    custom: dict[str, Any],
    shaft_support_mm: list[float],
) -> tuple[Component, Component]:
    """A gear with its two flanks on its own shaft; (gear, shaft)."""
    shaft = builder.component("shaft", f"{name} shaft", positioned(shaft_support_mm))
    gear = builder.component(gear_type, name, attributes, custom)
    builder.relate("assembly", (shaft, "assembly"), (gear, "part"))
    left = builder.component("cylindrical_gear_flank", f"{name} left flank", flank)
    right = builder.component("cylindrical_gear_flank", f"{name} right flank", flank)
    builder.relate("flank", (gear, "gear"), (left, "left"), (right, "right"))
    return gear, shaft
