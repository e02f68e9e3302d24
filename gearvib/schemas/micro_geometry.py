"""Flank micro-geometry of one gear in ISO 21771 / VDI 2607 terms.

Every amount is material removal in µm (a modification, not a deviation: the sign is the opposite
of ISO 1328's deviations, which count excess material as positive). Profile quantities run over the
active profile, from the start of active profile (SAP) to the tip circle, in roll length along the
path of contact; face quantities over this gear's face width, from its mid face.
:func:`gearvib.solver.mesh.micro_geometry.modifications_of` maps each onto the modification model
of :mod:`gearvib.schemas.modifications`.
"""

from typing import Literal, Self

from pydantic import Field, model_validator

from gearvib.schemas.common import Schema
from gearvib.schemas.modifications import ReliefShape, Topography


class ProfileRelief(Schema):
    """Tip relief C_αa or root relief C_αf: ``amount_um`` at the tip circle (tip relief) or at the
    SAP (root relief), falling to 0 at its start.

    Place the start by the relief length L_C (roll length along the path of contact from the tip
    circle, respectively from the SAP) or by the start diameter d_C.
    """

    amount_um: float = Field(gt=0, le=500, description="Relief amount C_α at the profile end, µm.")
    length_mm: float | None = Field(
        default=None, gt=0, le=500, description="Relief length L_C along the path of contact, mm."
    )
    start_diameter_mm: float | None = Field(
        default=None, gt=0, description="Diameter d_C where the relief starts, mm."
    )
    shape: ReliefShape = Field(default="linear", description="linear, parabolic or circular arc.")

    @model_validator(mode="after")
    def _one_start(self) -> Self:
        if (self.length_mm is None) == (self.start_diameter_mm is None):
            raise ValueError("give exactly one of length_mm and start_diameter_mm")
        return self


class EndRelief(Schema):
    """End relief C_I / C_II: ``amount_um`` at the face edge over ``length_mm`` (L_I / L_II)."""

    amount_um: float = Field(gt=0, le=500, description="Relief at the face edge, µm.")
    length_mm: float = Field(gt=0, description="Axial length of the relieved zone, mm.")
    side: Literal["both", "start", "end"] = Field(
        default="both", description="Face end: start (−face), end (+face) or both."
    )
    shape: ReliefShape = Field(default="linear", description="linear, parabolic or circular arc.")


class MicroGeometry(Schema):
    """The flank modifications of one gear; every part is optional and they add up."""

    tip_relief: ProfileRelief | None = None
    root_relief: ProfileRelief | None = None
    profile_crowning_um: float = Field(
        default=0.0, ge=0, le=500, description="Profile crowning C_α (parabolic, at both ends), µm."
    )
    profile_slope_um: float = Field(
        default=0.0,
        ge=-500,
        le=500,
        description="Profile slope modification f_Hα: removal at the tip minus at the SAP, µm.",
    )
    lead_crowning_um: float = Field(
        default=0.0, ge=0, le=500, description="Lead crowning C_β at both face edges, µm."
    )
    lead_crowning_shape: Literal["circular", "parabolic"] = Field(
        default="circular", description="Form of the lead crowning."
    )
    helix_slope_um: float = Field(
        default=0.0,
        ge=-500,
        le=500,
        description="Helix slope modification f_Hβ: removal at the +face edge minus at −face, µm.",
    )
    end_relief: list[EndRelief] = Field(default_factory=list, max_length=2)
    flank_twist_um: float = Field(
        default=0.0,
        ge=-500,
        le=500,
        description="Flank twist S_β: profile slope at the +face edge minus at the −face edge, µm.",
    )
    topography: Topography | None = Field(
        default=None, description="Topographic modification grid (roll angle or diameter × face)."
    )
