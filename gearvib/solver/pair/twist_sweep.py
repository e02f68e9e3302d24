"""Frequency sweep and backbone of the twist oscillator's primary resonance (Section 7.2.2).

Evaluates :func:`gearvib.solver.pair.twist_vibration.primary_resonance` (every fixed point of the
averaged equations) and the linear Eq. (3.20) response over a list of mesh frequencies, and the
backbone ν(a) of the reduced twist mode over a list of amplitudes. SI units (rad, Hz).
"""

from dataclasses import dataclass

import numpy as np

from gearvib.solver.pair.twist_vibration import (
    ResponseBranchPoint,
    TwistMode,
    TwistOscillator,
    linear_twist_response,
    primary_resonance,
)


@dataclass(frozen=True)
class TwistSweepPoint:
    """The response at one mesh frequency: every branch point and the linear amplitude (rad)."""

    mesh_frequency_Hz: float
    linear_twist_amplitude_rad: float
    branches: list[ResponseBranchPoint]


def twist_frequency_sweep(
    oscillator: TwistOscillator,
    mode: TwistMode,
    first_harmonic: np.ndarray,
    frequencies_Hz: np.ndarray,
) -> list[TwistSweepPoint]:
    """Branch points and linear response at each mesh frequency, for the first-harmonic twist
    moments ``first_harmonic`` (2,) complex, N·m."""
    return [
        TwistSweepPoint(
            mesh_frequency_Hz=float(f),
            linear_twist_amplitude_rad=linear_twist_response(oscillator, first_harmonic, float(f)),
            branches=primary_resonance(mode, first_harmonic, float(f)),
        )
        for f in frequencies_Hz
    ]


def backbone_Hz(mode: TwistMode, amplitudes_rad: np.ndarray) -> list[float | None]:
    """Backbone frequency ν(a)/2π at each twist amplitude; None where ν(a)² < 0."""
    return [
        None if np.isnan(w) else float(w / (2 * np.pi)) for w in mode.backbone_rad_s(amplitudes_rad)
    ]


def mean_static_twist_rad(q_static: np.ndarray) -> float:
    """γ_s: the mesh-cycle mean of θ_p − θ_g (DOFs 1 and 7) of the free static solution."""
    return float(np.mean(q_static[:, 1] - q_static[:, 7]))
