"""Check of the closed-form separation function along a response curve (Eqs. 4.38–4.39).

At ``count`` points spread along the curve, the separation harmonics Δ₀, Δ₁e^{iν₁}, Δ₂e^{iν₂} of
the closed form are compared with those of the numerically evaluated separation function of the
same response, and the contact losses per period are counted (the closed form assumes one).
"""

from dataclasses import dataclass
from typing import Any

import numpy as np

from gearvib.solver.oscillator.multiple_scales import FrequencyResponse
from gearvib.solver.oscillator.parameters import OscillatorParameters
from gearvib.solver.oscillator.separation_function import separation_numerical


@dataclass(frozen=True)
class SeparationComparison:
    """Curve indices checked, contact losses per period at each, largest |difference| of
    (Δ₀, Δ₁e^{iν₁}, Δ₂e^{iν₂})."""

    indices: np.ndarray
    losses_per_period: np.ndarray
    max_differences: np.ndarray


def compare_separation(
    parameters: OscillatorParameters, curve: FrequencyResponse, count: int
) -> SeparationComparison:
    """Closed-form against numerical separation at ``count`` points along ``curve`` (order 2
    includes the geometric terms α₀,₀, α₂,₀, α₃,₀, e₁, ψ₁)."""
    indices = np.unique(np.linspace(0, curve.omega.size - 1, count).astype(int))
    geometry: dict[str, Any]
    if curve.order == 2:
        geometry = {
            "alpha_0_0": parameters.alpha_0_0,
            "alpha_2_0": parameters.alpha_2_0,
            "alpha_3_0": parameters.alpha_3_0,
            "e_1": parameters.e_1,
            "psi_1": parameters.psi_1,
        }
    else:
        geometry = {"alpha_0_0": 0.0, "alpha_2_0": 0.0, "alpha_3_0": 0.0, "e_1": 0.0, "psi_1": 0.0}
    worst = np.zeros(3)
    losses = np.zeros(indices.size, dtype=int)
    for k, i in enumerate(indices):
        s = separation_numerical(curve.amplitude[i], curve.gamma[i], **geometry)
        d0, d1, d2, nu1, nu2 = curve.delta[i]
        losses[k] = s.losses_per_period
        worst = np.maximum(
            worst,
            [
                abs(d0 - s.delta_0),
                abs(d1 * np.exp(1j * nu1) - s.delta_1 * np.exp(1j * s.nu_1)),
                abs(d2 * np.exp(1j * nu2) - s.delta_2 * np.exp(1j * s.nu_2)),
            ],
        )
    return SeparationComparison(indices, losses, worst)
