"""Harmonic balance of Eq. (3.6) condensed onto the three mesh coordinates z = (ρ, θp, θg).

In the scaled form of :mod:`.orbit_system`, λ² M̃ r'' + λ C̃ r' + K̃ r + W̃ᵀ f̃(θ, W̃ r) = F̃, the
mesh force acts on r only through z = W̃ r. With the cycle-mean mesh stiffness K_z split off
(K̃ + W̃ᵀ K_z W̃ = the K_m + B of the time sweeps, whose modes Φ, ω_j and modal damping
c_j = 2ζω_j the reduced system has exactly), the rest g = f̃ − K_z z is a force on z alone, and
the linear part is solved harmonic by harmonic through the receptance on z,

    G_k = W̃ Φ diag(1 / (ω_j² − Ω_k² + i Ω_k c_j)) Φᵀ W̃ᵀ,   Ω_k = λ k / ν,

so the harmonic-balance equations close on the coefficients of z alone (3 per basis function
instead of n = 11): R(Z) = Z − Z_static + G ĝ(Z) = 0 with ĝ = E⁺ g(θ, E Z) by alternating
frequency–time, and the Jacobian I + G E⁺ (∂f̃/∂z − K_z) E from the mesh tangent at the AFT
samples. This is exact (the same equations as :class:`~gearvib.solver.periodic.harmonic_balance.
HarmonicBalance` on r), only smaller. z is scaled to micrometres of approach (the twists to
micrometres over the mesh tangent steps), so residuals, tolerances and arc lengths are in µm.
The basis is that of the full harmonic balance: 1, cos φ, sin φ, cos 2φ, … with φ = θ / ν over
ν = ``base_periods`` mesh cycles, coefficients harmonic-major.
"""

from dataclasses import dataclass

import numpy as np
from scipy.linalg import eigh

from gearvib.solver.pair.mesh_coordinates import sampled_force, sampled_force_and_tangent
from gearvib.solver.pair.orbit_system import HB_POSITIONS, TANGENT_STEP_M, OrbitSystem
from gearvib.solver.periodic.branch import Evaluation
from gearvib.solver.periodic.harmonic_balance import basis

MICROMETRE_M = 1e-6


@dataclass(frozen=True)
class MeshModes:
    """The reference linear system K̃ + W̃ᵀ K_z W̃ of an orbit system in its mass-normalised
    modes: Φ (n × n), ω_j² and c_j (per unit λ), the scaled mesh rows A = W̃_s Φ (3 × n) and
    K_z (3 × 3) on the scaled z."""

    shapes: np.ndarray
    omega_squared: np.ndarray
    damping: np.ndarray
    rows: np.ndarray
    mesh_stiffness: np.ndarray
    z_scale: np.ndarray
    """z (SI: m, rad, rad) = z_scale ⊙ z (scaled)."""
    static_force: np.ndarray
    """Φᵀ F̃: the torque in modal coordinates."""


def mesh_modes(orbit: OrbitSystem) -> MeshModes:
    """The modal data of :class:`MeshModes` for ``orbit`` (its K_m + B and modal damping)."""
    setup = orbit.setup
    total = orbit.basis.T @ setup.stiffness @ orbit.basis / orbit.energy_scale
    omega_squared, shapes = eigh(total, orbit.mass)
    z_scale = orbit.steps * (MICROMETRE_M / TANGENT_STEP_M)
    projection = orbit.projection / z_scale[:, None]
    pseudo = np.linalg.pinv(projection)
    return MeshModes(
        shapes=shapes,
        omega_squared=omega_squared,
        damping=np.diag(shapes.T @ orbit.damping @ shapes).copy(),
        rows=projection @ shapes,
        mesh_stiffness=pseudo.T @ (total - orbit.stiffness) @ pseudo,
        z_scale=z_scale,
        static_force=shapes.T @ orbit.excitation,
    )


def harmonic_orders(harmonics: int, base_periods: int) -> np.ndarray:
    """k / ν of the harmonics 1…H (multiples of the mesh frequency)."""
    return np.arange(1, harmonics + 1) / base_periods


def modal_receptance(modes: MeshModes, omega: np.ndarray) -> np.ndarray:
    """1 / (ω_j² − Ω² + i Ω c_j) for each Ω (… × n)."""
    w = np.asarray(omega)[..., None]
    return 1.0 / (modes.omega_squared - w * w + 1j * w * modes.damping)


