"""Pseudo-arclength continuation of the steady states of the slow flow, G₁ = G₂ = 0.

The closed-form separation quantities of Eqs. (4.38)–(4.39) depend on τ = cos⁻¹(·), whose
derivative is unbounded at the onset of total contact loss (τ → π), so the curve has a corner
there. The continuation therefore follows two smooth systems and switches between them:

* contact kept: unknowns (a, γ, σ), equations G₁ = G₂ = 0 with Δ ≡ 0;
* contact lost: unknowns (a, γ, σ, ϑ) with ϑ = π − τ, equations G₁ = G₂ = 0 with
  Δ₀ = −ϑ/π, Δ₁ = (2/π) sin ϑ, Δ₂ = −(1/π) sin 2ϑ, and Eq. (4.39) written as
  1 − s(a) − R(a, γ) cos ϑ = 0 (s the mean shift, R = |a e^{iγ} − e₁ e^{iψ₁}|).

The switch happens where R = 1 − s (ϑ = 0), located by Newton. Each system is traced in scaled
coordinates with a tangent predictor and a Newton corrector on the hyperplane normal to the
tangent, so folds in Ω pass without special treatment. Compiled with numba.
"""

import math

import numpy as np
from numba import njit

from gearvib.solver.oscillator.slow_flow import slow_flow_terms

STATUS_LEFT_RANGE = 0
STATUS_MAX_POINTS = 1
STATUS_STALLED = 2
STATUS_CLOSED = 3
STATUS_FULL_LOSS = 4


@njit(cache=True)
def _geometry(p: np.ndarray, a: float, gamma: float, order: int, printed: bool) -> tuple:
    """R, ν₁ and the mean shift s of Eq. (4.39) (first order: α₂,₀ = e₁ = 0)."""
    e1, psi1, a20 = (p[6], p[7], p[2]) if order == 2 else (0.0, 0.0, 0.0)
    cx = a * math.cos(gamma) - e1 * math.cos(psi1)
    sx = a * math.sin(gamma) - e1 * math.sin(psi1)
    shift = 0.5 * a20 * a if printed else 0.5 * a20 * a * a
    return math.sqrt(cx * cx + sx * sx), math.atan2(sx, cx), shift


@njit(cache=True)
def onset_function(p: np.ndarray, a: float, gamma: float, order: int, printed: bool) -> float:
    """R − (1 − s): negative while contact is kept, positive once it is lost (τ < π)."""
    radius, _, shift = _geometry(p, a, gamma, order, printed)
    return radius - (1.0 - shift)


@njit(cache=True)
def _equations(p: np.ndarray, x: np.ndarray, order: int, printed: bool) -> np.ndarray:
    """The equations of the contact-kept (len(x) = 3) or contact-lost (len(x) = 4) system."""
    a, gamma, sigma = x[0], x[1], x[2]
    if x.size == 3:
        g1, g2 = slow_flow_terms(p, a, gamma, sigma, order, 0.0, 0.0, 0.0, 0.0, 0.0)
        return np.array([g1, g2])
    theta = x[3]
    radius, nu1, shift = _geometry(p, a, gamma, order, printed)
    d0 = -theta / math.pi
    d1 = 2.0 / math.pi * math.sin(theta)
    d2 = -1.0 / math.pi * math.sin(2.0 * theta)
    g1, g2 = slow_flow_terms(p, a, gamma, sigma, order, d0, d1, d2, nu1, 2.0 * nu1)
    return np.array([g1, g2, 1.0 - shift - radius * math.cos(theta)])


@njit(cache=True)
def _jacobian(
    p: np.ndarray, y: np.ndarray, scale: np.ndarray, order: int, printed: bool
) -> tuple[np.ndarray, np.ndarray]:
    """Equations at scaled point y and their Jacobian with respect to y (central differences)."""
    n = y.size
    f = _equations(p, y * scale, order, printed)
    jac = np.empty((n - 1, n))
    for k in range(n):
        h = 1e-7 * max(1.0, abs(y[k]))
        yp = y.copy()
        ym = y.copy()
        yp[k] += h
        ym[k] -= h
        jac[:, k] = (
            _equations(p, yp * scale, order, printed) - _equations(p, ym * scale, order, printed)
        ) / (2 * h)
    return f, jac


