"""The slow flow of the contact oscillator near primary resonance and its Jacobian.

Reconstituted amplitude/phase equations (method of multiple scales, Section 4.3.1):

    a γ' = G₁(a, γ; σ),   a' = G₂(a, γ; σ),   Ω = 1 + σ,

first order Eqs. (4.27)/(4.28) (steady state gives Eq. (4.29)); second order adds the brackets of
Eq. (4.33) read as in docs/readings.md#r4-1 (the terms −⅛Δ₀q₁cos(γ − ρ₁) and −⅛Δ₀q₁sin(γ − ρ₁) from
D₁²A; Φ₂,₁ read as φ₂,₁). The separation quantities Δ₀, Δ₁, Δ₂, ν₁, ν₂ come from the closed form
(4.38)–(4.39) at (a, γ); the first order uses α₂,₀ = e₁ = 0 there, as Section 4.3.1 does for
Eq. (4.41), so contact is lost for a > 1.

Stability (Section 4.3.2): eigenvalues of the Jacobian of (a', γ') with respect to (a, γ) at a
stationary point, including the derivatives of the Δ (docs/readings.md#r4-6), by central
differences.

The parameter vector ``p`` is :meth:`OscillatorParameters.as_array`; ``printed`` selects the
printed numerator of Eq. (4.39). Functions are plain scalar code, compiled with numba.
"""

import math

import numpy as np
from numba import njit

from gearvib.solver.oscillator.separation_function import separation_closed_form_jit


@njit(cache=True)
def slow_flow(
    p: np.ndarray, a: float, gamma: float, sigma: float, order: int, printed: bool
) -> tuple[float, float]:
    """(G₁, G₂) of the reconstituted slow flow, a γ' = G₁ and a' = G₂, with closed-form Δ."""
    if order == 1:
        d0, d1, d2, nu1, nu2, _ = separation_closed_form_jit(a, gamma, 0.0, 0.0, 0.0, printed)
    else:
        d0, d1, d2, nu1, nu2, _ = separation_closed_form_jit(a, gamma, p[6], p[7], p[2], printed)
    return slow_flow_terms(p, a, gamma, sigma, order, d0, d1, d2, nu1, nu2)


@njit(cache=True)
def slow_flow_terms(
    p: np.ndarray,
    a: float,
    gamma: float,
    sigma: float,
    order: int,
    d0: float,
    d1: float,
    d2: float,
    nu1: float,
    nu2: float,
) -> tuple[float, float]:
    """(G₁, G₂) for given separation quantities Δ₀, Δ₁, Δ₂, ν₁, ν₂ (Eqs. (4.28), (4.33))."""
    a00, a01, a20, a30, a21, phi21, mu, q1, rho1 = (
        p[0],
        p[1],
        p[2],
        p[3],
        p[4],
        p[5],
        p[8],
        p[9],
        p[10],
    )
    cg = a01 * math.cos(gamma) - q1 * math.cos(gamma - rho1)
    sg = a01 * math.sin(gamma) - q1 * math.sin(gamma - rho1)
    g1 = a * sigma - 0.5 * d0 * a - 0.375 * a30 * a**3 - 0.5 * cg
    g2 = -mu * a - 0.5 * sg
    if order == 1:
        return g1, g2
    g1 += (
        0.25 * mu * sg
        + cg * (3.0 / 32.0 * a30 * a * a + 0.25 * sigma)
        - 0.375 * d0 * a01 * math.cos(gamma)
        - 0.125 * d0 * q1 * math.cos(gamma - rho1)
        - 0.5 * a00 * d1 * math.cos(nu1 - gamma)
        - 0.25 * d2 * a * math.cos(nu2 - 2.0 * gamma)
        - 0.375 * a21 * a * a * math.cos(phi21 - gamma)
        + 0.125 * d0 * d0 * a
        - 3.0 / 16.0 * a30 * d0 * a**3
        + 0.5 * mu * mu * a
        + 15.0 / 256.0 * a**5 * a30 * a30
        + a * a20 * a00 * d0
        + 5.0 / 12.0 * a**3 * a20 * a20
    )
    g2 += (
        -0.25 * mu * cg
        + sg * (9.0 / 32.0 * a30 * a * a + 0.25 * sigma)
        - 0.375 * d0 * a01 * math.sin(gamma)
        - 0.125 * d0 * q1 * math.sin(gamma - rho1)
        + 0.375 * mu * a30 * a**3
        + 0.5 * a00 * d1 * math.sin(nu1 - gamma)
        + 0.25 * d2 * a * math.sin(nu2 - 2.0 * gamma)
        + 0.125 * a21 * a * a * math.sin(phi21 - gamma)
    )
    return g1, g2


