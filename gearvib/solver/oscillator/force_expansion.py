"""Expansion of a periodic force-deflection function into the parameters of Eq. (4.11).

Given f(x, t) on a grid of deflection × phase (SI units), the applied load F(t), mass m and
damping c (Eqs. (4.1)–(4.2)):

1. g(t), the unloaded deflection with f(g(t), t) = 0, per phase: given by the caller when the
   force model knows it (a gear mesh does), otherwise the secant through the first two positive
   samples above the last f ≤ 0 along x;
2. x_m from Eq. (4.4): the mean over the period of f(x_m, t) equals the mean of F(t);
3. d = x_m − g₀ (Eq. (4.10)) and the expansion window x_m ± w·d, w = ``window_fraction``;
4. B_i(t), Eq. (4.3): least-squares polynomial of degree ``fit_degree`` in (x − x_m)/d through
   the table points inside the window, per phase; the coefficients of order 0–3 are kept;
5. Fourier coefficients of B_i(t), g(t) and F(t) by least squares over the phase samples,
   Eqs. (4.5), (4.6), (4.10), with phases Φ_i,r, Ψ_r, R_r;
6. ω_n = √(β₁,₀/m), and Eqs. (4.13)–(4.14) for μ, q_r, α_i,r, e_r and the relative phases.

Bad input raises :class:`ExpansionError` naming the offending field.
"""

import math
from dataclasses import dataclass

import numpy as np

from gearvib.solver.oscillator.parameters import OscillatorParameters


class ExpansionError(ValueError):
    """A force-deflection table the expansion cannot use; ``field`` names the input."""

    def __init__(self, field: str, message: str) -> None:
        super().__init__(f"{field}: {message}")
        self.field = field
        self.message = message


@dataclass(frozen=True)
class ForceExpansion:
    """Result of the expansion (SI units unless noted)."""

    parameters: OscillatorParameters
    x_m_m: float
    g_m: np.ndarray
    d_m: float
    omega_n_rad_per_s: float
    window_m: tuple[float, float]
    taylor_N_per_m_i: np.ndarray
    beta: np.ndarray
    beta_phase_rad: np.ndarray
    alpha: np.ndarray
    alpha_phase_rad: np.ndarray
    fit_rms_relative: float
    points_in_window: int
    higher_harmonic_fraction: float
    mean_load_mismatch: float


def fourier_coefficients(phase: np.ndarray, values: np.ndarray, harmonics: int) -> tuple:
    """Mean, amplitudes (r = 1..harmonics) and phases Φ_r of v ≈ v₀ + Σ v_r cos(2πr·phase − Φ_r)."""
    columns = [np.ones_like(phase)]
    for r in range(1, harmonics + 1):
        columns += [np.cos(2 * np.pi * r * phase), np.sin(2 * np.pi * r * phase)]
    coefficients, *_ = np.linalg.lstsq(np.column_stack(columns), values, rcond=None)
    cos_part, sin_part = coefficients[1::2], coefficients[2::2]
    return coefficients[0], np.hypot(cos_part, sin_part), np.arctan2(sin_part, cos_part)


def _unloaded_deflection(deflection: np.ndarray, force: np.ndarray) -> np.ndarray:
    """g per phase: the secant through the first two positive samples above the last f ≤ 0."""
    g = np.empty(force.shape[1])
    for j in range(force.shape[1]):
        column = force[:, j]
        below = np.nonzero(column <= 0.0)[0]
        if below.size == 0 or below[-1] >= column.size - 2:
            raise ExpansionError(
                "force_N",
                f"f(x, t) must cross zero along deflection_um at phase index {j} "
                "(the unloaded deflection g(t) of Eq. (4.2) must lie inside the table)",
            )
        i = below[-1]
        slope = (column[i + 2] - column[i + 1]) / (deflection[i + 2] - deflection[i + 1])
        g[j] = np.clip(deflection[i + 1] - column[i + 1] / slope, deflection[i], deflection[i + 1])
    return g


def _check_periodic(phase: np.ndarray, applied: np.ndarray) -> None:
    span = np.ptp(applied)
    if span <= 1e-12 * max(np.max(np.abs(applied)), 1e-300):
        return
    slopes = np.abs(np.diff(applied) / np.diff(phase))
    wrap = abs(applied[0] - applied[-1]) / (1.0 + phase[0] - phase[-1])
    if wrap > 4.0 * slopes.max() + 1e-9 * span:
        raise ExpansionError(
            "applied_force_N",
            "F(t) is not periodic over the phase grid: it jumps between the "
            "last and the first phase sample (give one period of F)",
        )


