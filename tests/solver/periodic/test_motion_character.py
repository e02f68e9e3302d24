"""Labels and evidence of :mod:`gearvib.solver.periodic.motion_character`, checked on maps and
systems whose exponents, periods and lines are known in closed form."""

import math

import numpy as np
import pytest
from scipy.linalg import expm

from gearvib.solver.periodic.motion_character import (
    characterise,
    lyapunov_exponents,
    repeat_period,
    spectral_lines,
)

GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0


def logistic_orbit(count: int, x: float = 0.1234) -> tuple[np.ndarray, np.ndarray]:
    """Iterates of x → 4x(1 − x) and their 1 × 1 Jacobians 4(1 − 2x)."""
    points, jacobians = np.empty((count, 1)), np.empty((count, 1, 1))
    for k in range(count):
        points[k, 0], jacobians[k, 0, 0] = x, 4.0 * (1.0 - 2.0 * x)
        x = 4.0 * x * (1.0 - x)
    return points, jacobians


def henon_orbit(count: int, a: float = 1.4, b: float = 0.3) -> tuple[np.ndarray, np.ndarray]:
    """Iterates of the Hénon map after 1 000 transient ones, with their Jacobians."""
    x, y = 0.1, 0.1
    for _ in range(1000):
        x, y = 1.0 - a * x * x + y, b * x
    points, jacobians = np.empty((count, 2)), np.empty((count, 2, 2))
    for k in range(count):
        points[k] = x, y
        jacobians[k] = [[-2.0 * a * x, 1.0], [b, 0.0]]
        x, y = 1.0 - a * x * x + y, b * x
    return points, jacobians


def rotation_orbit(count: int, angle: float) -> tuple[np.ndarray, np.ndarray]:
    """Iterates of a rotation of the plane by ``angle`` and its (constant) Jacobian."""
    k = np.arange(count)
    points = np.column_stack([np.cos(k * angle), np.sin(k * angle)])
    rotation = np.array([[math.cos(angle), -math.sin(angle)], [math.sin(angle), math.cos(angle)]])
    return points, np.broadcast_to(rotation, (count, 2, 2))


def test_logistic_map_exponent_is_ln_2() -> None:
    """x → 4x(1 − x) has the exponent ln 2 exactly (Ott, Chaos in Dynamical Systems, §2.3);
    20 000 iterates estimate it within 1 %."""
    _, jacobians = logistic_orbit(20000)
    assert abs(lyapunov_exponents(jacobians)[0] - math.log(2.0)) <= 0.01 * math.log(2.0)


def test_henon_attractor_is_irregular_with_its_known_exponents() -> None:
    """Hénon map a = 1.4, b = 0.3: λ₁ ≈ 0.4192 (Sprott, Chaos and Time-Series Analysis,
    Table A.1) within 2 %, and λ₁ + λ₂ = ln b exactly (the Jacobian's determinant is −b)."""
    points, jacobians = henon_orbit(20000)
    exponents = lyapunov_exponents(jacobians)
    assert abs(exponents[0] - 0.4192) <= 0.02 * 0.4192
    assert abs(exponents.sum() - math.log(0.3)) <= 1e-9
    character = characterise(np.repeat(points[:2000, 0], 4), 4, jacobians[:2000])
    assert character.label == "irregular" and character.period_cycles is None


def test_golden_rotation_is_quasi_periodic_with_zero_exponents() -> None:
    """A rotation by 2π × golden ratio never repeats; its exponents are 0 exactly."""
    _, jacobians = rotation_orbit(1000, 2.0 * math.pi * GOLDEN)
    t = np.arange(1000 * 32) / 32
    signal = np.cos(2.0 * math.pi * t) + 0.3 * np.cos(2.0 * math.pi * GOLDEN * t)
    character = characterise(signal, 32, jacobians)
    assert character.label == "quasi-periodic" and character.repeat_residual > 0.005
    assert np.max(np.abs(character.lyapunov_exponents)) <= 1e-12


def test_rotation_by_a_third_is_periodic_3() -> None:
    """A rotation by 2π/3 returns after three iterates, and so does a signal of a third of the
    forcing frequency: period 3 (not 6 or 9), residual at round-off."""
    _, jacobians = rotation_orbit(300, 2.0 * math.pi / 3.0)
    signal = np.cos(2.0 * math.pi * np.arange(300 * 8) / 24)
    character = characterise(signal, 8, jacobians)
    assert character.label == "periodic" and character.period_cycles == 3
    assert character.repeat_residual <= 1e-12


def test_a_small_non_periodic_floor_keeps_the_orbit_periodic() -> None:
    """A period-1 signal with a 0.5 % line at an incommensurate order g repeats after one
    period to within max |0.005 (cos 2πg(t + 1) − cos 2πgt)| = 0.01 sin πg of its
    peak-to-peak value 2 × 1.005: periodic, with that floor as residual (within 1 %)."""
    t = np.arange(600 * 32) / 32
    signal = np.cos(2.0 * math.pi * t) + 0.005 * np.cos(2.0 * math.pi * GOLDEN * t)
    floor = 0.01 * math.sin(math.pi * GOLDEN) / (2.0 * 1.005)
    assert repeat_period(signal, 32) == (1, pytest.approx(floor, rel=0.01))


def test_damped_oscillator_exponents_equal_the_decay_over_a_period() -> None:
    """A linear oscillator (ω_n, ζ) forced at Ω: every exponent per forcing period is
    −ζ ω_n 2π/Ω (the monodromy is exp(A T), eigenvalues exp((−ζω_n ± iω_d) T)). In the state
    (ω_n x, ẋ) the map is nearly a scaled rotation, so 2 000 periods give both within 1e-3;
    the finite-sample error is about ln(cond(eigenvectors)) / N."""
    omega_n, zeta, forcing = 2.0 * math.pi * 430.0, 0.02, 2.0 * math.pi * 1000.0
    period = 2.0 * math.pi / forcing
    state = np.array([[0.0, omega_n], [-omega_n, -2.0 * zeta * omega_n]])
    monodromy = expm(state * period)
    exponents = lyapunov_exponents(np.broadcast_to(monodromy, (2000, 2, 2)))
    assert np.allclose(exponents, -zeta * omega_n * period, rtol=1e-3)


def test_spectral_lines_find_incommensurate_orders_and_amplitudes() -> None:
    """Two lines at orders 1 and 0.618…, amplitudes 1 and 0.3: orders within 1e-3 and
    amplitudes within 2 % (Hann window, 500 periods)."""
    t = np.arange(500 * 32) / 32
    signal = np.cos(2.0 * math.pi * t) + 0.3 * np.cos(2.0 * math.pi * GOLDEN * t)
    first, second = spectral_lines(signal, 32, count=2)
    assert abs(first.order - 1.0) <= 1e-3 and abs(first.amplitude - 1.0) <= 0.02
    assert abs(second.order - GOLDEN) <= 1e-3 and abs(second.amplitude - 0.3) <= 0.02 * 0.3
