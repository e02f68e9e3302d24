"""Options and results of the ``planetary-response`` analysis (Sections 7.2.3–7.2.4, Chapter 6).

Steady-state response of the Chapter 5 planetary model to phased transmission-error excitation,
harmonic by harmonic of the mesh frequency (see :mod:`gearvib.solver.planetary.response`).
Amplitudes are single-sided: a harmonic x(t) = Re(X e^{jpωt}) has amplitude |X|. Loads are the
dynamic generalized forces on a central member, moments about its mass centre, basis {E}.
"""

from typing import Annotated, Literal, Self

from pydantic import Field, ValidationInfo, field_validator, model_validator

from gearvib.schemas.common import MAX_SAMPLES, ResultSchema, Schema
from gearvib.schemas.phasing_analysis import Category, MemberVanishing
from gearvib.schemas.planetary_nonlinear_results import (
    BearingLoad,
    BodyMotion,
    MeshLoads,
    MeshSpectra,
    NonlinearDetail,
)

MAX_MESH_FREQUENCIES = 5000
MAX_HARMONICS = 20
MAX_FREQUENCY_HARMONICS = 20_000
"""Cap on mesh frequencies × harmonics in one job: the result holds about 60 numbers per pair,
so 20 000 pairs is about a million numbers (tens of MB of JSON). Split larger studies."""
Member = Literal["sun", "ring", "carrier"]
ResponseModeType = Literal[
    "rotational-axial", "translational-tilting", "planet", "unclassified", "rigid-body"
]


MAX_NONLINEAR_POINTS = 100
MAX_NONLINEAR_CYCLES = 400
MAX_NONLINEAR_DETAILS = 4


class NonlinearSweepOptions(Schema):
    """A nonlinear sweep (Section 7.2.3): the 2p contact-line meshes integrated in time, ring
    fixed, input on the sun or the carrier; speed-up and speed-down."""

    mesh_frequency_start_Hz: float = Field(gt=0, description="Lowest mesh frequency, Hz.")
    mesh_frequency_stop_Hz: float = Field(gt=0, le=1e5, description="Highest mesh frequency, Hz.")
    mesh_frequency_points: int = Field(
        default=20, ge=2, le=MAX_NONLINEAR_POINTS, description="Mesh frequencies per direction."
    )
    tolerance: float = Field(
        default=1e-2, gt=0, lt=1, description="Periodicity residual of a steady state (relative)."
    )
    max_cycles: int = Field(
        default=200, ge=6, le=MAX_NONLINEAR_CYCLES, description="Mesh cycles per point at most."
    )
    input_member: Literal["sun", "carrier"] = Field(
        default="sun",
        description="The driving member, ring fixed. sun: the design's sun torque on the sun, "
        "ring and carrier held by their bearings' rotation springs; carrier: the carrier driven "
        "by −(1 + Z_r/Z_s) times the sun torque, the sun loaded by the sun torque (output), the "
        "ring held. The mesh frequency is Z_r n_c = Z_s (n_s − n_c) either way; the points give "
        "both speeds.",
    )
    detail_frequencies_Hz: list[Annotated[float, Field(gt=0)]] = Field(
        default_factory=list,
        max_length=MAX_NONLINEAR_DETAILS,
        description=f"Mesh frequencies within the nonlinear sweep (nearest sweep point, each "
        f"direction; at most {MAX_NONLINEAR_DETAILS}) with time histories over the recorded "
        "cycles and the dynamic contact pattern of every mesh.",
    )

    @model_validator(mode="after")
    def _grid(self) -> Self:
        if self.mesh_frequency_stop_Hz <= self.mesh_frequency_start_Hz:
            raise ValueError("mesh_frequency_stop_Hz must exceed mesh_frequency_start_Hz")
        return self

    @field_validator("detail_frequencies_Hz")
    @classmethod
    def _within_sweep(cls, value: list[float], info: ValidationInfo) -> list[float]:
        start = info.data.get("mesh_frequency_start_Hz")
        stop = info.data.get("mesh_frequency_stop_Hz")
        if start is not None and stop is not None:
            outside = [f for f in value if not start <= f <= stop]
            if outside:
                raise ValueError(
                    f"detail frequencies {outside} Hz lie outside the nonlinear sweep "
                    f"{start}–{stop} Hz"
                )
        return value


