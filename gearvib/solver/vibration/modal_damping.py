"""Modal damping: a viscous damping matrix D with a given ratio in every mode (Section 3.3.2).

D = M Φ diag(2 ζ_r ω_r) Φᵀ M with Φ the mass-normalised modes of (K, M), so that Φᵀ D Φ is
diagonal with 2 ζ_r ω_r. Rigid-body modes (ω_r = 0) are left undamped.
"""

import numpy as np
from scipy.linalg import eigh

DEFAULT_DAMPING_RATIO = 0.02
"""The default modal damping ratio ζ = 2 %.

The dissertation gives no value ("less than 10 %", Section 3.3.2); 2 % is the value with which an
independent sweep of the Table 2.1/2.2 pair reproduces its reported peaks
(docs/readings.md#r3-3)."""


def modal_damping_matrix(
    mass: np.ndarray, stiffness: np.ndarray, ratio: float | np.ndarray = DEFAULT_DAMPING_RATIO
) -> np.ndarray:
    """Damping matrix D (N·s/m, N·m·s/rad) for ``ratio`` ζ_r per mode of (stiffness, mass).

    ``ratio`` is one value for all modes or one per mode in ascending frequency order.
    """
    eigenvalues, shapes = eigh(stiffness, mass)
    omega = np.sqrt(np.clip(eigenvalues, 0.0, None))
    zeta = np.broadcast_to(np.asarray(ratio, dtype=float), omega.shape)
    rigid = eigenvalues <= 1e-9 * max(eigenvalues.max(), 1.0)
    modal = np.where(rigid, 0.0, 2 * zeta * omega)
    weighted = mass @ shapes
    return weighted @ np.diag(modal) @ weighted.T
