"""The fitted equivalent model (:mod:`mesh_surrogate`) as a fast mesh force for the dynamics.

With w̄ = w(b̄, c̄) of Eq. (2.1) the mesh deflection solves the scalar equation

    δ̄ = w̄(δ̄)·q − h̄(δ̄) cos ψ = r(q) − Ā_p(δ̄) θ_p − Ā_g(δ̄) θ_g − h̄(δ̄) cos ψ,

where r(q) collects the translations and the rotations β, φ, and Ā_p, Ā_g (Eq. 2.17) are linear
in the fitted b̄, c̄. Then F = k_m δ̄ (0 when δ̄ ≤ 0: total contact loss) and

    g(q, τ) = F w̄ + (k_t γ − M_h)(e_θp − e_θg),

Eq. (2.18) with the modification terms, exact for the discretized mesh at the fitted states.
Fitted quantities are held at their range ends outside the fitted (δ̄, γ) ranges; k_m and k_t are
clipped at 0. ``surrogate_force_kernel(*SurrogateMesh.kernel_args, q, position)`` has the calling
convention of :func:`~gearvib.solver.mesh.force.generalized_force_kernel` (callable from the
numba integrator); :meth:`SurrogateMesh.generalized_force` is the plain-numpy oracle (numpy
Legendre basis, Brent root) the tests hold it to.
"""

from dataclasses import dataclass
from math import cos, pi, sin

import numpy as np
from numba import njit
from scipy.optimize import brentq

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.equivalent_stiffness import THETA_G, THETA_P, MeshFrame, deflection_rows
from gearvib.solver.mesh.force import PairMesh
from gearvib.solver.mesh.surrogate import (
    BETA_P,
    FITTED,
    SurrogateFit,
    SurrogateRanges,
    approach_for_deflection,
    fit_surrogate,
    state_at,
)

K_M, K_T, B_BAR, C_BAR, H_BAR, M_H = range(6)
_NEWTON_STEPS = 60


@njit(cache=True)
def _legendre(x: float, degree: int, values: np.ndarray, slopes: np.ndarray) -> None:
    """P_n(x) and dP_n/dx for n ≤ degree (three-term recurrences)."""
    values[0], slopes[0] = 1.0, 0.0
    if degree >= 1:
        values[1], slopes[1] = x, 1.0
    for n in range(1, degree):
        values[n + 1] = ((2 * n + 1) * x * values[n] - n * values[n - 1]) / (n + 1)
        slopes[n + 1] = slopes[n - 1] + (2 * n + 1) * values[n]


@njit(cache=True)
def _scaled(v: float, lo: float, hi: float) -> tuple[float, float]:
    """(x, dx/dv) of the clipped map onto [−1, 1]."""
    if hi <= lo:
        return 0.0, 0.0
    x = 2.0 * (v - lo) / (hi - lo) - 1.0
    if x <= -1.0:
        return -1.0, 0.0
    if x >= 1.0:
        return 1.0, 0.0
    return x, 2.0 / (hi - lo)