class PlanetaryResponseOptions(Schema):
    """Mesh-frequency grid, harmonics, damping and excitation."""

    mesh_frequency_start_Hz: float = Field(
        default=500.0, gt=0, description="Lowest mesh frequency of the sweep, Hz."
    )
    mesh_frequency_stop_Hz: float = Field(
        default=12_000.0, gt=0, le=1e6, description="Highest mesh frequency of the sweep, Hz."
    )
    mesh_frequency_points: int = Field(
        default=200, ge=3, le=MAX_MESH_FREQUENCIES, description="Mesh frequencies in the sweep."
    )
    spacing: Literal["linear", "log"] = Field(
        default="linear", description="Grid spacing of the mesh frequencies."
    )
    harmonics: int = Field(
        default=4, ge=1, le=MAX_HARMONICS, description="P: mesh-frequency harmonics 1 … P."
    )
    damping_ratio: float = Field(
        default=0.02, gt=0, lt=1, description="Modal damping ratio ζ, the same in every mode."
    )
    sun_torque_Nm: float = Field(
        default=100.0,
        gt=0,
        description="Sun torque setting the mean mesh load of the default excitation, N·m.",
    )
    samples_per_mesh_cycle: int = Field(
        default=1024,
        ge=64,
        le=MAX_SAMPLES,
        description="Samples of the default waveform per cycle.",
    )
    sun_planet_transmission_error_um: list[float] | None = Field(
        default=None,
        min_length=4,
        max_length=MAX_SAMPLES,
        description=(
            "User static transmission error of one sun-planet mesh over a mesh cycle, equal time "
            "steps, along the mesh deflection δ of Eq. (5.11), µm (default: contact-line model)."
        ),
    )
    ring_planet_transmission_error_um: list[float] | None = Field(
        default=None,
        min_length=4,
        max_length=MAX_SAMPLES,
        description="The same for one ring-planet mesh, along δ of Eq. (5.12), µm.",
    )
    points_per_chunk: int = Field(
        default=50, ge=1, le=MAX_MESH_FREQUENCIES, description="Mesh frequencies per chunk."
    )
    nonlinear: NonlinearSweepOptions | None = Field(
        default=None,
        description="Also sweep the nonlinear model (a set given by its gears only): one chunk "
        "per direction, each keeping its branch. A planet override's sun-planet or ring-planet "
        "mesh mistunes that planet's contact-line mesh: k_c and k_b scaled by the override's k "
        "over the derived k; its κ and c kept as given (the contact pattern centred at c, the "
        "difference to the scaled mesh's κ added as a tilting spring).",
    )

    @model_validator(mode="after")
    def _grid(self) -> Self:
        if self.mesh_frequency_stop_Hz <= self.mesh_frequency_start_Hz:
            raise ValueError("mesh_frequency_stop_Hz must exceed mesh_frequency_start_Hz")
        pairs = self.mesh_frequency_points * self.harmonics
        if pairs > MAX_FREQUENCY_HARMONICS:
            raise ValueError(
                f"mesh_frequency_points × harmonics = {pairs} exceeds the cap of "
                f"{MAX_FREQUENCY_HARMONICS}"
            )
        return self


class LoadSpectrum(ResultSchema):
    """Net load amplitudes on a member, one value per mesh frequency."""

    radial_force_N: list[float] = Field(description="√(|F_x|² + |F_y|²), N.")
    tilting_moment_Nm: list[float] = Field(description="√(|M_φ|² + |M_θ|²), N·m.")
    axial_thrust_N: list[float] = Field(description="|F_z|, N.")
    torque_Nm: list[float] = Field(description="|M_β| about the gear axis, N·m.")


class MotionSpectrum(ResultSchema):
    """Motion amplitudes of a central member, one value per mesh frequency."""

    tilt_rad: list[float] = Field(description="√(|φ|² + |θ|²), rad.")
    rotation_rad: list[float] = Field(description="|β|, rad.")
    translation_m: list[float] = Field(description="√(|x|² + |y|²), m.")
    axial_m: list[float] = Field(description="|z|, m.")


class MemberResponse(ResultSchema):
    """Motion and dynamic net loads of one central member."""

    motion: MotionSpectrum
    bearing_loads: LoadSpectrum = Field(description="Sum over the member's ground bearings.")
    planet_loads: LoadSpectrum = Field(
        description="Sum over the links to the planets (meshes; planet bearings for the carrier)."
    )


