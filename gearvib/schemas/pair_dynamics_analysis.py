"""Options and results of the gear-pair dynamics
analyses `pair-modes` and `pair-response` (Ch. 3)."""

from typing import Literal, Self

from pydantic import Field, model_validator

from gearvib.schemas.common import ResultSchema, Schema
from gearvib.schemas.mesh_surrogate_analysis import MeshModelChoice, SurrogateSettings
from gearvib.schemas.pair_motion import MotionSurveyOptions, PairMotion

MAX_POINTS = 1000
"""Cap on mesh frequencies per sweep: more is absurd for one job (split it into several)."""
MAX_MESH_FREQUENCY_HZ = 100_000.0
"""Cap on the mesh frequency, Hz."""
MAX_DETAILS = 8
MAX_CONTINUATION_POINTS = 3000
"""Cap on the points of one continued branch."""
MAX_CONTINUATION_STEP = 20.0
"""Cap on the arc-length step (1 = 10 Hz of mesh frequency or 1 µm of state)."""
MAX_HARMONICS = 40
"""Cap on the harmonic count of the harmonic-balance start orbit."""

StiffnessKind = Literal["secant", "tangent"]
Role = Literal["mesh-deflection", "mesh-twist"]
SweepKind = Literal["linear", "up", "down"]
ResponseMethod = Literal["time", "continuation"]
OrbitBifurcationType = Literal["fold", "period-doubling", "neimark-sacker", "branch-point"]
ALL_SWEEPS: tuple[SweepKind, ...] = ("linear", "up", "down")


class _MeshModelOptions(Schema):
    stiffness: StiffnessKind = Field(
        default="secant",
        description="Mean mesh matrix K_m: 'secant' (Eq. 2.9, the dissertation's) or 'tangent' "
        "(∂g/∂q of the Eq. 2.30 force; what small vibrations see).",
    )
    positions_per_mesh_cycle: int = Field(
        default=24,
        ge=11,
        le=256,
        description="Static solutions per mesh period for K_m and q_s(t).",
    )
    segments_per_line: int = Field(
        default=40, ge=4, le=200, description="Segments per contact line."
    )
    remove_rigid_body_rotation: bool = Field(
        default=True,
        description="Drop the driveline rotation r_p β_p = −r_g β_g that bearings without "
        "rotational stiffness leave free. Any other unconstrained rigid-body mode is rejected.",
    )


class PairModesOptions(_MeshModelOptions):
    """Options of `pair-modes`."""


class BearingEnergyShare(ResultSchema):
    """Signed strain-energy shares (of the mode's total) in one bearing (Fig. 3.5)."""

    body: Literal["pinion", "gear"]
    index: int
    position_mm: float
    x: float = Field(description="Along the line of action E1, sign of the deflection.")
    y: float = Field(description="Along E2.")
    z: float = Field(description="Axial, E3.")
    tilt: float = Field(description="Rotation about E1 (tilting stiffness).")
    twist: float = Field(description="Rotation about E2 (tilting stiffness).")
    rotation: float = Field(description="Rotation about E3 (rotational stiffness).")


class ModeResult(ResultSchema):
    """One natural mode of (K_m + B, M)."""

    index: int = Field(description="1-based, ascending frequency, after rigid-body removal.")
    frequency_Hz: float
    role: Role | None = Field(
        description="mesh-deflection: largest k_m energy; mesh-twist: largest k_t."
    )
    k_m_energy_share: float = Field(
        description="Strain-energy share in the translational mesh spring."
    )
    k_t_energy_share: float = Field(description="Strain-energy share in the spread-twist spring.")
    bearing_energy: list[BearingEnergyShare]
    shape: list[float] = Field(
        description="Mode shape in dof_names order (rad, m), scaled so that the largest "
        "displacement at the base circles or bearings is 1 mm."
    )


class TwistModelResult(ResultSchema):
    """Two-DOF twist model of Eq. (3.20) beside the full model."""

    frequencies_Hz: list[float]
    twist_frequency_Hz: float
    full_model_twist_frequency_Hz: float | None


