"""Numerical frequency sweeps of the contact oscillator, continued from the closed form (Ch. 4).

A sweep is split into bands of its Ω grid. A band starts ``overlap`` outside its range (in its
sweep direction; the first band starts at its own first point) from the closed-form state the
sweep predicts there, and carries the integrated state from point to point, so its first
reported point has the history of a continuous sweep. The comparison helpers find the jumps of a
measured sweep and the points lying between a numerical jump and its closed-form counterpart,
where the two solutions follow different branches. Non-dimensional (Ω, amplitude) throughout.
"""

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from gearvib.solver.oscillator.integration import sweep
from gearvib.solver.oscillator.multiple_scales import (
    FrequencyResponse,
    initial_state,
    interpolate_along,
    predicted_sweep,
)
from gearvib.solver.oscillator.parameters import OscillatorParameters

JUMP_CHANGE = 0.3
"""Relative amplitude change between neighbouring sweep points taken as a jump."""


@dataclass(frozen=True)
class IntegrationSettings:
    """Time integration of each sweep point (see ``integration.sweep``)."""

    steps_per_period: int
    max_periods: int
    tolerance: float


@dataclass(frozen=True)
class BandPoint:
    """One settled point of a numerical sweep."""

    omega: float
    amplitude: float
    contact_loss_fraction: float
    losses_per_period: float
    periods: int
    converged: bool


def band_frequencies(
    grid: np.ndarray, first: int, last: int, up: bool, overlap: float, leading: bool
) -> tuple[np.ndarray, int]:
    """The Ω values a band integrates, in sweep order, and how many lead-in points precede its
    own ``grid[first:last + 1]`` (none for the band that starts the sweep, ``leading`` False)."""
    band = grid[first : last + 1]
    lead = (
        grid[(grid >= band[0] - overlap) & (grid < band[0])]
        if up
        else grid[(grid <= band[-1] + overlap) & (grid > band[-1])]
    )
    if not leading:
        lead = lead[:0]
    omegas = np.concatenate([lead, band]) if up else np.concatenate([lead[::-1], band[::-1]])
    return omegas, lead.size


def sweep_band(
    parameters: OscillatorParameters,
    curve: FrequencyResponse,
    grid: np.ndarray,
    omegas: np.ndarray,
    lead: int,
    up: bool,
    settings: IntegrationSettings,
    progress: Callable[[float, float], None],
) -> list[BandPoint]:
    """Integrate ``omegas`` in turn from the closed-form state the sweep over ``grid`` predicts
    at ``omegas[0]``; the points after the ``lead`` lead-in points. ``progress(fraction, Ω)``."""
    sweep_grid = grid if up else grid[::-1]
    _, positions, _ = predicted_sweep(
        curve,
        sweep_grid[
            : int(
                np.searchsorted(sweep_grid if up else -sweep_grid, omegas[0] if up else -omegas[0])
            )
            + 1
        ],
    )
    position = positions[-1]
    state = initial_state(
        parameters,
        float(omegas[0]),
        interpolate_along(curve.amplitude, position),
        interpolate_along(curve.gamma, position),
        interpolate_along(curve.delta[:, 0], position),
    )
    points = []
    for k, omega in enumerate(omegas):
        progress(k / omegas.size, float(omega))
        result = sweep(
            parameters,
            np.array([omega]),
            state,
            steps_per_period=settings.steps_per_period,
            max_periods=settings.max_periods,
            tolerance=settings.tolerance,
        )
        state = result.final_state
        if k >= lead:
            points.append(
                BandPoint(
                    omega=float(omega),
                    amplitude=float(result.amplitude[0]),
                    contact_loss_fraction=float(result.contact_loss_fraction[0]),
                    losses_per_period=float(result.losses_per_period[0]),
                    periods=int(result.periods[0]),
                    converged=bool(result.converged[0]),
                )
            )
    return points


def jump_indices(measured: np.ndarray) -> np.ndarray:
    """Indices i where the amplitude changed by more than :data:`JUMP_CHANGE` from point i − 1."""
    change = np.abs(np.diff(measured)) / np.maximum(measured[:-1], measured[1:])
    return np.nonzero(change > JUMP_CHANGE)[0] + 1


def between_jumps(
    omegas: np.ndarray, jumped: np.ndarray, predicted: list[float], step: float
) -> np.ndarray:
    """Points of a sweep lying between a numerical jump and the closed-form jump matched to it
    (the nearest predicted jump Ω, else the sweep's end), widened by 1.5 grid steps."""
    apart = np.zeros(omegas.size, dtype=bool)
    for i in jumped:
        if predicted:
            other = min(predicted, key=lambda o: abs(o - omegas[i]))
        else:
            other = omegas[-1]
        lo, hi = sorted((omegas[i], other))
        apart |= (omegas >= lo - 1.5 * step) & (omegas <= hi + 1.5 * step)
    return apart


def flag_runs(flags: np.ndarray) -> list[tuple[int, int]]:
    """(start, stop) index pairs of every contiguous run of true ``flags``."""
    padded = np.concatenate([[False], flags, [False]])
    starts = np.nonzero(padded[1:] & ~padded[:-1])[0]
    ends = np.nonzero(padded[:-1] & ~padded[1:])[0]
    return list(zip(starts.tolist(), ends.tolist(), strict=True))