class ResponsePeak(ResultSchema):
    """A local maximum of the M-norm response √(Qᴴ M Q) of one harmonic."""

    mesh_frequency_Hz: float
    response_frequency_Hz: float = Field(description="p × mesh frequency, Hz.")
    mode_index: int | None = Field(description="Nearest mode of an excitable type (0-based).")
    mode_frequency_Hz: float | None = Field(description="Its natural frequency, Hz.")
    mode_type: ResponseModeType | None
    mesh_frequency_offset_Hz: float | None = Field(
        description="Peak mesh frequency − mode frequency / p, Hz."
    )


class RuleCheck(ResultSchema):
    """The Chapter 6 rules under dynamic conditions, at one harmonic.

    Relative levels: a load group's amplitude over Σ_i of planet i's own planet-load amplitude
    on the member (1: all planets add up; 0: they cancel), bearing and planet loads alike.
    """

    vanishing: dict[Member, MemberVanishing] = Field(description="What Tables 6.1/6.2 cancel.")
    max_cancelled_relative: float = Field(
        description="Largest relative level of a load the rules cancel, over all frequencies."
    )
    min_surviving_relative: float | None = Field(
        description="Smallest relative level of a load the rules leave (loads the set transmits "
        "at all: maximum above 1e-6), over all frequencies; null if none survives."
    )
    max_cancellation_ratio: float = Field(
        description="Over frequencies: largest cancelled level over the largest surviving level "
        "at that frequency (over 1, full addition, where nothing survives)."
    )
    agrees: bool = Field(description="max_cancellation_ratio < 1e-8 (round-off floor).")


class HarmonicResponse(ResultSchema):
    """Response at harmonic p of the mesh frequency."""

    harmonic: int
    k: int = Field(description="mod(pZ_s, N) (equal spacing) or pZ_s, Eqs. (6.10)-(6.11).")
    category: Category
    excitable_mode_types: list[ResponseModeType] = Field(
        description="Mode types the Chapter 6 rules say this harmonic excites."
    )
    responding_mode_types: list[ResponseModeType] = Field(
        description="Mode types whose participation share exceeds 1e-12 at some frequency."
    )
    members: dict[Member, MemberResponse]
    modal_participation: dict[str, list[float]] = Field(
        description="√(Σ|η_r|²) over the modes of each type, η = Φᵀ M Q, kg^½·m, per frequency."
    )
    participation_share: dict[str, list[float]] = Field(
        description="Σ|η_r|² of each type over Σ|η_r|² of all modes, per frequency."
    )
    peaks: list[ResponsePeak]
    rule_check: RuleCheck


class MeshExcitationInfo(ResultSchema):
    """Where a mesh's transmission error came from (``mesh model``: the static transmission error
    of the Chapter 2 model of a set by gears) and its size."""

    source: Literal["contact-line model", "mesh model", "user"]
    samples: int
    peak_to_peak_um: float
    harmonic_amplitudes_um: list[float] = Field(description="|E_p|, p = 1 … P, µm.")
    profile_contact_ratio: float | None = None
    overlap_ratio: float | None = None
    mean_normal_force_N: float | None = None


class ResponseMode(ResultSchema):
    """A natural mode of the set (planetary-modes classification)."""

    index: int
    frequency_Hz: float
    type: ResponseModeType


LoadGroup = Literal["radial_force_N", "tilting_moment_Nm", "axial_thrust_N", "torque_Nm"]


class NetLoads(ResultSchema):
    """Net load on a central member at one harmonic: Σ over the planets of their loads on it
    (meshes; planet bearings for the carrier), amplitudes."""

    radial_force_N: float = Field(description="√(|F_x|² + |F_y|²), N.")
    tilting_moment_Nm: float = Field(description="√(|M_φ|² + |M_θ|²), N·m.")
    axial_thrust_N: float = Field(description="|F_z|, N.")
    torque_Nm: float = Field(description="|M_β| about the gear axis, N·m.")


