"""Options and result of ``mesh-surrogate`` (Section
7.2.1) and the surrogate settings of the dynamics."""

from typing import Literal, Self

from pydantic import Field, model_validator

from gearvib.schemas.common import ResultSchema, Schema
from gearvib.schemas.mesh_analysis import NetworkChoice

MeshModelChoice = Literal["contact", "surrogate"]


class SurrogateSettings(Schema):
    """Fitted ranges, sampling grid and basis of the equivalent-stiffness surrogate.

    Samples lie on Chebyshev–Lobatto nodes of each range (denser at the ends, where polynomials
    stray most) times equally spaced mesh phases. Outside the ranges the fitted values are held
    at the range ends. The defaults suit the Table 2.1/2.2 pair at 200 N·m (static δ̄ ≈ 3.3 µm,
    twist within ±0.1° at its twist resonance); narrow ranges fit better, so set them to what the
    response reaches.
    """

    deflection_min_um: float = Field(
        default=2.0, gt=0, le=200, description="Smallest fitted mesh deflection δ̄ = F/k_m, µm."
    )
    deflection_max_um: float = Field(
        default=6.0, gt=0, le=200, description="Largest fitted mesh deflection, µm."
    )
    deflection_points: int = Field(default=6, ge=2, le=40, description="Mesh deflections sampled.")
    twist_min_deg: float = Field(
        default=-0.1, ge=-1, le=1, description="Smallest fitted relative twist γ = θp − θg, deg."
    )
    twist_max_deg: float = Field(
        default=0.1, ge=-1, le=1, description="Largest fitted relative twist, deg."
    )
    twist_points: int = Field(
        default=11, ge=1, le=40, description="Relative twists sampled (one fan-out chunk each)."
    )
    positions: int = Field(
        default=32, ge=4, le=256, description="Mesh phases sampled per mesh period."
    )
    deflection_degree: int = Field(
        default=4, ge=0, le=12, description="Legendre degree in δ̄ (< deflection_points)."
    )
    twist_degree: int = Field(
        default=6, ge=0, le=12, description="Legendre degree in γ (< twist_points)."
    )
    harmonics: int = Field(
        default=12,
        ge=0,
        le=64,
        description="Fourier harmonics of the mesh frequency (< positions / 2).",
    )

    @model_validator(mode="after")
    def _consistent(self) -> Self:
        if self.deflection_max_um <= self.deflection_min_um:
            raise ValueError("deflection_max_um must be greater than deflection_min_um")
        if self.twist_max_deg < self.twist_min_deg:
            raise ValueError("twist_max_deg must not be smaller than twist_min_deg")
        if self.deflection_degree >= self.deflection_points:
            raise ValueError("deflection_degree must be smaller than deflection_points")
        if self.twist_degree >= self.twist_points:
            raise ValueError("twist_degree must be smaller than twist_points")
        if 2 * self.harmonics >= self.positions:
            raise ValueError("harmonics must be smaller than positions / 2")
        return self


class MeshSurrogateOptions(SurrogateSettings):
    """Options of ``mesh-surrogate``."""

    segments_per_line: int = Field(
        default=40, ge=4, le=400, description="Segments per contact line n (Section 2.2.5)."
    )
    network: NetworkChoice = Field(
        default="eq-2.30", description="Segment force law of the contact model that is fitted."
    )
    validation_states: int = Field(
        default=200,
        ge=1,
        le=5000,
        description="Random off-grid states (δ̄, γ, phase inside the ranges, random bearing "
        "displacements) at which the surrogate is compared with the full contact model.",
    )


class SurrogateBasisResult(ResultSchema):
    """How to evaluate a quantity: value = Σ c[a][d][f] P_a(x_δ) P_d(x_γ) F_f(phase)."""

    deflection_degree: int
    twist_degree: int
    harmonics: int
    deflection_range_um: list[float] = Field(
        description="[lo, hi] of δ̄; x_δ = clip(2(δ̄ − lo)/(hi − lo) − 1, −1, 1)."
    )
    twist_range_deg: list[float] = Field(description="[lo, hi] of γ; x_γ likewise (0 if lo = hi).")
    terms: str = Field(description="Term order and the Fourier functions F_f.")


class SurrogateQuantity(ResultSchema):
    """One fitted quantity (SI, unit in the name) with its fit and validation errors.

    Relative errors are divided by the RMS of the quantity over the samples (``rms_value``).
    """

    name: str = Field(
        description="k_m_N_per_m, k_t_Nm_per_rad, b_bar_m, c_bar_m, mean_separation_m (h̄) or "
        "modification_moment_Nm (M_h)."
    )
    coefficients: list[list[list[float]]] = Field(
        description="c[a][d][f], SI units of the quantity."
    )
    rms_value: float
    fit_rms_relative_error: float
    fit_max_relative_error: float
    validation_rms_relative_error: float
    validation_max_relative_error: float


class SurrogateValidation(ResultSchema):
    """The fast mesh against the full contact model at random off-grid states."""

    states: int
    contact_states: int = Field(description="States where both models carry load.")
    force_rms_relative_error: float = Field(description="Mesh force F, RMS error / RMS F.")
    force_max_relative_error: float
    twist_moment_rms_relative_error: float = Field(
        description="Pinion E2 moment g_θp, RMS error / RMS value."
    )
    twist_moment_max_relative_error: float


class MeshSurrogateResult(ResultSchema):
    """Result of ``mesh-surrogate``."""

    basis: SurrogateBasisResult
    quantities: list[SurrogateQuantity]
    samples: int = Field(description="Exact contact states the fit used.")
    validation: SurrogateValidation