def expand_force_table(
    deflection_m: np.ndarray,
    phase: np.ndarray,
    force_N: np.ndarray,
    applied_force_N: np.ndarray,
    mass_kg: float,
    damping_N_s_per_m: float,
    *,
    window_fraction: float = 0.5,
    fit_degree: int = 5,
    unloaded_deflection_m: np.ndarray | None = None,
) -> ForceExpansion:
    """Expand f(x, t) (rows: deflection, columns: phase in [0, 1)) into Eq. (4.11) parameters.

    ``unloaded_deflection_m``: g(t) at each phase, m, if the force model provides it.
    """
    x = np.asarray(deflection_m, dtype=float)
    t = np.asarray(phase, dtype=float)
    f = np.asarray(force_N, dtype=float)
    load = np.broadcast_to(np.asarray(applied_force_N, dtype=float), t.shape)
    harmonics = min(4, (t.size - 1) // 2)
    if t.size < 8:
        raise ExpansionError("phase", "at least 8 phase samples per period are needed")
    _check_periodic(t, load)
    f0 = float(np.mean(load))
    if f0 <= 0.0:
        raise ExpansionError("applied_force_N", "the mean applied load F₀ must be positive")
    g = (
        _unloaded_deflection(x, f)
        if unloaded_deflection_m is None
        else np.asarray(unloaded_deflection_m, float)
    )
    mean_force = f.mean(axis=1)
    if not (mean_force[0] < f0 < mean_force[-1]):
        raise ExpansionError("deflection_um", "the table does not reach the mean applied load F₀")
    crossings = np.nonzero(np.diff((mean_force >= f0).astype(int)) != 0)[0]
    if crossings.size != 1:
        raise ExpansionError("force_N", "f(x, t) is not monotone in deflection at the mean load")
    k = int(crossings[0])
    x_m = float(
        x[k] + (x[k + 1] - x[k]) * (f0 - mean_force[k]) / (mean_force[k + 1] - mean_force[k])
    )
    g0, g_r, g_phase = fourier_coefficients(t, g, harmonics)
    d = x_m - g0
    if d <= 0.0:
        raise ExpansionError(
            "force_N", "the mean deflection x_m does not exceed the unloaded deflection g₀"
        )
    window = (x_m - window_fraction * d, x_m + window_fraction * d)
    if window[0] < x[0] or window[1] > x[-1]:
        raise ExpansionError(
            "deflection_um",
            f"the table must cover the expansion window "
            f"[{window[0] * 1e6:.4g}, {window[1] * 1e6:.4g}] µm (x_m ± {window_fraction}·d)",
        )
    inside = (x >= window[0]) & (x <= window[1])
    if inside.sum() < fit_degree + 2:
        raise ExpansionError(
            "deflection_um",
            f"only {int(inside.sum())} deflection samples inside the expansion "
            f"window; at least {fit_degree + 2} are needed for a degree-{fit_degree} fit",
        )
    if np.any(np.diff(f[inside], axis=0) <= 0.0):
        raise ExpansionError(
            "force_N",
            "f(x, t) must be monotone (increasing) in deflection inside the expansion window "
            "around the mean load",
        )
    u = (x[inside] - x_m) / d
    fit, residual_rms, scale = [], [], np.ptp(f[inside])
    for j in range(t.size):
        c = np.polynomial.polynomial.polyfit(u, f[inside, j], fit_degree)
        residual_rms.append(
            np.sqrt(np.mean((np.polynomial.polynomial.polyval(u, c) - f[inside, j]) ** 2))
        )
        fit.append(c[:4] / d ** np.arange(4))
    taylor = np.array(fit).T
    beta = np.zeros((4, harmonics + 1))
    beta_phase = np.zeros((4, harmonics + 1))
    content = []
    for i in range(4):
        mean, amplitude, angle = fourier_coefficients(t, taylor[i], harmonics)
        beta[i, 0], beta[i, 1:], beta_phase[i, 1:] = mean, amplitude, angle
        content.append(np.sum(amplitude[1:] ** 2) / max(np.sum(amplitude**2), 1e-300))
    beta_1_0 = beta[1, 0]
    if beta_1_0 <= 0.0:
        raise ExpansionError("force_N", "the mean stiffness β₁,₀ at x_m must be positive")
    _, load_r, load_phase = fourier_coefficients(t, load, harmonics)
    reference = beta_phase[0, 1] if beta[0, 1] > 0.0 else 0.0
    alpha = beta * (d ** (np.arange(4) - 1.0))[:, None] / beta_1_0
    omega_n = math.sqrt(beta_1_0 / mass_kg)
    parameters = OscillatorParameters(
        alpha_0_0=float(alpha[0, 0]),
        alpha_0_1=float(alpha[0, 1]),
        alpha_2_0=float(alpha[2, 0]),
        alpha_3_0=float(alpha[3, 0]),
        alpha_2_1=float(alpha[2, 1]),
        phi_2_1=_wrap(beta_phase[2, 1] - reference),
        e_1=float(g_r[0] / d),
        psi_1=_wrap(g_phase[0] - reference),
        mu=damping_N_s_per_m / (2.0 * mass_kg * omega_n),
        q_1=float(load_r[0] / (d * beta_1_0)),
        rho_1=_wrap(load_phase[0] - reference) if load_r[0] > 1e-9 * f0 else 0.0,
    )
    return ForceExpansion(
        parameters=parameters,
        x_m_m=x_m,
        g_m=g,
        d_m=d,
        omega_n_rad_per_s=omega_n,
        window_m=window,
        taylor_N_per_m_i=taylor,
        beta=beta,
        beta_phase_rad=beta_phase,
        alpha=alpha,
        alpha_phase_rad=np.vectorize(_wrap)(beta_phase - reference),
        fit_rms_relative=float(max(residual_rms) / max(scale, 1e-300)),
        points_in_window=int(inside.sum()),
        higher_harmonic_fraction=float(max(content)),
        mean_load_mismatch=float((beta[0, 0] - f0) / f0),
    )


def _wrap(angle: float) -> float:
    return float((angle + math.pi) % (2.0 * math.pi) - math.pi)
