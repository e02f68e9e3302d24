"""Bearing and rigid-body inertia schemas shared by gear-pair and planetary designs."""

from typing import Annotated

from pydantic import Field

from gearvib.schemas.common import MAX_STIFFNESS, Schema


class Bearing(Schema):
    """One bearing at an axial position on a rigid shaft (Eqs. 2.11–2.14, 5.5–5.8).

    Translational stiffness is isotropic in the gear plane.
    """

    position_mm: float = Field(
        description="Axial position along E3 from the mid face (gear plane), mm."
    )
    k_radial_N_per_m: float = Field(
        ge=0, le=MAX_STIFFNESS, description="Radial (in-plane) stiffness k, N/m."
    )
    k_axial_N_per_m: float = Field(ge=0, le=MAX_STIFFNESS, description="Axial stiffness k^z, N/m.")
    kappa_tilt_Nm_per_rad: float = Field(
        default=0.0,
        ge=0,
        le=MAX_STIFFNESS,
        description="Tilting stiffness κ about in-plane axes, N·m/rad.",
    )
    kappa_rotation_Nm_per_rad: float = Field(
        default=0.0,
        ge=0,
        le=MAX_STIFFNESS,
        description="Rotational stiffness κ^z about the gear axis, N·m/rad.",
    )


class Inertia(Schema):
    """Rigid-body mass properties of one gear-shaft body."""

    mass_kg: float = Field(gt=0, description="Mass m, kg.")
    tilting_inertia_kg_m2: float = Field(gt=0, description="Tilting inertia J^x = J^y, kg·m².")
    rotational_inertia_kg_m2: float = Field(gt=0, description="Polar inertia J^z, kg·m².")
    center_of_mass_mm: float = Field(
        default=0.0, description="Axial mass-centre position e from the mid face, mm."
    )


Bearings = Annotated[list[Bearing], Field(min_length=1, max_length=2)]
