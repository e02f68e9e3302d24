"""Long integrations of the Table 2.1/2.2 pair (200 N·m, ζ = 0.02) characterised by
:mod:`gearvib.solver.pair.motion_survey`: a stable orbit, and the Neimark–Sacker torus beyond
the mesh resonance where time sweeps do not settle (issue 18)."""

import math

import numpy as np
import pytest
from pair_orbit_cases import table_2_1_orbits

from gearvib.solver.pair.motion_survey import survey_motion, unstable_start
from gearvib.solver.pair.orbit_system import FREQUENCY_SCALE_HZ
from gearvib.solver.pair.orbits import balance, balanced_state
from gearvib.solver.pair.period_map import PairPeriodMap
from gearvib.solver.periodic.shooting import ShootingResult, shoot


def period_1_orbit(frequency_Hz: float) -> tuple[PairPeriodMap, ShootingResult]:
    """The period-1 orbit by shooting from a 16-harmonic balance (stable or not)."""
    orbit = table_2_1_orbits()
    period_map = PairPeriodMap(orbit)
    guess = balanced_state(orbit, balance(orbit, frequency_Hz, harmonics=16))
    shot = shoot(period_map, guess, frequency_Hz / FREQUENCY_SCALE_HZ, tolerance=1e-2)
    assert shot.converged
    return period_map, shot


def test_stable_orbit_is_periodic_and_its_exponents_sum_to_the_damping() -> None:
    """At 3000 Hz the orbit is stable: the motion repeats every cycle (residual ≤ 0.5 %), and
    the exponents sum to ln det Φ(T) = −tr(M⁻¹C) T (Liouville: the mesh force is
    conservative in its stiffness part, so only damping shrinks phase volume), within 1e-3."""
    orbit = table_2_1_orbits()
    _, shot = period_1_orbit(3000.0)
    assert shot.stable
    survey = survey_motion(orbit, shot.y, 3000.0, transient_cycles=50, cycles=200)
    character = survey.character
    assert character.label == "periodic" and character.period_cycles == 1
    damping = np.trace(np.linalg.solve(orbit.mass, orbit.damping))
    liouville = -damping * 2.0 * math.pi / (3000.0 / FREQUENCY_SCALE_HZ)
    assert character.lyapunov_exponents.sum() == pytest.approx(liouville, rel=1e-3)


def test_beyond_the_neimark_sacker_point_the_motion_is_a_torus() -> None:
    """At 6600 Hz (down-sweep branch past the resonance peak) the period-1 orbit has a complex
    pair of multipliers outside the unit circle (a Neimark–Sacker bifurcation: why the time
    sweeps never settle there). Started from that orbit, the motion neither repeats nor
    separates: largest exponent 0 within the 0.01 threshold, and the DTE carries sidebands at
    orders 1 ± δ whose δ is the critical multiplier's angle / 2π within 10 % (the torus's
    second frequency is born at that angle; measured 0.0797 against 0.0831). After 2000
    transient cycles the section is a closed curve: its mean radius about its centre changes by
    under 5 % between the first and last 100 kept cycles (after 300 it was still growing 10×)."""
    orbit = table_2_1_orbits()
    period_map, shot = period_1_orbit(6600.0)
    critical = shot.multipliers[0]
    assert abs(critical) > 1.0 and abs(critical.imag) > 0.1
    start = unstable_start(period_map, shot.y, 6600.0 / FREQUENCY_SCALE_HZ)
    survey = survey_motion(orbit, start, 6600.0, transient_cycles=2000, cycles=600)
    character = survey.character
    assert character.label == "quasi-periodic" and character.period_cycles is None
    assert abs(character.lyapunov_exponents[0]) <= 0.01
    delta = abs(math.atan2(critical.imag, critical.real)) / (2.0 * math.pi)
    orders = [line.order for line in character.lines[:4]]
    assert any(abs((1.0 - order) - delta) <= 0.1 * delta for order in orders)
    assert any(abs((order - 1.0) - delta) <= 0.1 * delta for order in orders)
    x, y = survey.section_dte_um, survey.section_dte_quarter_um
    radius = np.hypot(x - x.mean(), y - y.mean())
    assert radius[-100:].mean() == pytest.approx(radius[:100].mean(), rel=0.05)
