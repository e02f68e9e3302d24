"""Tooth surface modifications h(v): micron-level material removal from the involute.

Positive amounts remove material (h > 0, Section 2.2.1). Profile modifications are placed by
roll angle (deg) or diameter (mm) on the modified gear; lead modifications by axial position
along the face (mm from mid face). All modifications on a gear are summed.
"""

from itertools import pairwise
from typing import Annotated, Literal, Self

from pydantic import Field, model_validator

from gearvib.schemas.common import MAX_TABLE_AXIS, Schema

ReliefShape = Literal["linear", "parabolic", "arc"]
"""Growth law of a relief over its length: x, x² (x = fraction of the length) or a circular arc
tangent to the unmodified surface at the start through the amount at the end."""


class _ProfileStart(Schema):
    start_roll_angle_deg: float | None = Field(
        default=None, ge=0, le=90, description="Roll angle where the relief begins, deg."
    )
    start_diameter_mm: float | None = Field(
        default=None, gt=0, description="Diameter where the relief begins, mm."
    )

    @model_validator(mode="after")
    def _one_start(self) -> Self:
        if (self.start_roll_angle_deg is None) == (self.start_diameter_mm is None):
            raise ValueError("give exactly one of start_roll_angle_deg and start_diameter_mm")
        return self


class TipRelief(_ProfileStart):
    """Relief growing from 0 at the start roll angle to ``amount_um`` at the tip."""

    type: Literal["tip-relief"] = "tip-relief"
    amount_um: float = Field(gt=0, le=500, description="Relief at the tip, µm.")
    shape: ReliefShape = "parabolic"


class RootRelief(_ProfileStart):
    """Relief growing from 0 at the start roll angle towards the root.

    It reaches ``amount_um`` at ``end_roll_angle_deg`` (default: the start of active profile)
    and keeps growing at the same law below it.
    """

    type: Literal["root-relief"] = "root-relief"
    amount_um: float = Field(gt=0, le=500, description="Relief at the end roll angle, µm.")
    end_roll_angle_deg: float | None = Field(
        default=None, ge=0, le=90, description="Roll angle where the relief equals amount_um, deg."
    )
    shape: ReliefShape = "parabolic"


class ProfileCrown(Schema):
    """Parabolic crown over the active profile: 0 at the centre, ``amount_um`` at its ends."""

    type: Literal["profile-crown"] = "profile-crown"
    amount_um: float = Field(
        gt=0, le=500, description="Crown at the ends of the active profile, µm."
    )
    center_roll_angle_deg: float | None = Field(
        default=None,
        ge=0,
        le=90,
        description="Roll angle of the crown centre (default mid profile), deg.",
    )


class LeadCrown(Schema):
    """Lead crown: 0 at the centre of [start_mm, end_mm], ``amount_um`` at its ends."""

    type: Literal["lead-crown"] = "lead-crown"
    amount_um: float = Field(gt=0, le=500, description="Crown at the span ends, µm.")
    shape: Literal["circular", "parabolic"] = "circular"
    start_mm: float | None = Field(
        default=None, description="Span start from mid face (default: face edge), mm."
    )
    end_mm: float | None = Field(
        default=None, description="Span end from mid face (default: face edge), mm."
    )

    @model_validator(mode="after")
    def _ordered(self) -> Self:
        if self.start_mm is not None and self.end_mm is not None and self.end_mm <= self.start_mm:
            raise ValueError("end_mm must be greater than start_mm")
        return self


class LeadEndRelief(Schema):
    """Relief over ``length_mm`` at one or both face ends, ``amount_um`` at the edge."""

    type: Literal["lead-end-relief"] = "lead-end-relief"
    amount_um: float = Field(gt=0, le=500, description="Relief at the face edge, µm.")
    length_mm: float = Field(gt=0, description="Axial length of the relieved zone, mm.")
    side: Literal["both", "start", "end"] = "both"
    shape: ReliefShape = "linear"


class HelixSlope(Schema):
    """Linear lead (helix slope) modification: −amount/2 at the −face edge, +amount/2 at +face."""

    type: Literal["helix-slope"] = "helix-slope"
    amount_um: float = Field(ge=-500, le=500, description="Removal difference across the face, µm.")


class ProfileSlope(Schema):
    """Linear profile (slope) modification: −amount/2 at the start of active profile, +amount/2
    at the tip, linear in roll angle."""

    type: Literal["profile-slope"] = "profile-slope"
    amount_um: float = Field(
        ge=-500, le=500, description="Removal at the tip minus at the SAP, µm."
    )


class Topography(Schema):
    """Removal on a grid of profile × face positions, bilinear in roll angle × face position.

    Give the profile nodes as roll angles or as diameters (converted to roll angles); face positions
    are from this gear's mid face. Outside the grid the edge values hold.
    """

    type: Literal["topography"] = "topography"
    roll_angles_deg: list[float] | None = Field(
        default=None,
        min_length=2,
        max_length=MAX_TABLE_AXIS,
        description="Profile nodes as roll angles, increasing, deg.",
    )
    diameters_mm: list[float] | None = Field(
        default=None,
        min_length=2,
        max_length=MAX_TABLE_AXIS,
        description="Profile nodes as diameters, increasing, mm.",
    )
    face_positions_mm: list[float] = Field(
        min_length=2,
        max_length=MAX_TABLE_AXIS,
        description="Face nodes from mid face, increasing, mm.",
    )
    amounts_um: list[Annotated[list[float], Field(max_length=MAX_TABLE_AXIS)]] = Field(
        min_length=2,
        max_length=MAX_TABLE_AXIS,
        description="Removal, µm: one row per profile node, one value per face node.",
    )

    @property
    def amount_um(self) -> float:
        """Largest |removal| on the grid, µm (what the depth rules report)."""
        return max(abs(value) for row in self.amounts_um for value in row)

    @model_validator(mode="after")
    def _grid(self) -> Self:
        if (self.roll_angles_deg is None) == (self.diameters_mm is None):
            raise ValueError("give exactly one of roll_angles_deg and diameters_mm")
        profile = self.roll_angles_deg or self.diameters_mm or []
        for name, nodes in (
            ("profile nodes", profile),
            ("face_positions_mm", self.face_positions_mm),
        ):
            if any(b <= a for a, b in pairwise(nodes)):
                raise ValueError(f"{name} must increase strictly")
        if len(self.amounts_um) != len(profile):
            raise ValueError("amounts_um needs one row per profile node")
        if any(len(row) != len(self.face_positions_mm) for row in self.amounts_um):
            raise ValueError("each row of amounts_um needs one value per face position")
        if any(abs(value) > 500 for row in self.amounts_um for value in row):
            raise ValueError("amounts_um must lie within ±500 µm")
        return self


Modification = Annotated[
    TipRelief
    | RootRelief
    | ProfileCrown
    | ProfileSlope
    | LeadCrown
    | LeadEndRelief
    | HelixSlope
    | Topography,
    Field(discriminator="type"),
]
