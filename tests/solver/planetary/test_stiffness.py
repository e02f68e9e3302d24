"""K from the energy (Eq. 5.1): symmetry, PSD, rigid-body invariance, printed sub-matrices."""

from math import tan

import numpy as np
import pytest
from planetary_cases import asymmetric, table51
from planetary_printed_matrices import printed_stiffness

from gearvib.solver.planetary.model import planetary_model
from gearvib.solver.planetary.stiffness import planetary_springs, stiffness_matrix

CASES = {
    "table5.1-p4": lambda: table51(4),
    "asymmetric-p5": lambda: asymmetric(5),
    "asymmetric-unequal-p3": lambda: asymmetric(
        3, planet_spacing="custom", planet_angles_deg=[0.0, 100.8, 230.4]
    ),
}


def _rigid_motions(model) -> np.ndarray:
    """Six rigid-body motions of the whole set plus the carrier-fixed gear-train rotation."""
    n = model.dof_count
    r_off = model.planet_offset_m
    p1, p2 = r_off * tan(model.sun_pressure_rad), -r_off
    out = []
    for omega, t in [
        (np.zeros(3), np.array([1.0, 0, 0])),
        (np.zeros(3), np.array([0, 1.0, 0])),
        (np.zeros(3), np.array([0, 0, 1.0])),
        (np.array([1.0, 0, 0]), np.zeros(3)),
        (np.array([0, 1.0, 0]), np.zeros(3)),
        (np.array([0, 0, 1.0]), np.zeros(3)),
    ]:
        q = np.zeros(n)
        for b, body in enumerate(model.bodies):
            if b < 3:
                frame, centre = np.eye(3), np.array([0.0, 0.0, body.center_of_mass_m])
            else:
                a = model.planet_angles_rad[b - 3]
                frame = np.array(
                    [[np.cos(a), np.sin(a), 0], [-np.sin(a), np.cos(a), 0], [0, 0, 1.0]]
                )
                centre = np.array([p1, p2, body.center_of_mass_m])
            w = frame @ omega
            q[6 * b : 6 * b + 3] = w
            q[6 * b + 3 : 6 * b + 6] = frame @ t + np.cross(w, centre)
        out.append(q)
    train = np.zeros(n)
    rs, rr, rp = model.sun_base_radius_m, model.ring_base_radius_m, model.planet_base_radius_m
    train[2], train[8] = 1.0, -rs / rr
    train[20::6] = -rs / rp
    out.append(train)
    return np.column_stack(out)


@pytest.mark.parametrize("case", CASES)
def test_symmetric_positive_semidefinite(case: str) -> None:
    k = stiffness_matrix(planetary_model(CASES[case]()))
    assert np.abs(k - k.T).max() <= 1e-12 * np.abs(k).max()
    d = 1 / np.sqrt(np.diag(k))
    assert np.linalg.eigvalsh(k * d[:, None] * d[None, :]).min() > -1e-10


@pytest.mark.parametrize("case", CASES)
def test_rigid_motion_deflects_no_mesh_or_planet_bearing(case: str) -> None:
    model = planetary_model(CASES[case]())
    springs = planetary_springs(model)
    internal = np.array(
        [e.split("-bearing")[0] not in ("sun", "ring", "carrier") for e in springs.element]
    )
    mesh = np.array(["planet-" in e and "bearing" not in e for e in springs.element])
    motions = _rigid_motions(model)
    deflection = springs.deflections(motions)
    scale = np.abs(springs.rows).max() * np.abs(motions).max()
    assert np.abs(deflection[internal][:, :6]).max() <= 1e-12 * scale
    # The gear train turning with the carrier held: meshes undeflected (planets spin in bearings).
    assert np.abs(deflection[mesh][:, 6]).max() <= 1e-12 * scale
    # A motion that is not rigid (sun alone rotates) must deflect the sun-planet meshes.
    lone = np.zeros(model.dof_count)
    lone[2] = 1.0
    assert np.abs(springs.deflections(lone)[internal]).max() > 1e-3


@pytest.mark.parametrize("case", CASES)
def test_energy_matrix_equals_printed_submatrices(case: str) -> None:
    """Eqs. (5.28)-(5.50) read as in docs/readings.md#r5-7 reproduce K to round-off."""
    model = planetary_model(CASES[case]())
    k = stiffness_matrix(model)
    scale = np.sqrt(np.outer(np.diag(k), np.diag(k)))
    assert np.abs(k - printed_stiffness(model)).max() / scale.max() < 1e-12
    assert (np.abs(k - printed_stiffness(model)) / scale).max() < 1e-12
