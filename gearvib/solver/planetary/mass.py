"""Inertia matrix M of the planetary set, Eq. (5.17): M_b = diag(J^x, J^x, J^z, m, m, m)."""

import numpy as np

from gearvib.solver.planetary.model import PlanetaryModel


def body_mass_diagonal(model: PlanetaryModel) -> np.ndarray:
    """Diagonal of M (kg·m² for φ, θ, β; kg for x, y, z), in the coordinate order of Eq. (5.16)."""
    return np.concatenate(
        [[b.j_tilt, b.j_tilt, b.j_polar, b.mass, b.mass, b.mass] for b in model.bodies]
    )


def mass_matrix(model: PlanetaryModel) -> np.ndarray:
    """M of Eq. (5.17)."""
    return np.diag(body_mass_diagonal(model))
