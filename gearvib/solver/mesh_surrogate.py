"""Surrogate of the equivalent stiffness model (the future work of Section 7.2.1 / Section 2.4).

k_m, k_t, b̄, c̄ — and the two quantities the equivalent model needs besides them to reproduce
the modification forces, the stiffness-weighted mean separation h̄ and the modification moment
M_h (ERRATA) — are fitted as

    Σ_{a ≤ D_δ, d ≤ D_γ} P_a(δ̃) P_d(γ̃) [α + Σ_h (β_h cos 2πhτ + σ_h sin 2πhτ)]

with Legendre polynomials P in the mesh deflection δ̄ and the relative twist γ (scaled to
[−1, 1] over the fitted ranges) and a Fourier series in the mesh phase τ, by least squares on
static solutions (only the rotations free, θ_p set to γ). The fit error is reported relative to
each quantity's RMS.

:class:`SurrogateMesh` is a fast mesh for the dynamics: with w̄ = w(b̄, c̄) (Eq. 2.1),
δ̄ = w̄·q − h̄ cos ψ is found by a few fixed-point steps, F = k_m δ̄ (0 when δ̄ ≤ 0) and
g = F w̄ + (k_t γ − M_h)(e_θp − e_θg), which is exact for the discretized mesh at the fitted
states (Eq. 2.18 with the modification terms). Inputs outside the fitted ranges are clipped.
"""

from dataclasses import dataclass
from math import cos, radians

import numpy as np
from numpy.polynomial import legendre

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.equivalent_stiffness import THETA_G, THETA_P, MeshFrame, deflection_rows
from gearvib.solver.mesh_cycle import run_mesh_cycle
from gearvib.solver.mesh_force import PairMesh
from gearvib.solver.mesh_sweep import SweepSettings, torque_for_deflection

FITTED = ("k_m_N_per_m", "k_t_Nm_per_rad", "b_bar_m", "c_bar_m", "mean_separation_m", "modification_moment_Nm")


@dataclass(frozen=True)
class SurrogateBasis:
    """Polynomial degrees, harmonics and the fitted input ranges (SI)."""

    deflection_degree: int
    twist_degree: int
    harmonics: int
    deflection_range_m: tuple[float, float]
    twist_range_rad: tuple[float, float]

    def matrix(self, deflection: np.ndarray, twist: np.ndarray, phase: np.ndarray) -> np.ndarray:
        """Design matrix (n_samples × n_terms)."""

        def scaled(x: np.ndarray, bounds: tuple[float, float]) -> np.ndarray:
            lo, hi = bounds
            return np.clip(2 * (x - lo) / (hi - lo) - 1, -1, 1) if hi > lo else np.zeros_like(x)

        p_d = legendre.legvander(scaled(deflection, self.deflection_range_m), self.deflection_degree)
        p_g = legendre.legvander(scaled(twist, self.twist_range_rad), self.twist_degree)
        fourier = [np.ones_like(phase)]
        for h in range(1, self.harmonics + 1):
            fourier += [np.cos(2 * np.pi * h * phase), np.sin(2 * np.pi * h * phase)]
        f = np.stack(fourier, axis=1)
        return np.einsum("na,nd,nf->nadf", p_d, p_g, f).reshape(deflection.shape[0], -1)


@dataclass(frozen=True)
class SurrogateFit:
    """Coefficients per quantity and the relative fit errors (RMS and max over the samples)."""

    basis: SurrogateBasis
    coefficients: dict[str, np.ndarray]
    rms_error: dict[str, float]
    max_error: dict[str, float]
    samples: int

    def evaluate(self, deflection_m: float, twist_rad: float, phase: float) -> dict[str, float]:
        """The fitted quantities at (δ̄, γ, τ)."""
        row = self.basis.matrix(np.array([deflection_m]), np.array([twist_rad]), np.array([phase]))[0]
        return {name: float(row @ c) for name, c in self.coefficients.items()}