@njit(cache=True)
def _tangent(jac: np.ndarray, previous: np.ndarray) -> np.ndarray:
    """Unit null vector of the (n−1)×n Jacobian, oriented along ``previous``."""
    n = previous.size
    m = np.empty((n, n))
    m[: n - 1] = jac
    m[n - 1] = previous
    rhs = np.zeros(n)
    rhs[n - 1] = 1.0
    t = np.linalg.solve(m, rhs)
    return t / math.sqrt(np.dot(t, t))


@njit(cache=True)
def _newton(
    p: np.ndarray,
    y0: np.ndarray,
    scale: np.ndarray,
    order: int,
    printed: bool,
    constraint: np.ndarray,
    target: float,
    tol: float,
) -> tuple[np.ndarray, bool, int, np.ndarray]:
    """Solve the equations and constraint·y = target from y0.

    Also returns the Jacobian of the last iteration, taken within 1e-11 of the solution, which
    the caller reuses for the tangent instead of differencing again.
    """
    y = y0.copy()
    n = y.size
    m = np.empty((n, n))
    rhs = np.empty(n)
    jac = np.zeros((n - 1, n))
    for iteration in range(1, 16):
        f, jac = _jacobian(p, y, scale, order, printed)
        m[: n - 1] = jac
        m[n - 1] = constraint
        rhs[: n - 1] = -f
        rhs[n - 1] = target - np.dot(constraint, y)
        if abs(np.linalg.det(m)) < 1e-300:
            return y, False, iteration, jac
        dy = np.linalg.solve(m, rhs)
        y += dy
        if y[0] <= 0.0:
            return y, False, iteration, jac
        if math.sqrt(np.dot(dy, dy)) < 1e-11:
            f = _equations(p, y * scale, order, printed)
            return y, np.sum(np.abs(f)) < tol, iteration, jac
    return y, False, 15, jac


@njit(cache=True)
def _switch_point(
    p: np.ndarray, x: np.ndarray, order: int, printed: bool, tol: float
) -> tuple[np.ndarray, bool]:
    """The contact-kept stationary point with R = 1 − s nearest to x = (a, γ, σ)."""
    y = x.copy()
    for _ in range(30):
        g1, g2 = slow_flow_terms(p, y[0], y[1], y[2], order, 0.0, 0.0, 0.0, 0.0, 0.0)
        f = np.array([g1, g2, onset_function(p, y[0], y[1], order, printed)])
        jac = np.empty((3, 3))
        for k in range(3):
            h = 1e-8 * max(1.0, abs(y[k]))
            yp = y.copy()
            yp[k] += h
            a1, a2 = slow_flow_terms(p, yp[0], yp[1], yp[2], order, 0.0, 0.0, 0.0, 0.0, 0.0)
            jac[0, k] = (a1 - g1) / h
            jac[1, k] = (a2 - g2) / h
            jac[2, k] = (onset_function(p, yp[0], yp[1], order, printed) - f[2]) / h
        if abs(np.linalg.det(jac)) < 1e-300:
            return y, False
        dy = np.linalg.solve(jac, -f)
        y += dy
        if math.sqrt(np.dot(dy, dy)) < 1e-13:
            return y, abs(f[0]) + abs(f[1]) < tol
    return y, False