class MeanMeshStiffness(ResultSchema):
    """Mesh-cycle means at the operating torque (static)."""

    k_m_N_per_m: float
    k_t_Nm_per_rad: float
    k_pt_Nm_per_rad: float
    k_gt_Nm_per_rad: float
    k_ct_Nm_per_rad: float


class PairBodies(ResultSchema):
    """What a 3-D view needs to draw the two gear bodies (mesh frame: E1 line of action)."""

    center_distance_mm: float
    base_radius_pinion_mm: float
    base_radius_gear_mm: float
    tip_radius_pinion_mm: float
    tip_radius_gear_mm: float
    face_width_mm: float
    operating_pressure_angle_deg: float
    base_helix_angle_deg: float


class PairModesResult(ResultSchema):
    """Natural modes of the gear pair with modal strain energy and roles."""

    stiffness: StiffnessKind
    dof_names: list[str]
    modes: list[ModeResult]
    frequencies_secant_Hz: list[float]
    frequencies_tangent_Hz: list[float]
    twist_model: TwistModelResult
    mean_stiffness: MeanMeshStiffness
    removed_rigid_body_modes: int
    static_converged: bool = Field(description="Every static solution of the mesh cycle converged.")
    bodies: PairBodies


class PairContinuationOptions(Schema):
    """Numerical settings of `method: continuation` (periodic orbits by harmonic balance on the
    mesh coordinates, stability from the monodromy along each kept orbit, shooting as the
    cross-check)."""

    step_max: float = Field(
        default=3.0,
        gt=0,
        le=MAX_CONTINUATION_STEP,
        description="Largest pseudo-arc-length step; 1 is 10 Hz of mesh frequency or 1 µm of "
        f"state (base-circle arc) (≤ {MAX_CONTINUATION_STEP:g}).",
    )
    max_points: int = Field(
        default=800,
        ge=2,
        le=MAX_CONTINUATION_POINTS,
        description=f"Point budget of each branch (≤ {MAX_CONTINUATION_POINTS}).",
    )
    start_harmonics: int = Field(
        default=16,
        ge=1,
        le=MAX_HARMONICS,
        description="Harmonics of the harmonic-balance orbit that starts the branch at "
        f"mesh_frequency_start_Hz (≤ {MAX_HARMONICS}; with total contact loss 8 can be too few "
        "for shooting to converge from it).",
    )
    period_doubled_branches: bool = Field(
        default=True, description="Trace the period-2 branch born at each period doubling."
    )
    motion_survey: MotionSurveyOptions = Field(
        default_factory=MotionSurveyOptions,
        description="Long integrations at chosen mesh frequencies, started from the primary "
        "branch's orbit and labelled periodic, quasi-periodic or irregular (where no stable "
        "orbit exists).",
    )


