"""Options and results of the ``planetary-modes`` analysis (Chapter 5)."""

from typing import Literal

from pydantic import Field

from gearvib.schemas.common import MAX_NAME_LENGTH, MAX_SWEEP_POINTS, ResultSchema, Schema

ModeTypeName = Literal[
    "rotational-axial", "translational-tilting", "planet", "unclassified", "rigid-body"
]


class PlanetarySweep(Schema):
    """A design parameter swept over values; every value is one chunk of the job."""

    parameter: str = Field(
        min_length=1,
        max_length=MAX_NAME_LENGTH,
        description=(
            "Dotted path into the design document, list items by index, e.g. "
            "'sun.bearings.0.k_radial_N_per_m', 'ring_planet_mesh.k_N_per_m' or 'planet_count'."
        ),
    )
    values: list[float] = Field(
        min_length=1, max_length=MAX_SWEEP_POINTS, description="Values of the parameter."
    )


class PlanetaryModesOptions(Schema):
    """How to compute and report the modes."""

    method: Literal["full", "reduced"] = Field(
        default="full",
        description=(
            "'full': eigenproblem (5.26) of all 6(p+3) coordinates, then "
            "classification; 'reduced': the reduced problems (5.76), (5.97), (5.105) "
            "(tuned, p >= 3, equal spacing)."
        ),
    )
    allow_rigid_body_modes: bool = Field(
        default=False,
        description="Accept an unconstrained set; its rigid-body modes are reported at 0 Hz.",
    )
    classification_tolerance: float = Field(
        default=1e-5,
        gt=0,
        lt=1,
        description="Relative residual of Eqs. (5.51)-(5.56), mass-weighted, "
        "below which a property holds.",
    )
    degeneracy_tolerance: float = Field(
        default=1e-6, gt=0, lt=1, description="Relative frequency difference treated as repeated."
    )
    carrier_speed_rpm: float = Field(
        default=0.0,
        description="Carrier speed Ω_c; non-zero solves the gyroscopic problem of Eq. (5.15), rpm.",
    )
    fixed_member: Literal["ring", "sun"] = Field(
        default="ring",
        description="Member held still when the carrier turns (sets the speed ratios).",
    )
    shape_mode_count: int = Field(
        default=60,
        ge=0,
        le=2000,
        description="Mode shapes (body motions) are reported for this many lowest modes.",
    )
    include_energy: bool = Field(
        default=True, description="Report strain and kinetic energy fractions per mode."
    )
    sweep: PlanetarySweep | None = Field(default=None, description="Optional parameter sweep.")


class BodyMotion(ResultSchema):
    """Mass-normalised modal motion of one body, in the
    fixed basis {E} (per unit modal coordinate)."""

    body: str
    phi_rad: float = Field(description="Rotation about E1.")
    theta_rad: float = Field(description="Rotation about E2.")
    beta_rad: float = Field(description="Rotation about E3 (the gear axis).")
    x_m: float = Field(description="Translation along E1.")
    y_m: float = Field(description="Translation along E2.")
    z_m: float = Field(description="Translation along E3 (axial).")


class PlanetaryMode(ResultSchema):
    """One mode; degenerate modes are listed once each."""

    index: int = Field(description="Position in ascending frequency, 0-based.")
    frequency_Hz: float
    type: ModeTypeName
    multiplicity: int = Field(description="Number of modes sharing this frequency.")
    group: int = Field(description="Index of the frequency group (repeated modes share it).")
    strain_energy_fraction: dict[str, float] | None = Field(
        default=None, description="Share of the modal strain energy in each mesh and bearing."
    )
    kinetic_energy_fraction: dict[str, float] | None = Field(
        default=None, description="Share of the modal kinetic energy in each body."
    )
    motion: list[BodyMotion] | None = Field(
        default=None, description="Motion of every body (for animation); real part if gyroscopic."
    )


class BodyGeometry(ResultSchema):
    """Undeformed position of one body, for display."""

    body: str
    base_radius_mm: float | None = Field(description="Base radius (the carrier: carrier radius).")
    center_mm: tuple[float, float, float] = Field(description="Centre in {E}, mm.")
    frame_angle_deg: float = Field(description="Angle of the body's coordinate basis from E1, deg.")
    bearing_positions_mm: list[float] = Field(description="Axial bearing positions, mm.")


class PlanetaryGeometry(ResultSchema):
    """What a dashboard needs to draw the set."""

    planet_count: int
    carrier_radius_mm: float = Field(description="Centre distance (r_s + r_p)/cos Φ_sp, mm.")
    face_width_mm: float
    planet_angles_deg: list[float] = Field(
        description="Planet angles α_i from the first planet, deg."
    )
    bodies: list[BodyGeometry]


class SweepPoint(ResultSchema):
    """Frequencies and types at one sweep value."""

    value: float
    frequencies_Hz: list[float]
    types: list[ModeTypeName]
    track: list[int] = Field(description="Track id of every mode at this point.")


class SweepTrack(ResultSchema):
    """One mode (or degenerate group) followed across the sweep by shape correlation."""

    track: int
    type: ModeTypeName = Field(description="Type at the first point where the track exists.")
    frequencies_Hz: list[float | None] = Field(description="Per sweep value; null where absent.")


class PlanetarySweepResult(ResultSchema):
    parameter: str
    values: list[float]
    points: list[SweepPoint]
    tracks: list[SweepTrack]


class PlanetaryModesResult(ResultSchema):
    """Modes of the set (of the first sweep value when sweeping), ascending in frequency."""

    method: Literal["full", "reduced", "gyroscopic"]
    carrier_speed_rpm: float
    stable: bool = Field(description="False if some mode grows at this carrier speed.")
    modes: list[PlanetaryMode]
    counts_by_type: dict[str, int] = Field(description="Number of modes of each type.")
    frequency_counts_by_type: dict[str, int] = Field(
        description="Number of distinct frequencies of each type."
    )
    geometry: PlanetaryGeometry
    sweep: PlanetarySweepResult | None = None