def basis_products(harmonics: int) -> np.ndarray:
    """P ((2H+1)² × 2(2H+1)) with E⁺ diag(d) E = P [C; S] for the cos and sin spectra
    C_m, S_m (m = 0…2H: means over the samples of d cos mφ, d sin mφ), rows (r, s) for basis
    functions of orders a, b (the mean is cos 0): 2 cos a cos b = cos(a−b) + cos(a+b),
    2 cos a sin b = sin(a+b) − sin(a−b), 2 sin a cos b = sin(a+b) + sin(a−b),
    2 sin a sin b = cos(a−b) − cos(a+b); E⁺ weighs the mean row 1, the others 2."""
    order = np.concatenate([[0], np.repeat(np.arange(1, harmonics + 1), 2)])
    width = order.size
    sine = np.zeros(width, dtype=bool)
    sine[2::2] = True
    a, b = order[:, None], order[None, :]
    sin_a, sin_b = sine[:, None], sine[None, :]
    cos_cos, sin_sin = (~sin_a & ~sin_b).astype(float), (sin_a & sin_b).astype(float)
    weight = np.where(order == 0, 0.5, 1.0)[:, None] * np.ones(width)
    rows = np.arange(width * width).reshape(width, width)
    table = np.zeros((width * width, 2 * width))
    np.add.at(table, (rows, np.abs(a - b)), weight * (cos_cos + sin_sin))
    np.add.at(table, (rows, a + b), weight * (cos_cos - sin_sin))
    sin_difference = np.sign(a - b) * (sin_a.astype(float) - sin_b.astype(float))
    np.add.at(table, (rows, width + np.abs(a - b)), weight * sin_difference)
    np.add.at(table, (rows, width + a + b), weight * (sin_a ^ sin_b).astype(float))
    return table


@dataclass(frozen=True)
class AftSamples:
    """One AFT evaluation: z (N × 3, scaled), the scaled force f̃ (N × 3) and, when asked for,
    the scaled tangent ∂f̃/∂z (N × 3 × 3) at the sample phases θ_j."""

    z: np.ndarray
    force: np.ndarray
    tangent: np.ndarray | None