def fit_surrogate(
    design: GearPairDesign,
    deflections_um: list[float],
    twists_deg: list[float],
    positions: int = 16,
    deflection_degree: int = 3,
    twist_degree: int = 2,
    harmonics: int = 4,
    segments_per_line: int = 40,
) -> SurrogateFit:
    """Fit the surrogate on mesh cycles at every (mesh deflection, twist) pair."""
    samples: dict[str, list[np.ndarray]] = {name: [] for name in (*FITTED, "deflection", "twist", "phase")}
    for twist in twists_deg:
        varied = design.model_copy(update={"relative_twist_deg": twist})
        settings = SweepSettings(positions=positions, segments_per_line=segments_per_line, support="rotation")
        for target_um in deflections_um:
            torque, _ = torque_for_deflection(varied, target_um * 1e-6, settings)
            cycle = run_mesh_cycle(
                varied, positions=positions, segments_per_line=segments_per_line, support="rotation",
                torque_Nm=torque, pattern_cells=None,
            )
            v = cycle.values
            cos_psi = cos(cycle.mesh.frame.base_helix_angle_rad)
            samples["mean_separation_m"].append((v["approach_m"] - v["mesh_deflection_m"]) / cos_psi)
            for name in FITTED:
                if name != "mean_separation_m":
                    samples[name].append(v[name])
            samples["deflection"].append(v["mesh_deflection_m"])
            samples["twist"].append(np.full(positions, radians(twist)))
            samples["phase"].append(cycle.positions)
    data = {name: np.concatenate(values) for name, values in samples.items()}
    basis = SurrogateBasis(
        deflection_degree=deflection_degree,
        twist_degree=min(twist_degree, len(twists_deg) - 1),
        harmonics=harmonics,
        deflection_range_m=(float(data["deflection"].min()), float(data["deflection"].max())),
        twist_range_rad=(float(data["twist"].min()), float(data["twist"].max())),
    )
    matrix = basis.matrix(data["deflection"], data["twist"], data["phase"])
    coefficients: dict[str, np.ndarray] = {}
    rms_error: dict[str, float] = {}
    max_error: dict[str, float] = {}
    for name in FITTED:
        target = data[name]
        c = np.linalg.lstsq(matrix, target, rcond=None)[0]
        scale = max(float(np.sqrt(np.mean(target**2))), 1e-300)
        error = matrix @ c - target
        coefficients[name] = c
        rms_error[name] = float(np.sqrt(np.mean(error**2)) / scale)
        max_error[name] = float(np.abs(error).max() / scale)
    return SurrogateFit(basis, coefficients, rms_error, max_error, samples=int(matrix.shape[0]))


class SurrogateMesh:
    """Fast mesh from a :class:`SurrogateFit` with PairMesh's ``generalized_force`` signature."""

    def __init__(self, fit: SurrogateFit, frame: MeshFrame, fixed_point_steps: int = 4) -> None:
        self.fit, self.frame, self.steps = fit, frame, fixed_point_steps

    @classmethod
    def from_mesh(cls, fit: SurrogateFit, mesh: PairMesh) -> "SurrogateMesh":
        """Use the frame (radii, B, mass centres, ψ) of ``mesh``."""
        return cls(fit, mesh.frame)

    def generalized_force(self, q: np.ndarray, position: float) -> np.ndarray:
        """g(q, position) (12,) from the fitted equivalent model."""
        q = np.asarray(q, float)
        gamma = float(q[THETA_P] - q[THETA_G])
        cos_psi = cos(self.frame.base_helix_angle_rad)
        deflection = self.fit.basis.deflection_range_m[1]
        for _ in range(self.steps):
            values = self.fit.evaluate(max(deflection, 0.0), gamma, position)
            w_bar = deflection_rows(self.frame, np.array([values["b_bar_m"]]), np.array([values["c_bar_m"]]))[0]
            deflection = float(w_bar @ q) - values["mean_separation_m"] * cos_psi
        if deflection <= 0:
            return np.zeros(12)
        force = values["k_m_N_per_m"] * deflection
        v = np.zeros(12)
        v[THETA_P], v[THETA_G] = 1.0, -1.0
        return force * w_bar + (values["k_t_Nm_per_rad"] * gamma - values["modification_moment_Nm"]) * v
