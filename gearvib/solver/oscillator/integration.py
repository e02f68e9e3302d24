"""Numerical integration of the contact oscillator, Eqs. (4.11)–(4.12), for frequency sweeps.

With the perturbation solution's terms (α₁,₀ = 1, r ≤ 1, cubic polynomial) the equation is

    u'' + 2μu' + C·[u + α₂,₀u² + α₃,₀u³ + α₂,₁cos(θ − φ₂,₁)u² + α₀,₁cos θ]
        = q₁cos(θ − ρ₁) − α₀,₀(C − 1),      θ = ΩT,

with C = 1 when u ≥ −1 + e₁cos(θ − ψ₁) and 0 otherwise. A sweep holds each frequency until the
first-harmonic amplitude of u settles, carrying the state on to the next frequency (speed-up or
speed-down). The integrator is classical RK4 with a fixed number of steps per forcing period,
compiled with numba; :func:`rhs` is the same right-hand side in plain Python, used with
scipy's solve_ivp as the reference in the tests.
"""

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from gearvib.solver.oscillator.parameters import OscillatorParameters


def rhs(theta: float, u: float, v: float, p: np.ndarray) -> float:
    """u'' of Eqs. (4.11)–(4.12) at phase θ = ΩT, deflection u and velocity v = u'."""
    a00, a01, a20, a30, a21, phi21, e1, psi1, mu, q1, rho1 = (
        p[0],
        p[1],
        p[2],
        p[3],
        p[4],
        p[5],
        p[6],
        p[7],
        p[8],
        p[9],
        p[10],
    )
    external = q1 * math.cos(theta - rho1)
    if u >= -1.0 + e1 * math.cos(theta - psi1):
        stiffness = u + a20 * u * u + a30 * u * u * u + a21 * math.cos(theta - phi21) * u * u
        return external - 2.0 * mu * v - stiffness - a01 * math.cos(theta)
    return external - 2.0 * mu * v + a00


_rhs = njit(cache=True)(rhs)


@njit(cache=True)
def _period(p: np.ndarray, omega: float, u: float, v: float, n: int) -> tuple:
    """One forcing period by RK4: end state, Σu cos θ, Σu sin θ, Σu, contact-loss steps, entries."""
    h = 2.0 * math.pi / (omega * n)
    dtheta = 2.0 * math.pi / n
    c = 0.0
    s = 0.0
    mean = 0.0
    lost = 0
    entries = 0
    previous_lost = u < -1.0 + p[6] * math.cos(-p[7])
    for k in range(n):
        theta = k * dtheta
        c += u * math.cos(theta)
        s += u * math.sin(theta)
        mean += u
        now_lost = u < -1.0 + p[6] * math.cos(theta - p[7])
        if now_lost:
            lost += 1
            if not previous_lost:
                entries += 1
        previous_lost = now_lost
        k1u = v
        k1v = _rhs(theta, u, v, p)
        k2u = v + 0.5 * h * k1v
        k2v = _rhs(theta + 0.5 * dtheta, u + 0.5 * h * k1u, k2u, p)
        k3u = v + 0.5 * h * k2v
        k3v = _rhs(theta + 0.5 * dtheta, u + 0.5 * h * k2u, k3u, p)
        k4u = v + h * k3v
        k4v = _rhs(theta + dtheta, u + h * k3u, k4u, p)
        u += h / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u)
        v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v)
    return u, v, c, s, mean, lost, entries


@njit(cache=True)
def _sweep(
    p: np.ndarray,
    omegas: np.ndarray,
    u: float,
    v: float,
    n: int,
    window: int,
    min_periods: int,
    max_periods: int,
    tol: float,
) -> tuple:
    m = omegas.size
    amplitude = np.zeros(m)
    mean = np.zeros(m)
    loss = np.zeros(m)
    losses_per_period = np.zeros(m)
    periods = np.zeros(m, dtype=np.int64)
    converged = np.zeros(m, dtype=np.bool_)
    for i in range(m):
        omega = omegas[i]
        previous = -1.0
        used = 0
        while used < max_periods:
            c = 0.0
            s = 0.0
            total = 0.0
            lost = 0
            entries = 0
            for _ in range(window):
                u, v, ci, si, mi, li, ei = _period(p, omega, u, v, n)
                c += ci
                s += si
                total += mi
                lost += li
                entries += ei
            used += window
            samples = n * window
            current = 2.0 * math.sqrt(c * c + s * s) / samples
            amplitude[i] = current
            mean[i] = total / samples
            loss[i] = lost / samples
            losses_per_period[i] = entries / window
            if used >= min_periods and abs(current - previous) <= tol * max(current, 1e-12):
                converged[i] = True
                break
            previous = current
        periods[i] = used
    return amplitude, mean, loss, losses_per_period, periods, converged, u, v


@dataclass(frozen=True)
class SweepResult:
    """Steady first-harmonic amplitudes along a sweep (non-dimensional)."""

    omega: np.ndarray
    amplitude: np.ndarray
    mean: np.ndarray
    contact_loss_fraction: np.ndarray
    losses_per_period: np.ndarray
    periods: np.ndarray
    converged: np.ndarray
    final_state: tuple[float, float]


def sweep(
    parameters: OscillatorParameters,
    omegas: np.ndarray,
    initial_state: tuple[float, float] = (0.0, 0.0),
    *,
    steps_per_period: int = 128,
    window_periods: int = 10,
    min_periods: int = 40,
    max_periods: int = 600,
    tolerance: float = 1e-3,
) -> SweepResult:
    """Integrate Eqs. (4.11)–(4.12) at each Ω of ``omegas`` in order, continuing the state.

    At each frequency, windows of ``window_periods`` periods are integrated until the amplitude
    of two consecutive windows agrees to ``tolerance`` (relative) after at least ``min_periods``,
    or ``max_periods`` are used (then ``converged`` is False there). The state (u, u') at the
    start of each frequency is the state at the end of the previous one, at phase θ = 0.
    """
    omegas = np.asarray(omegas, dtype=np.float64)
    out = _sweep(
        parameters.as_array(),
        omegas,
        float(initial_state[0]),
        float(initial_state[1]),
        steps_per_period,
        window_periods,
        min_periods,
        max_periods,
        tolerance,
    )
    return SweepResult(
        omega=omegas,
        amplitude=out[0],
        mean=out[1],
        contact_loss_fraction=out[2],
        losses_per_period=out[3],
        periods=out[4],
        converged=out[5],
        final_state=(float(out[6]), float(out[7])),
    )
