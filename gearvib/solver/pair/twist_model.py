"""The two-DOF twist model of Eq. (3.20): pinion and gear twist θp, θg only.

M_t = diag(J_p^x, J_g^x), K_t = [[k_pt + B₂₂, k_ct], [k_ct, k_gt + B₈₈]] with the total twist
stiffnesses k_pt = K₂₂, k_gt = K₈₈ and the coupling-twist stiffness k_ct = K₂₈ of the mesh
(Eqs. 3.15–3.16). Of its two modes the twist mode is the one with the larger relative twist
γ = θp − θg per unit motion. A lower k_ct raises it (Section 3.3.4).
"""

from dataclasses import dataclass

import numpy as np
from scipy.linalg import eigh


@dataclass(frozen=True)
class TwistModel:
    """Frequencies (Hz, ascending) of Eq. (3.20) and the index of the twist mode."""

    frequencies_Hz: np.ndarray
    twist_index: int

    @property
    def twist_frequency_Hz(self) -> float:
        """Frequency of the relative-twist mode, Hz."""
        return float(self.frequencies_Hz[self.twist_index])


def twist_model(
    j_pinion: float, j_gear: float, k_pt: float, k_gt: float, k_ct: float, b_22: float, b_88: float
) -> TwistModel:
    """Solve Eq. (3.20). Inertias kg·m², stiffnesses N·m/rad."""
    mass = np.diag([j_pinion, j_gear])
    stiffness = np.array([[k_pt + b_22, k_ct], [k_ct, k_gt + b_88]])
    eigenvalues, shapes = eigh(stiffness, mass)
    relative = np.abs(shapes[0] - shapes[1]) / np.linalg.norm(shapes, axis=0)
    frequencies = np.sqrt(np.clip(eigenvalues, 0.0, None)) / (2 * np.pi)
    return TwistModel(frequencies, int(np.argmax(relative)))


def twist_model_of(mass: np.ndarray, mesh_matrix: np.ndarray, bearings: np.ndarray) -> TwistModel:
    """Eq. (3.20) from the 12-DOF mass, mesh and bearing matrices (DOF order of Eq. 3.7)."""
    return twist_model(
        mass[1, 1],
        mass[7, 7],
        mesh_matrix[1, 1],
        mesh_matrix[7, 7],
        mesh_matrix[1, 7],
        bearings[1, 1],
        bearings[7, 7],
    )
