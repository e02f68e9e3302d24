"""The separation function H = C − 1 of the contact oscillator and its Fourier coefficients.

Eq. (4.18): H = ½ sgn[u + 1 − e₁ cos(θ − ψ₁)] − ½ with θ = ΩT (T₀ read as ΩT,
docs/readings.md#r4-5), so H = −1 while contact is lost.
Eq. (4.19): H ≈ Δ₀ + Δ₁ cos(θ − ν₁) + Δ₂ cos(2θ − ν₂).

Two ways to get Δ₀, Δ₁, Δ₂, ν₁, ν₂ from a steady state (a, γ):

* closed form, Eqs. (4.38)–(4.39), valid for one contact loss per period, with the sign of
  docs/readings.md#r4-2, ν_r = r·atan2(a sin γ − e₁ sin ψ₁, a cos γ − e₁ cos ψ₁);
* numerical, Eqs. (4.34)–(4.37), from the separation instants of u of Eq. (4.30) sampled over one
  period, which also counts the contact losses per period.

Eq. (4.39) prints the numerator −1 + α₂,₀a/2; the mean shift of u in Eq. (4.30) is −α₂,₀a²/2, which
gives −1 + α₂,₀a²/2. Both are offered (either is defensible, docs/readings.md#r4-3);
``printed_threshold`` picks the printed one, from which Eq. (4.40) follows.

Everything here is non-dimensional (deflections in units of d, angles in radians).
"""

import math
from dataclasses import dataclass

import numpy as np
from numba import njit


def separation_closed_form(
    a: float, gamma: float, e_1: float, psi_1: float, alpha_2_0: float, printed_threshold: bool
) -> tuple[float, float, float, float, float, float]:
    """Δ₀, Δ₁, Δ₂, ν₁, ν₂ of Eqs. (4.38)–(4.39) and the argument of cos⁻¹ in Eq. (4.39).

    The argument is ≤ −1 while contact is kept (then all Δ are 0, τ = π) and ≥ 1 when contact is
    lost during the whole period (Δ₀ = −1). Plain scalar math, compiled with numba below.
    """
    cx = a * math.cos(gamma) - e_1 * math.cos(psi_1)
    sx = a * math.sin(gamma) - e_1 * math.sin(psi_1)
    radius = math.sqrt(cx * cx + sx * sx)
    shift = 0.5 * alpha_2_0 * a if printed_threshold else 0.5 * alpha_2_0 * a * a
    argument = (-1.0 + shift) / max(radius, 1e-300)
    nu_1 = math.atan2(sx, cx)
    if argument <= -1.0:
        tau = math.pi
    elif argument >= 1.0:
        tau = 0.0
    else:
        tau = math.acos(argument)
    delta_0 = -1.0 + tau / math.pi
    delta_1 = 2.0 / math.pi * math.sin(tau)
    delta_2 = 1.0 / math.pi * math.sin(2.0 * tau)
    return delta_0, delta_1, delta_2, nu_1, 2.0 * nu_1, argument


separation_closed_form_jit = njit(cache=True)(separation_closed_form)


@dataclass(frozen=True)
class NumericalSeparation:
    """Fourier coefficients of H from the separation instants, Eqs. (4.34)–(4.37)."""

    delta_0: float
    delta_1: float
    delta_2: float
    nu_1: float
    nu_2: float
    losses_per_period: int
    converged: bool


def response_harmonics(
    a: float,
    gamma: float,
    alpha_0_0: float,
    alpha_2_0: float,
    alpha_3_0: float,
    delta_0: float,
    theta: np.ndarray,
) -> np.ndarray:
    """u(θ) of Eq. (4.30) with θ = ΩT (non-dimensional deflection)."""
    phase = theta - gamma
    return (
        a * np.cos(phase)
        + 0.5 * alpha_2_0 * a**2 * (np.cos(2.0 * phase) / 3.0 - 1.0)
        + alpha_3_0 * a**3 / 32.0 * np.cos(3.0 * phase)
        - alpha_0_0 * delta_0
    )


def separation_numerical(
    a: float,
    gamma: float,
    *,
    alpha_0_0: float,
    alpha_2_0: float,
    alpha_3_0: float,
    e_1: float,
    psi_1: float,
    samples: int = 2048,
    iterations: int = 50,
) -> NumericalSeparation:
    """Δ₀, Δ₁, Δ₂, ν₁, ν₂ from the instants where u of Eq. (4.30) crosses −1 + e₁cos(θ − ψ₁).

    u contains −α₀,₀Δ₀, so Δ₀ is found by fixed-point iteration (``converged`` says whether it
    settled to 1e-10). Crossings are located by linear interpolation between ``samples`` points.
    """
    theta = np.linspace(0.0, 2.0 * np.pi, samples, endpoint=False)
    step = theta[1] - theta[0]
    boundary = -1.0 + e_1 * np.cos(theta - psi_1)
    delta_0 = 0.0
    converged = False
    intervals: list[tuple[float, float]] = []
    for _ in range(iterations):
        gap = (
            response_harmonics(a, gamma, alpha_0_0, alpha_2_0, alpha_3_0, delta_0, theta) - boundary
        )
        intervals = _loss_intervals(gap, step)
        updated = -sum(end - start for start, end in intervals) / (2.0 * np.pi)
        if abs(updated - delta_0) < 1e-10:
            delta_0, converged = updated, True
            break
        delta_0 = 0.5 * (delta_0 + updated)
    coefficients = []
    for r in (1, 2):
        d_a = -sum(math.sin(r * e) - math.sin(r * s) for s, e in intervals) / (r * math.pi)
        d_b = sum(math.cos(r * e) - math.cos(r * s) for s, e in intervals) / (r * math.pi)
        coefficients.append((math.hypot(d_a, d_b), math.atan2(d_b, d_a)))
    return NumericalSeparation(
        delta_0=delta_0,
        delta_1=coefficients[0][0],
        delta_2=coefficients[1][0],
        nu_1=coefficients[0][1],
        nu_2=coefficients[1][1],
        losses_per_period=len(intervals),
        converged=converged,
    )


def _loss_intervals(gap: np.ndarray, step: float) -> list[tuple[float, float]]:
    """Intervals [start, end) in θ (end may exceed 2π) where the periodic samples ``gap`` < 0."""
    lost = gap < 0.0
    if lost.all():
        return [(0.0, 2.0 * np.pi)]
    if not lost.any():
        return []
    n = gap.size
    first_kept = int(np.argmax(~lost))
    order = np.roll(np.arange(n), -first_kept)
    intervals: list[tuple[float, float]] = []
    start = 0.0
    for position in range(1, n + 1):
        i_prev, i = order[position - 1], order[position % n]
        if lost[i] != lost[i_prev]:
            fraction = gap[i_prev] / (gap[i_prev] - gap[i])
            instant = (position - 1 + fraction) * step + first_kept * step
            if lost[i]:
                start = instant
            else:
                intervals.append((start, instant))
    return intervals