class NonlinearHarmonic(ResultSchema):
    """Harmonic p of the mesh frequency in a steady window of the nonlinear sweep (7.2.4)."""

    harmonic: int
    category: Category
    excitable_mode_types: list[ResponseModeType] = Field(
        description="Mode types the Chapter 6 rules say this harmonic excites."
    )
    mode_type_share: dict[str, float] = Field(
        description="Σ|η_p,r|² of each mode type over all modes, η_p = Φᵀ M Q_p (mode_basis)."
    )
    leak_share: float = Field(description="Share of the types the rules say are not excited.")
    leak_amplitude_ratio: float | None = Field(
        description="√(leak_share / share of the excited types) (null: nothing excited)."
    )
    net_loads: dict[Member, NetLoads]
    cancelled: dict[Member, list[LoadGroup]] = Field(
        description="The net loads the Chapter 6 rules cancel at this harmonic."
    )
    cancellation_ratio: float = Field(
        description="Largest cancelled relative level over the largest surviving one (bearing "
        "and planet loads; relative to Σ_i of each planet's own load amplitude), 0 when the "
        "rules cancel nothing."
    )


class NonlinearPoint(ResultSchema):
    """One point of the nonlinear sweep or of its linear counterpart (blocked mesh forces)."""

    mesh_frequency_Hz: float
    sweep: Literal["linear", "up", "down"]
    rms_dte_um: list[float] = Field(
        description="RMS approach at each mesh's centre of stiffness, sun-planet meshes first, µm."
    )
    contact_loss_fraction: list[float] = Field(
        description="Fraction of the steps with zero mesh force, same order as rms_dte_um."
    )
    steady_state: bool
    periodicity_residual: float = Field(description="Last two-cycle residual (relative).")
    cycles: int = Field(description="Mesh cycles integrated (0 for linear points).")
    mode_type_participation: dict[str, float] = Field(
        description="Share of Σ|η_r|² of each linear mode type in the response."
    )
    max_cancellation_ratio: float | None = Field(
        description="Largest net load the Chapter 6 rules cancel over the largest surviving one, "
        "harmonics 1 … 4 (null for linear points)."
    )
    harmonics: list[NonlinearHarmonic] | None = Field(
        default=None, description="Harmonics 1 … 4: net loads, cancellation, mode-type shares."
    )
    mode_basis: Literal["own", "tuned equally spaced counterpart"] | None = Field(
        default=None,
        description="Modes of the per-harmonic shares: the set's own, or where those are "
        "unclassified (mistuned, unequally spaced) those of its tuned, equally spaced "
        "counterpart.",
    )
    sun_speed_rpm: float | None = Field(
        default=None, description="Sun speed at this mesh frequency, ring fixed, rpm."
    )
    carrier_speed_rpm: float | None = Field(
        default=None, description="Carrier speed at this mesh frequency, ring fixed, rpm."
    )
    motions: dict[str, BodyMotion] | None = Field(
        default=None, description="RMS motions of sun, ring, carrier and planet-1 … planet-p."
    )
    bearing_loads: list[BearingLoad] | None = Field(
        default=None, description="Dynamic loads of every bearing (stiffness × deflection)."
    )
    mesh_loads: MeshLoads | None = Field(
        default=None, description="Dynamic mesh loads, same order as rms_dte_um."
    )
    spectrum: MeshSpectra | None = Field(
        default=None, description="DTE and mesh-force amplitudes at mesh harmonics 1 … 4."
    )


class PlanetaryResponseResult(ResultSchema):
    """Harmonic-by-harmonic steady-state response over the mesh-frequency sweep."""

    mesh_frequencies_Hz: list[float]
    damping_ratio: float
    harmonics: list[HarmonicResponse]
    rms: dict[Member, MemberResponse] = Field(
        description="RMS over harmonics 1 … P: √(Σ_p |X_p|²/2), per frequency."
    )
    modes: list[ResponseMode]
    sun_planet_excitation: MeshExcitationInfo
    ring_planet_excitation: MeshExcitationInfo
    rules_hold: bool = Field(description="Every harmonic's rule_check agrees.")
    warnings: list[str]
    nonlinear_points: list[NonlinearPoint] | None = Field(
        default=None, description="The nonlinear sweep's points: linear, up, down."
    )
    nonlinear_details: list[NonlinearDetail] | None = Field(
        default=None,
        description="Histories and contact patterns at the nonlinear sweep's detail frequencies "
        "(up then down).",
    )
