"""What a planetary response sweep amounts to (Sections 7.2.3–7.2.4): the mass-weighted response
norm, each mode type's share of the modal participation, the levels a rule check compares, and
the RMS over mesh harmonics.
"""

import numpy as np
from numpy.typing import NDArray

from gearvib.solver.planetary.response import OFFERED_LEVEL, ResponseSystem

Array = NDArray[np.float64]


def response_norm(system: ResponseSystem, response: NDArray[np.complex128]) -> Array:
    """‖q‖_M = √(q̄ᵀ M q) per frequency and harmonic, from (frequencies, harmonics, dofs)."""
    return np.asarray(
        np.sqrt(np.einsum("fpn,n,fpn->fp", response.conj(), system.mass_diagonal, response).real)
    )


def participation_shares(participation: dict[str, Array]) -> dict[str, Array]:
    """Each mode type's share of Σ participation² per frequency (zero where all vanish)."""
    total = sum(a**2 for a in participation.values())
    return {
        t: np.divide(a**2, total, out=np.zeros_like(a), where=total > 0)
        for t, a in participation.items()
    }


def rule_levels(
    relative_max: Array, relative_min: Array, vanishing: NDArray[np.bool_]
) -> tuple[float, float | None]:
    """Largest relative level of a load the rules cancel, and the smallest of a load they let
    survive that the excitation offers (> OFFERED_LEVEL; None when there is none)."""
    mask = np.broadcast_to(vanishing[:, None, :], relative_max.shape)
    offered = ~mask & (relative_max > OFFERED_LEVEL)
    cancelled = float(relative_max[mask].max(initial=0.0))
    return cancelled, float(relative_min[offered].min()) if offered.any() else None


def rms_over_harmonics(amplitudes: Array) -> Array:
    """RMS in time of a sum of harmonics with amplitudes along axis 0: √(Σ a² / 2)."""
    return np.asarray(np.sqrt((amplitudes**2).sum(axis=0) / 2))