class MeshBalance:
    """R(Z, λ) of the condensed harmonic balance (an :class:`Evaluation` with its Jacobians, or
    the residual alone), and the orbit's coordinates r and state at θ = 0."""

    def __init__(
        self,
        orbit: OrbitSystem,
        harmonics: int,
        base_periods: int = 1,
        samples_per_cycle: int = HB_POSITIONS,
    ) -> None:
        self.orbit = orbit
        self.modes = mesh_modes(orbit)
        self.harmonics = harmonics
        self.base_periods = base_periods
        self.samples = samples_per_cycle * base_periods
        self.phi, self.e, self.e_inv = basis(harmonics, self.samples)
        self.theta = base_periods * self.phi
        self.positions = np.mod(self.theta / (2 * np.pi), 1.0)
        self.grid = orbit.grid(HB_POSITIONS)
        self.size = 3 * (2 * harmonics + 1)
        m = self.modes
        self.static_receptance = (m.rows / m.omega_squared) @ m.rows.T
        self.static = np.zeros(self.size)
        self.static[:3] = m.rows @ (m.static_force / m.omega_squared)
        self.last: tuple[np.ndarray, float, AftSamples] | None = None
        """(x, λ, samples) of the last full evaluation (its tangent serves the multipliers)."""
        self._pairs = basis_products(harmonics)

    def aft(self, x: np.ndarray, tangent: bool = True) -> AftSamples:
        """Force (and tangent) of the mesh at the samples of the orbit with coefficients x."""
        z = np.ascontiguousarray(self.e @ x.reshape(-1, 3))
        s = self.modes.z_scale
        energy = self.orbit.energy_scale
        if not tangent:
            return AftSamples(z, sampled_force(self.grid, z * s, self.positions) * s / energy, None)
        f, t = sampled_force_and_tangent(self.grid, z * s, self.positions, self.orbit.steps)
        return AftSamples(z, f * s / energy, t * np.outer(s, s) / energy)

    def receptance(self, lam: float) -> tuple[np.ndarray, np.ndarray]:
        """G_k (H × 3 × 3 complex) at λ and ∂G_k/∂λ."""
        m = self.modes
        orders = harmonic_orders(self.harmonics, self.base_periods)
        omega = lam * orders
        h = modal_receptance(m, omega)
        dh = -h * h * (orders[:, None] * (-2 * omega[:, None] + 1j * m.damping))
        return (m.rows * h[:, None, :]) @ m.rows.T, (m.rows * dh[:, None, :]) @ m.rows.T

    def _receptance_only(self, lam: float) -> np.ndarray:
        m = self.modes
        h = modal_receptance(m, lam * harmonic_orders(self.harmonics, self.base_periods))
        return (m.rows * h[:, None, :]) @ m.rows.T

    def _nonlinear(self, samples: AftSamples) -> np.ndarray:
        """ĝ: coefficients ((2H+1) × 3) of g = f̃ − K_z z."""
        return self.e_inv @ (samples.force - samples.z @ self.modes.mesh_stiffness.T)

    def residual(self, x: np.ndarray, lam: float) -> np.ndarray:
        """R(Z, λ) alone (the force without its tangent)."""
        g = self._receptance_only(lam)
        applied = _apply(g, self.static_receptance, self._nonlinear(self.aft(x, False)))
        return x - self.static + applied.reshape(-1)

    def __call__(self, x: np.ndarray, lam: float) -> Evaluation:
        """Residual, ∂R/∂Z and ∂R/∂λ at coefficients x and λ = f_mesh / 10 Hz."""
        samples = self.aft(x)
        assert samples.tangent is not None
        self.last = (x.copy(), float(lam), samples)
        g_hat = self._nonlinear(samples)
        d = samples.tangent - self.modes.mesh_stiffness
        jac_g = self._products(d)
        g, dg = self.receptance(lam)
        applied = _apply(g, self.static_receptance, g_hat)
        coupled = _apply(g, self.static_receptance, jac_g).reshape(self.size, self.size)
        return Evaluation(
            residual=x - self.static + applied.reshape(-1),
            jacobian_y=np.eye(self.size) + coupled,
            jacobian_parameter=_apply(dg, np.zeros((3, 3)), g_hat).reshape(-1),
        )

    def _products(self, d: np.ndarray) -> np.ndarray:
        """E⁺ diag(d) E ((2H+1) × 3 × (2H+1) × 3: basis r, coordinate a, basis s, b) from the
        spectrum of d: products of cos/sin of orders a, b are sums of orders a ± b."""
        width = 2 * self.harmonics + 1
        spectrum = np.fft.rfft(d.reshape(self.samples, 9), axis=0)[:width] / self.samples
        out = self._pairs @ np.concatenate([spectrum.real, -spectrum.imag])
        return out.reshape(width, width, 3, 3).transpose(0, 2, 1, 3)

    def modal_coefficients(self, x: np.ndarray, lam: float) -> np.ndarray:
        """η̂ ((2H+1) × n): the modal coordinates' coefficients, η̂_k = h_k Φᵀ (F̃_k − W̃ᵀ ĝ_k)."""
        m = self.modes
        last = self.last
        same = last is not None and last[1] == lam and np.array_equal(last[0], x)
        samples = last[2] if same and last is not None else self.aft(x, False)
        modal = -(self._nonlinear(samples) @ m.rows)
        modal[0] += m.static_force
        h = modal_receptance(m, lam * harmonic_orders(self.harmonics, self.base_periods))
        eta = np.empty_like(modal)
        eta[0] = modal[0] / m.omega_squared
        a, b = modal[1::2], modal[2::2]
        eta[1::2] = h.real * a + h.imag * b
        eta[2::2] = h.real * b - h.imag * a
        return eta

    def coordinates(self, x: np.ndarray, lam: float, theta: np.ndarray) -> np.ndarray:
        """r (samples × n) of the orbit at mesh phases θ."""
        phase = np.asarray(theta) / self.base_periods
        k = np.arange(1, self.harmonics + 1)
        e = np.empty((phase.size, 2 * self.harmonics + 1))
        e[:, 0] = 1.0
        e[:, 1::2] = np.cos(np.outer(phase, k))
        e[:, 2::2] = np.sin(np.outer(phase, k))
        return (e @ self.modal_coefficients(x, lam)) @ self.modes.shapes.T

    def state(self, x: np.ndarray, lam: float) -> np.ndarray:
        """(r, dr/dθ) at θ = 0: the shooting state of the orbit."""
        eta = self.modal_coefficients(x, lam)
        rate = harmonic_orders(self.harmonics, self.base_periods) @ eta[2::2]
        shapes = self.modes.shapes
        return np.concatenate([shapes @ (eta[0] + eta[1::2].sum(axis=0)), shapes @ rate])


def _apply(g: np.ndarray, g0: np.ndarray, c: np.ndarray) -> np.ndarray:
    """G ĉ for coefficients ĉ ((2H+1) × 3 …): cos/sin pairs through G_k = Gr + i Gi as
    a' = Gr a + Gi b, b' = Gr b − Gi a (the complex Z = a − i b)."""
    flat = c.reshape(c.shape[0], 3, -1)
    out = np.empty_like(flat)
    out[0] = g0 @ flat[0]
    a, b = flat[1::2], flat[2::2]
    gr, gi = g.real, g.imag
    out[1::2] = gr @ a + gi @ b
    out[2::2] = gr @ b - gi @ a
    return out.reshape(c.shape)
