"""Frequency-amplitude curves of the contact oscillator by the method of multiple scales.

First order: Eq. (4.29) (slow flow (4.27)); second order: Eq. (4.33) with the terms of
docs/readings.md#r4-1 (see :mod:`gearvib.solver.oscillator.slow_flow`). All branches connected to
the ends of the frequency range are traced by continuation
(:mod:`gearvib.solver.oscillator.continuation`), each point with its stability from the slow-flow
Jacobian (Section 4.3.2), its separation quantities (4.38)–(4.39) and its region 1–4 of Fig. 4.4.
The onset of total contact loss is where the curve switches between the contact-kept and
contact-lost systems; for the second order this is Eq. (4.40) substituted into Eq. (4.33), for the
first order Eq. (4.41) as read in docs/readings.md#r4-4: σ = (3/8)α₃,₀ ± √(F² − μ²), a = 1. The
response u(T) of Eq. (4.30) is reconstructed by :func:`response`. Non-dimensional throughout
(amplitude in units of d, Ω = ω/ω_n).
"""

import math
from dataclasses import dataclass

import numpy as np

from gearvib.solver.oscillator.continuation import (
    STATUS_LEFT_RANGE,
    solve_at_sigma,
    trace_branch,
)
from gearvib.solver.oscillator.parameters import OscillatorParameters
from gearvib.solver.oscillator.separation_function import response_harmonics
from gearvib.solver.oscillator.slow_flow import point_properties

REGION_LABELS = {
    1: "linear",
    2: "nonlinear, contact kept (partial contact loss)",
    3: "onset of total contact loss",
    4: "total contact loss",
}


@dataclass(frozen=True)
class FrequencyResponse:
    """Points of the frequency-amplitude curve, ordered along each branch.

    Arrays have one entry per point; ``branch`` numbers the branches (0 starts at Ω_min);
    ``onset`` marks the points where total contact loss starts or ends (the kinks).
    ``stability_artefact`` marks unstable points with complex Jacobian eigenvalues that lose
    contact during at most ``onset_band`` of the period: next to the onset, where ∂Δ/∂(a, γ) of
    the closed form (4.38)–(4.39) grows without bound as τ → π. Numerical integration does not
    show this oscillatory instability (Section 4.3.2, docs/readings.md#r4-6); real-eigenvalue
    (saddle) instabilities are not marked.
    """

    order: int
    omega: np.ndarray
    amplitude: np.ndarray
    gamma: np.ndarray
    stable: np.ndarray
    growth_rate: np.ndarray
    oscillatory: np.ndarray
    delta: np.ndarray
    region: np.ndarray
    branch: np.ndarray
    onset: np.ndarray
    second_order_ratio: np.ndarray
    stability_artefact: np.ndarray
    statuses: tuple[int, ...]

    @property
    def fold_indices(self) -> np.ndarray:
        """Indices of turning points in Ω along each branch."""
        d = np.diff(self.omega)
        same = self.branch[1:-1] == self.branch[2:]
        turn = (np.sign(d[1:]) != np.sign(d[:-1])) & same & (self.branch[:-2] == self.branch[1:-1])
        return np.nonzero(turn)[0] + 1


def frequency_response(
    parameters: OscillatorParameters,
    omega_min: float,
    omega_max: float,
    *,
    order: int = 2,
    points: int = 1000,
    printed_threshold: bool = False,
    linear_tolerance: float = 0.05,
    onset_band: float = 0.05,
) -> FrequencyResponse:
    """Trace every branch reaching Ω_min or Ω_max with about ``points`` points in all.

    ``linear_tolerance`` (relative deviation from the linear solution) separates regions 1 and 2;
    points losing contact during at most ``onset_band`` of the period are region 3, beyond that 4.
    """
    p = parameters.as_array()
    sigma_low, sigma_high = omega_min - 1.0, omega_max - 1.0
    peak = float(np.max(parameters.linear_amplitude(np.linspace(omega_min, omega_max, 401))))
    scale = np.array([max(min(peak, 3.0), 1e-9), math.pi, omega_max - omega_min, math.pi])
    step = 3.0 / points
    tol = 1e-11 * max(abs(parameters.alpha_0_1) + abs(parameters.q_1), 1e-12)
    branches = []
    statuses = []
    low = _start(parameters, p, sigma_low, order)
    trace, switches, status = trace_branch(
        p, low, 1.0, scale, sigma_low, sigma_high, step, 20 * points, order, printed_threshold, tol
    )
    branches.append((trace, switches))
    statuses.append(int(status))
    high = _start(parameters, p, sigma_high, order)
    ends_high = status == STATUS_LEFT_RANGE and trace[-1, 2] > sigma_high
    if not (ends_high and abs(trace[-1, 0] - high[0]) < 1e-3 * scale[0] + 0.05 * high[0]):
        back, back_switches, back_status = trace_branch(
            p,
            high,
            -1.0,
            scale,
            sigma_low,
            sigma_high,
            step,
            20 * points,
            order,
            printed_threshold,
            tol,
        )
        branches.append((back[::-1], back_switches[::-1]))
        statuses.append(int(back_status))
    return _assemble(
        parameters,
        p,
        branches,
        order,
        printed_threshold,
        linear_tolerance,
        onset_band,
        tuple(statuses),
    )


