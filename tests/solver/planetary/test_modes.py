"""Frequencies and types of the Table 5.1 set against Table 5.2 and Figs. 5.3-5.6."""

import numpy as np
import pytest
from planetary_cases import table51

from gearvib.solver.planetary.mass import mass_matrix
from gearvib.solver.planetary.mode_classification import classify_modes
from gearvib.solver.planetary.model import planetary_model
from gearvib.solver.planetary.modes import planetary_modes
from gearvib.solver.planetary.stiffness import stiffness_matrix

RA, TT, P = "rotational-axial", "translational-tilting", "planet"
# Table 5.2, lowest ten natural frequencies (Hz) and types.
TABLE_5_2 = {
    4: [
        (953, RA),
        (3120, TT),
        (3120, TT),
        (3251, RA),
        (3743, RA),
        (5426, TT),
        (5426, TT),
        (8177, P),
        (8537, TT),
        (8537, TT),
    ],
    5: [
        (1011, RA),
        (3068, TT),
        (3068, TT),
        (3114, RA),
        (3670, RA),
        (5184, TT),
        (5184, TT),
        (8177, P),
        (8177, P),
        (8506, RA),
    ],
}
# Figure captions, four planets: Fig. 5.3 (R-A), 5.4 and 5.5 (T-T pairs), 5.6 (planet).
FIGURES = [(953, RA), (3251, RA), (10591, TT), (25696, TT), (8177, P), (80538, P)]


@pytest.mark.parametrize("p", [4, 5])
def test_table_5_2_within_0_2_percent(p: int) -> None:
    model = planetary_model(table51(p))
    solution = planetary_modes(model)
    types = classify_modes(model, solution).types
    for k, (f_ref, t_ref) in enumerate(TABLE_5_2[p]):
        assert solution.frequencies_Hz[k] == pytest.approx(f_ref, rel=2e-3)
        assert types[k] == t_ref


def test_figure_caption_frequencies_within_0_5_percent() -> None:
    model = planetary_model(table51(4))
    solution = planetary_modes(model)
    types = np.array(classify_modes(model, solution).types)
    for f_ref, t_ref in FIGURES:
        candidates = solution.frequencies_Hz[types == t_ref]
        nearest = candidates[np.argmin(np.abs(candidates - f_ref))]
        assert nearest == pytest.approx(f_ref, rel=5e-3)


def test_shapes_mass_normalised_and_solve_eq_5_26() -> None:
    model = planetary_model(table51(5))
    solution = planetary_modes(model)
    k, m, q = stiffness_matrix(model), mass_matrix(model), solution.shapes
    assert np.abs(q.T @ m @ q - np.eye(q.shape[1])).max() < 1e-9
    residual = np.linalg.norm(k @ q - m @ q * solution.eigenvalues, axis=0)
    assert (residual / np.linalg.norm(k @ q, axis=0)).max() < 1e-7


def test_unconstrained_set_has_rigid_modes_at_zero() -> None:
    design = table51(4).model_copy(deep=True)
    for bearing in design.ring.bearings + design.carrier.bearings:
        bearing.kappa_rotation_Nm_per_rad = 0.0
    solution = planetary_modes(planetary_model(design))
    # Sun, ring and carrier all free to turn: the two-degree-of-freedom gear train.
    assert solution.rigid.sum() == 2
    assert (solution.frequencies_Hz[:2] == 0.0).all()
    assert not solution.rigid[2:].any()
    assert solution.frequencies_Hz[2] > 100.0