class PairResponseOptions(_MeshModelOptions):
    """Options of `pair-response`: a sweep of mesh frequencies, linear and nonlinear."""

    mesh_frequency_start_Hz: float = Field(
        gt=0, le=MAX_MESH_FREQUENCY_HZ, description="First mesh frequency, Hz."
    )
    mesh_frequency_stop_Hz: float = Field(
        gt=0, le=MAX_MESH_FREQUENCY_HZ, description="Last mesh frequency, Hz."
    )
    points: int = Field(
        default=50, ge=1, le=MAX_POINTS, description=f"Mesh frequencies per sweep (≤ {MAX_POINTS})."
    )
    spacing: Literal["linear", "log"] = "linear"
    sweeps: list[SweepKind] = Field(
        default_factory=lambda: list(ALL_SWEEPS),
        min_length=1,
        max_length=3,
        description="linear: Eq. (3.19); up/down: nonlinear integration, speed-up and speed-down.",
    )
    damping_ratio: float = Field(
        default=0.02,
        gt=0,
        lt=1,
        description="Modal damping ratio in every mode (default 2 %; the text gives none: "
        "docs/readings.md#r3-3).",
    )
    include_speed_terms: bool = Field(
        default=False,
        description="Gyroscopic and centripetal terms of Eqs. (3.9)–(3.10) (off as in Ch. 3).",
    )
    detail_frequencies_Hz: list[float] = Field(
        default_factory=list,
        max_length=MAX_DETAILS,
        description="Mesh frequencies (nearest sweep point) with time histories, contact pattern "
        "and dynamic natural frequencies (Figs. 3.4, 3.6–3.8, 3.13).",
    )
    points_per_band: int = Field(
        default=20,
        ge=2,
        le=MAX_POINTS,
        description="Accepted for existing specs; no longer splits a sweep: each nonlinear sweep "
        "runs as one chunk so that every point starts on the branch of the previous one.",
    )
    overlap_points: int = Field(
        default=4,
        ge=0,
        le=50,
        description="Accepted for existing specs; unused since a sweep is no longer split into "
        "bands (see points_per_band).",
    )
    steps_per_period: int = Field(
        default=20,
        ge=8,
        le=512,
        description="RK4 steps per period of the highest natural frequency.",
    )
    steady_state_tolerance: float = Field(
        default=1e-2, gt=0, lt=0.5, description="Periodicity residual (relative) for steady state."
    )
    max_cycles: int = Field(
        default=200, ge=4, le=20000, description="Mesh cycles before giving up."
    )
    start: Literal["static", "linear"] = Field(
        default="static",
        description="Initial state of each nonlinear sweep: the static solution (Section 3.3.1) "
        "or the linear steady state of Eq. (3.19).",
    )
    mesh_model: MeshModelChoice = Field(
        default="contact",
        description="Mesh force of the nonlinear integration: 'contact' (the Chapter 2 contact "
        "lines, exact state every step) or 'surrogate' (the fitted k_m, k_t, b̄, c̄ of Section "
        "7.2.1, see the mesh-surrogate analysis; faster, errors of a few %). The static cycle, "
        "K_m, the linear solution and the detail histories always use the contact model.",
    )
    surrogate: SurrogateSettings | None = Field(
        default=None,
        description="Fitted ranges and basis of the surrogate (used when mesh_model is "
        "'surrogate'; null: the SurrogateSettings defaults); the ranges should cover the "
        "deflections and twists the response reaches.",
    )

    method: ResponseMethod = Field(
        default="time",
        description="time: sweeps of time integrations (the sweeps option); continuation: the "
        "periodic orbits traced in mesh frequency by harmonic balance and pseudo-arc-length "
        "continuation over [mesh_frequency_start_Hz, mesh_frequency_stop_Hz], with Floquet "
        "stability, folds and bifurcations (points, sweeps and spacing unused).",
    )
    continuation: PairContinuationOptions = Field(default_factory=PairContinuationOptions)

    @model_validator(mode="after")
    def _range(self) -> Self:
        if self.points > 1 and self.mesh_frequency_stop_Hz <= self.mesh_frequency_start_Hz:
            raise ValueError("mesh_frequency_stop_Hz must be greater than mesh_frequency_start_Hz")
        return self


class BearingDisplacement(ResultSchema):
    """RMS (mean removed) displacement of one bearing, µm."""

    body: Literal["pinion", "gear"]
    index: int
    position_mm: float
    rms_x_um: float
    rms_y_um: float
    rms_z_um: float


class Spectrum(ResultSchema):
    """Amplitudes at orders n/2 of the mesh frequency (Fig. 3.11)."""

    orders: list[float]
    twist_deg: list[float]
    dte_um: list[float]


class ResponsePoint(ResultSchema):
    """One mesh frequency of one sweep. DTE: mesh deflection at the pitch point, mid face."""

    mesh_frequency_Hz: float
    pinion_speed_rpm: float
    sweep: SweepKind
    rms_dte_um: float
    rms_twist_deg: float
    rms_mesh_force_N: float
    mean_mesh_force_N: float
    min_mesh_force_N: float
    total_contact_loss: bool = Field(
        description="The mesh force reaches zero (linear: goes negative)."
    )
    contact_loss_fraction: float = Field(description="Fraction of time in total contact loss.")
    bearings: list[BearingDisplacement]
    spectrum: Spectrum
    subharmonic_twist_deg: float = Field(description="Largest twist amplitude at a half order.")
    steady_state: bool
    periodicity_residual: float
    period_cycles: int | None
    cycles: int