@njit(cache=True)
def slow_flow_jacobian(
    p: np.ndarray, a: float, gamma: float, sigma: float, order: int, printed: bool
) -> tuple[float, float, float, float]:
    """Entries (∂a'/∂a, ∂a'/∂γ, ∂γ'/∂a, ∂γ'/∂γ) at a stationary point, central differences."""
    ha = 1e-7 * max(a, 1e-3)
    hg = 1e-7
    g1p, g2p = slow_flow(p, a + ha, gamma, sigma, order, printed)
    g1m, g2m = slow_flow(p, a - ha, gamma, sigma, order, printed)
    g1q, g2q = slow_flow(p, a, gamma + hg, sigma, order, printed)
    g1r, g2r = slow_flow(p, a, gamma - hg, sigma, order, printed)
    # γ' = G₁/a; at a stationary point G₁ = 0, so ∂γ'/∂x = (∂G₁/∂x)/a.
    return (
        (g2p - g2m) / (2 * ha),
        (g2q - g2r) / (2 * hg),
        (g1p - g1m) / (2 * ha) / a,
        (g1q - g1r) / (2 * hg) / a,
    )


@njit(cache=True)
def largest_growth_rate(
    p: np.ndarray, a: float, gamma: float, sigma: float, order: int, printed: bool
) -> tuple[float, bool]:
    """Largest real part of the Jacobian eigenvalues and whether the eigenvalues are complex."""
    j11, j12, j21, j22 = slow_flow_jacobian(p, a, gamma, sigma, order, printed)
    trace = j11 + j22
    det = j11 * j22 - j12 * j21
    disc = 0.25 * trace * trace - det
    if disc >= 0.0:
        return 0.5 * trace + math.sqrt(disc), False
    return 0.5 * trace, True


@njit(cache=True)
def point_properties(
    p: np.ndarray, a: np.ndarray, gamma: np.ndarray, sigma: np.ndarray, order: int, printed: bool
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Per stationary point: Δ₀, Δ₁, Δ₂, ν₁, ν₂; growth rate; complex eigenvalues; and the size
    of the second-order brackets of Eq. (4.33) relative to the first-order terms."""
    n = a.size
    delta = np.zeros((n, 5))
    growth = np.zeros(n)
    oscillatory = np.zeros(n, dtype=np.bool_)
    ratio = np.zeros(n)
    e1, psi1, a20 = (p[6], p[7], p[2]) if order == 2 else (0.0, 0.0, 0.0)
    for i in range(n):
        d0, d1, d2, nu1, nu2, _ = separation_closed_form_jit(a[i], gamma[i], e1, psi1, a20, printed)
        delta[i, 0], delta[i, 1], delta[i, 2], delta[i, 3], delta[i, 4] = d0, d1, d2, nu1, nu2
        growth[i], oscillatory[i] = largest_growth_rate(p, a[i], gamma[i], sigma[i], order, printed)
        if order == 2:
            f1, f2 = slow_flow_terms(p, a[i], gamma[i], sigma[i], 1, d0, d1, d2, nu1, nu2)
            s1, s2 = slow_flow_terms(p, a[i], gamma[i], sigma[i], 2, d0, d1, d2, nu1, nu2)
            size = (
                abs(a[i] * sigma[i])
                + abs(0.5 * d0 * a[i])
                + abs(0.375 * p[3] * a[i] ** 3)
                + 0.5 * (abs(p[1]) + abs(p[9]))
            )
            ratio[i] = max(abs(s1 - f1), abs(s2 - f2)) / max(size, 1e-300)
    return delta, growth, oscillatory, ratio