def _start(parameters: OscillatorParameters, p: np.ndarray, sigma: float, order: int) -> np.ndarray:
    omega = 1.0 + sigma
    a, gamma, ok = solve_at_sigma(
        p, float(parameters.linear_amplitude(omega)), parameters.linear_phase(omega), sigma, order
    )
    if not ok:
        a, gamma = float(parameters.linear_amplitude(omega)), parameters.linear_phase(omega)
    return np.array([a, gamma, sigma])


def _assemble(
    parameters: OscillatorParameters,
    p: np.ndarray,
    branches: list,
    order: int,
    printed: bool,
    linear_tolerance: float,
    onset_band: float,
    statuses: tuple[int, ...],
) -> FrequencyResponse:
    rows = np.concatenate([trace for trace, _ in branches])
    onset = np.concatenate([switches for _, switches in branches])
    branch = np.concatenate([np.full(len(t), i) for i, (t, _) in enumerate(branches)])
    a, gamma, sigma = rows[:, 0], rows[:, 1], rows[:, 2]
    delta, growth, oscillatory, ratio = point_properties(p, a, gamma, sigma, order, printed)
    omega = 1.0 + sigma
    linear = parameters.linear_amplitude(omega)
    loss = -delta[:, 0]
    region = np.where(
        loss > onset_band,
        4,
        np.where(loss > 0.0, 3, np.where(np.abs(a - linear) <= linear_tolerance * linear, 1, 2)),
    )
    region[onset] = 3
    stable = growth <= 0.0
    return FrequencyResponse(
        order=order,
        omega=omega,
        amplitude=a,
        gamma=gamma,
        stable=stable,
        growth_rate=growth,
        oscillatory=oscillatory,
        delta=delta,
        region=region,
        branch=branch,
        onset=onset,
        second_order_ratio=ratio,
        stability_artefact=~stable & oscillatory & (loss > 0.0) & (loss <= onset_band),
        statuses=statuses,
    )


def first_order_onset(parameters: OscillatorParameters) -> list[tuple[float, float]]:
    """(Ω, a) at the onset of total contact loss, first order: Eq. (4.41) as in
    docs/readings.md#r4-4, a = 1."""
    f2 = (parameters.alpha_0_1**2 + parameters.q_1**2) / 4.0 - (
        parameters.alpha_0_1 * parameters.q_1 * math.cos(parameters.rho_1) / 2.0
    )
    radicand = f2 - parameters.mu**2
    if radicand < 0.0:
        return []
    root = math.sqrt(radicand)
    centre = 0.375 * parameters.alpha_3_0
    return [(1.0 + centre - root, 1.0), (1.0 + centre + root, 1.0)]


def onset_amplitude_printed(parameters: OscillatorParameters, gamma: float) -> float:
    """Amplitude at the onset of total contact loss by Eq. (4.40) (printed form of Eq. (4.39))."""
    e1, a20 = parameters.e_1, parameters.alpha_2_0
    c = math.cos(gamma - parameters.psi_1)
    s = math.sin(gamma - parameters.psi_1)
    root = math.sqrt(e1**2 * a20**2 + 4.0 - 4.0 * e1**2 * s**2 - 4.0 * e1 * a20 * c)
    return (4.0 * e1 * c - 2.0 * a20 + 2.0 * root) / (4.0 - a20**2)