class History(ResultSchema):
    """Mesh quantities over mesh phases (mesh periods)."""

    phase: list[float]
    k_m_N_per_m: list[float]
    k_t_Nm_per_rad: list[float]
    c_bar_mm: list[float | None]
    F_N: list[float]
    k_pt_Nm_per_rad: list[float]
    k_gt_Nm_per_rad: list[float]
    k_ct_Nm_per_rad: list[float]


class ContactPattern(ResultSchema):
    """Largest contact load per length over the recorded cycles on a (roll angle × face) grid."""

    roll_angle_pinion_deg: list[float]
    face_mm: list[float]
    load_N_per_mm: list[list[float]] = Field(description="[roll angle][face] grid.")


class ResponseDetail(ResultSchema):
    """Time histories and dynamic natural frequencies at one mesh frequency of one sweep."""

    mesh_frequency_Hz: float
    sweep: Literal["up", "down"]
    static: History
    dynamic: History
    contact_pattern: ContactPattern
    static_contact_pattern: ContactPattern
    natural_twist_frequency_Hz: float | None
    natural_mesh_deflection_frequency_Hz: float | None
    dynamic_twist_frequency_Hz: float | None = Field(
        description="From the cycle-averaged dynamic stiffness (Fig. 3.7a)."
    )
    dynamic_mesh_deflection_frequency_Hz: float | None = Field(description="Fig. 3.7b.")
    dynamic_twist_model_frequency_Hz: float = Field(
        description="Eq. (3.20) with cycle-averaged k_pt, k_gt, k_ct."
    )


class ResonanceSummary(ResultSchema):
    """Natural frequencies used for damping and labelling."""

    frequencies_Hz: list[float]
    mesh_twist_Hz: float | None
    mesh_deflection_Hz: float | None
    highest_Hz: float


class OrbitPoint(ResultSchema):
    """One periodic orbit of a continued branch: the time sweeps' quantities over the orbit,
    with its Floquet stability."""

    mesh_frequency_Hz: float
    rms_dte_um: float
    stable: bool
    max_multiplier_abs: float = Field(description="Largest Floquet multiplier modulus.")
    rms_twist_deg: float
    rms_mesh_force_N: float
    mean_mesh_force_N: float
    min_mesh_force_N: float
    contact_loss_fraction: float = Field(
        description="Fraction of the period in total contact loss."
    )
    subharmonic_twist_deg: float = Field(description="Largest twist amplitude at a half order.")


class OrbitBranch(ResultSchema):
    """A branch of periodic orbits in arc-length order."""

    period_cycles: int = Field(description="Period in mesh cycles (2: born at a period doubling).")
    converged: bool = Field(description="The branch reached the end of the frequency range.")
    reason: str = Field(description="Why the branch stopped.")
    points: list[OrbitPoint]


class OrbitBifurcation(ResultSchema):
    """A located fold or bifurcation on a branch."""

    mesh_frequency_Hz: float
    type: OrbitBifurcationType
    branch: int = Field(description="Index into branches.")
    rms_dte_um: float


class PairResponseResult(ResultSchema):
    """Linear and nonlinear frequency response of the gear pair."""

    points: list[ResponsePoint]
    details: list[ResponseDetail]
    modes: ResonanceSummary
    damping_ratio: float
    stiffness: StiffnessKind
    integration: str = Field(description="Integrator and its error control.")
    unsteady_points: int = Field(description="Points that did not reach steady state.")
    mesh_model: MeshModelChoice = Field(
        default="contact", description="Mesh force of the nonlinear integration."
    )
    surrogate_fit_rms_relative_error: dict[str, float] | None = Field(
        default=None,
        description="RMS relative fit error per fitted quantity when mesh_model is 'surrogate'.",
    )
    branches: list[OrbitBranch] | None = Field(
        default=None, description="method continuation: the traced branches (primary first)."
    )
    bifurcations: list[OrbitBifurcation] | None = Field(
        default=None, description="method continuation: folds and bifurcations located."
    )
    converged: bool | None = Field(
        default=None, description="method continuation: every branch reached its end."
    )
    reason: str | None = Field(
        default=None, description="method continuation: why the first unfinished branch stopped."
    )
    motions: list[PairMotion] | None = Field(
        default=None, description="method continuation: the motion survey, in the order asked."
    )
