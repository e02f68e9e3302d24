"""Eq. (2.9) = Eq. (2.18): the equivalent stiffness model reproduces the load distribution."""

from math import cos, sin

import numpy as np
import pytest
from support import load_example

from gearvib.schemas.gear_pair import GearPairDesign
from gearvib.solver.mesh.equivalent_stiffness import (
    EquivalentStiffness,
    MeshFrame,
    deflection_rows,
    equivalent_matrix,
    equivalent_parameters,
    load_distribution_matrix,
)
from gearvib.solver.mesh.force import PairMesh


def printed_eq_2_18(frame: MeshFrame, eq: EquivalentStiffness) -> np.ndarray:
    """Eq. (2.18) transcribed entry by entry, with the corrections of docs/readings.md#r2-2
    ((β_p, x_p) = −k_m r_p c²) and docs/readings.md#r2-3 (coupling (β_p, φ_g) =
    −k_m r_p r_g s c)."""
    s, c = sin(frame.base_helix_angle_rad), cos(frame.base_helix_angle_rad)
    rp, rg, km, kt, ap, ag = (
        frame.base_radius_pinion_m,
        frame.base_radius_gear_m,
        eq.k_m,
        eq.k_t,
        eq.A_p,
        eq.A_g,
    )
    pp = np.array(
        [
            [
                km * rp**2 * s**2,
                km * rp * ap * s,
                -km * rp**2 * s * c,
                km * rp * s * c,
                0,
                km * rp * s**2,
            ],
            [0, km * ap**2 + kt, -km * rp * ap * c, km * ap * c, 0, km * ap * s],
            [0, 0, km * rp**2 * c**2, -km * rp * c**2, 0, -km * rp * s * c],
            [0, 0, 0, km * c**2, 0, km * s * c],
            [0, 0, 0, 0, 0, 0],
            [0, 0, 0, 0, 0, km * s**2],
        ]
    )
    gg = np.array(
        [
            [
                km * rg**2 * s**2,
                km * rg * ag * s,
                -km * rg**2 * s * c,
                -km * rg * s * c,
                0,
                -km * rg * s**2,
            ],
            [0, km * ag**2 + kt, -km * rg * ag * c, -km * ag * c, 0, -km * ag * s],
            [0, 0, km * rg**2 * c**2, km * rg * c**2, 0, km * rg * s * c],
            [0, 0, 0, km * c**2, 0, km * s * c],
            [0, 0, 0, 0, 0, 0],
            [0, 0, 0, 0, 0, km * s**2],
        ]
    )
    pg = np.array(
        [
            [
                km * rp * rg * s**2,
                km * rp * ag * s,
                -km * rp * rg * s * c,
                -km * rp * s * c,
                0,
                -km * rp * s**2,
            ],
            [km * rg * ap * s, km * ap * ag - kt, -km * rg * ap * c, -km * ap * c, 0, -km * ap * s],
            [
                -km * rp * rg * s * c,
                -km * rp * ag * c,
                km * rp * rg * c**2,
                km * rp * c**2,
                0,
                km * rp * s * c,
            ],
            [km * rg * s * c, km * ag * c, -km * rg * c**2, -km * c**2, 0, -km * s * c],
            [0, 0, 0, 0, 0, 0],
            [km * rg * s**2, km * ag * s, -km * rg * s * c, -km * s * c, 0, -km * s**2],
        ]
    )
    k = np.zeros((12, 12))
    k[:6, :6] = np.triu(pp) + np.triu(pp, 1).T
    k[6:, 6:] = np.triu(gg) + np.triu(gg, 1).T
    k[:6, 6:] = pg
    k[6:, :6] = pg.T
    return k


@pytest.mark.parametrize("name", ["table2.1-modified-helical", "table2.1-unmodified-spur"])
def test_eq_2_9_equals_eq_2_18_with_partial_contact_loss(name: str) -> None:
    mesh = PairMesh.from_design(
        GearPairDesign.model_validate(load_example(f"mesh--{name}")["design"])
    )
    rng = np.random.default_rng(5)
    checked = 0
    for _ in range(40):
        q = np.zeros(12)
        q[2] = rng.uniform(2e-6, 8e-6) / mesh.frame.base_radius_pinion_m
        q[[1, 7]] = rng.normal(0, 1.5e-4, 2)
        q[[0, 3, 5, 6, 9, 11]] = rng.normal(0, 1e-6, 6) * np.array([30, 1, 1, 30, 1, 1])
        position = rng.random()
        system = mesh.position_system(position)
        state = mesh.state(q, position)
        stiffness = state.stiffness_N_per_m
        slots = system.length_m > 0
        if not (0 < np.sum(stiffness > 0) < np.sum(slots)):
            continue
        checked += 1
        k_29 = load_distribution_matrix(system.rows, stiffness)
        eq = equivalent_parameters(mesh.frame, stiffness, system.b_m, system.c_m)
        scale = np.abs(k_29).max()
        np.testing.assert_allclose(
            printed_eq_2_18(mesh.frame, eq), k_29, rtol=0, atol=1e-12 * scale
        )
        np.testing.assert_allclose(
            equivalent_matrix(mesh.frame, eq), k_29, rtol=0, atol=1e-12 * scale
        )
    assert checked >= 10


def test_printed_eq_2_9_entries() -> None:
    """Spot entries of Eq. (2.9): K₁₂ = r_p s Σk A_p
    (2.20), K₃₄ = −r_p c² Σk (docs/readings.md#r2-2), K₂₂ = Σk A_p²."""
    frame = MeshFrame(0.0352, 0.0456, 0.037, 0.0, 0.0, 0.49)
    rng = np.random.default_rng(6)
    b, c, k = rng.uniform(0.011, 0.023, 50), rng.uniform(-0.01, 0.01, 50), rng.uniform(0, 1e8, 50)
    matrix = load_distribution_matrix(deflection_rows(frame, b, c), k)
    s, co = sin(0.49), cos(0.49)
    a_p = c * co + b * s
    assert matrix[0, 1] == pytest.approx(0.0352 * s * np.sum(k * a_p), rel=1e-12)
    assert matrix[2, 3] == pytest.approx(-0.0352 * co**2 * np.sum(k), rel=1e-12)
    assert matrix[1, 1] == pytest.approx(np.sum(k * a_p**2), rel=1e-12)
    assert np.all(matrix[4] == 0) and np.all(matrix[10] == 0)


def test_twist_stiffness_relations() -> None:
    eq = EquivalentStiffness(k_m=2e9, k_t=2e4, b_bar=0.017, c_bar=0.001, A_p=0.009, A_g=0.008)
    assert eq.k_pt == pytest.approx(2e9 * 0.009**2 + 2e4)
    assert eq.k_ct == pytest.approx(2e9 * 0.009 * 0.008 - 2e4)
    assert eq.k_go == pytest.approx(2e9 * 0.008**2)
