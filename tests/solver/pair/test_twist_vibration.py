"""Eq. (7.2) twist oscillator: closed form vs the
linear Eq. (3.20) solve and vs time integration."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from gearvib.solver.pair.twist_vibration import (
    TwistStiffnessFit,
    fit_twist_stiffness,
    linear_twist_response,
    primary_resonance,
    twist_mode,
    twist_oscillator,
)

# Representative Table 2.1/2.2 values (N·m/rad per rad^j): k_pt, k_gt, k_ct about γ = 0.
BASE = np.array([1.375e5, 1.870e5, 1.225e5])
SLOPE = np.array([-3.0e7, 3.4e7, 0.0])
CURVE = np.array([2.0e10, 1.0e10, -1.5e10])
INERTIA = (0.008, 0.008)
BEARINGS = (2.0e4, 2.0e4)
MOMENT = 0.5 * np.array([5.2 - 1.64j, -5.2 + 1.64j])


def _oscillator(coefficients: np.ndarray, zeta: float = 0.02):  # type: ignore[no-untyped-def]
    fit = TwistStiffnessFit(coefficients, np.zeros(3), np.zeros(3))
    return twist_oscillator(fit, INERTIA, BEARINGS, -1.2e-4, "secant", zeta)


def test_fit_reproduces_a_polynomial_and_keeps_the_zero_sample() -> None:
    twists = np.radians(np.linspace(-0.1, 0.1, 11))
    values = np.array([BASE + SLOPE * g + CURVE * g**2 for g in twists])
    fit = fit_twist_stiffness(twists, values, 2)
    assert np.allclose(fit.coefficients, np.array([BASE, SLOPE, CURVE]).T, rtol=1e-9, atol=1e-3)
    assert fit.rms_error.max() < 1e-12
    cubic = values + 1e13 * twists[:, None] ** 3
    assert fit_twist_stiffness(twists, cubic, 2).rms_error.min() > 1e-3


def test_without_nonlinearity_the_curve_is_the_linear_eq_3_20_response() -> None:
    """(a) α = 0: one branch per frequency, Γ equal to the direct complex solve (1e-9)."""
    oscillator = _oscillator(np.array([BASE, np.zeros(3), np.zeros(3)]).T)
    mode = twist_mode(oscillator, 0.02)
    assert np.allclose(mode.alpha, 0.0)
    for f in np.linspace(200.0, 1500.0, 27):
        (point,) = primary_resonance(mode, MOMENT, f)
        assert point.stable
        assert point.twist_amplitude_rad == pytest.approx(
            linear_twist_response(oscillator, MOMENT, f), rel=1e-9
        )


def test_hardening_backbone_and_multivalued_stability() -> None:
    oscillator = _oscillator(np.array([BASE, SLOPE, CURVE]).T)
    mode = twist_mode(oscillator, 0.02)
    increment = mode.stiffness_increment()
    expected = (
        0.75 * mode.alpha[1]
        - 5 / 6 * mode.alpha[0] ** 2 / mode.omega0_rad_s**2
        - mode.cross_coefficient
    )
    assert increment.coef[1] == pytest.approx(expected)
    assert mode.cross_coefficient != 0.0
    assert mode.backbone_rad_s(np.radians([0.0]))[0] == pytest.approx(mode.omega0_rad_s)
    counts = {f: primary_resonance(mode, MOMENT, f) for f in np.arange(400.0, 700.0, 5.0)}
    triple = [points for points in counts.values() if len(points) == 3]
    assert triple, "a hardening response of this size has a multi-valued band"
    for points in triple:
        assert [p.stable for p in points] == [True, False, True]


def _integrate(oscillator, mode, f: float, start: np.ndarray) -> float:  # type: ignore[no-untyped-def]
    """First-harmonic |γ| of Eq. (7.2) by RK45 after 80 mesh cycles (last 20 analysed)."""
    omega = 2 * np.pi * f
    inv_mass = np.linalg.inv(oscillator.mass)

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        u, v = y[:2], y[2:]
        moment = (MOMENT * np.exp(1j * omega * t)).real
        return np.concatenate(
            [v, inv_mass @ (moment - oscillator.damping @ v - oscillator.restoring_moment(u))]
        )

    period = 1 / f
    samples = np.linspace(60 * period, 80 * period, 20 * 64, endpoint=False)
    solution = solve_ivp(
        rhs, (0.0, 80 * period), start, t_eval=samples, rtol=1e-9, atol=1e-14, method="DOP853"
    )
    assert solution.success, solution.message
    gamma = solution.y[0] - solution.y[1]
    return float(2 * np.abs(np.fft.rfft(gamma)[20]) / gamma.size)


@pytest.mark.parametrize("f", [400.0, 440.0, 470.0, 500.0, 540.0])
def test_closed_form_matches_time_integration_from_rest(f: float) -> None:
    """(b) Closed form (smallest-amplitude branch) vs DOP853 integration of the same nonlinear
    2-DOF model (Eq. 7.2) started at rest: within 6 % (second-order averaging; the quadratic
    coupling to the in-phase mode is ~25 % of the cubic effect here)."""
    oscillator = _oscillator(np.array([BASE, SLOPE, CURVE]).T)
    mode = twist_mode(oscillator, 0.02)
    lowest = primary_resonance(mode, MOMENT, f)[0]
    assert lowest.stable
    measured = _integrate(oscillator, mode, f, np.zeros(4))
    assert measured == pytest.approx(lowest.twist_amplitude_rad, rel=0.06)
