"""Per-point motions and loads and the detail-frequency histories of the nonlinear planetary sweep
(Section 7.2.3; :mod:`gearvib.solver.planetary.nonlinear_motions`,
:mod:`gearvib.solver.planetary.nonlinear_details`).

Meshes are in the order of ``rms_dte_um``: the p sun-planet meshes, then the p ring-planet ones.
RMS values are about the window mean (the alternating part); means and maxima include the static
load.
"""

from typing import Literal

from pydantic import Field

from gearvib.schemas.common import ResultSchema
from gearvib.schemas.pair_dynamics_analysis import ContactPattern


class BodyMotion(ResultSchema):
    """RMS motion of one body about its mean (central members in {E}, planets in {E^i})."""

    rms_translation_um: float = Field(description="√(σ_x² + σ_y²), µm.")
    rms_axial_um: float = Field(description="σ_z, µm.")
    rms_tilt_urad: float = Field(description="√(σ_φ² + σ_θ²), µrad.")
    rms_rotation_urad: float = Field(description="σ_β, µrad.")


class BearingLoad(ResultSchema):
    """Spring forces k (r q) of one bearing (Eqs. 5.5–5.10), static part included."""

    bearing: str = Field(description="sun-bearing-A, …, planet-1-bearing-B, … (spring labels).")
    mean_radial_force_N: float = Field(description="Mean of |(F_1, F_2)|, N.")
    rms_radial_force_N: float = Field(description="√(σ_F1² + σ_F2²), N.")
    max_radial_force_N: float = Field(description="Largest |(F_1, F_2)|, N.")
    mean_axial_force_N: float = Field(description="Mean F_3, N.")
    rms_axial_force_N: float = Field(description="σ_F3, N.")
    rms_tilting_moment_Nm: float = Field(description="√(σ_M1² + σ_M2²), N·m.")
    rms_rotation_moment_Nm: float = Field(description="σ_M3 (rotation spring), N·m.")


class MeshLoads(ResultSchema):
    """Dynamic mesh loads, one value per mesh."""

    mean_force_N: list[float] = Field(description="Mean normal force F_j, N.")
    rms_force_N: list[float] = Field(description="RMS of F_j about its mean, N.")
    max_force_N: list[float] = Field(description="Largest F_j, N.")
    rms_moment_Nm: list[float] = Field(description="RMS of the tilting moment M_j, N·m.")


class MeshSpectra(ResultSchema):
    """Single-sided amplitudes at harmonics of the mesh frequency, [mesh][harmonic]."""

    harmonics: list[int]
    dte_um: list[list[float]] = Field(description="Approach δ_j q at the centre of stiffness, µm.")
    mesh_force_N: list[list[float]] = Field(description="Normal force F_j, N.")


class MemberHistory(ResultSchema):
    """The six coordinates of a central member (Eq. 5.16, {E}), static part included."""

    phi_urad: list[float]
    theta_urad: list[float]
    beta_urad: list[float]
    x_um: list[float]
    y_um: list[float]
    z_um: list[float]


class NonlinearDetail(ResultSchema):
    """Time histories and dynamic contact patterns over the recorded window at one sweep point."""

    requested_frequency_Hz: float = Field(description="The detail frequency asked for, Hz.")
    mesh_frequency_Hz: float = Field(description="The nearest sweep point, Hz.")
    sweep: Literal["up", "down"]
    steady_state: bool
    phase_cycles: list[float] = Field(description="Mesh position of each sample, mesh cycles.")
    dte_um: list[list[float]] = Field(
        description="Approach δ_j q at each mesh's centre of stiffness, [mesh][sample], µm."
    )
    mesh_force_N: list[list[float]] = Field(description="Normal force F_j, [mesh][sample], N.")
    members: dict[Literal["sun", "ring", "carrier"], MemberHistory]
    contact_patterns: list[ContactPattern] = Field(
        description="Per mesh: largest line load per cell over the window (pinion of the pair: "
        "sun or planet roll angle)."
    )
