"""Reduced eigenproblems (5.76), (5.97), (5.105): their union is the full spectrum."""

import numpy as np
import pytest
from planetary_cases import asymmetric, table51

from gearvib.solver.planetary.mass import mass_matrix
from gearvib.solver.planetary.mode_classification import classify_modes
from gearvib.solver.planetary.model import planetary_model
from gearvib.solver.planetary.modes import planetary_modes
from gearvib.solver.planetary.reduced import reduced_applicable, reduced_eigenvalues, reduced_modes
from gearvib.solver.planetary.stiffness import stiffness_matrix


@pytest.mark.parametrize(
    "design", [table51(3), table51(4), table51(8), asymmetric(5)], ids=["p3", "p4", "p8", "asym-p5"]
)
def test_union_of_reduced_spectra_is_full_spectrum(design) -> None:
    model = planetary_model(design)
    full = planetary_modes(model)
    lam = reduced_eigenvalues(model)
    p = model.planet_count
    assert lam["rotational-axial"].size == 12 and lam["translational-tilting"].size == 24
    union = np.sort(
        np.concatenate(
            [lam["rotational-axial"], lam["translational-tilting"], np.repeat(lam["planet"], p - 3)]
        )
    )
    assert union.size == full.eigenvalues.size
    assert np.abs(union / full.eigenvalues - 1).max() < 1e-7
    # The same frequency gets the same type by either route.
    _, reduced_types = reduced_modes(model)
    assert reduced_types.types == classify_modes(model, full).types


def test_rebuilt_shapes_are_mass_normalised_modes() -> None:
    model = planetary_model(asymmetric(6))
    solution, classified = reduced_modes(model)
    k, m, q = stiffness_matrix(model), mass_matrix(model), classified.shapes
    assert np.abs(q.T @ m @ q - np.eye(q.shape[1])).max() < 1e-9
    residual = np.linalg.norm(k @ q - m @ q * solution.eigenvalues, axis=0)
    assert (residual / np.linalg.norm(k @ q, axis=0)).max() < 1e-7


def test_reduced_needs_equal_spacing() -> None:
    design = table51(4).model_copy(
        update={"planet_spacing": "custom", "planet_angles_deg": [0.0, 90.0, 180.0, 262.8]}
    )
    model = planetary_model(design)
    assert not reduced_applicable(model)
    with pytest.raises(ValueError):
        reduced_modes(model)
