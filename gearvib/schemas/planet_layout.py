"""Planet positions, assembly condition and mesh phases of a planetary set, as results."""

from pydantic import Field

from gearvib.schemas.common import ResultSchema


class PlanetPhaseResult(ResultSchema):
    """Planet position and fundamental mesh phases relative to planet 1."""

    planet: int
    angle_deg: float
    sun_planet_phase_cycles: float = Field(description="Z_s(α_i − α_1)/2π mod 1.")
    ring_planet_phase_cycles: float = Field(description="−Z_r(α_i − α_1)/2π mod 1.")


class PlacementResult(ResultSchema):
    """Whether one planet can be assembled at its angle, and the nearest angle that can."""

    planet: int
    angle_deg: float
    assemblable: bool
    nearest_angle_deg: float
    deviation_deg: float


class AssemblyResult(ResultSchema):
    """Assembly condition (Z_s + Z_r)(α_i − α_1)/2π ∈ ℤ."""

    assemblable: bool
    tooth_sum: int = Field(description="Z_s + Z_r.")
    angle_step_deg: float = Field(description="360/(Z_s + Z_r): assemblable angle step.")
    condition: str
    planets: list[PlacementResult]