@njit(cache=True)
def trace_branch(
    p: np.ndarray,
    start: np.ndarray,
    direction: float,
    scale: np.ndarray,
    sigma_low: float,
    sigma_high: float,
    step: float,
    max_points: int,
    order: int,
    printed: bool,
    tol: float,
) -> tuple[np.ndarray, np.ndarray, int]:
    """Stationary points (a, γ, σ, ϑ) of one branch from the contact-kept point ``start``.

    ``scale`` has 4 entries (a, γ, σ, ϑ). The branch leaves ``start`` = (a, γ, σ) towards
    increasing σ if ``direction`` > 0 and ends when σ leaves [σ_low, σ_high], it closes on
    itself, ``max_points`` are stored, the step stalls or contact is lost over the whole period.
    Returns the points, a flag per point that marks switches (onset of total contact loss or
    regain of contact) and a status code (STATUS_*).
    """
    points = np.zeros((max_points, 4))
    switches = np.zeros(max_points, dtype=np.bool_)
    x = start.copy()
    y = x / scale[:3]
    _, jac = _jacobian(p, y, scale[:3], order, printed)
    t = _tangent(jac, np.array([0.0, 0.0, direction]))
    points[0, :3] = start
    n = 1
    h = step
    h_min = step * 1e-5
    status = STATUS_MAX_POINTS
    while n < max_points:
        sc = scale[: y.size]
        y_new, ok, iterations, jac = _newton(
            p, y + h * t, sc, order, printed, t, np.dot(t, y + h * t), tol
        )
        t_new = t
        if ok:
            t_new = _tangent(jac, t)
            distance = math.sqrt(np.dot(y_new - y, y_new - y))
            ok = (np.dot(t_new, t) > math.cos(0.25) and distance < 2.0 * h) or h <= 4.0 * h_min
        if not ok:
            h *= 0.5
            if h < h_min:
                status = STATUS_STALLED
                break
            continue
        x_new = y_new * sc
        if y.size == 3 and onset_function(p, x_new[0], x_new[1], order, printed) > 0.0:
            onset, found = _switch_point(p, x, order, printed, tol)
            if not found:
                status = STATUS_STALLED
                break
            points[n, :3] = onset
            switches[n] = True
            n += 1
            y = np.zeros(4)
            y[:3] = onset
            x = y.copy()
            y /= scale
            _, jac = _jacobian(p, y, scale, order, printed)
            t = _tangent(jac, np.array([0.0, 0.0, 0.0, 1.0]))
            h = min(h, 0.25 * step)
            continue
        if y.size == 4 and x_new[3] < 0.0:
            regain, found = _switch_point(p, x[:3], order, printed, tol)
            if not found:
                status = STATUS_STALLED
                break
            points[n, :3] = regain
            switches[n] = True
            n += 1
            x = regain
            y = regain / scale[:3]
            _, jac = _jacobian(p, y, scale[:3], order, printed)
            t = _tangent(jac, t[:3])
            probe = regain + 1e-6 * t * scale[:3]
            if onset_function(p, probe[0], probe[1], order, printed) > 0.0:
                t = -t
            h = min(h, 0.25 * step)
            continue
        y = y_new
        x = x_new
        t = t_new
        points[n, : x.size] = x
        n += 1
        if iterations <= 3:
            h = min(1.5 * h, step)
        if x[2] < sigma_low or x[2] > sigma_high:
            status = STATUS_LEFT_RANGE
            break
        if x.size == 4 and x[3] > math.pi - 1e-3:
            status = STATUS_FULL_LOSS
            break
        if (
            n > 20
            and x.size == 3
            and math.sqrt(np.sum((x - start) ** 2 / scale[:3] ** 2)) < 0.5 * step
        ):
            status = STATUS_CLOSED
            break
    return points[:n], switches[:n], status


@njit(cache=True)
def solve_at_sigma(
    p: np.ndarray, a: float, gamma: float, sigma: float, order: int
) -> tuple[float, float, bool]:
    """Contact-kept stationary point (a, γ) at fixed σ by Newton from the guess (a, γ)."""
    for _ in range(60):
        g1, g2 = slow_flow_terms(p, a, gamma, sigma, order, 0.0, 0.0, 0.0, 0.0, 0.0)
        ha = 1e-7 * max(a, 1e-6)
        hg = 1e-7
        a1, a2 = slow_flow_terms(p, a + ha, gamma, sigma, order, 0.0, 0.0, 0.0, 0.0, 0.0)
        b1, b2 = slow_flow_terms(p, a, gamma + hg, sigma, order, 0.0, 0.0, 0.0, 0.0, 0.0)
        j11, j12 = (a1 - g1) / ha, (b1 - g1) / hg
        j21, j22 = (a2 - g2) / ha, (b2 - g2) / hg
        det = j11 * j22 - j12 * j21
        if det == 0.0:
            return a, gamma, False
        da = (-g1 * j22 + g2 * j12) / det
        dg = (-j11 * g2 + j21 * g1) / det
        a += max(da, -0.5 * a)
        gamma += dg
        if abs(da) < 1e-13 * max(a, 1e-9) and abs(dg) < 1e-12:
            return a, gamma, True
    return a, gamma, False