def response(
    parameters: OscillatorParameters,
    amplitude: float,
    gamma: float,
    delta_0: float,
    theta: np.ndarray,
) -> np.ndarray:
    """u at phases θ = ΩT of the steady state (a, γ), Eq. (4.30)."""
    return response_harmonics(
        amplitude,
        gamma,
        parameters.alpha_0_0,
        parameters.alpha_2_0,
        parameters.alpha_3_0,
        delta_0,
        np.asarray(theta, dtype=float),
    )


def initial_state(
    parameters: OscillatorParameters, omega: float, amplitude: float, gamma: float, delta_0: float
) -> tuple[float, float]:
    """(u, u') at θ = 0 of the steady state (a, γ), from Eq. (4.30)."""
    h = 1e-6
    u = response(parameters, amplitude, gamma, delta_0, np.array([-h, 0.0, h]))
    return float(u[1]), float(omega * (u[2] - u[0]) / (2 * h))


def predicted_sweep(
    curve: FrequencyResponse, omegas: np.ndarray
) -> tuple[np.ndarray, np.ndarray, list[dict]]:
    """Where on the curve a slow sweep through ``omegas`` is, and its jumps.

    The state moves continuously along its branch while Ω moves monotonically; at a turning point
    it jumps to the stable solution at the new Ω nearest in amplitude. Returns the amplitude and
    the (fractional) curve index per Ω, and the jumps as {"Omega", "amplitude_from",
    "amplitude_to"}.
    """
    omegas = np.asarray(omegas, dtype=float)
    segments = _segments(curve)
    position = _nearest_solution(curve, segments, omegas[0], None)
    amplitudes = np.empty(omegas.size)
    positions = np.empty(omegas.size)
    jumps = []
    for k, target in enumerate(omegas):
        moved = _walk(curve, position, target)
        if moved is None:
            before = _amplitude_at(curve, position)
            position = _nearest_solution(curve, segments, target, before)
            jumps.append(
                {
                    "Omega": float(target),
                    "amplitude_from": before,
                    "amplitude_to": _amplitude_at(curve, position),
                }
            )
        else:
            position = moved
        amplitudes[k] = _amplitude_at(curve, position)
        positions[k] = position
    return amplitudes, positions, jumps


def _segments(curve: FrequencyResponse) -> np.ndarray:
    same = curve.branch[1:] == curve.branch[:-1]
    return np.nonzero(same)[0]


def _amplitude_at(curve: FrequencyResponse, position: float) -> float:
    return interpolate_along(curve.amplitude, position)


def interpolate_along(values: np.ndarray, position: float) -> float:
    """``values`` (one per curve point) at a fractional curve index."""
    i = min(int(position), values.size - 2)
    f = position - i
    return float((1 - f) * values[i] + f * values[i + 1])


def _walk(curve: FrequencyResponse, position: float, target: float) -> float | None:
    """Position reached moving along the branch from ``position`` until Ω = target, or None."""
    om = curve.omega
    i = min(int(position), om.size - 2)
    here = (1 - (position - i)) * om[i] + (position - i) * om[i + 1]
    if target == here:
        return position
    forward = (om[i + 1] - om[i]) * (target - here) > 0
    step = 1 if forward else -1
    j = i if forward else i + 1
    previous_direction = np.sign(om[i + 1] - om[i])
    while 0 <= j + step < om.size and curve.branch[j + step] == curve.branch[j]:
        lo, hi = om[j], om[j + step]
        if np.sign(hi - lo) * (1 if forward else -1) != previous_direction:
            return None
        if (lo - target) * (hi - target) <= 0 and hi != lo:
            f = (target - lo) / (hi - lo)
            return j + step * f if forward else j - f
        j += step
    return None


def _nearest_solution(
    curve: FrequencyResponse, segments: np.ndarray, target: float, amplitude: float | None
) -> float:
    om = curve.omega
    lo, hi = om[segments], om[segments + 1]
    hit = segments[(lo - target) * (hi - target) <= 0]
    if hit.size == 0:
        return float(np.argmin(np.abs(om - target)))
    f = (target - om[hit]) / np.where(om[hit + 1] != om[hit], om[hit + 1] - om[hit], 1.0)
    amp = (1 - f) * curve.amplitude[hit] + f * curve.amplitude[hit + 1]
    stable = curve.stable[hit] & curve.stable[hit + 1]
    if amplitude is None:
        choice = np.argmin(amp)
    else:
        cost = np.abs(amp - amplitude) + np.where(stable, 0.0, 1e9)
        choice = np.argmin(cost)
    return float(hit[choice] + f[choice])
