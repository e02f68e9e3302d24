"""Numerical verification of the phasing rules and the default contact-line mesh waveform.

Acceptance (issue 7): loads the rules cancel come out below 1e-9 of full addition, those they
keep well above it, for N = 3 … 8 equally spaced and diametrically opposed planets.
"""

import json
from math import cos, radians

import numpy as np
import pytest
from support import EXAMPLES

from gearvib.schemas.planetary import PlanetaryDesign
from gearvib.solver.phasing.rules import phasing_rules
from gearvib.solver.phasing.verification import (
    cancellation_summary,
    synthesize,
    verify_phasing,
)
from gearvib.solver.planetary.assembly import diametrically_opposed_angles, equal_angles
from gearvib.solver.planetary.geometry import carrier_radius_m
from gearvib.solver.planetary.mesh_waveform import (
    contact_lines,
    mesh_load_waveform,
    ring_planet_geometry,
    sun_planet_geometry,
    waveform_harmonics,
)

HARMONICS = 24


def table_5_1(**changes: object) -> PlanetaryDesign:
    document = json.loads((EXAMPLES / "phasing--table5.1-p4.json").read_text())["design"]
    return PlanetaryDesign.model_validate(document | changes)


def scaled(sun: int, planet: int, planets: int, spacing: str = "equal") -> PlanetaryDesign:
    """Table 5.1 proportions (0.8 mm base radius per tooth) with other tooth counts."""
    design = table_5_1(
        sun_teeth=sun,
        planet_teeth=planet,
        ring_teeth=sun + 2 * planet,
        planet_count=planets,
        planet_spacing=spacing,
    )
    for body, teeth in (("sun", sun), ("planet", planet), ("ring", sun + 2 * planet)):
        getattr(design, body).base_radius_mm = 0.8 * teeth
    return design


def verify(design: PlanetaryDesign, angles: np.ndarray):
    sun = mesh_load_waveform(sun_planet_geometry(design, 100.0), 2048).stacked()
    ring = mesh_load_waveform(ring_planet_geometry(design, 100.0), 2048).stacked()
    rules = phasing_rules(design.sun_teeth, design.ring_teeth, angles, HARMONICS)
    phases = np.array(
        [[p.sun_planet_phase_cycles, p.ring_planet_phase_cycles] for p in rules.planets]
    )
    result = verify_phasing(
        sun, ring, angles, phases[:, 0], phases[:, 1], carrier_radius_m(design), HARMONICS
    )
    return rules, result, cancellation_summary(rules, result)


@pytest.mark.parametrize("planets", range(3, 9))
def test_equal_spacing_cancellation(planets: int) -> None:
    sun = 31
    planet = next(zp for zp in range(20, 40) if (2 * sun + 2 * zp) % planets == 0)
    rules, _, summary = verify(scaled(sun, planet, planets), equal_angles(planets))
    assert summary.max_cancelled_relative < 1e-9
    assert summary.min_uncancelled_relative > 1e-3
    assert summary.agrees
    categories = {h.category for h in rules.harmonics}
    assert "in-phase" in categories and "sequential-phase" in categories


@pytest.mark.parametrize("planets", [4, 6, 8])
def test_diametrically_opposed_cancellation(planets: int) -> None:
    sun, planet = 31, 18  # Z_s + Z_r = 98: even, but not divisible by 4, 6 or 8
    design = scaled(sun, planet, planets, "diametrically-opposed")
    angles = diametrically_opposed_angles(planets, sun, sun + 2 * planet)
    rules, result, summary = verify(design, angles)
    assert rules.spacing == "diametrically-opposed"
    assert summary.max_cancelled_relative < 1e-9 and summary.agrees
    for h in rules.harmonics:
        odd = h.harmonic % 2 == 1
        levels = result.members["carrier"].relative[h.harmonic - 1]
        assert (levels[2] < 1e-9) == odd and (levels[0] < 1e-9) == (not odd)


def test_in_phase_thrust_is_full_addition() -> None:
    """Table 5.1, N = 4, p = 2 in-phase: net thrust N·f3 (Eq. 6.18), relative level f3/|f|."""
    design = table_5_1()
    _, result, _ = verify(design, equal_angles(4))
    sun = mesh_load_waveform(sun_planet_geometry(design, 100.0), 2048).stacked()
    c = waveform_harmonics(sun, 2)[2]
    assert result.members["sun"].amplitudes[1, 2] == pytest.approx(4 * abs(c[2]), rel=1e-9)
    assert result.members["sun"].relative[1, 2] == pytest.approx(
        abs(c[2]) / np.linalg.norm(c[:3]), rel=1e-9
    )


def test_user_waveform_random_harmonics() -> None:
    rng = np.random.default_rng(3)
    tau = np.arange(64)[:, None] / 64
    loads = []
    for _ in range(2):
        coeff = rng.normal(size=(10, 6)) + 1j * rng.normal(size=(10, 6))
        p = np.arange(1, 11)[:, None, None]
        loads.append(np.real(coeff[:, None, :] * np.exp(2j * np.pi * p * tau[None])).sum(axis=0))
    angles = equal_angles(5)
    rules = phasing_rules(32, 78, angles, 10)
    phases = np.array([p.sun_planet_phase_cycles for p in rules.planets])
    result = verify_phasing(loads[0], loads[1], angles, phases, phases, 0.05, 10)
    assert cancellation_summary(rules, result).agrees


def test_synthesis_is_an_exact_time_shift() -> None:
    rng = np.random.default_rng(1)
    harmonics = np.zeros((6, 2), complex)
    harmonics[1:] = rng.normal(size=(5, 2)) + 1j * rng.normal(size=(5, 2))
    base = synthesize(harmonics, 0.0, 32)
    assert synthesize(harmonics, 3 / 32, 32) == pytest.approx(np.roll(base, -3, axis=0), abs=1e-12)
    assert waveform_harmonics(base, 5) == pytest.approx(harmonics, abs=1e-12)


def test_contact_lines_mean_length() -> None:
    """Mean total contact-line length of a helical mesh is ε_α b / cos ψ_b (independent)."""
    geometry = sun_planet_geometry(table_5_1(), 100.0)
    total, _, _ = contact_lines(geometry, np.arange(4096) / 4096)
    expected = geometry.profile_contact_ratio * geometry.face_width_m / cos(radians(28.5))
    assert total.mean() == pytest.approx(expected, rel=1e-6)
    assert geometry.profile_contact_ratio == pytest.approx(1.557, abs=1e-3)
    assert geometry.overlap_ratio == pytest.approx(
        0.020 * np.tan(radians(28.5)) / (2 * np.pi * 0.8e-3), rel=1e-9
    )
    assert total.std() > 1e-3 * total.mean()  # the stiffness fluctuates: ε_β is not an integer


def test_mean_mesh_loads_balance_the_planet() -> None:
    """Sun torque −T/N per mesh; the planet's mesh torques and axial forces cancel on average."""
    design = table_5_1()
    sun = mesh_load_waveform(sun_planet_geometry(design, 100.0), 2048).stacked().mean(axis=0)
    ring = mesh_load_waveform(ring_planet_geometry(design, 100.0), 2048).stacked().mean(axis=0)
    assert sun[5] == pytest.approx(-100.0 / 4, rel=1e-9)
    assert sun[2] + ring[2] == pytest.approx(0, abs=1e-9 * abs(sun[2]))
    centre = np.array([carrier_radius_m(design), 0, 0])
    spin = -(sun[5] + ring[5]) + np.cross(centre, sun[:3] + ring[:3])[2]
    assert spin == pytest.approx(0, abs=1e-9 * abs(sun[5]))
