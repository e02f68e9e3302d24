"""Options and result of `twist-response`: the
nonlinear two-DOF twist oscillator (Section 7.2.2)."""

from typing import Literal, Self

from pydantic import Field, model_validator

from gearvib.schemas.common import ResultSchema, Schema


class TwistResponseOptions(Schema):
    """Options of `twist-response`."""

    twist_range_deg: float = Field(
        default=0.1,
        gt=0,
        le=2.0,
        description="Half width of the relative twists γ (deg) at which the mesh-period mean twist "
        "stiffnesses are sampled (static solution with γ specified, symmetric about 0).",
    )
    twist_points: int = Field(
        default=11,
        ge=3,
        le=41,
        description="Twist samples over ±twist_range_deg (odd, so that γ = 0 is one of them).",
    )
    polynomial_degree: int = Field(
        default=2,
        ge=1,
        le=4,
        description="Degree of the polynomial fits k_pt(γ), k_gt(γ), k_ct(γ).",
    )
    stiffness: Literal["secant", "tangent"] = Field(
        default="secant",
        description="'secant': the mean Eq. (2.9) matrix times the motion (the dissertation's Eq. "
        "7.2); 'tangent': the mean ∂g/∂θ integrated along the motion (what small vibrations see).",
    )
    excitation: Literal["twist-moments", "static-twist"] = Field(
        default="twist-moments",
        description="'twist-moments': fluctuating mesh twist moments Σ f A_p, Σ f A_g at γ = 0; "
        "'static-twist': the moments (B + K) θ̃_s that reproduce the free static twist fluctuation.",
    )
    damping_ratio: float = Field(
        default=0.02, gt=0, lt=1, description="Modal damping ratio ζ of both modes."
    )
    mesh_frequency_start_Hz: float = Field(
        default=300.0, gt=0, le=100_000.0, description="First mesh frequency, Hz."
    )
    mesh_frequency_stop_Hz: float = Field(
        default=800.0, gt=0, le=100_000.0, description="Last mesh frequency, Hz."
    )
    points: int = Field(
        default=101, ge=2, le=5000, description="Mesh frequencies (linearly spaced)."
    )
    backbone_points: int = Field(
        default=41, ge=2, le=1000, description="Amplitudes on the backbone curve."
    )
    positions_per_mesh_cycle: int = Field(
        default=16,
        ge=8,
        le=256,
        description="Static solutions per mesh period for each twist sample.",
    )
    excitation_positions: int = Field(
        default=32,
        ge=8,
        le=256,
        description="Static solutions per mesh period for the excitation harmonics.",
    )
    segments_per_line: int = Field(
        default=40, ge=4, le=200, description="Segments per contact line."
    )

    @model_validator(mode="after")
    def _rules(self) -> Self:
        if self.twist_points % 2 == 0:
            raise ValueError("twist_points must be odd (γ = 0 is a sample)")
        if self.twist_points <= self.polynomial_degree:
            raise ValueError("twist_points must exceed polynomial_degree")
        if self.mesh_frequency_stop_Hz <= self.mesh_frequency_start_Hz:
            raise ValueError("mesh_frequency_stop_Hz must be greater than mesh_frequency_start_Hz")
        return self


class TwistStiffnessSample(ResultSchema):
    """Mesh-period mean twist stiffnesses at one specified relative twist, N·m/rad."""

    twist_deg: float
    k_pt_Nm_per_rad: float
    k_gt_Nm_per_rad: float
    k_ct_Nm_per_rad: float
    converged: bool
    max_residual: float


class TwistStiffnessFitResult(ResultSchema):
    """k(γ) = Σ_j c_j γ^j with γ in rad (c_j in N·m/rad^(j+1)); errors relative to max |k|."""

    name: Literal["k_pt", "k_gt", "k_ct"]
    coefficients_Nm_per_rad: list[float] = Field(
        description="c_0, c_1, ... (ascending powers of γ in rad)."
    )
    rms_relative_error: float
    max_relative_error: float


class BackbonePoint(ResultSchema):
    """ω(Γ) of the undamped, unforced twist oscillator."""

    twist_amplitude_deg: float
    frequency_Hz: float | None


class TwistCurvePoint(ResultSchema):
    """One fixed point of the averaged equations (several per frequency where multi-valued)."""

    mesh_frequency_Hz: float
    twist_amplitude_deg: float = Field(
        description="Amplitude of γ at the mesh frequency (both modes)."
    )
    modal_amplitude_deg: float = Field(description="Amplitude a of the twist-mode coordinate.")
    linear_twist_amplitude_deg: float = Field(
        description="Direct complex solve of the linear Eq. (3.20)."
    )
    stable: bool
    branch: int = Field(description="0 = smallest amplitude at this frequency, 1, 2 = larger ones.")


class TwistExcitationHarmonic(ResultSchema):
    """Complex amplitude of the fluctuating twist moments at one mesh order, N·m."""

    order: int
    pinion_real_Nm: float
    pinion_imag_Nm: float
    gear_real_Nm: float
    gear_imag_Nm: float
    modal_force_Nm: float = Field(description="|φᵀM_n| with φp − φg = 1.")


class TwistResponseResult(ResultSchema):
    """Result of `twist-response`."""

    stiffness: Literal["secant", "tangent"]
    excitation: Literal["twist-moments", "static-twist"]
    damping_ratio: float
    static_twist_deg: float = Field(
        description="Mean relative twist γ_s of the free static solution."
    )
    samples: list[TwistStiffnessSample]
    fits: list[TwistStiffnessFitResult]
    linear_twist_frequency_Hz: float = Field(
        description="Twist mode of the fitted 2-DOF model at γ_s."
    )
    eq_3_20_twist_frequency_Hz: float = Field(
        description="Eq. (3.20) with the 12-DOF mean mesh matrix of the "
        "chosen stiffness kind (reference)."
    )
    modal_mass_kg_m2: float
    nonlinear_coefficients: list[float] = Field(
        description="α_n (n = 2, 3, ...) of η̈ + ω₀²η + Σ α_n η^n, SI."
    )
    effective_cubic_coefficient: float = Field(
        description="d ν / d(a²) at a = 0: (3/4) α₃ − (5/6) α₂²/ω₀², 1/(s²·rad²); > 0 is hardening."
    )
    excitation_harmonics: list[TwistExcitationHarmonic]
    backbone: list[BackbonePoint]
    curve: list[TwistCurvePoint]
    peak_frequency_Hz: float
    peak_twist_amplitude_deg: float
    multivalued_range_Hz: list[float] | None = Field(
        description="[low, high] where three branches coexist."
    )
    warnings: list[str]
