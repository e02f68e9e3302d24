"""Natural frequencies and mass-normalised mode shapes of the planetary set, Eq. (5.26).

With Ω_c = 0 the eigenproblem is (K − λ M) q = 0. M is diagonal, so it is solved as the standard
symmetric problem of M^{-1/2} K M^{-1/2}; the shapes returned satisfy qᵀ M q = 1.
"""

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sl

from gearvib.solver.planetary.mass import body_mass_diagonal
from gearvib.solver.planetary.model import PlanetaryModel
from gearvib.solver.planetary.stiffness import stiffness_matrix

RIGID_BODY_RATIO = 1e-5


@dataclass(frozen=True)
class ModalSolution:
    """Eigenvalues λ (rad²/s², ascending) and mass-normalised shapes (columns).

    ``rigid`` marks modes with ω below ``RIGID_BODY_RATIO`` times the highest ω: numerically zero
    eigenvalues of a set with an unconstrained rigid-body motion; their frequency is reported as 0.
    """

    eigenvalues: np.ndarray
    shapes: np.ndarray
    rigid: np.ndarray

    @property
    def frequencies_Hz(self) -> np.ndarray:
        omega = np.sqrt(np.clip(self.eigenvalues, 0.0, None))
        return np.where(self.rigid, 0.0, omega / (2 * np.pi))


def rigid_mask(eigenvalues: np.ndarray) -> np.ndarray:
    """Which eigenvalues are numerically zero (rigid-body modes)."""
    omega = np.sqrt(np.abs(eigenvalues))
    return omega <= RIGID_BODY_RATIO * max(float(omega.max(initial=0.0)), 1e-300)


def solve_modes(stiffness: np.ndarray, mass_diagonal: np.ndarray) -> ModalSolution:
    """Solve Eq. (5.26) for a diagonal M given by ``mass_diagonal``."""
    scale = 1.0 / np.sqrt(mass_diagonal)
    eigenvalues, vectors = sl.eigh(stiffness * scale[:, None] * scale[None, :], driver="evr")
    return ModalSolution(
        eigenvalues=eigenvalues, shapes=vectors * scale[:, None], rigid=rigid_mask(eigenvalues)
    )


def planetary_modes(model: PlanetaryModel) -> ModalSolution:
    """All 6(p+3) modes of the set."""
    return solve_modes(stiffness_matrix(model), body_mass_diagonal(model))
