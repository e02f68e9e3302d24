"""Mode types, multiplicities and the T-T basis (Eqs. 5.51-5.56, Section 5.3.4)."""

import numpy as np
import pytest
from planetary_cases import asymmetric, table51

from gearvib.schemas.planetary import PlanetOverride
from gearvib.solver.planetary.mode_classification import ROTATION_R, classify_modes, count_types
from gearvib.solver.planetary.model import planetary_model
from gearvib.solver.planetary.modes import planetary_modes


def _classified(design):
    model = planetary_model(design)
    solution = planetary_modes(model)
    return model, solution, classify_modes(model, solution)


def _check_counts(p: int, design) -> None:
    _, solution, c = _classified(design)
    counts = count_types(c.types)
    assert counts["rotational-axial"] == 12
    assert counts["translational-tilting"] == 24
    assert counts["planet"] == 6 * (p - 3)
    assert counts["unclassified"] == counts["rigid-body"] == 0
    types = np.array(c.types)
    assert set(c.multiplicity[types == "rotational-axial"]) == {1}
    assert set(c.multiplicity[types == "translational-tilting"]) == {2}
    if p > 3:
        assert set(c.multiplicity[types == "planet"]) == {p - 3}
        assert np.unique(solution.frequencies_Hz[types == "planet"].round(3)).size == 6


@pytest.mark.parametrize("p", range(3, 9))
def test_three_mode_types_for_p_3_to_8(p: int) -> None:
    _check_counts(p, table51(p))


@pytest.mark.parametrize("p", [3, 4, 7])
def test_types_persist_for_axially_asymmetric_sets(p: int) -> None:
    """Section 5.3.4: unequal bearings, overhung carrier, off-centre mass and contact."""
    _check_counts(p, asymmetric(p))


def test_tt_pairs_rebased_so_w_equals_r_v() -> None:
    """Eq. (5.53) w_h = R v_h and Eq. (5.54) for planets, in the returned basis."""
    model, _, c = _classified(asymmetric(5))
    alphas = model.planet_angles_rad
    for k in np.flatnonzero(np.array(c.types) == "translational-tilting")[::2]:
        v, w = c.shapes[:, k].reshape(-1, 6), c.shapes[:, k + 1].reshape(-1, 6)
        scale = np.abs(v).max()
        for h in range(3):
            assert np.abs(w[h] - ROTATION_R @ v[h]).max() < 1e-6 * scale
            assert np.abs(v[h][[2, 5]]).max() < 1e-6 * scale
        for i, a in enumerate(alphas):
            assert np.abs(v[3 + i] - (np.cos(a) * v[3] + np.sin(a) * w[3])).max() < 1e-6 * scale
            assert np.abs(w[3 + i] - (-np.sin(a) * v[3] + np.cos(a) * w[3])).max() < 1e-6 * scale


def test_rotational_axial_and_planet_properties_hold() -> None:
    _, _, c = _classified(table51(6))
    for k, t in enumerate(c.types):
        q = c.shapes[:, k].reshape(-1, 6)
        scale = np.abs(q).max()
        if t == "rotational-axial":
            assert np.abs(q[:3][:, [0, 1, 3, 4]]).max() < 1e-6 * scale
            assert np.abs(q[3:] - q[3]).max() < 1e-6 * scale
        if t == "planet":
            assert np.abs(q[:3]).max() < 1e-6 * scale
            assert np.linalg.svd(q[3:], compute_uv=False)[1] < 1e-6 * scale


def test_mistuned_set_is_unclassified() -> None:
    design = table51(4).model_copy(
        update={"planet_overrides": [PlanetOverride(planet=2, mass_kg=0.26)]}
    )
    counts = count_types(_classified(design)[2].types)
    assert counts["unclassified"] > 0
    assert counts["translational-tilting"] < 24


def test_unequal_spacing_keeps_no_translational_tilting_pairs() -> None:
    design = table51(3).model_copy(
        update={"planet_spacing": "custom", "planet_angles_deg": [0.0, 108.0, 237.6]}
    )
    counts = count_types(_classified(design)[2].types)
    assert counts["translational-tilting"] == 0
    assert counts["unclassified"] == 36 - counts["rotational-axial"] - counts["planet"]
