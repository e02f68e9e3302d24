"""What a forced motion does where no stable periodic orbit exists: periodic, quasi-periodic or
irregular, with the evidence.

The motion is given by a response signal sampled a fixed number of times per forcing period and
by the per-period Jacobians of the period map (the monodromies of successive periods, from the
variational equations), which are composed into the Lyapunov exponents by repeated QR
factorisation (Benettin et al. 1980): λ_i = (1/N) Σ_k ln |R_k[i, i]| per forcing period. The
label:

- ``periodic``: the signal repeats after ν ≤ :data:`MAX_PERIOD` forcing periods to within
  :data:`REPEAT_TOLERANCE` of its peak-to-peak value (a subharmonic of order 1/ν when ν > 1);
  the residual is kept, so a small non-periodic floor (a piecewise force's jumps exciting
  lightly damped modes) is visible without hiding the orbit;
- ``irregular``: no repeat, and the largest exponent exceeds :data:`CHAOS_THRESHOLD` per
  period: neighbouring motions separate exponentially (sensitive dependence);
- ``quasi-periodic``: no repeat, and the largest exponent is zero within the threshold (an
  invariant torus with an incommensurate second frequency, seen in the spectral lines).

The evidence is returned with the label: the exponents, the repeat residual and the spectral
lines of the signal with their frequencies as multiples of the forcing frequency.
"""

from dataclasses import dataclass

import numpy as np

MAX_PERIOD = 16
"""Largest number of forcing periods a motion labelled ``periodic`` may take to repeat."""
CHAOS_THRESHOLD = 0.01
"""Largest Lyapunov exponent (per forcing period) above which a motion is ``irregular``: a
finite sample of N periods estimates a zero exponent to about ±1/N, so N ≥ 500 periods keeps a
torus below this."""
REPEAT_TOLERANCE = 0.005
"""A signal that repeats after ν periods to within this fraction of its peak-to-peak value is
periodic with period ν."""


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
    repeat_residual: float
    """max |s(t + νT) − s(t)| / peak-to-peak of s at the ν of :func:`repeat_period`."""
    lyapunov_exponents: np.ndarray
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


def repeat_period(signal: np.ndarray, samples_per_period: int) -> tuple[int, float]:
    """The ν ≤ :data:`MAX_PERIOD` whose shift s(t + νT) − s(t) is smallest relative to the
    peak-to-peak value of ``signal``, and that residual (the shortest ν within
    :data:`REPEAT_TOLERANCE` wins, so that 2ν never displaces ν)."""
    span = max(float(np.ptp(signal)), np.finfo(float).tiny)
    residuals = [
        float(
            np.max(np.abs(signal[nu * samples_per_period :] - signal[: -nu * samples_per_period]))
        )
        / span
        for nu in range(1, MAX_PERIOD + 1)
    ]
    within = [nu for nu, residual in enumerate(residuals, 1) if residual <= REPEAT_TOLERANCE]
    nu = within[0] if within else int(np.argmin(residuals)) + 1
    return nu, residuals[nu - 1]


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
    signal: np.ndarray, samples_per_period: int, jacobians: np.ndarray
) -> MotionCharacter:
    """Label the motion from a response signal sampled ``samples_per_period`` times a forcing
    period over N periods and the per-period Jacobians of the same N periods (N × n × n)."""
    exponents = lyapunov_exponents(jacobians)
    nu, residual = repeat_period(signal, samples_per_period)
    lines = spectral_lines(signal, samples_per_period)
    if residual <= REPEAT_TOLERANCE:
        label, period = "periodic", nu
    elif exponents[0] > CHAOS_THRESHOLD:
        label, period = "irregular", None
    else:
        label, period = "quasi-periodic", None
    return MotionCharacter(label, period, residual, exponents, lines)
