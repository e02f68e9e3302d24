"""Inputs of the contact oscillator of Chapter 4, Eq. (4.1), other than a gear-pair design.

(a) the non-dimensional parameters of Table 4.1 directly; (b) a tabulated periodic
force-deflection function f(x, t) with F(t), m and c; (d) Hertzian sphere/half-space contact,
Eqs. (4.15)–(4.16).
"""

from typing import Annotated, Literal, Self

from pydantic import Field, model_validator

from gearvib.schemas.common import MAX_NAME_LENGTH, MAX_TABLE_AXIS, Schema


class NondimensionalInput(Schema):
    """Non-dimensional parameters of Eq. (4.11) and Table 4.1 (angles in radians)."""

    kind: Literal["nondimensional"] = "nondimensional"
    name: str = Field(default="", max_length=MAX_NAME_LENGTH)
    alpha_0_0: float = Field(default=0.0, ge=0, description="Mean load α₀,₀.")
    alpha_0_1: float = Field(default=0.0, ge=0, description="First excitation harmonic α₀,₁.")
    alpha_2_0: float = Field(default=0.0, description="Mean quadratic stiffness α₂,₀.")
    alpha_3_0: float = Field(default=0.0, description="Mean cubic stiffness α₃,₀.")
    alpha_2_1: float = Field(
        default=0.0, ge=0, description="First harmonic of quadratic stiffness α₂,₁."
    )
    phi_2_1: float = Field(default=0.0, description="Phase of α₂,₁, φ₂,₁, rad.")
    e_1: float = Field(default=0.0, ge=0, description="First harmonic of unloaded deflection e₁.")
    psi_1: float = Field(default=0.0, description="Phase of e₁, ψ₁, rad.")
    mu: float = Field(gt=0, lt=1, description="Damping ratio μ.")
    q_1: float = Field(default=0.0, ge=0, description="External force harmonic q₁.")
    rho_1: float = Field(default=0.0, description="Phase of q₁, ρ₁, rad.")
    d_um: float | None = Field(
        default=None,
        gt=0,
        description="Deflection scale d = x_m − g₀, µm, for dimensional amplitudes.",
    )
    natural_frequency_Hz: float | None = Field(
        default=None, gt=0, description="ω_n/2π, Hz, for dimensional frequencies."
    )


class ForceTableInput(Schema):
    """A periodic force-deflection function f(x, t) on a grid of deflection × phase.

    ``force_N[i][j]`` is f at ``deflection_um[i]`` and mesh phase ``phase[j]`` (fractions of one
    period in [0, 1)). The applied load is ``applied_force_N`` (constant) or one value per phase.
    """

    kind: Literal["force-table"] = "force-table"
    name: str = Field(default="", max_length=MAX_NAME_LENGTH)
    deflection_um: list[float] = Field(
        min_length=5, max_length=MAX_TABLE_AXIS, description="Deflection grid, µm (ascending)."
    )
    phase: list[float] = Field(
        min_length=8,
        max_length=MAX_TABLE_AXIS,
        description="Phase grid, fraction of a period in [0, 1); at least 8 samples.",
    )
    force_N: list[Annotated[list[float], Field(max_length=MAX_TABLE_AXIS)]] = Field(
        max_length=MAX_TABLE_AXIS, description="f(x, t), N, one row per deflection."
    )
    applied_force_N: float | Annotated[list[float], Field(max_length=MAX_TABLE_AXIS)] = Field(
        description="F(t), N: constant or per phase."
    )
    mass_kg: float = Field(gt=0, description="Equivalent mass m, kg.")
    damping_N_s_per_m: float = Field(gt=0, description="Viscous damping c, N·s/m.")
    period_s: float | None = Field(
        default=None,
        gt=0,
        description="Period P_f of f(x, t), s (optional: the response is swept in Ω = ω/ω_n).",
    )

    @model_validator(mode="after")
    def _grid(self) -> Self:
        if any(b <= a for a, b in zip(self.deflection_um, self.deflection_um[1:])):
            raise ValueError("deflection_um must be strictly ascending")
        if any(b <= a for a, b in zip(self.phase, self.phase[1:])) or not (
            0 <= self.phase[0] and self.phase[-1] < 1
        ):
            raise ValueError("phase must be strictly ascending within [0, 1)")
        if len(self.force_N) != len(self.deflection_um) or any(
            len(row) != len(self.phase) for row in self.force_N
        ):
            raise ValueError("force_N must have len(deflection_um) rows of len(phase) values")
        if isinstance(self.applied_force_N, list) and len(self.applied_force_N) != len(self.phase):
            raise ValueError("applied_force_N per phase must have len(phase) values")
        return self


class HertzContactInput(Schema):
    """Sphere/half-space Hertz contact under a shaker, Eqs. (4.15)–(4.16)."""

    kind: Literal["hertz-contact"] = "hertz-contact"
    name: str = Field(default="", max_length=MAX_NAME_LENGTH)
    excitation_amplitude: float = Field(gt=0, lt=1, description="Shaker amplitude k of Eq. (4.15).")
    mu: float = Field(gt=0, lt=1, description="Damping ratio μ.")
    boundary_matched: bool = Field(
        default=True,
        description="Use α₂,₀ = 2/7, α₃,₀ = −1/21 matched to contact loss (ref. "
        "[69]) instead of 1/4, −1/24.",
    )
