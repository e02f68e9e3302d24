"""The union of every design kind, discriminated by ``kind`` (inferred from keys when absent)."""

from typing import Annotated, Any

from pydantic import Discriminator, Tag

from gearvib.schemas.contact_oscillator import (
    ForceTableInput,
    HertzContactInput,
    NondimensionalInput,
)
from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.schemas.planetary import PlanetaryDesign

_KEY_HINTS = (
    ("sun_teeth", "planetary"),
    ("pinion", "gear-pair"),
    ("alpha_0_0", "nondimensional"),
    ("force_N", "force-table"),
    ("hertz_excitation", "hertz-contact"),
)


def design_kind(value: Any) -> str | None:
    """The ``kind`` of a design document, inferred from its keys when it is not given."""
    if isinstance(value, dict):
        if "kind" in value:
            return str(value["kind"])
        return next((kind for key, kind in _KEY_HINTS if key in value), None)
    return getattr(value, "kind", None)


Design = Annotated[
    Annotated[GearPairDesign, Tag("gear-pair")]
    | Annotated[PlanetaryDesign, Tag("planetary")]
    | Annotated[NondimensionalInput, Tag("nondimensional")]
    | Annotated[ForceTableInput, Tag("force-table")]
    | Annotated[HertzContactInput, Tag("hertz-contact")],
    Discriminator(design_kind),
]
