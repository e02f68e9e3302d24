"""Harmonic balance by alternating frequency–time (AFT) for M q'' + C q' + K q + f(θ, q) = F(θ).

The response q(φ) = Σ_k a_k cos kφ + b_k sin kφ, k = 0…H, is written in the base phase
φ = θ/ν over ν forcing periods (ν = 1, or 2 for period-2 orbits: subharmonics of order 1/2), so
d/dt = (Ω/ν) d/dφ with Ω the forcing frequency. The nonlinear force acts on few coordinates
z = W q (W: m × n): ``force(θ, z)`` (N × m) and its tangent stiffness ``tangent(θ, z)``
(N × m × m) are sampled at N phases per base period and transformed back, so the Jacobian is
E⁺ Wᵀ ∂f/∂z W E over the harmonics, not finite differences. θ is the forcing phase, so a
time-varying (parametric) nonlinearity f(θ, q) is allowed. Unknowns are the coefficients,
harmonic-major: x[(r·n) + i] for basis function r (1, cos φ, sin φ, cos 2φ, …) and coordinate i.
"""

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from gearvib.solver.periodic.branch import Evaluation

ForceFunction = Callable[[np.ndarray, np.ndarray], np.ndarray]


@dataclass(frozen=True)
class SecondOrderSystem:
    """M q'' + C q' + K q + Wᵀ f(θ, W q) = F(θ) (any consistent units; θ the forcing phase)."""

    mass: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    projection: np.ndarray
    force: ForceFunction
    tangent: ForceFunction
    excitation: Callable[[np.ndarray], np.ndarray]

    @property
    def size(self) -> int:
        """Number of generalized coordinates n."""
        return int(self.mass.shape[0])


def basis(harmonics: int, samples: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Sample phases φ (N), basis E (N × 2H+1) and its least-squares inverse E⁺ (2H+1 × N)."""
    phi = 2 * np.pi * np.arange(samples) / samples
    k = np.arange(1, harmonics + 1)
    e = np.empty((samples, 2 * harmonics + 1))
    e[:, 0] = 1.0
    e[:, 1::2] = np.cos(np.outer(phi, k))
    e[:, 2::2] = np.sin(np.outer(phi, k))
    inverse = e.T * (2.0 / samples)
    inverse[0] /= 2.0
    return phi, e, inverse


def derivative_matrix(harmonics: int) -> np.ndarray:
    """D with d/dφ (E c) = E (D c)."""
    d = np.zeros((2 * harmonics + 1, 2 * harmonics + 1))
    for k in range(1, harmonics + 1):
        d[2 * k - 1, 2 * k] = k
        d[2 * k, 2 * k - 1] = -k
    return d


class HarmonicBalance:
    """Residual and Jacobians of the harmonic-balance equations of ``system``."""

    def __init__(
        self,
        system: SecondOrderSystem,
        harmonics: int,
        *,
        samples: int | None = None,
        base_periods: int = 1,
    ) -> None:
        self.system = system
        self.harmonics = harmonics
        self.base_periods = base_periods
        self.samples = samples or max(64, 8 * harmonics)
        self.phi, self.e, self.e_inv = basis(harmonics, self.samples)
        self.theta = base_periods * self.phi
        n = system.size
        d = derivative_matrix(harmonics)
        self._d1 = np.kron(d, system.damping)
        self._d2 = np.kron(d @ d, system.mass)
        self._k = np.kron(np.eye(2 * harmonics + 1), system.stiffness)
        self._forcing = (self.e_inv @ system.excitation(self.theta)).reshape(-1)
        self._n = n

    def coordinates(self, x: np.ndarray) -> np.ndarray:
        """q at the sample phases (N × n)."""
        return self.e @ x.reshape(-1, self._n)

    def __call__(self, x: np.ndarray, omega: float) -> Evaluation:
        """Residual, ∂/∂x and ∂/∂Ω at coefficients x and forcing frequency Ω; the measure
        ``amplitude`` is the first forcing harmonic of coordinate 0."""
        s = self.system
        w = omega / self.base_periods
        q = self.coordinates(x)
        z = q @ s.projection.T
        f = s.force(self.theta, z) @ s.projection
        # E⁺ diag(∂f/∂z) E on the m few coordinates first, then Wᵀ · W (cheap for m ≪ n)
        t = np.einsum(
            "rt,tab,ts->rsab", self.e_inv, s.tangent(self.theta, z), self.e, optimize=True
        )
        nonlinear = (self.e_inv @ f).reshape(-1)
        jac_nl = np.einsum(
            "rsab,ai,bj->risj", t, s.projection, s.projection, optimize=True
        ).reshape(x.size, x.size)
        linear = w * w * self._d2 + w * self._d1 + self._k
        return Evaluation(
            residual=linear @ x + nonlinear - self._forcing,
            jacobian_y=linear + jac_nl,
            jacobian_parameter=(2 * w * self._d2 + self._d1) @ x / self.base_periods,
            measures={"amplitude": self.forcing_harmonic_amplitude(x)},
        )

    def forcing_harmonic_amplitude(self, x: np.ndarray, coordinate: int = 0) -> float:
        """Amplitude of the harmonic at the forcing frequency (k = ν) of one coordinate."""
        c = x.reshape(-1, self._n)[:, coordinate]
        k = self.base_periods
        return float(np.hypot(c[2 * k - 1], c[2 * k]))

    def embed(self, x: np.ndarray, harmonics: int) -> np.ndarray:
        """The same coefficients in a basis of ``harmonics`` harmonics (truncated or padded)."""
        c = x.reshape(-1, self._n)
        out = np.zeros((2 * harmonics + 1, self._n))
        rows = min(c.shape[0], out.shape[0])
        out[:rows] = c[:rows]
        return out.reshape(-1)