@njit(cache=True)
def surrogate_force_kernel(
    params: np.ndarray, coefficients: np.ndarray, q: np.ndarray, position: float
) -> np.ndarray:
    """g(q, position) (12,), SI. params: (r_p, r_g, B, e_p, e_g, ψ, δ_lo, δ_hi, γ_lo, γ_hi)."""
    r_p, r_g, big_b, e_p, e_g, psi = (
        params[0],
        params[1],
        params[2],
        params[3],
        params[4],
        params[5],
    )
    n_q, n_a, n_d, n_f = coefficients.shape
    s, co = sin(psi), cos(psi)
    gamma = q[THETA_P] - q[THETA_G]
    p_gamma, unused = np.empty(n_d), np.empty(n_d)
    _legendre(_scaled(gamma, params[8], params[9])[0], n_d - 1, p_gamma, unused)
    fourier = np.empty(n_f)
    fourier[0] = 1.0
    for h in range(1, (n_f - 1) // 2 + 1):
        fourier[2 * h - 1] = cos(2.0 * pi * h * position)
        fourier[2 * h] = sin(2.0 * pi * h * position)
    # Polynomial coefficients in x_δ of every quantity at this (γ, τ).
    poly = np.zeros((n_q, n_a))
    for k in range(n_q):
        for a in range(n_a):
            total = 0.0
            for d in range(n_d):
                inner = 0.0
                for f in range(n_f):
                    inner += coefficients[k, a, d, f] * fourier[f]
                total += inner * p_gamma[d]
            poly[k, a] = total
    # δ̄ = r − Ā_p θ_p − Ā_g θ_g − h̄ cos ψ; Ā_p, Ā_g linear in b̄, c̄: one polynomial residual.
    rigid = co * (q[9] - q[3] + q[2] * r_p + q[8] * r_g) + s * (
        q[11] - q[5] - q[0] * r_p - q[6] * r_g
    )
    offset = rigid + e_p * co * q[THETA_P] - (e_g * co + big_b * s) * q[THETA_G]
    b_weight = -s * q[THETA_P] + s * q[THETA_G]
    c_weight = -co * q[THETA_P] + co * q[THETA_G]
    residual = np.empty(n_a)
    for a in range(n_a):
        residual[a] = b_weight * poly[B_BAR, a] + c_weight * poly[C_BAR, a] - co * poly[H_BAR, a]
    values, slopes = np.empty(n_a), np.empty(n_a)
    lo, hi = params[6], params[7]

    def fixed_point_map(delta: float) -> tuple[float, float]:
        x, dx = _scaled(delta, lo, hi)
        _legendre(x, n_a - 1, values, slopes)
        value, slope = offset, 0.0
        for a in range(n_a):
            value += residual[a] * values[a]
            slope += residual[a] * slopes[a] * dx
        return value, slope

    # Root of R(δ) = δ − map(δ); the map is constant outside [lo, hi].
    at_lo = fixed_point_map(lo)[0]
    at_hi = fixed_point_map(hi)[0]
    if at_lo <= lo:
        delta = at_lo
    elif at_hi >= hi:
        delta = at_hi
    else:
        left, right = lo, hi
        delta = 0.5 * (lo + hi)
        for _ in range(_NEWTON_STEPS):
            value, slope = fixed_point_map(delta)
            r = delta - value
            if r > 0.0:
                right = delta
            else:
                left = delta
            step = r / (1.0 - slope) if slope != 1.0 else 0.0
            candidate = delta - step
            if not (left < candidate < right) or slope >= 1.0:
                candidate = 0.5 * (left + right)
            if abs(candidate - delta) <= 1e-15 * (abs(delta) + 1e-9):
                delta = candidate
                break
            delta = candidate
    g = np.zeros(12)
    if delta <= 0.0:
        return g
    x, _ = _scaled(delta, lo, hi)
    _legendre(x, n_a - 1, values, slopes)
    fitted = np.zeros(n_q)
    for k in range(n_q):
        for a in range(n_a):
            fitted[k] += poly[k, a] * values[a]
    k_m = max(fitted[K_M], 0.0)
    k_t = max(fitted[K_T], 0.0)
    b_bar, c_bar = fitted[B_BAR], fitted[C_BAR]
    a_p = (c_bar - e_p) * co + b_bar * s
    a_g = -(c_bar - e_g) * co + (big_b - b_bar) * s
    force = k_m * delta
    g[0], g[1], g[2], g[3], g[5] = (
        -r_p * s * force,
        -a_p * force,
        r_p * co * force,
        -co * force,
        -s * force,
    )
    g[6], g[7], g[8], g[9], g[11] = (
        -r_g * s * force,
        -a_g * force,
        r_g * co * force,
        co * force,
        s * force,
    )
    spread = k_t * gamma - fitted[M_H]
    g[THETA_P] += spread
    g[THETA_G] -= spread
    return g


class SurrogateMesh:
    """Fast mesh from a :class:`SurrogateFit` (see the module docstring)."""

    def __init__(self, fit: SurrogateFit, frame: MeshFrame) -> None:
        self.fit, self.frame = fit, frame
        basis = fit.basis
        params = np.concatenate([frame.params, basis.deflection_range_m, basis.twist_range_rad])
        self.kernel_args: tuple[np.ndarray, np.ndarray] = (params, fit.coefficient_array())

    @classmethod
    def from_mesh(cls, fit: SurrogateFit, mesh: PairMesh) -> "SurrogateMesh":
        """Use the frame (radii, B, mass centres, ψ) of ``mesh``."""
        return cls(fit, mesh.frame)

    def _fitted(
        self, deflection_m: float, gamma: float, position: float
    ) -> tuple[dict[str, float], np.ndarray]:
        values = self.fit.evaluate(deflection_m, gamma, position)
        w_bar = deflection_rows(
            self.frame, np.array([values["b_bar_m"]]), np.array([values["c_bar_m"]])
        )[0]
        return values, w_bar

    def generalized_force(self, q: np.ndarray, position: float) -> np.ndarray:
        """g(q, position) (12,) in plain numpy: the oracle of :func:`surrogate_force_kernel`."""
        q = np.asarray(q, float)
        gamma = float(q[THETA_P] - q[THETA_G])
        cos_psi = cos(self.frame.base_helix_angle_rad)
        lo, hi = self.fit.basis.deflection_range_m

        def mapped(delta: float) -> float:
            values, w_bar = self._fitted(delta, gamma, position)
            return float(w_bar @ q) - values["mean_separation_m"] * cos_psi

        if mapped(lo) <= lo:
            deflection = mapped(lo)
        elif mapped(hi) >= hi:
            deflection = mapped(hi)
        else:
            deflection = brentq(lambda d: d - mapped(d), lo, hi, xtol=1e-22, rtol=1e-15)
        if deflection <= 0:
            return np.zeros(12)
        values, w_bar = self._fitted(deflection, gamma, position)
        v = np.zeros(12)
        v[THETA_P], v[THETA_G] = 1.0, -1.0
        spread = max(values["k_t_Nm_per_rad"], 0.0) * gamma - values["modification_moment_Nm"]
        return max(values["k_m_N_per_m"], 0.0) * deflection * w_bar + spread * v


@dataclass(frozen=True)
class SurrogateValidation:
    """Relative errors of the surrogate at random
    off-grid states (see :func:`validate_surrogate`)."""

    states: int
    contact_states: int
    rms_error: dict[str, float]
    max_error: dict[str, float]
    force_rms_error: float
    force_max_error: float
    twist_moment_rms_error: float
    twist_moment_max_error: float


def _relative(approx: np.ndarray, exact: np.ndarray) -> tuple[float, float]:
    scale = max(float(np.sqrt(np.mean(exact**2))), 1e-300)
    error = np.abs(approx - exact)
    return float(np.sqrt(np.mean(error**2)) / scale), float(error.max() / scale)


def validate_surrogate(
    mesh: PairMesh, fast: SurrogateMesh, states: int, seed: int = 0
) -> SurrogateValidation:
    """Compare the fit and the fast force with the contact model at random states.

    Each state draws (δ̄, γ, phase) uniformly inside the fitted ranges, finds the approach s of
    that δ̄ on the exact model and adds random bearing-like displacements (µm, and rotations of
    µm at the base radius) that keep s and γ: the surrogate must reduce a general q correctly.
    Fitted quantities are compared where the exact state is in contact; forces at every state.
    """
    rng = np.random.default_rng(seed)
    basis = fast.fit.basis
    r_p, psi = mesh.frame.base_radius_pinion_m, mesh.frame.base_helix_angle_rad
    exact_q: dict[str, list[float]] = {name: [] for name in FITTED}
    approx_q: dict[str, list[float]] = {name: [] for name in FITTED}
    forces, moments = [], []
    for _ in range(states):
        deflection = rng.uniform(*basis.deflection_range_m)
        twist = rng.uniform(*basis.twist_range_rad)
        phase = float(rng.uniform())
        s = float(approach_for_deflection(mesh, phase, twist, np.array([deflection]))[0])
        q = state_at(mesh, s, twist)
        shift = rng.normal(scale=1e-6, size=12)
        shift[[0, 1, 2, 6, 7, 8]] /= r_p
        shift[THETA_P] = shift[THETA_G]
        rows = deflection_rows(mesh.frame, np.zeros(1), np.zeros(1))[0]
        shift[BETA_P] -= float(rows @ shift) / (r_p * cos(psi))
        q = q + shift
        state = mesh.state(q, phase)
        exact_g, approx_g = mesh.generalized_force(q, phase), fast.generalized_force(q, phase)
        forces.append((approx_g[BETA_P] / (r_p * cos(psi)), exact_g[BETA_P] / (r_p * cos(psi))))
        moments.append((approx_g[THETA_P], exact_g[THETA_P]))
        if state.k_m_N_per_m > 0:
            fitted = fast.fit.evaluate(state.mesh_deflection_m, twist, phase)
            for name in FITTED:
                exact = (
                    (state.approach_m - state.mesh_deflection_m) / cos(psi)
                    if name == "mean_separation_m"
                    else getattr(state, name)
                )
                exact_q[name].append(float(exact))
                approx_q[name].append(fitted[name])
    errors = {name: _relative(np.array(approx_q[name]), np.array(exact_q[name])) for name in FITTED}
    f, m = np.array(forces), np.array(moments)
    force_rms, force_max = _relative(f[:, 0], f[:, 1])
    moment_rms, moment_max = _relative(m[:, 0], m[:, 1])
    return SurrogateValidation(
        states=states,
        contact_states=len(exact_q["k_m_N_per_m"]),
        rms_error={name: e[0] for name, e in errors.items()},
        max_error={name: e[1] for name, e in errors.items()},
        force_rms_error=force_rms,
        force_max_error=force_max,
        twist_moment_rms_error=moment_rms,
        twist_moment_max_error=moment_max,
    )


def surrogate_mesh(
    design: GearPairDesign, ranges: SurrogateRanges, segments_per_line: int = 40
) -> SurrogateMesh:
    """Fit ``ranges`` on the Eq. (2.30) contact model of ``design`` and wrap it as a fast mesh."""
    mesh = PairMesh.from_design(design, segments_per_line=segments_per_line)
    return SurrogateMesh.from_mesh(fit_surrogate(mesh, ranges), mesh)
