"""What a forced motion does where no stable periodic orbit exists: periodic, quasi-periodic or
irregular, with the evidence.

The motion is sampled once per forcing period on the Poincaré section θ = 0 (mod 2π), and the
per-period Jacobians of the period map (the monodromies of successive periods, from the
variational equations) are composed into the Lyapunov exponents by repeated QR factorisation
(Benettin et al. 1980): λ_i = (1/N) Σ_k ln |R_k[i, i]| per forcing period. The label:

- ``periodic``: the section points fall on ν distinct points (ν ≤ :data:`MAX_PERIOD`), the
  motion repeats after ν forcing periods (a subharmonic of order 1/ν);
- ``irregular``: the largest exponent exceeds :data:`CHAOS_THRESHOLD` per period, neighbouring
  motions separate exponentially (sensitive dependence, a strange attractor);
- ``quasi-periodic``: neither: the largest exponent is zero within the threshold, the section
  points fill a closed curve (an invariant torus with an incommensurate second frequency).

The evidence is returned with the label: the exponents, the number of distinct section points
and the spectral lines of a response signal with their frequencies as multiples of the forcing
frequency.
"""

from dataclasses import dataclass

import numpy as np

MAX_PERIOD = 16
"""Largest number of forcing periods a motion labelled ``periodic`` may take to repeat."""
CHAOS_THRESHOLD = 0.01
"""Largest Lyapunov exponent (per forcing period) above which a motion is ``irregular``: a
finite sample of N periods estimates a zero exponent to about ±1/N, so N ≥ 500 periods keeps a
torus below this."""
REPEAT_TOLERANCE = 1e-6
"""Section points within this fraction of the section's spread count as the same point."""


@dataclass(frozen=True)
class SpectralLine:
    """One line of a response spectrum: frequency as a multiple of the forcing frequency, and
    its amplitude in the signal's units."""

    order: float
    amplitude: float


@dataclass(frozen=True)
class MotionCharacter:
    """The label of a motion and its evidence (exponents per forcing period)."""

    label: str
    period_cycles: int | None
    lyapunov_exponents: np.ndarray
    distinct_section_points: int
    lines: list[SpectralLine]


def lyapunov_exponents(jacobians: np.ndarray) -> np.ndarray:
    """Lyapunov exponents per map iterate from the Jacobians J_k (N × n × n) of successive
    iterates, largest first, by QR re-orthonormalisation of J_k Q_{k−1}."""
    count, size = jacobians.shape[0], jacobians.shape[1]
    basis = np.eye(size)
    sums = np.zeros(size)
    for jacobian in jacobians:
        basis, upper = np.linalg.qr(jacobian @ basis)
        sums += np.log(np.abs(np.diag(upper)))
    return np.sort(sums / count)[::-1]


def distinct_points(points: np.ndarray, tolerance: float = REPEAT_TOLERANCE) -> int:
    """Number of distinct points among the section points (N × n), up to ``MAX_PERIOD`` + 1:
    points within ``tolerance`` × the largest spread of a coordinate are one point."""
    spread = float(np.max(np.ptp(points, axis=0))) if len(points) > 1 else 0.0
    scale = max(spread, float(np.max(np.abs(points))), np.finfo(float).tiny)
    distinct: list[np.ndarray] = []
    for point in points:
        if not any(np.max(np.abs(point - seen)) <= tolerance * scale for seen in distinct):
            distinct.append(point)
            if len(distinct) > MAX_PERIOD:
                break
    return len(distinct)


def spectral_lines(
    signal: np.ndarray, samples_per_period: int, count: int = 8
) -> list[SpectralLine]:
    """The ``count`` strongest lines of ``signal`` (sampled ``samples_per_period`` times per
    forcing period), mean removed, through a Hann window; amplitudes are corrected for the
    window's coherent gain, orders refined by parabolic interpolation of the log magnitude."""
    values = signal - np.mean(signal)
    window = np.hanning(len(values))
    magnitude = np.abs(np.fft.rfft(values * window)) * 2.0 / np.sum(window)
    peaks = [
        i
        for i in range(1, len(magnitude) - 1)
        if magnitude[i] > magnitude[i - 1] and magnitude[i] >= magnitude[i + 1]
    ]
    peaks.sort(key=lambda i: -magnitude[i])
    periods = len(values) / samples_per_period
    return [_line(magnitude, i, periods) for i in peaks[:count]]


def _line(magnitude: np.ndarray, index: int, periods: float) -> SpectralLine:
    """The line at FFT bin ``index`` with a parabolic refinement of its position."""
    left, centre, right = np.log(np.maximum(magnitude[index - 1 : index + 2], 1e-300))
    shift = 0.5 * (left - right) / (left - 2.0 * centre + right) if left != right else 0.0
    return SpectralLine(order=(index + shift) / periods, amplitude=float(magnitude[index]))


def characterise(
    section: np.ndarray,
    jacobians: np.ndarray,
    signal: np.ndarray,
    samples_per_period: int,
) -> MotionCharacter:
    """Label the motion from its section points (N × n), the per-period Jacobians of the same
    N periods (N × n × n) and a response signal sampled ``samples_per_period`` times a period."""
    exponents = lyapunov_exponents(jacobians)
    distinct = distinct_points(section)
    lines = spectral_lines(signal, samples_per_period)
    if distinct <= MAX_PERIOD:
        label, period = "periodic", distinct
    elif exponents[0] > CHAOS_THRESHOLD:
        label, period = "irregular", None
    else:
        label, period = "quasi-periodic", None
    return MotionCharacter(label, period, exponents, distinct, lines)
