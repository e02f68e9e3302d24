"""Modal strain and kinetic energy fractions."""

import numpy as np
from planetary_cases import table51

from gearvib.solver.planetary.energy import kinetic_energy_fractions, strain_energy_fractions
from gearvib.solver.planetary.mode_classification import classify_modes
from gearvib.solver.planetary.model import planetary_model
from gearvib.solver.planetary.modes import planetary_modes
from gearvib.solver.planetary.stiffness import planetary_springs


def test_fractions_sum_to_one_and_total_strain_is_half_lambda() -> None:
    model = planetary_model(table51(4))
    solution = planetary_modes(model)
    springs = planetary_springs(model)
    names, strain = strain_energy_fractions(springs, solution.shapes)
    bodies, kinetic = kinetic_energy_fractions(model, solution.shapes)
    assert np.allclose(strain.sum(axis=0), 1.0) and np.allclose(kinetic.sum(axis=0), 1.0)
    total = 0.5 * (springs.stiffness[:, None] * springs.deflections(solution.shapes) ** 2).sum(
        axis=0
    )
    assert np.allclose(total, 0.5 * solution.eigenvalues, rtol=1e-6)
    assert "sun-planet-1" in names and "planet-4-bearing-B" in names and len(bodies) == 7


def test_planet_modes_keep_central_members_still() -> None:
    model = planetary_model(table51(5))
    solution = planetary_modes(model)
    c = classify_modes(model, solution)
    names, strain = strain_energy_fractions(planetary_springs(model), c.shapes)
    _, kinetic = kinetic_energy_fractions(model, c.shapes)
    planet = np.array(c.types) == "planet"
    assert kinetic[:3, planet].max() < 1e-10
    ground = [
        i for i, n in enumerate(names) if n.split("-bearing")[0] in ("sun", "ring", "carrier")
    ]
    assert strain[ground][:, planet].max() < 1e-10
    assert kinetic[:3, ~planet].sum(axis=0).max() > 0.1
