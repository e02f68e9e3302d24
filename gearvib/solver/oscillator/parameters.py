"""The non-dimensional parameters of the contact oscillator, Eq. (4.11) and Table 4.1.

One small value object shared by the expansion (which produces it), the multiple-scales solution,
the separation function and the numerical integration (which consume it). Terms the perturbation
solution keeps: α₀,₀, α₀,₁, α₂,₀, α₃,₀, α₂,₁, φ₂,₁, e₁, ψ₁, μ, q₁, ρ₁ (α₁,₀ = 1 by scaling).
"""

from dataclasses import dataclass, fields

import numpy as np


@dataclass(frozen=True)
class OscillatorParameters:
    """Non-dimensional parameters of Eq. (4.11) (angles in radians, relative to Φ₀,₁)."""

    alpha_0_0: float
    alpha_0_1: float
    alpha_2_0: float
    alpha_3_0: float
    alpha_2_1: float
    phi_2_1: float
    e_1: float
    psi_1: float
    mu: float
    q_1: float
    rho_1: float

    def as_array(self) -> np.ndarray:
        """The parameters in field order, for the compiled kernels."""
        return np.array([getattr(self, f.name) for f in fields(self)], dtype=np.float64)

    def linear_amplitude(self, omega: np.ndarray | float) -> np.ndarray:
        """First-harmonic amplitude of the linear
        time-invariant oscillator u'' + 2μu' + u = forcing."""
        forcing = abs(-self.alpha_0_1 + self.q_1 * np.exp(-1j * self.rho_1))
        omega = np.asarray(omega, dtype=float)
        return forcing / np.abs(1.0 - omega**2 + 2j * self.mu * omega)

    def linear_phase(self, omega: float) -> float:
        """γ of the linear response u = a cos(ΩT − γ), rad."""
        response = (-self.alpha_0_1 + self.q_1 * np.exp(-1j * self.rho_1)) / (
            1.0 - omega**2 + 2j * self.mu * omega
        )
        return float(-np.angle(response))
