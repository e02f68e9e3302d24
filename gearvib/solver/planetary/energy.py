"""Modal energy distribution: strain energy per mesh and bearing, kinetic energy per body.

For a mode shape q the strain energy of spring m is ½ k_m (r_m·q)² (Eq. 5.1); the energies of
the translational and tilting springs of a mesh, and of the six springs of a bearing, are summed
per element. The kinetic energy of body b is ½ λ q_bᵀ M_b q_b. Both are returned as fractions of
their totals (for a mass-normalised mode the totals are both ½ λ).
"""

import numpy as np

from gearvib.solver.planetary.mass import body_mass_diagonal
from gearvib.solver.planetary.model import PlanetaryModel
from gearvib.solver.planetary.stiffness import Springs


def strain_energy_fractions(springs: Springs, shapes: np.ndarray) -> tuple[list[str], np.ndarray]:
    """Element names and the (elements × modes) strain-energy fractions of each mode."""
    names = list(dict.fromkeys(springs.element))
    index = np.array([names.index(e) for e in springs.element])
    per_spring = 0.5 * springs.stiffness[:, None] * springs.deflections(shapes) ** 2
    per_element = np.zeros((len(names), shapes.shape[1]))
    np.add.at(per_element, index, per_spring)
    total = per_element.sum(axis=0)
    return names, per_element / np.where(total > 0, total, 1.0)


def kinetic_energy_fractions(
    model: PlanetaryModel, shapes: np.ndarray
) -> tuple[list[str], np.ndarray]:
    """Body names and the (bodies × modes) kinetic-energy fractions of each mode."""
    weighted = body_mass_diagonal(model)[:, None] * np.abs(shapes) ** 2
    per_body = weighted.reshape(len(model.bodies), 6, -1).sum(axis=1)
    total = per_body.sum(axis=0)
    return [b.name for b in model.bodies], per_body / np.where(total > 0, total, 1.0)
